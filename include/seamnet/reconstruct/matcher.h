#pragma once
/// The learned cluster matcher of reconstruction step 3 (paper §4.3.5, "cluster matching"): which
/// cluster of panel A's seam segments is sewn to which cluster of panel B's, for one candidate
/// pair with several clusters on a side.
///
/// The paper scores cluster pairs with a small learned network. Ours is a logistic model over
/// eight mirror-invariant features of a pair (cluster a read forward, cluster b backward — the
/// direction they are sewn in):
///   0 |log(sewn_a / sewn_b)|                 length agreement
///   1 Σ |turning_a − turning_b| inside        shape of the two stretches (24 samples)
///   2 Σ |turning_a − turning_b| beyond ends   what lies just past the seam ends (2 × 4 samples)
///   3 |end turn_a − end turn_b| at the start  corner agreement where the seam starts
///   4 |end turn_a − end turn_b| at the end    … and where it ends
///   5 |sewn_a / L_a − sewn_b / L_b|           share of each panel's boundary
///   6 |#segments_a − #segments_b|             a dart splits one side only
///   7 Σ over both ends |sewn_a − sewn_b| just beyond the ends (4 points in 6 cm), where "sewn"
///     is what any pair's evidence claims on that panel: the context that tells the two ends of
///     a symmetric stretch apart (a waistband's short side: the skirt-side end meets the
///     skirt-side end). Features 0–6 tie exactly there.
/// p(match) = σ(w · standardised(f) + b); the assignment minimises Σ −log p. The geometric
/// fallback (no matcher loaded) minimises f0 + f1 + f2 + f3 + f4 instead, with unit weights.
/// Trained (`seamnet train matcher`) on clusters of ground-truth seam maps of the training split;
/// labels from the ground-truth seams. Everything here is plain C++ (no LibTorch).

#include <array>
#include <string>
#include <vector>

#include "seamnet/reconstruct/reconstruct.h"

namespace seamnet {

constexpr int kNumMatchFeatures = 8;
using MatchFeatures = std::array<double, kNumMatchFeatures>;

/// Short name of feature k ("log_length_ratio", …).
const char* match_feature_name(int k);

/// Unit-weight sum of features 0–4: the geometric matching cost.
double geometric_match_cost(const MatchFeatures& f);

struct ClusterMatcher {
  MatchFeatures mean{}, scale{};  ///< standardisation: z = (f − mean) / scale
  MatchFeatures weight{};
  double bias = 0;

  double logit(const MatchFeatures& f) const;
  double probability(const MatchFeatures& f) const;
  /// −log p(match), clamped to [0, 30].
  double cost(const MatchFeatures& f) const;
};

/// JSON: {"format":"seamnet-cluster-matcher","version":1,"features":[…],"mean":[…],"scale":[…],
/// "weight":[…],"bias":b, …provenance}. Reading names `source` and the bad field on error.
std::string cluster_matcher_to_json(const ClusterMatcher& m, const std::string& provenance_json = "{}");
ClusterMatcher cluster_matcher_from_json(const std::string& text, const std::string& source);
ClusterMatcher load_cluster_matcher(const std::string& path);
/// Writes atomically (temporary file + rename).
void save_cluster_matcher(const ClusterMatcher& m, const std::string& path, const std::string& provenance_json = "{}");

/// One ambiguous candidate pair (more than one cluster on a side) from ground-truth seam maps:
/// the features of every cluster pair and whether a ground-truth seam joins them.
struct MatchProblem {
  std::vector<std::vector<MatchFeatures>> features;  ///< [cluster of A][cluster of B]
  std::vector<std::vector<bool>> truth;
};

/// The ambiguous pairs of one pattern whose ground-truth seams are `gt`, clustered exactly as
/// reconstruct_seams clusters evidence_from_seams(gt) (same options).
std::vector<MatchProblem> match_problems(const Pattern& pattern, const std::vector<Boundary>& boundaries,
                                         const std::vector<Seam>& gt, const ReconstructOptions& options = {},
                                         int samples_per_cm = 2);

/// The least-cost assignment used by reconstruction: min(m, n) (row, column) pairs.
std::vector<std::pair<size_t, size_t>> assign_clusters(const std::vector<std::vector<double>>& cost);

/// Mean logistic loss over the examples plus l2/2 · |w|² (not the bias), on standardised features;
/// `grad` (optional) gets d/d(weight…, bias).
double matcher_loss(const ClusterMatcher& m, const std::vector<std::pair<MatchFeatures, bool>>& examples, double l2,
                    std::array<double, kNumMatchFeatures + 1>* grad = nullptr);

struct MatcherTrainOptions {
  double l2 = 1e-3;
  int iterations = 50;  ///< Newton steps (the loss is convex; it converges in far fewer)
};

/// Fits mean/scale on the examples, then the weights by Newton's method. Deterministic.
ClusterMatcher train_cluster_matcher(const std::vector<std::pair<MatchFeatures, bool>>& examples,
                                     const MatcherTrainOptions& options = {});

/// Share of problems whose assignment under `matcher` (null: geometric) holds as many true
/// matches as it can: min(#true pairs, min(m, n)).
double assignment_accuracy(const std::vector<MatchProblem>& problems, const ClusterMatcher* matcher);
/// The same for a perfect scorer (cost 0 for true pairs, 1 otherwise): what assignment allows.
double assignment_accuracy_ceiling(const std::vector<MatchProblem>& problems);

}  // namespace seamnet
