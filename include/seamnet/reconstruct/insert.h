#pragma once
/// Two panels left unsewn let into the two side seams of a two-panel tube whose sides they match:
/// the narrow side panels of a four-panel skirt.
///
/// A skirt cut in four (a front, a back and two narrow side panels, the 2021 templates'
/// skirt_4_panels) looks to both networks like a two-panel skirt beside a second, small one: the
/// front and the back are sewn to each other at both sides (their side seams agree in length to
/// the millimetre) and the side panels' own maps are too weak to keep, so they come out with no
/// seam at all. Yet no garment has a piece that is sewn to nothing.
///
/// `insert_unsewn_panels` takes two `eligible` panels X1, X2 with no seam that are copies of each
/// other (perimeter and area within `tolerance`, X1 first in panel order) and a two-panel tube:
/// two other eligible panels P and Q, neither a copy of X1, sewn to each other by exactly two
/// seams S1, S2 (a ring of gores, or a tier beside a piece of the next tier, makes no room). Each
/// seam must be one straight correspondence (two knots) with sides of nearly one length L (within
/// `tolerance`), and its X two stretches between consecutive corners within `tolerance` of L, one
/// on the low-x side of X's box and one on the high-x side. S1 is replaced by P ↔ X1 and X1 ↔ Q,
/// S2 by P ↔ X2 and X2 ↔ Q: P's side goes to X's stretch on the other side from it (the low-x
/// side of one panel meets the high-x side of its neighbour, as in a ring laid out flat seen from
/// outside), Q's to the remaining one; each new seam runs top to top (panels stand upright). Of
/// the tubes that qualify, the one whose lengths agree best is taken. The new seams keep their
/// seam's confidence. Returns the number of panels let in (call classify_seams after).
///
/// The predictor makes only skirt panels eligible (stage 1's labels): on the corpora the panels
/// this let in otherwise were cuffs that belonged elsewhere, and one side panel alone was a tier
/// piece of the next tier down (docs/RESULTS.md "Session 31").

#include <vector>

#include "seamnet/geometry/boundary.h"
#include "seamnet/seams/seam.h"

namespace seamnet {

struct InsertOptions {
  double tolerance = 0.03;     ///< relative length mismatch allowed between all four sides
  double min_side_cm = 10.0;   ///< shorter stretches are not sides
};

int insert_unsewn_panels(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                         const std::vector<std::vector<double>>& corners, const std::vector<bool>& eligible,
                         const InsertOptions& options = {});

}  // namespace seamnet
