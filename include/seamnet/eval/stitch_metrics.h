#pragma once
/// Stitch-level evaluation (issue 6 §5): how well predicted seams reproduce the ground truth.
///
/// Definitions (also in docs/RESULTS.md):
///  - point correspondence: every ground-truth seam is sampled every `step_cm` along BOTH of its
///    sides (sample k at (k + ½)·step). A sample on panel P at position s is right when some
///    predicted seam covers s on P and maps it to the true partner panel within `tol_cm`
///    (Euclidean, in the partner panel's frame) of the true partner point. Recall = right samples
///    / ground-truth samples; precision likewise from samples along the predicted seams checked
///    against the ground truth.
///  - seam F1: a predicted seam matches a ground-truth seam of the same panel pair when the
///    interval IoU is ≥ `iou` on both sides (greedy one-to-one, best IoU first).
///  - connectivity F1: over unordered pairs of different panels joined by at least one seam.
///  - RLE: for every ground-truth connected (pair, panel side), |L_pred − L_gt| / L_gt where L is the
///    total seam length on that panel for that pair; averaged.
///  - overlap ratio: share of predicted seams one of whose sides overlaps another predicted side on
///    the same panel by more than `overlap_tol_cm`.
///  - boundary Dice: 2|P ∩ G| / (|P| + |G|) in arc length, summed over (pair, panel side).

#include <array>
#include <map>
#include <utility>
#include <vector>

#include "seamnet/raster/canonical.h"
#include "seamnet/seams/seam.h"

namespace seamnet {

struct StitchMetricsOptions {
  double step_cm = 1.0;
  double tol_cm = 2.0;
  double iou = 0.5;
  double overlap_tol_cm = 0.5;
  double success_f1 = 0.95;
  /// Per panel (−1: unknown), the panel's label: when given, evaluate_stitches also counts the
  /// point samples per unordered pair of the labels of a seam's two panels (StitchCounts::by_labels).
  std::vector<int> panel_labels;
};

/// Counts, so that garments can be summed (micro averages).
struct StitchCounts {
  long point_gt = 0, point_gt_right = 0;      ///< recall side
  long point_pred = 0, point_pred_right = 0;  ///< precision side
  std::array<long, kNumSeamTypes> type_gt{}, type_gt_right{};      ///< by ground-truth type
  std::array<long, kNumSeamTypes> type_pred{}, type_pred_right{};  ///< by predicted type
  long seam_gt = 0, seam_pred = 0, seam_matched = 0;
  long pair_gt = 0, pair_pred = 0, pair_matched = 0;
  double rle_sum = 0;
  long rle_n = 0;
  long overlap_seams = 0;  ///< predicted seams with an overlapping side
  double dice_inter = 0, dice_total = 0;
  int garments = 0, garments_success = 0;
  /// With StitchMetricsOptions::panel_labels: (lower label, higher label) → {ground-truth samples,
  /// right ones, predicted samples, right ones} of the seams between panels of those labels.
  std::map<std::pair<int, int>, std::array<long, 4>> by_labels;

  void add(const StitchCounts& o);
};

double f1(double precision, double recall);

struct StitchScores {
  double point_precision = 0, point_recall = 0, point_f1 = 0;
  double seam_precision = 0, seam_recall = 0, seam_f1 = 0;
  double conn_precision = 0, conn_recall = 0, conn_f1 = 0;
  double rle = 0, overlap_ratio = 0, boundary_dice = 0, success_rate = 0;
  std::array<double, kNumSeamTypes> type_recall{}, type_precision{}, type_f1{};
};

/// Scores from (summed) counts.
StitchScores score(const StitchCounts& counts);

/// Counts for one garment. `boundaries` belong to the pattern's panels; seams are in stored-loop
/// positions (as everywhere in seamnet). Predicted seams should be typed (classify_seams) for the
/// per-type precision.
StitchCounts evaluate_stitches(const std::vector<Boundary>& boundaries, const std::vector<Seam>& truth,
                               const std::vector<Seam>& predicted, const StitchMetricsOptions& options = {});

/// Predicted seams with panel p renamed perm[p] (a permutation of panel indices within groups of
/// congruent panels, raster::congruent_panels): every side on a moved panel keeps its canonical
/// positions σ on the new panel (so the same stretch of the same shape), and where the two
/// panels' stored loops run opposite ways the side's direction and the knots are flipped so that
/// the seam still joins the same points.
std::vector<Seam> permute_seams(const std::vector<Seam>& seams, const std::vector<int>& perm,
                                const std::vector<raster::CanonicalBoundary>& canonical);

/// Renamings of congruent panels to start the search of evaluate_stitches_interchangeable from:
/// (1) by votes: predicted member m to the member of its group that the truth sews where the
/// prediction sews m to panels outside the group (overlap in cm, greedily, largest first; the rest
/// keep their names where free); (2) for every group whose in-group seams form one cycle through
/// all members in both the prediction and the truth (a ring of gores), each turn and reflection of
/// the predicted cycle onto the true one, on top of (1).
std::vector<std::vector<int>> renaming_starts(const std::vector<Boundary>& boundaries, const std::vector<int>& group,
                                              const std::vector<Seam>& truth, const std::vector<Seam>& predicted);

/// evaluate_stitches up to interchangeable panels. Congruent panels (`group`, as from
/// congruent_panels) are the same piece of fabric: which of two identical cuffs the file sews to
/// the left sleeve, or which of twelve equal gores to which, is not in the pattern. This scores
/// the predicted seams under the renaming of congruent panels that agrees best with the ground
/// truth (right point samples, recall + precision side): hill climbing over swaps within each
/// group (groups of up to 24 panels), from the best of the identity, renaming_starts and the
/// chained votes (the votes cast again on the prediction renamed by the votes so far, composed,
/// while the renaming changes, up to 4 rounds: a chain of congruent groups such as cuffs on
/// sleeves and cuff skirts on cuffs), until no swap helps. `perm_out` (optional)
/// receives the renaming. With no group of two or more it is evaluate_stitches.
StitchCounts evaluate_stitches_interchangeable(const std::vector<Boundary>& boundaries,
                                               const std::vector<raster::CanonicalBoundary>& canonical,
                                               const std::vector<int>& group, const std::vector<Seam>& truth,
                                               const std::vector<Seam>& predicted,
                                               const StitchMetricsOptions& options = {},
                                               std::vector<int>* perm_out = nullptr);

}  // namespace seamnet
