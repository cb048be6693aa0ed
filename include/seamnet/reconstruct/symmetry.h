#pragma once
/// Mirror completion: a garment is sewn the same way on its left and its right.
///
/// A skirt's front and back panels, a tank top's whole front and back, are each symmetric about a
/// vertical axis, and whatever sews one side of such a piece to one side of another sews the
/// mirror-image stretches too (both side seams, both shoulders). Stage 2 often finds one of the two
/// and misses the other (CAD pieces it has never seen whole, docs/RESULTS.md "Session 15").
/// The same holds between a left piece and its right: the seam of a left sleeve to the bodice has
/// its mirror image between the right sleeve and the bodice's other armhole. `complete_by_symmetry`
/// adds the mirror image of every seam whose stretches' images are still free.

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
  /// false: only midline pieces are their own images; no panel has a mirror twin.
  bool twins = true;
};

/// Per panel: the x of its vertical axis of symmetry (the bounding-box centre), or NaN when the
/// panel is not symmetric (SymmetryOptions).
std::vector<double> symmetry_axes(const Pattern& pattern, const SymmetryOptions& options = {});

/// The stored-loop position of the boundary point nearest to p (to ~0.05 cm).
double nearest_position(const Boundary& boundary, const Vec2& p);

/// Where a panel's mirror image lies in the garment: the map p ↦ (2·axis_x − p.x, p.y) + shift
/// takes its outline onto panel `panel`'s.
struct MirrorImage {
  int panel = -1;  ///< −1: none (or not one that can be told)
  double axis_x = 0;
  Vec2 shift = Vec2::Zero();
  /// The two loops run the same way round, so the image of a stretch runs backwards on `panel`.
  bool flips = true;
};

/// Per panel, its mirror image: itself for a symmetric piece on the body's midline (symmetry_axes,
/// and one of a kind — no other panel has its perimeter and area to 1 % — or the two of them each
/// other's only copy, a front and back drawn alike), else its one mirror twin (a panel with its
/// perimeter and area whose outline is its mirror image to max_asymmetry of its width: a left
/// sleeve's right sleeve, a left front half's right). `lateral[i]` (or empty): the panel is known
/// to lie off the midline (stage 1 reads it as a sleeve) and is never its own image.
std::vector<MirrorImage> mirror_images(const Pattern& pattern, const std::vector<Boundary>& boundaries,
                                       const std::vector<bool>& lateral = {}, const SymmetryOptions& options = {});

/// The image on `to` of side `x` of `from` under p ↦ (2·axis_x − p.x, p.y) + shift (`reflect`) or
/// p ↦ p + shift: from the image of x's start to that of its end, or the other way round where
/// `flips` (the image runs backwards on `to`).
BoundaryInterval side_image(const BoundaryInterval& x, const Boundary& from, const Boundary& to, double axis_x,
                            const Vec2& shift, bool reflect, bool flips);

/// For every seam both of whose panels have a mirror image, the seam between the images of its
/// two sides is appended when both images are free (SymmetryOptions::max_sewn_share), do not lie on
/// the original sides (max_self_overlap: a waistband along a skirt's top, a seam along the centre
/// front between two halves, a dart whose legs swap) and are as long as the originals to 10 %. The
/// mirror seam keeps the gathering and confidence of the original; its direction and knots follow
/// the reflection. Returns the number of seams added (call classify_seams after).
int complete_by_symmetry(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                         const std::vector<MirrorImage>& images, const SymmetryOptions& options = {});

}  // namespace seamnet
