#pragma once
/// Pieces cut on the fold, shown to the networks as GarmentCode would draw them.
///
/// CAD exports give a piece that is cut on the fold (a T-shirt front, a one-piece sleeve) as one
/// whole, mirror-symmetric outline. GarmentCode — all our training data — draws every such piece as
/// two halves sewn along the centre line, and the networks have never seen the whole outline (on
/// the DXF exports a whole front is read as a skirt, docs/RESULTS.md "CAD pieces"). split_halves
/// cuts each symmetric piece along its vertical axis of symmetry into a left and a right half
/// (the pattern must stand upright: grain vertical, top up);
/// seams_on_wholes maps the seams found on the halves back to the whole pieces: positions on a
/// half's outline are positions on the whole's (same direction, shifted), the cut itself is the
/// fold and carries no seam, and a seam between the two halves of one piece becomes a self-stitch
/// of that piece (a one-piece sleeve's underarm).

#include <cstdint>
#include <vector>

#include "seamnet/pattern/pattern.h"
#include "seamnet/seams/seam.h"

namespace seamnet {

struct HalvesOptions {
  /// A piece is symmetric when its outline mirrored about the vertical line through its bounding
  /// box centre lies within this share of the box width of the outline, on average (one-piece
  /// sleeves, whose front and back caps differ a little, measure 0.8 %; GMH1006F18).
  double max_asymmetry = 0.015;
  /// Bands, cuffs and other near-rectangles stay whole (GarmentCode has them whole too): a piece
  /// whose area exceeds this share of its bounding box is not split.
  double max_box_fill = 0.9;
  /// Pieces narrower than this (cm) stay whole.
  double min_width_cm = 10.0;
  /// Per input panel (or empty): true keeps that piece whole whatever its shape.
  std::vector<bool> keep_whole;
  /// A one-piece sleeve (its top is a cap: the axis crosses the outline at the piece's highest
  /// point, within `cap_top_cm`, and 10 % of the height below it the piece is narrower than
  /// `cap_width` of its width) is halved as GarmentCode draws sleeves: both halves lying with the
  /// arm along x, the cap toward +x and the cut (the top of the arm) on top — the right half turned
  /// a quarter clockwise, the left half mirrored onto it. false: sleeves are halved upright too.
  bool sleeves = true;
  double cap_top_cm = 0.5;
  double cap_width = 0.6;
};

/// Where a panel of the split pattern comes from.
struct HalfOrigin {
  int whole = -1;        ///< index of the input panel
  bool is_half = false;  ///< false: the input panel as it is
  /// For a half: its outline's positions [0, length_cm) are the whole's positions
  /// [from_cm, from_cm + length_cm) (wrapping); the rest of its outline is the cut (the fold).
  double from_cm = 0;
  double length_cm = 0;
  bool sleeve = false;   ///< halved as a sleeve (HalvesOptions::sleeves)
};

struct HalvedPattern {
  Pattern pattern;                 ///< halves in place of the symmetric pieces, the rest unchanged
  std::vector<HalfOrigin> origin;  ///< per panel of `pattern`
  int split_count = 0;             ///< number of pieces cut in two
  int sleeve_count = 0;            ///< of which halved as sleeves
};

/// Mean distance (cm) of the panel's outline, mirrored about x = axis_x, to the outline, over
/// points every ~0.5 cm (64 to 1,000 of them; outlines of more than 4,000 points are thinned).
double mirror_asymmetry_cm(const Panel& panel, double axis_x);
/// The same mean distance from `from`'s outline, mirrored about x = axis_x and moved by `shift`,
/// to `to`'s outline: small when `to` is `from`'s mirror image (a right sleeve and its left).
double mirror_distance_cm(const Panel& from, const Panel& to, double axis_x, const Vec2& shift);

/// Cuts every symmetric piece (HalvesOptions) along x = its bounding-box centre. The halves are
/// named "<name>#1" (from the first crossing of the axis along the stored loop) and "<name>#2",
/// keep the loop direction, placement and extra fields, start at a crossing, and close with a
/// straight cut. Pieces the axis crosses other than exactly twice stay whole.
HalvedPattern split_halves(const Pattern& pattern, const HalvesOptions& options = {});

/// Seams of `halved.pattern` on the input panels. A side that lies mostly (> 10 %) on a cut is
/// dropped with its seam; a smaller overlap is trimmed. Seams between panels that map to one piece
/// become self-stitches.
std::vector<Seam> seams_on_wholes(const HalvedPattern& halved, const Pattern& input, const std::vector<Seam>& seams);

/// A message about panels of `halved.pattern` in the input's words: every quoted half's name
/// ('<name>#1', '<name>#2') becomes '<name>' (half), since the halves exist only inside seamnet.
std::string on_wholes(const std::string& message, const HalvedPattern& halved, const Pattern& input);

// --- The converse, for training: halves joined into whole pieces -----------------------------------

/// Training augmentation (dataset build --joined): GarmentCode draws cut-on-fold pieces as halves,
/// the 2021 templates and CAD exports draw them whole (a T-shirt front, a one-piece cuff), and the
/// networks only ever saw halves. join_halves glues two panels that GarmentCode sews along one
/// straight whole edge each into one piece, as a pattern maker would cut it: the second panel is
/// moved (mirrored first when its loop runs the other way) so that its edge lies on the first's,
/// and the loop runs along the first panel, then the second. The seam between them disappears;
/// their other seams follow them (a second seam between the two becomes a self-stitch: a cuff's
/// other side). Lengths and the correspondence of every remaining seam are unchanged.
struct JoinOptions {
  double min_length_cm = 5.0;         ///< shorter straight seams stay
  double length_tolerance_cm = 0.05;  ///< the two edges' lengths may differ by this
  /// Each panel must lie on its own side of the seam's line (no point of it further across than
  /// this), so the joined outline does not overlap itself.
  double side_tolerance_cm = 0.05;
  /// Each eligible seam is joined with this probability (seeded by `seed`); a panel joins once.
  double probability = 1.0;
  uint64_t seed = 1;
};

struct JoinedPattern {
  Pattern pattern;
  int joined_count = 0;
};

/// Joins, in stitch order, every eligible stitch: two different panels with the same known
/// ground-truth label (label_from_name, unchanged by the join), each side one whole straight
/// edge, equally long (JoinOptions). The joined piece keeps the first panel's name, placement,
/// loop direction and fields; the panels keep their order with the second one removed.
JoinedPattern join_halves(const Pattern& pattern, const JoinOptions& options = {});

// --- More pieces, for training: panels cut apart along a new seam --------------------------------

/// Training augmentation (dataset build --cuts): pattern makers divide pieces where GarmentCode
/// does not — side panels of a four-panel skirt, princess lines, a centre-back seam. cut_panels
/// cuts chosen torso, skirt and trouser panels along a vertical line (panel frame) into two
/// pieces sewn together along the cut, and carries the ground-truth seams over: a seam side the cut
/// crosses is divided, its partner side at the corresponding point. Seams rather than GarmentCode
/// stitches, since the partner edges are not divided.
struct CutOptions {
  double probability = 0.3;    ///< chance that each eligible panel is cut (seeded by `seed`)
  double min_width_cm = 30.0;  ///< narrower panels stay whole
  /// The cut runs at x = left + f · width, f uniform in [min_fraction, max_fraction].
  double min_fraction = 0.25;
  double max_fraction = 0.75;
  uint64_t seed = 1;
};

struct CutPattern {
  Pattern pattern;          ///< the pieces in place of the cut panels (named <name>#1, #2); no stitches
  std::vector<Seam> seams;  ///< its ground truth: the input's seams on the pieces, then the cuts
  int cut_count = 0;
};

/// Cuts eligible panels (known front/back bodice, skirt or trouser label, kept by both pieces;
/// the line crossing the outline exactly twice) of `pattern`, whose ground-truth seams are `seams`
/// (seams_from_stitches). Seams keep their order, divided ones in place; the new seams follow.
CutPattern cut_panels(const Pattern& pattern, const std::vector<Seam>& seams, const CutOptions& options = {});

}  // namespace seamnet
