#pragma once
/// The canonical boundary: what of a panel's outline the networks are allowed to see (§4.1).
///
/// A GarmentCode panel carries vertices that a real 2D pattern does not have: wherever a seam ends in
/// the middle of an edge, GarmentCode splits the edge there, so the vertex list leaks where the
/// seams are. The loop direction (clockwise for mirrored panels, counter-clockwise otherwise) and
/// vertex 0 are file artefacts too. A CanonicalBoundary removes all three:
///
///  1. **Merge.** Neighbouring edges that are one curve continuing are joined: two lines on one line,
///     two arcs of one circle turning the same way, two Bézier pieces that are the de Casteljau
///     halves of one Bézier of the same degree (checked by splitting the rebuilt parent again).
///  2. **Quantise.** Rebuilding a Bézier parent from its halves is exact only up to rounding, so the
///     interior control points of every Bézier (merged or not) are rounded to a 2⁻¹⁶ cm grid. Every
///     arc is rebuilt from its end points, radius and turn (`Curve::arc_through`; a merged arc keeps
///     its first piece's radius, and sweeps within 1e-6 rad of π count as half circles, so that
///     rounding cannot pick the other centre); whole circles get a quantised centre and radius.
///     Lines and end points are exact already (`Curve::split` keeps them). After this the pieces of
///     a pattern and of the same pattern with edges split are the same numbers, so everything
///     computed from them (images, descriptors, segments, samples) is bit-identical. A coordinate
///     within ~1e-13 cm of a rounding midpoint could still round differently (probability ~1e-8 per
///     coordinate on the 1.5e-5 cm grid); over the whole 4 678-pattern corpus no panel does.
///
/// GarmentCode sometimes re-fits the halves of a split Bézier instead of cutting it exactly; those
/// junctions are tangent-continuous but not one curve, so they stay. They are not corners and no
/// channel marks piece junctions, so the networks cannot see them.
///  3. **Orient and start.** The loop is made clockwise (the paper's convention) and rotated to
///     start at a corner: the corner with the largest y (ties: smallest x). A loop without corners
///     starts at its highest point, the piece there being split.
///
/// Positions on the canonical loop are written σ (cm, clockwise from the canonical start) to tell
/// them from the stored-loop positions s of pattern.h. Each piece remembers the stretch of the stored
/// loop it covers, so σ ↔ s maps both ways (piecewise linear per piece; exact at piece ends).
///
/// Failure modes: a corner whose turn is close to `corner_deg` may flip between corner and smooth
/// under augmentation (never under splitting: merged junctions are not candidates); a genuinely
/// different curve that happens to continue another within `merge_tol_cm` is merged (harmless: the
/// shape changes by less than the tolerance).

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "seamnet/geometry/curve.h"
#include "seamnet/pattern/pattern.h"
#include "seamnet/seams/seam.h"

namespace seamnet::raster {

struct CanonOptions {
  /// A junction where the boundary turns by more than this is a corner (degrees). Corners delimit
  /// the smooth segments of §4.1 and pick the start point. 20° matches SeamOptions::smooth_turn_deg.
  double corner_deg = 20.0;
  /// Two curves "continue each other" when the rebuilt merged curve reproduces both within this (cm).
  double merge_tol_cm = 1e-3;
  /// Bézier interior control points are rounded to multiples of this (cm); ≤ 0 disables.
  double control_grid_cm = 1.0 / 65536.0;
  /// > 0: after canonicalisation every corner-to-corner segment is replaced by straight pieces of
  /// (about) this length (cm), corners kept exactly. 0: keep the exact curves.
  double resample_spacing_cm = 0;
};

/// One piece of the canonical loop: a curve traversed clockwise, and the stretch of the stored loop
/// it covers: stored positions [stored_from_cm, stored_from_cm + stored_len_cm] (may run past the
/// stored loop's length, i.e. wrap past vertex 0).
struct CanonicalPiece {
  Curve curve;
  double stored_from_cm = 0;
  double stored_len_cm = 0;
};

class CanonicalBoundary {
 public:
  CanonicalBoundary() = default;
  /// Canonicalises one panel's loop. Throws seamnet::Error when the panel has no edges or no length.
  explicit CanonicalBoundary(const Panel& panel, const CanonOptions& options = {});

  /// Pieces in clockwise order, pieces()[0] starting at the canonical start point.
  const std::vector<CanonicalPiece>& pieces() const { return pieces_; }
  int piece_count() const { return static_cast<int>(pieces_.size()); }
  /// Loop length L (cm).
  double length() const { return cumulative_.back(); }
  /// σ where piece j starts, and its length.
  double piece_start(int j) const { return cumulative_[j]; }
  double piece_length(int j) const { return cumulative_[j + 1] - cumulative_[j]; }
  /// Indices of the pieces that start at a corner, ascending; corner_pieces()[0] == 0 when the loop
  /// has corners, empty when it has none.
  const std::vector<int>& corner_pieces() const { return corners_; }
  /// Turn (degrees, unsigned) at the start of piece j, i.e. between piece j−1's end and piece j's start.
  double turn_deg(int j) const;
  const CanonOptions& options() const { return options_; }

  /// σ wrapped into [0, L).
  double wrap(double sigma) const;
  /// Piece containing σ (wrapped) and the curve parameter there.
  std::pair<int, double> locate(double sigma) const;
  Vec2 point_at(double sigma) const;
  /// Unit tangent in the clockwise direction.
  Vec2 tangent_at(double sigma) const;

  /// Signed area (cm², negative: the loop is clockwise).
  double signed_area() const;
  /// Exact axis-aligned bounding box of the curves: (min, max).
  std::pair<Vec2, Vec2> bbox() const;

  /// Length of the stored loop this was built from (cm).
  double stored_length() const { return stored_length_; }
  /// True when the canonical (clockwise) direction runs against the stored loop.
  bool reversed() const { return reversed_; }
  /// σ ↦ stored-loop position s ∈ [0, stored_length()).
  double to_stored(double sigma) const;
  /// s ↦ σ ∈ [0, L).
  double from_stored(double s) const;
  /// A stored-loop interval (runs forward from start_cm) as a canonical one (runs clockwise from
  /// start_cm, in σ). A whole-loop interval stays whole.
  BoundaryInterval interval_from_stored(const BoundaryInterval& stored) const;
  /// The inverse: a canonical interval as a stored-loop one (runs forward from start_cm).
  BoundaryInterval interval_to_stored(const BoundaryInterval& canonical) const;

  /// The same boundary under p ↦ scale·R(angle)·M(p), M = (x ↦ −x) when `mirror_x`; re-oriented
  /// and re-started (the start is "the highest corner" in the new frame). Stored ranges are kept.
  CanonicalBoundary transformed(double scale, double angle_rad, bool mirror_x) const;
  /// Every piece junction moved by an independent Gaussian offset of standard deviation `sigma_cm`
  /// (Bézier control points follow their end points; arcs keep their radius where they can).
  CanonicalBoundary jittered(double sigma_cm, uint64_t seed) const;

 private:
  // Orients clockwise, finds the corners, rotates to the canonical start, sums lengths.
  void finish();
  void resample(double spacing_cm);

  std::vector<CanonicalPiece> pieces_;
  std::vector<double> cumulative_{0.0};  // #pieces + 1
  std::vector<int> corners_;
  std::vector<double> turn_deg_;         // #pieces
  double stored_length_ = 0;
  bool reversed_ = false;
  CanonOptions options_;
};

/// One CanonicalBoundary per panel, in pattern order.
std::vector<CanonicalBoundary> canonicalise(const Pattern& pattern, const CanonOptions& options = {});

/// The pattern with each panel's edge list rotated so that its stored loop starts at the vertex
/// where its canonical loop starts (the highest corner), stitches re-indexed: a prediction on it
/// does not depend on which vertex the file happens to start a loop at (a CAD export's, an
/// anonymiser's). A panel without corners keeps its start. `offset_cm` (optional, per panel): the
/// input loop's position of the new start, so s_input = wrap(s_new + offset).
Pattern with_canonical_starts(const Pattern& pattern, std::vector<double>* offset_cm = nullptr,
                              const CanonOptions& options = {});

/// The pattern without the vertices that only split an edge (neighbouring edges that are one curve
/// continuing, merge_curves), as a real CAD export draws it and held-out runs anonymise it: where
/// GarmentCode ends a seam inside an edge it splits the edge, so those vertices tell where seams
/// are. Each loop keeps its start vertex, so stored-loop positions are unchanged. The stitches,
/// which name the split edges, are dropped.
Pattern with_split_vertices_merged(const Pattern& pattern, const CanonOptions& options = {});

/// Panels that are translated copies of each other: equal lengths and, sampled at 128 equal-σ
/// points from the canonical start, the same points up to one translation, all within `tol_cm`.
/// Their canonical positions σ then name corresponding points, so a seam moves from one to the
/// other by σ alone. Group id per panel (0, 1, … in order of first appearance).
std::vector<int> congruent_panels(const std::vector<CanonicalBoundary>& panels, double tol_cm = 0.05);
/// Group ids for n panels under an equivalence `same(i, j)` (asked for i < j only): 0, 1, … in
/// order of first appearance. Behind congruent_panels and interchangeable_panels.
std::vector<int> group_panels(int n, const std::function<bool(int, int)>& same);

/// Tries to join curve `a` and the curve `b` that starts where `a` ends into one curve of the same
/// kind (see the file comment for the rules). Returns false when they are not one curve continuing.
bool merge_curves(const Curve& a, const Curve& b, double tol_cm, Curve* merged);

/// Curve parameters in (0, 1) where the `axis` coordinate (0: x, 1: y) has a local extremum.
std::vector<double> axis_extrema(const Curve& curve, int axis);

/// Deterministic, platform-independent random numbers for augmentation (splitmix64).
class SplitMix {
 public:
  explicit SplitMix(uint64_t seed) : state_(seed) {}
  uint64_t next();
  /// Uniform in [0, 1).
  double uniform();
  /// Standard normal (Box–Muller).
  double normal();

 private:
  uint64_t state_;
};

/// Mixes several values into one seed.
uint64_t mix_seed(uint64_t a, uint64_t b);

}  // namespace seamnet::raster
