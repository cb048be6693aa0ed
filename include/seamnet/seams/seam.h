#pragma once
/// Seams: which stretch of which boundary is sewn to which stretch of another (or the same) panel.
///
/// A Seam pairs an interval on panel A with an interval on panel B. Intervals are arc-length ranges
/// on the stored loop (see pattern.h): they start at `start_cm` and run forward `length_cm`,
/// wrapping past vertex 0. Points correspond by normalised arc length, piecewise linearly between
/// `knots` (one knot pair per original stitch boundary, so merged stitches with different gathering
/// keep their exact correspondence). With `reversed` (GarmentCode's default stitch: the end of the
/// first edge meets the start of the second) A's interval read forward meets B's read backward.

#include <string>
#include <utility>
#include <vector>

#include "seamnet/geometry/boundary.h"
#include "seamnet/pattern/pattern.h"

namespace seamnet {

struct BoundaryInterval {
  double start_cm = 0;
  double length_cm = 0;
  double end_cm(double loop_length) const;
};

/// The paper's five seam types (Fig. "stitch types"); definitions in docs/ARCHITECTURE.md.
enum class SeamType { kSelf, kOneToOneSingle, kOneToOneMultiple, kManyToOne, kManyToMany };
constexpr int kNumSeamTypes = 5;
const char* seam_type_name(SeamType type);

struct Seam {
  int panel_a = -1, panel_b = -1;
  BoundaryInterval a, b;
  bool reversed = true;
  SeamType type = SeamType::kOneToOneSingle;
  /// Knots (u_a, u_b) of the piecewise-linear correspondence, u measured from each interval's start
  /// in its seam direction (for reversed seams u_b runs from B's interval end backwards); always
  /// starts at (0, 0) and ends at (1, 1).
  std::vector<std::pair<double, double>> knots{{0.0, 0.0}, {1.0, 1.0}};
  std::vector<int> stitches;  ///< indices of the GarmentCode stitches it came from (may be empty)
  double confidence = 1.0;    ///< for predicted seams: mean seam probability of its sides

  /// Position on B (stored-loop arc length) that corresponds to fraction u ∈ [0, 1] of A's interval.
  double partner_position(double u, const Boundary& boundary_b) const;
  /// The correspondence over the knots: u_b at u_a = u (clamped to [0, 1]), and with `inverse`
  /// u_a at u_b = u.
  double along_knots(double u, bool inverse = false) const;
  /// Length ratio (longer side / shorter side), ≥ 1: the gathering.
  double gathering() const;
};

struct SeamOptions {
  /// Two seam sides that touch form one continuous stretch when the boundary turns by less than
  /// this at the junction (degrees).
  double smooth_turn_deg = 20.0;
  /// Positions closer than this are the same point (cm).
  double touch_tol_cm = 1e-3;
};

/// Builds seams from GarmentCode stitches: one seam per stitch, adjacent stitches between the same
/// two panels that continue each other merged, then typed. `boundaries[i]` belongs to panel i.
std::vector<Seam> seams_from_stitches(const Pattern& pattern, const std::vector<Boundary>& boundaries,
                                      const SeamOptions& options = {});

/// Assigns `type` to every seam (see ARCHITECTURE.md for the definitions).
void classify_seams(std::vector<Seam>& seams, const Pattern& pattern, const std::vector<Boundary>& boundaries,
                    const SeamOptions& options = {});

/// The knots with side A read from its other end: (1 − u_a, 1 − u_b), in order of the new u_a —
/// for a side moved onto a loop where its image runs backwards (B is then read from its other end
/// too, and `reversed` flips).
std::vector<std::pair<double, double>> knots_from_a_end(const std::vector<std::pair<double, double>>& knots);

/// The same seam with the roles of A and B swapped (knots adjusted so the correspondence is equal).
Seam flip_sides(const Seam& seam);

/// Where the partner of a boundary position lies: when `position_cm` on `panel` is inside one of
/// the seam's sides, returns true and sets the partner panel and its position.
bool seam_partner(const Seam& seam, int panel, double position_cm, const std::vector<Boundary>& boundaries,
                  int* partner_panel, double* partner_position_cm);

/// Length of the overlap of two intervals on a loop of length L (cm).
double interval_overlap(const BoundaryInterval& x, const BoundaryInterval& y, double loop_length);

/// Whether seam s joins panels p and q (either way round).
inline bool joins(const Seam& s, int p, int q) {
  return (s.panel_a == p && s.panel_b == q) || (s.panel_a == q && s.panel_b == p);
}

/// How much of interval x on `panel` (loop length L) the seams' sides cover, summed (cm).
double sewn_length(const std::vector<Seam>& seams, int panel, const BoundaryInterval& x, double loop_length);

/// True when position s lies in the interval (forward from its start, within `length_cm`).
bool interval_covers(const BoundaryInterval& x, double s, double loop_length, double tol_cm = 1e-9);

/// One Boundary per panel, in pattern order.
std::vector<Boundary> make_boundaries(const Pattern& pattern);

/// For the direction-convention check: the summed 3D distance between the ends that the stitch's
/// convention pairs, and that of the opposite pairing, using each panel's 3D placement.
std::pair<double, double> stitch_end_distances_3d(const Pattern& pattern, const Stitch& stitch);

}  // namespace seamnet
