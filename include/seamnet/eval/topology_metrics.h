#pragma once
/// Stage-1 metrics (paper Table 1), computed from plain numbers so they live in the core library.
///
/// Definitions (docs/RESULTS.md repeats them next to the table):
///   LA    label accuracy: correct / labelled panels, over all panels of all garments (micro).
///   pairs every unordered pair {i, j}, i ≠ j, of panels of the same garment; positive when the
///         ground truth sews them together. Scores are the predicted connection probabilities.
///   E-P, E-R, E-F1 at threshold t: a pair is predicted connected when score ≥ t; precision,
///         recall and F1 over all pairs of all garments (micro).
///   THR   the t maximising E-F1 over the distinct scores (ties broken towards the larger t);
///         E-F1, E-P, E-R are reported at THR.
///   MAP   average precision of the pair ranking, micro over all pairs:
///         AP = Σ_k P(k) · 1[pair k positive] / #positives, pairs sorted by decreasing score,
///         tied scores form one block (each positive of the block gets the block's end precision).
///
/// Interchangeable panels (raster::interchangeable_panels: identical inputs, so identical outputs
/// of any permutation-equivariant model) bound what any model can score, and make the strict LA
/// count a file artefact (which of two identical cuffs the file calls "left") as an error. With
/// add_garment_symmetry the scores also carry:
///   LA~   LA up to interchangeable panels: per group of interchangeable panels, the size of the
///         multiset intersection of true and predicted labels (so {left, right} for two identical
///         cuffs is right in either order), summed over groups / labelled panels.
///   LA*   the LA ceiling: per group the count of its most frequent true label — the most any model
///         that gives identical panels the same label can get right under the strict LA.
///   E-F1*, MAP*  the connectivity ceilings: pairs fall into classes (group of i, group of j); an
///         equivariant model scores every pair of a class the same, so the best it can do is to
///         score each pair with its class's share of sewn pairs. E-F1* and MAP* are E-F1 (at its
///         best threshold) and MAP of those oracle scores.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace seamnet {

/// Accumulates panels and pairs garment by garment.
class TopologyMetrics {
 public:
  explicit TopologyMetrics(int num_labels = 12);

  /// One panel: ground truth (−1 = unknown, not counted) and prediction.
  void add_label(int truth, int predicted);
  /// One unordered pair: score in [0, 1] and ground truth.
  void add_pair(float score, bool connected);
  /// One garment's interchangeable-panel structure: group[i] (interchangeable_panels), truth[i]
  /// (−1 = unknown, not counted), predicted[i] (the labels the predictor outputs), connected
  /// (#N·N ground-truth connectivity, row-major). Adds to LA~, LA*, E-F1* and MAP*; the strict
  /// scores still come from add_label / add_pair only.
  void add_garment_symmetry(const std::vector<int>& group, const std::vector<int>& truth,
                            const std::vector<int>& predicted, const std::vector<uint8_t>& connected);

  struct Scores {
    double label_accuracy = 0;  ///< LA in [0, 1]
    double f1 = 0, precision = 0, recall = 0, threshold = 0.5;  ///< at THR
    double f1_at_half = 0;      ///< E-F1 at t = 0.5, for reference
    double candidate_threshold = 0.3, candidate_precision = 0, candidate_recall = 0;  ///< at set_candidate_threshold
    double average_precision = 0;  ///< MAP
    int64_t panels = 0, pairs = 0, positive_pairs = 0;
    std::vector<double> class_accuracy;   ///< per class (NaN when the class never occurs)
    std::vector<int64_t> class_count;
    std::vector<std::vector<int64_t>> confusion;  ///< [truth][predicted]
    bool has_symmetry = false;             ///< add_garment_symmetry was called
    double label_accuracy_interchangeable = 0;  ///< LA~
    double label_accuracy_ceiling = 0;          ///< LA*
    double f1_ceiling = 0, average_precision_ceiling = 0;  ///< E-F1*, MAP*
    int64_t interchangeable_panels = 0;    ///< labelled panels in groups of two or more
  };
  /// compute() also reports E-P / E-R at this threshold; 0.3 is seamnet predict's default
  /// candidate threshold (PredictorOptions::connectivity_threshold).
  void set_candidate_threshold(double t) { candidate_threshold_ = t; }
  Scores compute() const;

 private:
  int num_labels_;
  double candidate_threshold_ = 0.3;
  std::vector<std::vector<int64_t>> confusion_;
  std::vector<std::pair<float, bool>> pairs_;
  bool has_symmetry_ = false;
  int64_t sym_labelled_ = 0, sym_right_ = 0, ceiling_right_ = 0, sym_grouped_ = 0;
  std::vector<std::pair<float, bool>> oracle_pairs_;
};

/// The scores as a multi-line table (Table-1 columns, per-class accuracy, confusion matrix).
std::string format_topology_scores(const TopologyMetrics::Scores& s);
nlohmann::json topology_scores_json(const TopologyMetrics::Scores& s);

}  // namespace seamnet
