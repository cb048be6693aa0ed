#pragma once
/// Seam correspondence reconstruction (paper §4.3.5): from per-pair seam probabilities read at
/// boundary samples to Seams.
///
/// Steps, per candidate pair (A, B):
///  1. segments: runs of samples above `threshold` on each panel's loop, short gaps closed, short
///     runs dropped, ends snapped to nearby corners;
///  2. clustering: consecutive segments of one panel join a cluster when the gap between them is
///     short or is (mostly) covered by a self-stitch of that panel (a dart between two halves of a
///     waist seam);
///  3. cluster matching across A and B: the assignment with the least summed cost, where the cost
///     of sewing cluster a (read forward) to cluster b (read backward) is −log p(match) of the
///     learned matcher (matcher.h) when one is given; the geometric fallback adds |log length
///     ratio|, the difference of their turning profiles (unsigned, so mirror images agree) and of
///     the boundary turn at the ends that meet;
///  4. intra-cluster correspondence: both clusters' sewn lengths are mapped proportionally onto each
///     other, A forward against B backward; the union of both sides' segment ends cuts the cluster
///     into one-to-one pieces, so one-to-one, many-to-one and many-to-many come out of one rule.
///     Self pairs: the segments of the panel pair up with each other (a single segment — a dart
///     whose legs meet at the tip — is cut at its sharpest corner near the middle).
/// Direction: sides run opposite along the **stored** loops (98.9 % of GarmentCode's seams do; see
/// docs/RESULTS.md). Finally overlaps between seams on one boundary are resolved by confidence.

#include <memory>
#include <string>
#include <vector>

#include "seamnet/seams/seam.h"

namespace seamnet {

struct ClusterMatcher;  // matcher.h

/// Seam probability at sorted boundary positions of one panel.
struct BoundaryEvidence {
  std::vector<double> position_cm;  ///< #S, ascending in [0, L)
  std::vector<float> prob;          ///< #S
};

/// Evidence for one candidate pair (A ≤ B; A == B for self-stitches).
struct PairEvidence {
  int panel_a = -1, panel_b = -1;
  BoundaryEvidence a, b;     ///< for a self pair only `a` is used
  double pair_probability = 1.0;
  /// Stage 1's probability of a rival pair this one beat for the same stretch (the predictor's
  /// twin competitions), else 0: the seam confidence floor (min_seam_confidence) reads the larger
  /// of the two, the order of confidence only pair_probability.
  double rival_probability = 0.0;
};

struct ReconstructOptions {
  double threshold = 0.5;
  double min_segment_cm = 0.5;
  /// A run shorter than min_segment_cm is kept when both its ends snap to corners and the edge
  /// between them is at least min_segment_cm long (a short edge lit for most of its length).
  bool short_whole_edges = true;
  double close_gap_cm = 1.0;
  double snap_corner_cm = 1.5;
  double corner_turn_deg = 20.0;
  double cluster_gap_cm = 3.0;
  /// A pair whose sewn lengths differ by more than this factor is reported as suspicious.
  double max_gathering = 3.0;
  /// true: such a matched cluster pair is dropped instead of only reported.
  bool drop_over_gathering = false;
  /// Seams whose confidence (mean map probability of the two clusters × the pair's stage-1
  /// probability) is below this are dropped. 0 keeps all.
  double min_seam_confidence = 0;
  /// … unless the two clusters' mean map probability is at least this (the maps are sure where
  /// stage 1 doubted the pair). > 1: never.
  double sure_map_confidence = 2.0;
  /// Step 3b: a matched cluster more than balance_min_ratio shorter than its partner, but at
  /// least balance_min_share of the partner's length, takes in the
  /// unmatched clusters of its side next to it (gaps ≤ balance_gap_cm, filled) while that brings
  /// the lengths closer, kept when they then differ ≤ balance_max_ratio. A gap more than a quarter
  /// claimed by another pair's run of mean map value ≥ balance_block_confidence stops it, and so
  /// does a vertex in the gap turning more than balance_max_turn_deg (the corners of a godet's V).
  bool balance_clusters = false;
  double balance_min_ratio = 1.8;
  double balance_min_share = 0.4;
  double balance_max_ratio = 1.25;
  double balance_gap_cm = 15.0;
  double balance_block_confidence = 0.6;
  double balance_max_turn_deg = 45.0;
  /// Step 3 scores cluster pairs with this learned matcher (matcher.h); null: the geometric cost.
  std::shared_ptr<const ClusterMatcher> matcher;
};

struct ReconstructResult {
  std::vector<Seam> seams;            ///< typed (classify_seams)
  std::vector<std::string> warnings;  ///< suspicious length mismatches and dropped pieces
};

/// Reconstructs seams for a whole garment from the evidence of all its candidate pairs.
ReconstructResult reconstruct_seams(const Pattern& pattern, const std::vector<Boundary>& boundaries,
                                    const std::vector<PairEvidence>& evidence,
                                    const ReconstructOptions& options = {});

/// How many times the longer of two sewn lengths is the shorter (≥ 1).
double length_ratio(double x, double y);

/// The part of seam `s` between fractions u0 and u1 of side A, the correspondence taken linear
/// (two knots).
Seam sub_seam(const Seam& s, double u0, double u1, const Boundary& a, const Boundary& b);

/// Cuts off the end of side A (and B in proportion) that overlaps `taken`, however little; false
/// when the overlap lies inside the side or leaves less than `min_cm` of it.
bool trim_side_a(Seam& s, const BoundaryInterval& taken, const std::vector<Boundary>& boundaries, double min_cm);

/// Samples positions i·L/S, i < S, on a loop of length L.
std::vector<double> uniform_positions(double loop_length, int samples);

/// Ground-truth evidence: probability 1 at the samples a seam of that pair covers, 0 elsewhere;
/// one PairEvidence for every pair that has a seam. The oracle for testing reconstruction.
std::vector<PairEvidence> evidence_from_seams(const std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                                              int samples_per_cm = 2);

/// Positions (stored loop) of the panel's corners: vertices where the boundary turns by more than
/// `turn_deg`.
std::vector<double> corner_positions(const Panel& panel, const Boundary& boundary, double turn_deg);

/// (position, turn angle in degrees) of every vertex of the panel, in loop order.
std::vector<std::pair<double, double>> vertex_turns(const Panel& panel, const Boundary& boundary);

}  // namespace seamnet
