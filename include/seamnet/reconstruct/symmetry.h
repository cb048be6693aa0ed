#pragma once
/// Mirror completion: a garment is sewn the same way on its left and its right.
///
/// A skirt's front and back panels, a tank top's whole front and back, are each symmetric about a
/// vertical axis, and whatever sews one side of such a piece to one side of another sews the
/// mirror-image stretches too (both side seams, both shoulders). Stage 2 often finds one of the two
/// and misses the other (CAD pieces it has never seen whole, docs/RESULTS.md "Session 15").
/// `complete_by_symmetry` adds the mirror image of every seam between two symmetric panels (or on
/// one, a dart) whose mirrored stretches are still free.

#include <vector>

#include "seamnet/geometry/boundary.h"
#include "seamnet/pattern/pattern.h"
#include "seamnet/seams/seam.h"

namespace seamnet {

struct SymmetryOptions {
  /// A panel is symmetric when its outline mirrored about the vertical line through its bounding
  /// box centre lies within this share of the box width of the outline, on average (as
  /// HalvesOptions::max_asymmetry).
  double max_asymmetry = 0.015;
  /// Near-rectangles (area above this share of the bounding box: bands, cuffs) are left out: each
  /// end of a band is sewn to something different.
  double max_box_fill = 0.9;
  /// Panels narrower than this (cm) are left out.
  double min_width_cm = 10.0;
  /// A seam side whose mirror image overlaps it by more than this share of its length crosses the
  /// axis (a waistband along a skirt's top) and has no separate mirror seam.
  double max_self_overlap = 0.2;
  /// A mirrored side is free when existing seams cover less than this share of it.
  double max_sewn_share = 0.1;
  /// Sides shorter than this (cm) are not mirrored.
  double min_side_cm = 2.0;
};

/// Per panel: the x of its vertical axis of symmetry (the bounding-box centre), or NaN when the
/// panel is not symmetric (SymmetryOptions).
std::vector<double> symmetry_axes(const Pattern& pattern, const SymmetryOptions& options = {});

/// The stored-loop position of the boundary point nearest to p (to ~0.05 cm).
double nearest_position(const Boundary& boundary, const Vec2& p);

/// For every seam whose two panels are symmetric (`axes[i]` finite; the same panel for a dart)
/// and lie on the body's midline — each one of a kind (no other panel has its perimeter and area
/// to 1 %: a sleeve cut twice lies off it, and its seam's mirror image belongs to the other
/// sleeve), or the two of them each other's only copy (identical front and back skirt panels) —
/// the seam between the mirror images of its two sides is appended when both are free, do not
/// overlap the originals (SymmetryOptions) and are as long as the originals to 10 %. The mirror
/// seam keeps the direction (`reversed`), gathering and confidence of the original; its knots are
/// the original's, mirrored. Returns the number of seams added (call classify_seams after).
int complete_by_symmetry(std::vector<Seam>& seams, const Pattern& pattern, const std::vector<Boundary>& boundaries,
                         const std::vector<double>& axes, const SymmetryOptions& options = {});

}  // namespace seamnet
