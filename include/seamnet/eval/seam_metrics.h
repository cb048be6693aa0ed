#pragma once
/// Stage-2 metrics (paper Table 2), from plain arrays so they live in the core library.
///
/// Every quantity is about one garment's ordered pairs (a, b) with a ground-truth seam ("GT pairs";
/// a = b for self seams) and the predicted map of each on panel a's boundary. A predicted pixel or
/// sample is "on" when its probability ≥ `threshold` (0.5). Definitions (docs/RESULTS.md repeats them):
///
///   Pixel Dice    per GT pair: 2|P ∩ T| / (|P| + |T|) over panel a's boundary pixels (P predicted
///                 on, T ground truth); the mean over all GT pairs of all garments (macro).
///   Arc Dice      the same over the S boundary samples (equal arc length), so it does not depend on
///                 the image resolution: each sample stands for L/S cm of boundary.
///   RLE           per GT pair: |ℓ(P) − ℓ(T)| / ℓ(T), ℓ = (on samples) · L/S; mean over GT pairs.
///   Overlap ratio per panel a: samples that are on in the maps of two or more different pairs
///                 (a, ·), divided by the samples on in at least one; summed over panels and garments
///                 before dividing (Σ overlapping / Σ claimed).
///   Empty rate    for false candidate pairs (no GT seam): the share whose map has no sample on.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace seamnet {

/// One predicted map of an ordered pair, read at the boundary pixels and at the samples.
struct SeamMapObservation {
  int panel = -1, partner = -1;
  bool has_truth = false;               ///< a GT pair (false: a false candidate pair)
  std::vector<float> pixel_prob;        ///< at panel a's boundary pixels (any fixed order)
  std::vector<uint8_t> pixel_truth;     ///< same order; all 0 for a false pair
  std::vector<float> sample_prob;       ///< #S, at the boundary samples
  std::vector<uint8_t> sample_truth;    ///< #S
  double loop_length_cm = 0;            ///< L of panel a
};

class SeamMetrics {
 public:
  explicit SeamMetrics(double threshold = 0.5) : threshold_(threshold) {}
  /// All observed pairs of one garment (the overlap ratio needs them together).
  void add_garment(const std::vector<SeamMapObservation>& pairs);

  struct Scores {
    double pixel_dice = 0, arc_dice = 0, rle = 0, overlap_ratio = 0, empty_rate = 0;
    int64_t gt_pairs = 0, false_pairs = 0, garments = 0;
    int64_t overlap_samples = 0, claimed_samples = 0;
  };
  Scores compute() const;

 private:
  double threshold_;
  double dice_sum_ = 0, arc_sum_ = 0, rle_sum_ = 0;
  int64_t gt_ = 0, false_ = 0, empty_ = 0, garments_ = 0, overlap_ = 0, claimed_ = 0;
};

std::string format_seam_scores(const SeamMetrics::Scores& s);
nlohmann::json seam_scores_json(const SeamMetrics::Scores& s);

}  // namespace seamnet
