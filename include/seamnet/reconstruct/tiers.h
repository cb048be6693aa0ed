#pragma once
/// Tiers of a skirt stacked by their lengths: each tier's top sewn to the hem of the tier just
/// above it.
///
/// A skirt of levels (GarmentCode's SkirtLevels, a tiered skirt) is a stack of tubes, each two
/// panels sewn to each other at both sides, every tube's top gathered onto the hem of the one
/// above. The seam network finds the side seams, but on thin, wide tiers it reads the tops and hems
/// poorly and sews them to the wrong tier, or not at all (docs/RESULTS.md "Session 33"). Yet the
/// lengths tell the order: a tier's top is its hem above times the ruffle (≥ 1), and a tier's hem
/// is at least as long as its top, so the tiers sorted by length are the stack.
///
/// `stack_tiers` reads every `eligible` panel whose corners cut its loop into stretches. A band
/// (exactly four stretches, two opposite ones straight and of one length: its sides; for a
/// rectangle the pair whose middles lie level) has a hem and a top: the lower of the other two
/// where one lies clearly above the other, else the longer (a band round most of a circle). Any
/// other piece has a hem, its lowest stretch in the middle half of its box (panels stand upright),
/// and sides, the stretches before and after it, one on each side of the box. A tube is two such
/// panels whose sides are all sewn to each other (each side at least half by seams with the other);
/// bands left in no tube, with no side sewn to a third piece whose side is sewn back to them (a
/// ring of gores, a four-panel skirt), are paired by shape, sides of one length (2 %) and tops and
/// hems within `max_pair_mismatch` of each other, their tops together longer than a side (a tier
/// goes round the body; two narrow side panels are no tier), and no third band as alike to either
/// (its sides are sewn when the tube is re-sewn).
///
/// For every tube L of bands, the tube above it is the one whose hem is the longest no longer than
/// L's top / `min_ruffle`, with L's top at most `max_ruffle` times it (the nearest smaller hem; two
/// tubes wanting one hem: the lower ratio wins, the other takes its next). L is left as it is when
/// its top is already sewn to that hem (at least `sewn_share` of it), when its top is sewn that
/// much to panels that are not eligible (a skirt's waist on a bodice), or when L's hem is sewn to
/// the other tube away from its hem (more than 1 − `sewn_share` of it: L is above it, a waistband
/// on a skirt that narrows to its hem; hem to hem is a misreading). Otherwise every seam with more
/// than `trim_share` of a side on the stretches re-sewn is removed and the others are cut off them;
/// each panel of L is sewn top to hem with a panel of the tube above: panels whose loops run the
/// same way (`clockwise`, when the loops tell), else those whose shares of the two lengths agree
/// best. The garment's left end of the top meets the left end of the hem (for two panels whose
/// loops run opposite ways one is drawn mirrored, and its left end is the garment's right). A tube
/// paired by shape has its low-x side sewn to the other piece's high-x side (low to low when one is
/// drawn mirrored), top to top. Returns the number of tubes re-sewn (call classify_seams after).

#include <vector>

#include "seamnet/geometry/boundary.h"
#include "seamnet/seams/seam.h"

namespace seamnet {

struct TierStackOptions {
  double min_ruffle = 0.97;      ///< a tier's top over the hem it is sewn to: at least this …
  double max_ruffle = 1.8;       ///< … and at most this
  double sewn_share = 0.7;       ///< of a top sewn where it belongs, for it to stay as it is
  double trim_share = 0.5;       ///< a seam with more of a side on the stretches re-sewn is removed
  double min_stretch_cm = 5.0;   ///< shorter stretches are no hems or tops
  /// Two bands with unsewn sides pair into a tube when their tops and their hems differ by at
  /// most this factor.
  double max_pair_mismatch = 1.25;
  double confidence = 0.5;       ///< of the seams made
};

/// `clockwise`: per panel, whether its stored loop runs clockwise, or empty when the loops tell
/// nothing about mirroring (CAD input). With SEAMNET_DEBUG_TIERS set, the pieces, tubes and the
/// tubes re-sewn are printed to stderr.
int stack_tiers(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                const std::vector<std::vector<double>>& corners, const std::vector<bool>& eligible,
                const std::vector<bool>& clockwise, const TierStackOptions& options = {});

}  // namespace seamnet
