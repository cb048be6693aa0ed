#pragma once
/// Garment constructions the shared corpus lacks, built from its skirts: godet inserts and tiers.
///
/// GarmentCodeData's corpus holds six skirt types; pattern makers use more constructions, and
/// two common ones change a skirt's structure: *godets* (a V cut into the hem with a triangular
/// insert sewn into it, which flares the hem) and *tiers* (bands sewn under the hem, usually cut
/// wider and gathered). Without examples of them the networks read an insert as a bodice piece
/// and sew a tier's top to a waist. Both builders work on GarmentCode patterns with stitches
/// (ground truth only: they use panel names to find the skirt panels) and return a new pattern
/// whose stitches are its ground truth — training copies (`dataset build --godets / --tiers`) and
/// evaluation sets (`convert --godets / --tiers`, scripts/style_sets.sh).
///
/// A skirt panel is one whose name-derived label (label_from_name) is a front or back skirt; its
/// *hem* is its longest edge in no stitch whose middle lies in the lowest quarter of the panel's
/// height (panel frame, Y up), at least 5 cm long.

#include <cstdint>
#include <optional>

#include "seamnet/pattern/pattern.h"

namespace seamnet {

/// The hem edge of panel `index` (see above), or nullopt when it is no skirt panel or has none.
std::optional<int> skirt_hem(const Pattern& pattern, int index);

struct GodetOptions {
  /// Chance that each skirt panel with a hem receives inserts (seeded by `seed`).
  double probability = 1.0;
  int min_inserts = 1;  ///< inserts per panel, uniform in [min, max]
  int max_inserts = 3;
  /// Side length of a cut (= of its insert), uniform in [min, max] cm, at most 60 % of the panel's
  /// height.
  double min_side_cm = 15.0;
  double max_side_cm = 40.0;
  /// Width of a cut along the hem, as a fraction of the hem length per insert.
  double min_cut_fraction = 0.25;
  double max_cut_fraction = 0.6;
  /// Insert base width = cut width × f, f uniform in [min, max] (at most 1.8 × the side length).
  double min_flare = 1.3;
  double max_flare = 2.5;
  uint64_t seed = 1;
};

/// GarmentCode's own GodetSkirt (assets/garment_programs, `GodetSkirt.inserts`), as it builds
/// them: every insert of a garment one upright isosceles triangle (base `width`, height `depth`),
/// the same piece for every cut; the hem filled with n cuts each (L − n·gap)/n wide, gap/2 at its
/// ends and gap between cuts, each cut a V whose sides are as long as the insert's; no slits.
struct GodetSkirtOptions {
  int min_inserts = 2;  ///< inserts per skirt panel, uniform in [min, max]
  int max_inserts = 4;
  double min_width_cm = 15.0;  ///< insert base width, uniform
  double max_width_cm = 40.0;
  double min_depth_cm = 15.0;  ///< insert height, uniform
  double max_depth_cm = 35.0;
  double max_gap_cm = 6.0;     ///< space between cuts, uniform in [0, max], at least 0.5
  /// A hem whose chord turns more than this from the horizontal is no GodetSkirt base (degrees).
  double max_hem_tilt_deg = 10.0;
  uint64_t seed = 1;
};

struct StyledPattern {
  Pattern pattern;
  int added = 0;  ///< panels added (inserts or tier pieces); 0: nothing eligible, pattern unchanged
};

/// Cuts evenly spaced V notches into the hems of skirt panels (the hem stays one curve between
/// the cuts, split exactly) and adds a triangular insert per cut, named `godet_<panel>_<i>`, with
/// the panel's placement and loop direction; the insert's two sides are sewn to the cut's two
/// sides (GarmentCode's default stitch), its base is hem. Stitches of the cut panels are
/// renumbered.
StyledPattern add_godets(const Pattern& pattern, const GodetOptions& options = {});

/// add_godets as GarmentCode's GodetSkirt does it (GodetSkirtOptions): only garments whose skirt
/// panels all have a straight hem within max_hem_tilt_deg of horizontal and no slit (no other
/// unsewn edge in the lower half of the panel), as for GarmentCode's two bases (Skirt2 and
/// PencilSkirt, their slits removed); otherwise the pattern is returned unchanged (added = 0).
/// The inserts (`godet_<panel>_<i>`, its two sides sewn to the cut's) are exact copies of each
/// other.
StyledPattern add_godet_skirt(const Pattern& pattern, const GodetSkirtOptions& options = {});

struct TierOptions {
  int min_tiers = 1;  ///< tiers below each skirt panel, uniform in [min, max]
  int max_tiers = 2;
  /// Chance that the tiers are gathered; a gathered tier's top is ruffle times the hem above,
  /// ruffle uniform in [min_ruffle, max_ruffle]; otherwise 1.
  double gather_probability = 0.5;
  double min_ruffle = 1.1;
  double max_ruffle = 1.7;
  double min_depth_cm = 15.0;  ///< tier depth, uniform in [min, max]
  double max_depth_cm = 35.0;
  /// The depth drawn is that of all tiers together, shared equally (at least 5 cm each), as
  /// GarmentCode's SkirtLevels shares its length between its levels.
  bool depth_is_total = false;
  double max_flare = 0.25;     ///< the bottom is wider than the top by up to this × depth each side
  /// At most this many skirt panels with a hem (0: any number); a garment with more is returned
  /// unchanged. GarmentCode's SkirtLevels builds on two-panel skirts only (Skirt2, PencilSkirt,
  /// SkirtCircle, AsymmSkirtCircle), never on SkirtManyPanels.
  int max_skirt_panels = 0;
  uint64_t seed = 1;
};

/// Adds tiers under every skirt panel: a tier's top is the hem above scaled about its chord's
/// middle (ruffle times longer), its bottom the same shape scaled a little more and moved the
/// depth away from the panel, its sides straight. The top is sewn to the hem above; the sides are
/// sewn where the sides above them are (the side edges next to each hem must be sewn to side edges
/// next to another skirt panel's hem; otherwise — a slit — nothing is added). Tiers are named
/// `<panel>_tier<k>` and take their panel's placement and loop direction.
StyledPattern add_tiers(const Pattern& pattern, const TierOptions& options = {});

/// GarmentCode's SkirtLevels (assets/garment_programs, skirt_levels.py) as add_tiers options: 1–5
/// levels under the skirt, every level gathered onto the one above by one ruffle in [1, 1.7] (so
/// the widths compound), the levels of equal depth sharing 15–60 cm; only two-panel skirts.
TierOptions skirt_levels_options(uint64_t seed);

enum class Style { kGodets, kTiers, kGodetSkirt, kLevels };

/// add_godets, add_tiers, add_godet_skirt or add_tiers with skirt_levels_options, with their
/// default options and this seed: the one way `dataset build` and `convert` apply a style.
StyledPattern add_style(const Pattern& pattern, Style style, uint64_t seed);

}  // namespace seamnet
