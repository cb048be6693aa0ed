#pragma once
/// A garment's left and right kept apart: seams between pieces that have mirror twins join pieces
/// of one side.
///
/// A shirt's two front halves, its two collar fronts, its two sleeve halves each come as a left
/// piece and its mirror twin, and the predictor decides every pair of pieces on its own: the left
/// front's collar front can end up sewn to the collar back that is sewn to the right back — a
/// garment twisted across its middle (gcd val: collar–bodice pairs lose about as many samples to
/// such swaps as they get right, rand_69DBMTU8C2). Which twin is the left one the seams decide;
/// that every seam between twins of two different pairs joins pieces of one side is the rule.
///
/// `keep_sides_apart` reads every pair of mirror twins (`images`: panels i and j with
/// images[i].panel == j and images[j].panel == i, symmetry.h) as one binary choice, which twin is
/// on side 0. A seam between twins of two different pairs asks for both on one side. The choices
/// that agree with the most seam length (the sides' shorter length; exhaustively per connected set
/// of pairs, up to max_exhaustive_groups of them, else one pair at a time) are taken, and each seam
/// that still joins the two sides gets one end moved onto that panel's twin, as the mirror image of
/// the stretch (complete_by_symmetry's reflection): the end whose image is as long as the side (to
/// 10 %) and has less of it sewn by the other seams; none where both images have more than
/// `max_overlap` sewn. Seams within a pair, self seams and seams with panels without a twin do
/// not take part. `copies` (optional; per panel, raster::interchangeable_panels groups): two copies
/// of a piece (and no third) that have no mirror twins and whose loops run the same way are twins
/// too, the translation taking one onto the other (a collar's two back halves drawn alike;
/// GarmentCode draws a front and a back copy opposite ways, and those are no left and right).
/// Returns the number of seams moved (call classify_seams after).

#include <vector>

#include "seamnet/geometry/boundary.h"
#include "seamnet/reconstruct/symmetry.h"
#include "seamnet/seams/seam.h"

namespace seamnet {

struct SidesOptions {
  /// A seam end is not moved onto a twin that has more than this share of the image sewn.
  double max_overlap = 0.25;
  /// Connected sets of more pairs than this are decided one pair at a time.
  int max_exhaustive_groups = 16;
};

int keep_sides_apart(std::vector<Seam>& seams, const std::vector<MirrorImage>& images,
                     const std::vector<Boundary>& boundaries, const std::vector<int>& copies = {},
                     const SidesOptions& options = {});

}  // namespace seamnet
