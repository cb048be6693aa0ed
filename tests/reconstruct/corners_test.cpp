// extend_to_corners: seam sides that stop short of a corner are carried on to it;
// ungather_collar_seams: collar seams carried on onto a corner, taking the stretch from a neighbour;
// sew_alike_centres: two alike halves sewn along their centre line;
// share_junctions_by_length: a stretch shared by two halves in proportion to their lengths;
// snap_to_sharp_corners: seam ends moved onto the sharp corners they run round or stop short of;
// trim_to_agreeing_corners: both sides trimmed back to sharp corners where the lengths then agree;
// align_at_vertices: seams sewn vertex to vertex.
#include "seamnet/reconstruct/corners.h"

#include <gtest/gtest.h>

#include "test_patterns.h"

namespace seamnet {
namespace {

using testing_patterns::make_seam;
using testing_patterns::rect;

// Two counter-clockwise rectangles: panel 0 is 40 × 50 (bottom [0, 40], right [40, 90], top
// [90, 130], left [130, 180]), panel 1 is 30 × 50 (bottom [0, 30], right [30, 80], top [80, 110],
// left [110, 160]); their corners are the rectangles' corners.
struct Fixture {
  Pattern pattern;
  std::vector<Boundary> boundaries;
  std::vector<std::vector<double>> corners{{0, 40, 90, 130}, {0, 30, 80, 110}};
  Fixture() {
    pattern.panels = {rect("a", 0, 0, 40, 50), rect("b", 100, 0, 30, 50)};
    boundaries = make_boundaries(pattern);
  }
};

// Both sides of `s` are [a0, a0 + la] and [b0, b0 + lb].
void expect_sides(const Seam& s, double a0, double la, double b0, double lb) {
  EXPECT_NEAR(s.a.start_cm, a0, 1e-9);
  EXPECT_NEAR(s.a.length_cm, la, 1e-9);
  EXPECT_NEAR(s.b.start_cm, b0, 1e-9);
  EXPECT_NEAR(s.b.length_cm, lb, 1e-9);
}

TEST(ExtendToCorners, CarriesAShortSideOnToTheCornerItsPartnerEndsAt) {
  Fixture f;
  // Panel 0's right side (corner to corner) to panel 1's left side read 4 cm short of the corner
  // at 160 ≡ 0; reversed: panel 0's start (40, a corner) meets panel 1's end (156).
  std::vector<Seam> seams{make_seam(0, 40, 50, 1, 110, 46)};
  EXPECT_EQ(extend_to_corners(seams, f.boundaries, f.corners), 1);
  EXPECT_NEAR(seams[0].b.start_cm, 110.0, 1e-9);
  EXPECT_NEAR(seams[0].b.length_cm, 50.0, 1e-9);
  EXPECT_NEAR(seams[0].a.start_cm, 40.0, 1e-9);  // the corner-to-corner side stays
  EXPECT_NEAR(seams[0].a.length_cm, 50.0, 1e-9);
  EXPECT_EQ(extend_to_corners(seams, f.boundaries, f.corners), 0);  // nothing left to do
}

TEST(ExtendToCorners, BothEndsTheCloserFitFirst) {
  Fixture f;
  // Panel 1's side starts 2 cm after its corner (110) and ends 4 cm before the next (160).
  std::vector<Seam> seams{make_seam(0, 40, 50, 1, 112, 44)};
  EXPECT_EQ(extend_to_corners(seams, f.boundaries, f.corners), 2);
  EXPECT_NEAR(seams[0].b.start_cm, 110.0, 1e-9);
  EXPECT_NEAR(seams[0].b.length_cm, 50.0, 1e-9);
}

TEST(ExtendToCorners, FollowsTheSeamDirection) {
  Fixture f;
  // Not reversed: start meets start. Panel 1's side [110, 156] now meets panel 0's start (40, a
  // corner) with its start (110, a corner already) and panel 0's end (90, a corner) with its end.
  std::vector<Seam> seams{make_seam(0, 40, 50, 1, 110, 46, /*reversed=*/false)};
  EXPECT_EQ(extend_to_corners(seams, f.boundaries, f.corners), 1);
  EXPECT_NEAR(seams[0].b.length_cm, 50.0, 1e-9);
  // Where the end's partner is no corner (panel 0's side starts 3 cm in), nothing moves.
  std::vector<Seam> off{make_seam(0, 43, 47, 1, 110, 42)};
  EXPECT_EQ(extend_to_corners(off, f.boundaries, f.corners), 0);
  EXPECT_NEAR(off[0].b.length_cm, 42.0, 1e-9);
}

TEST(ExtendToCorners, LeavesSidesThatAgreeAreFarOrWouldTakeAnotherSeamsStretch) {
  Fixture f;
  const std::vector<Seam> agree{make_seam(0, 40, 50, 1, 110, 49.5)};  // 1 % short: as read
  const std::vector<Seam> far{make_seam(0, 40, 50, 1, 110, 44)};    // the corner 6 cm away
  // Another seam sews the 4 cm before the corner.
  const std::vector<Seam> taken{make_seam(0, 40, 50, 1, 110, 46), make_seam(1, 156, 4, 0, 0, 4)};
  const std::vector<Seam> self{make_seam(1, 110, 46, 1, 30, 50)};  // self seams are left alone
  for (const auto& before : {agree, far, taken, self}) {
    std::vector<Seam> seams = before;
    EXPECT_EQ(extend_to_corners(seams, f.boundaries, f.corners), 0);
    for (size_t i = 0; i < seams.size(); ++i) {
      EXPECT_DOUBLE_EQ(seams[i].a.length_cm, before[i].a.length_cm);
      EXPECT_DOUBLE_EQ(seams[i].b.length_cm, before[i].b.length_cm);
    }
  }
}

TEST(ExtendToCorners, PullsALongSideBackOntoTheCornerItRunsPast) {
  Fixture f;
  // Panel 1's left side [110, 160] to panel 0's right side read 3 cm round the corner at 90 (onto
  // the top): [40, 93]. Reversed: panel 0's end (93) meets panel 1's start (110, a corner).
  std::vector<Seam> seams{make_seam(0, 40, 53, 1, 110, 50)};
  EXPECT_EQ(extend_to_corners(seams, f.boundaries, f.corners), 1);
  EXPECT_NEAR(seams[0].a.start_cm, 40.0, 1e-9);
  EXPECT_NEAR(seams[0].a.length_cm, 50.0, 1e-9);
  EXPECT_NEAR(seams[0].b.length_cm, 50.0, 1e-9);
  // A side that is longer because it is gathered, with both ends at corners, stays.
  std::vector<Seam> gathered{make_seam(0, 40, 50, 1, 30, 50), make_seam(0, 0, 40, 1, 0, 30)};
  EXPECT_EQ(extend_to_corners(gathered, f.boundaries, f.corners), 0);
  EXPECT_NEAR(gathered[1].a.length_cm, 40.0, 1e-9);
}

TEST(ExtendToCorners, RejectsCornerListsOfTheWrongSize) {
  Fixture f;
  std::vector<Seam> seams;
  EXPECT_THROW(extend_to_corners(seams, f.boundaries, {{0.0}}), std::exception);
}

// share_junctions_by_length. Panel 0 (90 × 50: bottom [0, 90]) has its bottom sewn to two halves
// of one bodice, 36 and 23 cm wide (panels 1 and 2, one label, sewn to each other), read with the
// junction at its middle.
struct HalvesFixture {
  Pattern pattern;
  std::vector<Boundary> boundaries;
  std::vector<std::vector<double>> corners{{0, 90, 140, 230}, {0, 36, 66, 102}, {0, 23, 53, 76}};
  std::vector<int> labels{0, 1, 1};
  std::vector<Seam> seams{make_seam(0, 0, 45, 1, 0, 36), make_seam(0, 45, 45, 2, 0, 23),
                          make_seam(1, 36, 30, 2, 53, 30)};
  HalvesFixture() {
    pattern.panels = {rect("skirt", 0, 0, 90, 50), rect("left", 0, 60, 36, 30), rect("right", 40, 60, 23, 30)};
    boundaries = make_boundaries(pattern);
  }
};

TEST(ShareJunctionsByLength, SharesAStretchInProportionToTheHalves) {
  HalvesFixture f;
  EXPECT_EQ(share_junctions_by_length(f.seams, f.boundaries, f.corners, f.labels), 1);
  const double split = 90.0 * 36 / 59;  // 54.9 cm
  EXPECT_NEAR(f.seams[0].a.start_cm, 0.0, 1e-9);
  EXPECT_NEAR(f.seams[0].a.length_cm, split, 1e-9);
  EXPECT_NEAR(f.seams[1].a.start_cm, split, 1e-9);
  EXPECT_NEAR(f.seams[1].a.length_cm, 90 - split, 1e-9);
  EXPECT_NEAR(f.seams[0].b.length_cm, 36.0, 1e-12);  // the halves' sides stay
  EXPECT_EQ(share_junctions_by_length(f.seams, f.boundaries, f.corners, f.labels), 0);
}

TEST(ShareJunctionsByLength, LeavesOtherKindsUnsewnHalvesCornersAndFarMoves) {
  {
    HalvesFixture f;  // two kinds of piece (a front and a back bodice on a one-piece sleeve cap)
    f.labels = {0, 1, 2};
    EXPECT_EQ(share_junctions_by_length(f.seams, f.boundaries, f.corners, f.labels), 0);
  }
  {
    HalvesFixture f;  // the halves not sewn to each other
    f.seams.pop_back();
    EXPECT_EQ(share_junctions_by_length(f.seams, f.boundaries, f.corners, f.labels), 0);
  }
  {
    HalvesFixture f;  // a corner (a dart) inside the stretch
    f.corners[0] = {0, 30, 90, 140, 230};
    EXPECT_EQ(share_junctions_by_length(f.seams, f.boundaries, f.corners, f.labels), 0);
  }
  {
    HalvesFixture f;  // the sides do not meet: 2 cm apart
    f.seams[1].a = {47, 43};
    EXPECT_EQ(share_junctions_by_length(f.seams, f.boundaries, f.corners, f.labels), 0);
  }
  {
    HalvesFixture f;  // the move (9.9 cm) is more than asked here
    JunctionShareOptions o;
    o.max_share = 0.1;
    EXPECT_EQ(share_junctions_by_length(f.seams, f.boundaries, f.corners, f.labels, o), 0);
  }
  {
    HalvesFixture f;  // alike halves: already shared out
    f.seams[1].b.length_cm = 36;
    EXPECT_EQ(share_junctions_by_length(f.seams, f.boundaries, f.corners, f.labels), 0);
    EXPECT_THROW(share_junctions_by_length(f.seams, f.boundaries, f.corners, {0, 1}), std::exception);
  }
}

// snap_to_sharp_corners. Panel 0 is 40 × 50 (bottom [0, 40]), panel 1 38 × 50 (bottom [0, 38],
// right [38, 88], top [88, 126], left [126, 176]); all their corners are sharp (90°).
struct SharpFixture {
  Pattern pattern;
  std::vector<Boundary> boundaries;
  std::vector<std::vector<double>> corners{{0, 40, 90, 130}, {0, 38, 88, 126}};
  SharpFixture() {
    pattern.panels = {rect("a", 0, 0, 40, 50), rect("b", 100, 0, 38, 50)};
    boundaries = make_boundaries(pattern);
  }
};

TEST(SnapToSharpCorners, PullsBackARunRoundACornerAndCarriesOnOneThatStopsShort) {
  SharpFixture f;
  // Panel 1's bottom read 3 cm round its corner (38) onto its right side; the end meets panel 0's
  // start (0, a corner). The lengths agreed better before (41 against 40): gathered is right.
  std::vector<Seam> past{make_seam(0, 0, 40, 1, 0, 41)};
  EXPECT_EQ(snap_to_sharp_corners(past, f.boundaries, f.corners, f.corners), 1);
  EXPECT_NEAR(past[0].b.start_cm, 0.0, 1e-9);
  EXPECT_NEAR(past[0].b.length_cm, 38.0, 1e-9);
  EXPECT_NEAR(past[0].a.length_cm, 40.0, 1e-12);  // the side that ends at corners stays
  EXPECT_EQ(snap_to_sharp_corners(past, f.boundaries, f.corners, f.corners), 0);
  // Read from 3 cm after its corner (0): carried back onto it.
  std::vector<Seam> short_of{make_seam(0, 0, 40, 1, 3, 35)};
  EXPECT_EQ(snap_to_sharp_corners(short_of, f.boundaries, f.corners, f.corners), 1);
  EXPECT_NEAR(short_of[0].b.start_cm, 0.0, 1e-9);
  EXPECT_NEAR(short_of[0].b.length_cm, 38.0, 1e-9);
  // Round the corner at the loop's start: read from 173 (3 cm before 176 ≡ 0) to 38.
  std::vector<Seam> wrapped{make_seam(0, 0, 40, 1, 173, 41)};
  EXPECT_EQ(snap_to_sharp_corners(wrapped, f.boundaries, f.corners, f.corners), 1);
  EXPECT_NEAR(wrapped[0].b.start_cm, 0.0, 1e-9);
  EXPECT_NEAR(wrapped[0].b.length_cm, 38.0, 1e-9);
}

TEST(SnapToSharpCorners, LeavesGentleFarUnmatchedTakenAndOverGatheredEnds) {
  SharpFixture f;
  const std::vector<std::vector<double>> none{{}, {}};
  std::vector<Seam> gentle{make_seam(0, 0, 40, 1, 0, 41)};  // the corner is not sharp
  EXPECT_EQ(snap_to_sharp_corners(gentle, f.boundaries, f.corners, none), 0);
  std::vector<Seam> far{make_seam(0, 0, 40, 1, 0, 43)};  // 5 cm round it
  EXPECT_EQ(snap_to_sharp_corners(far, f.boundaries, f.corners, f.corners), 0);
  // The end it meets (panel 0 at 2) is no corner.
  std::vector<Seam> unmatched{make_seam(0, 2, 38, 1, 0, 41)};
  EXPECT_EQ(snap_to_sharp_corners(unmatched, f.boundaries, f.corners, f.corners), 0);
  // Another seam sews the 3 cm it would carry on over.
  std::vector<Seam> taken{make_seam(0, 0, 40, 1, 3, 35), make_seam(1, 0, 3, 0, 130, 3)};
  EXPECT_EQ(snap_to_sharp_corners(taken, f.boundaries, f.corners, f.corners), 0);
  // Pulled back onto its corner it would be gathered 40 / 38 = 1.053 times: more than asked here.
  std::vector<Seam> gathered{make_seam(0, 0, 40, 1, 0, 41)};
  SharpCornerOptions o;
  o.max_gathering = 1.05;
  EXPECT_EQ(snap_to_sharp_corners(gathered, f.boundaries, f.corners, f.corners, o), 0);
  o.max_gathering = 1.06;
  EXPECT_EQ(snap_to_sharp_corners(gathered, f.boundaries, f.corners, f.corners, o), 1);
  EXPECT_THROW(snap_to_sharp_corners(gathered, f.boundaries, f.corners, {{0.0}}), std::exception);
}

TEST(SnapToSharpCorners, SelfStitchesToo) {
  SharpFixture f;
  // Panel 1's bottom read 3 cm round its corner (38) against its own top [88, 126]: pulled back.
  std::vector<Seam> self{make_seam(1, 0, 41, 1, 88, 38)};
  EXPECT_EQ(snap_to_sharp_corners(self, f.boundaries, f.corners, f.corners), 1);
  EXPECT_NEAR(self[0].a.start_cm, 0.0, 1e-9);
  EXPECT_NEAR(self[0].a.length_cm, 38.0, 1e-9);
  SharpCornerOptions off;
  off.self_seams = false;
  std::vector<Seam> kept{make_seam(1, 0, 41, 1, 88, 38)};
  EXPECT_EQ(snap_to_sharp_corners(kept, f.boundaries, f.corners, f.corners, off), 0);
  // Stopped 2 cm short of the corner (38) where its own other side starts (37.6, at the corner):
  // carried on, it would run onto that side.
  std::vector<Seam> onto_itself{make_seam(1, 0, 36, 1, 37.6, 36)};
  EXPECT_EQ(snap_to_sharp_corners(onto_itself, f.boundaries, f.corners, f.corners), 0);
}

// trim_to_agreeing_corners, on Fixture: panel 0's right side [40, 90] and panel 1's left side
// [110, 160], each 50 cm.
TEST(TrimToAgreeingCorners, BothSidesPastTheirCornersAreTrimmedWhereTheLengthsThenAgree) {
  Fixture f;
  // Panel 0 read 10 cm on onto its top (to 100), panel 1 from 2 cm before its corner to 2 cm past
  // the next (108 to 2, across the loop's start): 60 against 54.
  std::vector<Seam> seams{make_seam(0, 40, 60, 1, 108, 54)};
  EXPECT_EQ(trim_to_agreeing_corners(seams, f.boundaries, f.corners, f.corners), 1);
  expect_sides(seams[0], 40.0, 50.0, 110.0, 50.0);
  EXPECT_EQ(trim_to_agreeing_corners(seams, f.boundaries, f.corners, f.corners), 0);
}

TEST(TrimToAgreeingCorners, AgreeingSidesThatBledRoundTheirCornersAreTrimmedToo) {
  Fixture f;
  // Panel 0 read from 2 cm before its corner (40) to 4 cm past the next (90); panel 1 from 3 cm
  // before its corner (110) to 3 cm past the next (160 ≡ 0): 56 against 56, 50 corner to corner.
  std::vector<Seam> seams{make_seam(0, 38, 56, 1, 107, 56)};
  EXPECT_EQ(trim_to_agreeing_corners(seams, f.boundaries, f.corners, f.corners), 1);
  expect_sides(seams[0], 40.0, 50.0, 110.0, 50.0);
  // Without the option, agreeing lengths are left.
  CornerTrimOptions off;
  off.trim_agreeing_bleeds = false;
  std::vector<Seam> kept{make_seam(0, 38, 56, 1, 107, 56)};
  EXPECT_EQ(trim_to_agreeing_corners(kept, f.boundaries, f.corners, f.corners, off), 0);
  // 5 cm round panel 0's corner: past the bleed's 4.5 cm reach.
  std::vector<Seam> far{make_seam(0, 38, 57, 1, 107, 56)};
  EXPECT_EQ(trim_to_agreeing_corners(far, f.boundaries, f.corners, f.corners), 0);
  // Panel 1 corner to corner, panel 0 2 cm round each corner: panel 0 trimmed alone (its end that
  // snap_to_sharp_corners would carry on to the nearer corner outside stays inside).
  std::vector<Seam> one_sided{make_seam(0, 38, 54, 1, 110, 50)};
  EXPECT_EQ(trim_to_agreeing_corners(one_sided, f.boundaries, f.corners, f.corners), 1);
  EXPECT_NEAR(one_sided[0].a.start_cm, 40.0, 1e-9);
  EXPECT_NEAR(one_sided[0].a.length_cm, 50.0, 1e-9);
  EXPECT_NEAR(one_sided[0].b.length_cm, 50.0, 1e-9);
}

TEST(TrimToAgreeingCorners, LeavesAgreeingGentleAndUnmatchedSeams) {
  Fixture f;
  const std::vector<std::vector<double>> none{{}, {}};
  std::vector<Seam> gentle{make_seam(0, 40, 60, 1, 108, 54)};  // no corner is sharp
  EXPECT_EQ(trim_to_agreeing_corners(gentle, f.boundaries, f.corners, none), 0);
  // Lengths within min_ratio already (52 against 50) and the 2 cm past panel 0's corner more than
  // the bleed's reach allows: left to the other steps.
  std::vector<Seam> close{make_seam(0, 40, 52, 1, 110, 50)};
  CornerTrimOptions short_reach;
  short_reach.bleed_max_cm = 1.5;
  EXPECT_EQ(trim_to_agreeing_corners(close, f.boundaries, f.corners, f.corners, short_reach), 0);
  // Panel 1's end (155) is no corner and none lies in reach inward: no trim leaves it at one.
  std::vector<Seam> unmatched{make_seam(0, 40, 60, 1, 108, 47)};
  EXPECT_EQ(trim_to_agreeing_corners(unmatched, f.boundaries, f.corners, f.corners), 0);
  // Trimmed, the lengths would still differ (50 against panel 1's bottom, 30): gathered.
  std::vector<Seam> gathered{make_seam(0, 40, 60, 1, 0, 30)};
  EXPECT_EQ(trim_to_agreeing_corners(gathered, f.boundaries, f.corners, f.corners), 0);
  EXPECT_NEAR(gathered[0].a.length_cm, 60.0, 1e-12);
  EXPECT_THROW(trim_to_agreeing_corners(gathered, f.boundaries, f.corners, {{0.0}}), std::exception);
}

TEST(TrimToAgreeingCorners, SelfStitchesToo) {
  Fixture f;
  // A dart-like self-stitch on panel 0: its right side [40, 90] read 10 cm on (to 100) against its
  // left side [130, 180], read 4 cm on past 180 ≡ 0.
  std::vector<Seam> self{make_seam(0, 40, 60, 0, 130, 54)};
  EXPECT_EQ(trim_to_agreeing_corners(self, f.boundaries, f.corners, f.corners), 1);
  expect_sides(self[0], 40.0, 50.0, 130.0, 50.0);
  CornerTrimOptions off;
  off.self_seams = false;
  std::vector<Seam> kept{make_seam(0, 40, 60, 0, 130, 54)};
  EXPECT_EQ(trim_to_agreeing_corners(kept, f.boundaries, f.corners, f.corners, off), 0);
}

// align_at_vertices. Panel 0's right side [40, 90] (50 cm) sewn to panel 1's left side read as
// [110, 158] (48 cm); panel 0 has a vertex 35 cm up (75), panel 1 one 0.96 cm off where the
// linear correspondence puts it.
TEST(AlignAtVertices, SewsVertexToVertex) {
  Fixture f;
  // Reversed: panel 0's u meets panel 1's 1 − u; 1 − 0.72 of 48 cm from 110 is 123.44.
  std::vector<Seam> seams{make_seam(0, 40, 50, 1, 110, 48)};
  EXPECT_EQ(align_at_vertices(seams, f.boundaries, {{75.0}, {123.44}}), 1);
  ASSERT_EQ(seams[0].knots.size(), 3u);
  EXPECT_NEAR(seams[0].knots[1].first, 0.7, 1e-9);
  EXPECT_NEAR(seams[0].knots[1].second, 0.72, 1e-9);
  EXPECT_NEAR(seams[0].partner_position(0.7, f.boundaries[1]), 123.44, 1e-9);
  EXPECT_NEAR(seams[0].a.length_cm, 50.0, 1e-12);  // the sides stay
  EXPECT_NEAR(seams[0].b.start_cm, 110.0, 1e-12);
  EXPECT_EQ(align_at_vertices(seams, f.boundaries, {{75.0}, {123.44}}), 0);  // done once
  // Start meets start: the vertex at 0.72 of panel 1's side from its start.
  std::vector<Seam> same{make_seam(0, 40, 50, 1, 110, 48, /*reversed=*/false)};
  EXPECT_EQ(align_at_vertices(same, f.boundaries, {{75.0}, {110 + 0.72 * 48}}), 1);
  EXPECT_NEAR(same[0].partner_position(0.7, f.boundaries[1]), 110 + 0.72 * 48, 1e-9);
  // Two vertices a side, matched in order; a third on panel 0 with no partner in reach is left.
  std::vector<Seam> two{make_seam(0, 40, 50, 1, 110, 48)};
  EXPECT_EQ(align_at_vertices(two, f.boundaries, {{50.0, 65.0, 75.0}, {123.44, 148.0}}), 1);
  ASSERT_EQ(two[0].knots.size(), 4u);
  EXPECT_NEAR(two[0].knots[1].first, 0.2, 1e-9);                 // 50 ↔ 148 (1 − 38 / 48)
  EXPECT_NEAR(two[0].knots[1].second, 1 - 38.0 / 48, 1e-9);
  EXPECT_NEAR(two[0].knots[2].first, 0.7, 1e-9);
}

TEST(AlignAtVertices, LeavesFarAmbiguousOneSidedAndSelfSeams) {
  Fixture f;
  const std::vector<std::vector<std::vector<double>>> cases{
      {{75.0}, {158 - 0.8 * 48}},         // 10 % of the side away: 4.8 cm > 4
      {{75.0}, {123.44, 125.0}},          // two in reach: a curve read as short pieces
      {{75.0}, {}},                       // a vertex on one side only
      {{40.5}, {157.6}},                  // at the side's ends, not inside it
      {{45, 50, 55, 60, 65, 70, 75, 80, 85}, {123.44}},  // a polyline's: one per 5 cm
  };
  for (const auto& vertices : cases) {
    std::vector<Seam> seams{make_seam(0, 40, 50, 1, 110, 48)};
    EXPECT_EQ(align_at_vertices(seams, f.boundaries, vertices), 0);
    EXPECT_EQ(seams[0].knots.size(), 2u);
  }
  std::vector<Seam> self{make_seam(1, 110, 48, 1, 30, 48)};
  EXPECT_EQ(align_at_vertices(self, f.boundaries, {{}, {75.0, 123.44}}), 0);
  // A piece gathered far more than the whole seam: 2.5 cm of panel 0 against 4.8 of panel 1.
  std::vector<Seam> gathered{make_seam(0, 40, 50, 1, 110, 48)};
  EXPECT_EQ(align_at_vertices(gathered, f.boundaries, {{42.5}, {158 - 0.1 * 48}}), 0);
  EXPECT_THROW(align_at_vertices(gathered, f.boundaries, {{0.0}}), std::exception);
}

// A torso (panel 0, 40 × 50), a second piece (panel 1, 30 × 50) and a collar (panel 2, 40 × 2:
// bottom [0, 40], right [40, 42], top [42, 82], left [82, 84]).
struct CollarFixture {
  Pattern pattern;
  std::vector<Boundary> boundaries;
  std::vector<std::vector<double>> corners{{0, 40, 90, 130}, {0, 30, 80, 110}, {0, 40, 42, 82}};
  std::vector<bool> collar{false, false, true};
  CollarFixture() {
    pattern.panels = {rect("torso", 0, 0, 40, 50), rect("other", 100, 0, 30, 50), rect("collar", 0, 60, 40, 2)};
    boundaries = make_boundaries(pattern);
  }
};

TEST(UngatherCollarSeams, CarriesTheNecklineOnOntoItsCornerAndTrimsTheSeamThatTookIt) {
  CollarFixture f;
  // The collar's whole bottom edge (40 cm) on 34 cm of the torso's top edge [90, 130]: the seam
  // from the torso to panel 1 runs on from 124 over the corner at 130 (26 cm, reversed: the torso's
  // 124 meets panel 1's 136).
  std::vector<Seam> seams{make_seam(0, 90, 34, 2, 0, 40), make_seam(0, 124, 26, 1, 110, 26)};
  EXPECT_EQ(ungather_collar_seams(seams, f.boundaries, f.corners, f.corners, f.collar), 1);
  EXPECT_NEAR(seams[0].a.start_cm, 90.0, 1e-9);
  EXPECT_NEAR(seams[0].a.length_cm, 40.0, 1e-9);
  EXPECT_NEAR(seams[0].b.length_cm, 40.0, 1e-9);
  EXPECT_NEAR(seams[1].a.start_cm, 130.0, 1e-9);  // the neighbour gave up its first 6 cm …
  EXPECT_NEAR(seams[1].a.length_cm, 20.0, 1e-9);
  EXPECT_NEAR(seams[1].b.start_cm, 110.0, 1e-9);  // … and its partner the 6 cm they met (its end)
  EXPECT_NEAR(seams[1].b.length_cm, 20.0, 1e-9);
  EXPECT_EQ(ungather_collar_seams(seams, f.boundaries, f.corners, f.corners, f.collar), 0);  // nothing left to do
  // A neighbour that ran past the corner on the torso only (26 cm against 20) keeps its partner
  // side whole: the cut ungathers it.
  std::vector<Seam> gathered{make_seam(0, 90, 34, 2, 0, 40), make_seam(0, 124, 26, 1, 110, 20)};
  EXPECT_EQ(ungather_collar_seams(gathered, f.boundaries, f.corners, f.corners, f.collar), 1);
  EXPECT_NEAR(gathered[1].a.start_cm, 130.0, 1e-9);
  EXPECT_NEAR(gathered[1].a.length_cm, 20.0, 1e-9);
  EXPECT_NEAR(gathered[1].b.start_cm, 110.0, 1e-9);
  EXPECT_NEAR(gathered[1].b.length_cm, 20.0, 1e-9);
}

TEST(UngatherCollarSeams, ExtendsAtTheEndThatLandsOnACorner) {
  CollarFixture f;
  // Short at its start: [96, 34] carried back onto the corner at 90 (free boundary there).
  std::vector<Seam> seams{make_seam(0, 96, 34, 2, 0, 40)};
  EXPECT_EQ(ungather_collar_seams(seams, f.boundaries, f.corners, f.corners, f.collar), 1);
  EXPECT_NEAR(seams[0].a.start_cm, 90.0, 1e-9);
  EXPECT_NEAR(seams[0].a.length_cm, 40.0, 1e-9);
}

TEST(UngatherCollarSeams, PullsALongSideBackOntoAVertexItRanPast) {
  CollarFixture f;
  // The torso's side ran 6 cm past the neckline's start (84 instead of 90) into the seam before
  // it; the collar's side is its whole edge. The neckline starts at a gentle vertex (90 is no
  // corner here, only a vertex): pulled back onto it, nothing else changes.
  std::vector<std::vector<double>> corners{{0, 40, 130}, {0, 30, 80, 110}, {0, 40, 42, 82}};
  // The seam before it, which ends where the neckline started (84; reversed, its partner side
  // starts there), gets the 6 cm back on both sides.
  std::vector<Seam> seams{make_seam(0, 84, 46, 2, 0, 40), make_seam(0, 60, 24, 1, 116, 24)};
  EXPECT_EQ(ungather_collar_seams(seams, f.boundaries, corners, f.corners, f.collar), 1);
  EXPECT_NEAR(seams[0].a.start_cm, 90.0, 1e-9);
  EXPECT_NEAR(seams[0].a.length_cm, 40.0, 1e-9);
  EXPECT_NEAR(seams[1].a.start_cm, 60.0, 1e-9);
  EXPECT_NEAR(seams[1].a.length_cm, 30.0, 1e-9);
  EXPECT_NEAR(seams[1].b.start_cm, 110.0, 1e-9);
  EXPECT_NEAR(seams[1].b.length_cm, 30.0, 1e-9);
  // Without give_back, or where the partner's stretch is sewn already, the neighbour stays.
  CollarUngatherOptions keep;
  keep.give_back = false;
  std::vector<Seam> kept_back{make_seam(0, 84, 46, 2, 0, 40), make_seam(0, 60, 24, 1, 116, 24)};
  EXPECT_EQ(ungather_collar_seams(kept_back, f.boundaries, corners, f.corners, f.collar, keep), 1);
  EXPECT_NEAR(kept_back[1].a.length_cm, 24.0, 1e-9);
  std::vector<Seam> taken{make_seam(0, 84, 46, 2, 0, 40), make_seam(0, 60, 24, 1, 116, 24),
                          make_seam(1, 108, 4, 0, 0, 4)};
  EXPECT_EQ(ungather_collar_seams(taken, f.boundaries, corners, f.corners, f.collar), 1);
  EXPECT_NEAR(taken[1].a.length_cm, 24.0, 1e-9);
  CollarUngatherOptions no_pull;
  no_pull.pull_back = false;
  std::vector<Seam> kept{make_seam(0, 84, 46, 2, 0, 40)};
  EXPECT_EQ(ungather_collar_seams(kept, f.boundaries, corners, f.corners, f.collar, no_pull), 0);
  // With no vertex to land on, the collar's length decides at the end that is at no corner …
  std::vector<Seam> by_length{make_seam(0, 84, 46, 2, 0, 40)};
  EXPECT_EQ(ungather_collar_seams(by_length, f.boundaries, corners, corners, f.collar), 1);
  EXPECT_NEAR(by_length[0].a.start_cm, 90.0, 1e-9);
  EXPECT_NEAR(by_length[0].a.length_cm, 40.0, 1e-9);
  // … but not when neither end is at a corner, nor with pull_back_by_length off.
  std::vector<Seam> loose{make_seam(0, 83, 46, 2, 0, 40)};
  EXPECT_EQ(ungather_collar_seams(loose, f.boundaries, corners, corners, f.collar), 0);
  CollarUngatherOptions no_length;
  no_length.pull_back_by_length = false;
  std::vector<Seam> none{make_seam(0, 84, 46, 2, 0, 40)};
  EXPECT_EQ(ungather_collar_seams(none, f.boundaries, corners, corners, f.collar, no_length), 0);
}

TEST(UngatherCollarSeams, LeavesWhatIsNoCollarSeamOrWouldNotLandOnACorner) {
  CollarFixture f;
  const std::vector<bool> none(3, false);
  std::vector<Seam> seams{make_seam(0, 90, 34, 2, 0, 40)};
  EXPECT_EQ(ungather_collar_seams(seams, f.boundaries, f.corners, f.corners, none), 0);  // no collar
  std::vector<Seam> mid{make_seam(0, 93, 34, 2, 0, 40)};  // either end 3 cm from a corner, 6 missing
  EXPECT_EQ(ungather_collar_seams(mid, f.boundaries, f.corners, f.corners, f.collar), 0);
  std::vector<Seam> partial{make_seam(0, 90, 34, 2, 3, 37)};  // the collar's side is no whole edge
  EXPECT_EQ(ungather_collar_seams(partial, f.boundaries, f.corners, f.corners, f.collar), 0);
  // The neighbour would keep under 2 cm of its side.
  std::vector<Seam> small{make_seam(0, 90, 34, 2, 0, 40), make_seam(0, 124, 7, 1, 110, 7)};
  EXPECT_EQ(ungather_collar_seams(small, f.boundaries, f.corners, f.corners, f.collar), 0);
  EXPECT_NEAR(small[1].a.length_cm, 7.0, 1e-9);
  EXPECT_THROW(ungather_collar_seams(seams, f.boundaries, f.corners, f.corners, {true}), std::exception);
}

// Two collar back halves drawn counter-clockwise, each the other's mirror image about x = 30:
// panel 0 has its neck [0, 20], front tip [20, 25.385] (slanted), top [25.385, 43.385] and centre
// back [43.385, 48.385] (x = 0); panel 1 its neck [0, 20], centre back [20, 25] (x = 60), top
// [25, 43] and front tip [43, 48.385]. Panels 2 and 3 are a torso each.
struct AlikeFixture {
  Pattern pattern;
  std::vector<Boundary> boundaries;
  std::vector<double> areas;
  const double tip = std::sqrt(29.0);
  std::vector<std::vector<double>> corners;
  std::vector<bool> eligible{true, true, true, true};
  std::vector<PairEvidence> evidence;
  AlikeFixture() {
    pattern.panels = {testing_patterns::polygon("back_l", {{0, 0}, {20, 0}, {18, 5}, {0, 5}}),
                      testing_patterns::polygon("back_r", {{40, 0}, {60, 0}, {60, 5}, {42, 5}}),
                      rect("torso_l", 0, 20, 40, 50), rect("torso_r", 100, 20, 40, 50)};
    boundaries = make_boundaries(pattern);
    for (const Panel& p : pattern.panels) areas.push_back(p.signed_area());
    corners = {{0, 20, 20 + tip, 38 + tip}, {0, 20, 25, 43}, {0, 40, 90, 130}, {0, 40, 90, 130}};
    // The pair's map lights both halves' centre back and both front tips at 0.8.
    PairEvidence e;
    e.panel_a = 0;
    e.panel_b = 1;
    e.pair_probability = 0.95;
    auto light = [&](BoundaryEvidence& r, double loop, std::vector<std::pair<double, double>> lit) {
      for (double x = 0.25; x < loop; x += 0.5) {
        r.position_cm.push_back(x);
        bool on = false;
        for (const auto& [from, to] : lit) on = on || (x > from && x < to);
        r.prob.push_back(on ? 0.8f : 0.05f);
      }
    };
    light(e.a, boundaries[0].length(), {{20, 20 + tip}, {38 + tip, 43 + tip}});
    light(e.b, boundaries[1].length(), {{20, 25}, {43, 43 + tip}});
    evidence.push_back(e);
  }
  // The front tips taken by other seams (as the collar fronts do).
  std::vector<Seam> tips_sewn() const {
    return {make_seam(0, 20, tip, 2, 0, tip), make_seam(1, 43, tip, 3, 0, tip)};
  }
};

TEST(SewAlikeCentres, SewsTheFreeLitEdgesPointToMirrorPoint) {
  AlikeFixture f;
  std::vector<Seam> seams = f.tips_sewn();
  EXPECT_EQ(sew_alike_centres(seams, f.boundaries, f.areas, f.corners, f.evidence, f.eligible), 1);
  ASSERT_EQ(seams.size(), 3u);
  const Seam& s = seams[2];
  EXPECT_EQ(s.panel_a, 0);
  EXPECT_EQ(s.panel_b, 1);
  EXPECT_NEAR(s.a.start_cm, 38 + f.tip, 1e-9);
  EXPECT_NEAR(s.a.length_cm, 5.0, 1e-9);
  EXPECT_NEAR(s.b.start_cm, 20.0, 1e-9);
  EXPECT_NEAR(s.b.length_cm, 5.0, 1e-9);
  // Panel 0's centre runs from (0, 5) down, panel 1's from (60, 0) up: start meets end.
  EXPECT_TRUE(s.reversed);
  EXPECT_NEAR(s.confidence, 0.95 * 0.8, 1e-6);
  // Sewn to each other now: nothing more.
  EXPECT_EQ(sew_alike_centres(seams, f.boundaries, f.areas, f.corners, f.evidence, f.eligible), 0);
  // One half drawn clockwise: its loop runs along the centre the other way, start meets start.
  AlikeFixture g;
  g.areas[1] = -g.areas[1];
  std::vector<Seam> turned = g.tips_sewn();
  EXPECT_EQ(sew_alike_centres(turned, g.boundaries, g.areas, g.corners, g.evidence, g.eligible), 1);
  EXPECT_FALSE(turned[2].reversed);
}

TEST(SewAlikeCentres, LeavesUnsurePairsUnlikePanelsSewnEdgesAndJunctionsThatDisagree) {
  {
    AlikeFixture f;
    f.evidence[0].pair_probability = 0.5;
    std::vector<Seam> seams = f.tips_sewn();
    EXPECT_EQ(sew_alike_centres(seams, f.boundaries, f.areas, f.corners, f.evidence, f.eligible), 0);
  }
  {
    AlikeFixture f;
    f.eligible[1] = false;
    std::vector<Seam> seams = f.tips_sewn();
    EXPECT_EQ(sew_alike_centres(seams, f.boundaries, f.areas, f.corners, f.evidence, f.eligible), 0);
  }
  {
    AlikeFixture f;
    f.areas[1] *= 1.05;  // not alike
    std::vector<Seam> seams = f.tips_sewn();
    EXPECT_EQ(sew_alike_centres(seams, f.boundaries, f.areas, f.corners, f.evidence, f.eligible), 0);
  }
  {
    AlikeFixture f;
    std::vector<Seam> seams = f.tips_sewn();
    seams.push_back(make_seam(0, 38 + f.tip, 2, 2, 50, 2));  // 2 of the 5 cm sewn: not free
    EXPECT_EQ(sew_alike_centres(seams, f.boundaries, f.areas, f.corners, f.evidence, f.eligible), 0);
  }
  {
    AlikeFixture f;
    for (size_t i = 0; i < f.evidence[0].b.prob.size(); ++i)  // half of panel 1's centre unlit
      if (f.evidence[0].b.position_cm[i] > 22.5 && f.evidence[0].b.position_cm[i] < 25) f.evidence[0].b.prob[i] = 0.1f;
    std::vector<Seam> seams = f.tips_sewn();
    EXPECT_EQ(sew_alike_centres(seams, f.boundaries, f.areas, f.corners, f.evidence, f.eligible), 0);
  }
  {
    // The tops sewn to torsos that are sewn to each other, at the ends that meet start to start
    // (panel 0's top ends where its centre starts, panel 1's neck where its centre starts): the
    // pieces were read the other way round, and no centre is sewn.
    AlikeFixture f;
    std::vector<Seam> seams = f.tips_sewn();
    seams.push_back(make_seam(0, 20 + f.tip, 18, 2, 90, 18));
    seams.push_back(make_seam(1, 0, 20, 3, 90, 20));
    seams.push_back(make_seam(2, 40, 50, 3, 130, 50));
    EXPECT_EQ(sew_alike_centres(seams, f.boundaries, f.areas, f.corners, f.evidence, f.eligible), 0);
  }
  AlikeFixture f;
  std::vector<Seam> seams;
  EXPECT_THROW(sew_alike_centres(seams, f.boundaries, {1.0}, f.corners, f.evidence, f.eligible), std::exception);
}

// A collar of two symmetric back halves (isosceles trapezoids, counter-clockwise: neck [0, 20],
// tips [20, 25.385] and [41.385, 46.770], top between), two fronts (panels 2, 3: 30 × 5.385, neck
// [0, 30], back tip [30, 35.385], centre front tip [65.385, 70.770]) and four torsos 40 × 50 (back
// 4, 5; front 6, 7: top [90, 130]), sewn at the centre back, the shoulders and the necklines. Back
// half 0's neck end at 20 meets back torso 4 at 100, where 4's shoulder meets front torso 6, which
// front 2 is sewn to: its front tip is [20, …]. Back half 1, its mirror image, has its front tip
// at [41.385, …]: its neck end at 0 meets back torso 5 at 120, at the right shoulder.
struct CollarRing {
  const double tip = std::sqrt(29.0);
  Pattern pattern;
  std::vector<Boundary> boundaries;
  std::vector<double> areas;
  std::vector<std::vector<double>> corners;
  const std::vector<bool> eligible = std::vector<bool>(8, true);
  std::vector<Seam> seams{
      make_seam(4, 120, 10, 5, 90, 10),  // 0: the back torsos' centre back
      make_seam(4, 90, 10, 6, 90, 10),   // 1: left shoulder
      make_seam(5, 120, 10, 7, 90, 10),  // 2: right shoulder
      make_seam(0, 0, 20, 4, 100, 20),   // 3: back half 0's neck
      make_seam(1, 0, 20, 5, 100, 20),   // 4: back half 1's neck
      make_seam(2, 0, 30, 6, 100, 30),   // 5: front 2 on front torso 6
      make_seam(3, 0, 30, 7, 100, 30),   // 6: front 3 on front torso 7
  };
  CollarRing() {
    pattern.panels = {testing_patterns::polygon("back_l", {{0, 0}, {20, 0}, {18, 5}, {2, 5}}),
                      testing_patterns::polygon("back_r", {{40, 0}, {60, 0}, {58, 5}, {42, 5}}),
                      rect("front_l", 0, 10, 30, tip), rect("front_r", 40, 10, 30, tip),
                      rect("btorso_l", 0, 20, 40, 50), rect("btorso_r", 50, 20, 40, 50),
                      rect("ftorso_l", 100, 20, 40, 50), rect("ftorso_r", 150, 20, 40, 50)};
    boundaries = make_boundaries(pattern);
    for (const Panel& p : pattern.panels) areas.push_back(p.signed_area());
    const std::vector<double> collar{0, 20, 20 + tip, 36 + tip}, band{0, 30, 30 + tip, 60 + tip},
        torso{0, 40, 90, 130};
    corners = {collar, collar, band, band, torso, torso, torso, torso};
  }
  // The map of pair (a, b) lighting, on both panels, [from, to] and the last to − from of the loop.
  static PairEvidence both_tips(int a, int b, double from, double to, double loop) {
    PairEvidence e;
    e.panel_a = a;
    e.panel_b = b;
    e.pair_probability = 0.99;
    for (BoundaryEvidence* r : {&e.a, &e.b})
      for (double x = 0.25; x < loop; x += 0.5) {
        r->position_cm.push_back(x);
        r->prob.push_back((x > from && x < to) || x > loop - (to - from) ? 0.8f : 0.05f);
      }
    return e;
  }
  PairEvidence backs() const { return both_tips(0, 1, 20, 20 + tip, 36 + 2 * tip); }
  PairEvidence fronts() const { return both_tips(2, 3, 30, 30 + tip, 60 + 2 * tip); }
};

// Back half 1 read alike instead of as a mirror image: front 3 sewn to its tip at the neck end that
// meets back torso 5 at its centre back seam.
TEST(SewAlikeCentres, MovesATipReadAtTheCentreEnd) {
  CollarRing f;
  std::vector<Seam> seams = f.seams;
  seams.push_back(make_seam(0, 20, f.tip, 2, 30, f.tip));  // 7: back half 0's front tip, right
  seams.push_back(make_seam(1, 20, f.tip, 3, 30, f.tip));  // 8: back half 1's tip at its centre end, wrong
  AlikeCentreOptions fixed;
  fixed.move_tips = false;
  std::vector<Seam> unmoved = seams;
  EXPECT_EQ(sew_alike_centres(unmoved, f.boundaries, f.areas, f.corners, {f.backs()}, f.eligible, fixed),
            0);  // the junctions disagree
  EXPECT_EQ(sew_alike_centres(seams, f.boundaries, f.areas, f.corners, {f.backs()}, f.eligible), 1);
  ASSERT_EQ(seams.size(), 10u);
  EXPECT_NEAR(seams[8].a.start_cm, 36 + f.tip, 1e-9);  // front 3 moved to the other tip …
  EXPECT_FALSE(seams[8].reversed);                     // … and turned
  EXPECT_NEAR(seams[7].a.start_cm, 20.0, 1e-9);        // back half 0 left as it was
  const Seam& centre = seams[9];
  EXPECT_EQ(centre.panel_a, 0);
  EXPECT_EQ(centre.panel_b, 1);
  EXPECT_NEAR(centre.a.start_cm, 36 + f.tip, 1e-9);
  EXPECT_NEAR(centre.b.start_cm, 20.0, 1e-9);
  EXPECT_TRUE(centre.reversed);
}

// The collar read as two tubes: each front sewn to both tips of its back half (its centre front
// tip to the back's centre tip). The backs' map and the fronts' map each light both tips of both.
TEST(SewAlikeCentres, SewsATubeReadCollarAsARing) {
  CollarRing f;
  const double tip = f.tip;
  std::vector<Seam> seams = f.seams;
  seams.push_back(make_seam(2, 30, tip, 0, 20, tip));              // front 2's back tip to back 0's front tip
  seams.push_back(make_seam(2, 60 + tip, tip, 0, 36 + tip, tip));  // front 2's centre tip to back 0's centre tip
  seams.push_back(make_seam(3, 30, tip, 1, 36 + tip, tip));        // front 3's back tip to back 1's front tip
  seams.push_back(make_seam(3, 60 + tip, tip, 1, 20, tip));        // front 3's centre tip to back 1's centre tip
  const std::vector<PairEvidence> evidence{f.backs(), f.fronts()};
  AlikeCentreOptions tubes;
  tubes.exchange_doubled = false;
  std::vector<Seam> left = seams;
  EXPECT_EQ(sew_alike_centres(left, f.boundaries, f.areas, f.corners, evidence, f.eligible, tubes), 0);
  EXPECT_EQ(sew_alike_centres(seams, f.boundaries, f.areas, f.corners, evidence, f.eligible), 2);
  ASSERT_EQ(seams.size(), 11u);
  auto find = [&](int a, int b) -> const Seam* {
    for (const Seam& s : seams)
      if (s.panel_a == a && s.panel_b == b) return &s;
    return nullptr;
  };
  const Seam* back = find(0, 1);  // the centre back …
  ASSERT_NE(back, nullptr);
  EXPECT_NEAR(back->a.start_cm, 36 + tip, 1e-9);
  EXPECT_NEAR(back->b.start_cm, 20.0, 1e-9);
  EXPECT_TRUE(back->reversed);
  const Seam* front = find(2, 3);  // … the centre front …
  ASSERT_NE(front, nullptr);
  EXPECT_NEAR(front->a.start_cm, 60 + tip, 1e-9);
  EXPECT_NEAR(front->b.start_cm, 60 + tip, 1e-9);
  const Seam* left_tip = find(2, 0);  // … and each front on its back's front tip
  const Seam* right_tip = find(3, 1);
  ASSERT_NE(left_tip, nullptr);
  ASSERT_NE(right_tip, nullptr);
  EXPECT_NEAR(left_tip->a.start_cm, 30.0, 1e-9);
  EXPECT_NEAR(left_tip->b.start_cm, 20.0, 1e-9);
  EXPECT_NEAR(right_tip->a.start_cm, 30.0, 1e-9);
  EXPECT_NEAR(right_tip->b.start_cm, 36 + tip, 1e-9);
}

}  // namespace
}  // namespace seamnet
