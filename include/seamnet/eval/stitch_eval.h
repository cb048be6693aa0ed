#pragma once
/// Runs a seam predictor over a folder of ground-truth patterns and sums the stitch metrics.

#include <functional>
#include <string>
#include <vector>

#include "seamnet/eval/stitch_metrics.h"
#include "seamnet/pattern/pattern.h"
#include "seamnet/reconstruct/reconstruct.h"

namespace seamnet {

/// Predicts seams for a pattern whose stitches it must not look at (the evaluator removes them
/// before calling). `boundaries` belong to `pattern`.
/// Predicts seams for `pattern` (stitches removed). `truth` (the ground-truth pattern) is passed for
/// oracle diagnostics only (eval stitches --oracle-graph / --oracle-labels); a real predictor
/// ignores it.
using SeamPredictor = std::function<std::vector<Seam>(const Pattern& pattern, const std::vector<Boundary>& boundaries,
                                                      const Pattern& truth)>;

struct StitchEvalResult {
  StitchCounts counts;
  /// The same predictions scored up to interchangeable panels (evaluate_stitches_interchangeable
  /// with raster::congruent_panels of the ground truth), and how many garments had congruent
  /// panels / were scored under a renaming other than the identity.
  StitchCounts counts_interchangeable;
  int garments_with_congruent = 0, garments_renamed = 0;
  /// The point samples of counts_interchangeable per pair of ground-truth panel labels (read from
  /// the files' panel names before any anonymising; −1 where a name gives none): where the
  /// remaining loss lies (StitchCounts::by_labels).
  std::map<std::pair<int, int>, std::array<long, 4>> by_labels;
  /// With StitchEvalOptions::by_names: the same samples per pair of panel-name kinds
  /// (panel_name_kind of the files' names: "sl_cuff_skirt", "collar_back", "torso"), over all
  /// garments and per garment (file → its pairs): which pieces of which garments lose.
  using NameTally = std::map<std::pair<std::string, std::string>, std::array<long, 4>>;
  NameTally by_names;
  std::vector<std::pair<std::string, NameTally>> per_garment_by_names;
  /// With by_names, per garment: the sewn pairs of different panels (the files' panel names, lower
  /// name first) that the prediction misses and those it sews falsely, under the renaming that
  /// counts_interchangeable scored: which pairs lose the connectivity F1.
  struct PairErrors {
    std::vector<std::pair<std::string, std::string>> missed, false_pairs;
  };
  std::vector<std::pair<std::string, PairErrors>> per_garment_pairs;
  int patterns = 0;
  std::vector<std::pair<std::string, std::string>> failures;  ///< file, message
  std::vector<std::pair<std::string, double>> per_garment_f1;  ///< file, point F1
  std::vector<std::pair<std::string, double>> per_garment_f1_interchangeable;  ///< file, point F1 up to interchangeable panels
};

struct StitchEvalOptions {
  StitchMetricsOptions metrics;
  int threads = 2;
  /// Only these pattern ids (file stem without `_specification`); empty: all.
  std::vector<std::string> ids;
  int limit = 0;  ///< at most this many patterns (0: all), after sorting by name
  /// Ignore the predictor and reconstruct from ground-truth seam maps instead
  /// (evidence_from_seams → reconstruct_seams): the ceiling the networks can reach through this
  /// reconstruction.
  bool oracle = false;
  int oracle_samples_per_cm = 2;
  ReconstructOptions oracle_reconstruct;  ///< e.g. a learned cluster matcher
  /// ≥ 0: every pattern is first anonymised (pattern.h `anonymised`, seed mixed from this and the
  /// file name) as held-out evaluations do — panel order shuffled, names, labels and placement
  /// gone — and scored on that. The file order of GarmentCode patterns is structured (the left
  /// cuff before the right one), so ties between identical panels broken in file order agree with
  /// the file's names more often than chance would (docs/RESULTS.md "Session 10").
  int64_t anonymise_seed = -1;
  /// The predictor sees each pattern without its split-only vertices (raster::
  /// with_split_vertices_merged), as held-out runs and CAD exports give it; scored against the
  /// file's own seams (positions are unchanged).
  bool merge_splits = false;
  /// Also tally the samples per pair of panel-name kinds (StitchEvalResult::by_names).
  bool by_names = false;
};

/// A GarmentCode panel name without its side and front/back marks and trailing numbers, the kind
/// of piece it names: "left_sleeve_f" → "sleeve", "sl_right_cuff_skirt_b" → "sl_cuff_skirt",
/// "pant_f_l" → "pant", "right_ftorso" → "torso", "skirt_panel_3" → "skirt_panel",
/// "wb_front" → "wb_front". A diagnostic for ground-truth files; the predictor never sees names.
std::string panel_name_kind(const std::string& name);

/// Pattern files under `dir` (recursively), sorted; filtered by `ids` when given.
std::vector<std::string> list_pattern_files(const std::string& dir, const std::vector<std::string>& ids = {});

/// The by_labels table (up to interchangeable panels), label pairs ordered by the samples they lose
/// (missed ground-truth samples + wrong predicted ones), at most `rows` of them.
std::string format_by_labels(const StitchEvalResult& r, int rows = 30);
/// The same for by_names.
std::string format_by_names(const StitchEvalResult& r, int rows = 30);

/// Evaluates `predictor` on every file. Ground truth from each file's stitches.
StitchEvalResult evaluate_stitch_predictor(const std::vector<std::string>& files, const SeamPredictor& predictor,
                                           const StitchEvalOptions& options = {});


/// Formats the overall and per-type table.
std::string format_stitch_scores(const StitchEvalResult& result);
Json stitch_scores_json(const StitchEvalResult& result);

}  // namespace seamnet
