// orient_by_junctions: a seam is turned start to start only where its ends' neighbours say so.
#include "seamnet/reconstruct/directions.h"

#include <gtest/gtest.h>

#include "test_patterns.h"

namespace seamnet {
namespace {

using testing_patterns::make_seam;
using testing_patterns::rect;

// Only the loop lengths matter: panel i is a rectangle with perimeter 180 (torsos) or 100 (bands).
enum { kFront, kBack, kCollarFront, kCollarBack, kOtherFront, kSleeve };
std::vector<Boundary> boundaries() {
  Pattern p;
  p.panels = {rect("front", 0, 0, 40, 50),        rect("back", 0, 0, 40, 50),
              rect("collar_front", 0, 0, 40, 10), rect("collar_back", 0, 0, 40, 10),
              rect("other_front", 0, 0, 40, 50),  rect("sleeve", 0, 0, 40, 10)};
  return make_boundaries(p);
}

// A collar stand on the front neckline [0, 20]: the neckline's end at 20 is the shoulder (seam to
// the back), its start at 0 the centre front (seam to the other front); the stand's edge [50, 70]
// ends at 70 where the back collar is sewn on, which is sewn to the back's neckline.
std::vector<Seam> collar(bool with_centre_front = true) {
  std::vector<Seam> s = {
      make_seam(kFront, 0, 20, kCollarFront, 50, 20),        // 0: the seam under test
      make_seam(kFront, 20, 10, kBack, 60, 10),              // 1: shoulder
      make_seam(kCollarFront, 70, 5, kCollarBack, 0, 5),     // 2: stand end to back collar
      make_seam(kCollarBack, 5, 20, kBack, 70, 20),          // 3: back collar on the back neckline
  };
  if (with_centre_front) s.push_back(make_seam(kFront, 160, 20, kOtherFront, 0, 20));  // 4
  return s;
}

TEST(JunctionAgreement, CollarStandAgreesStartToStart) {
  const auto b = boundaries();
  const std::vector<Seam> s = collar();
  // Start to end: front 0 (other front) meets stand 70 (back collar): not sewn, −1; front 20 meets
  // stand 50 (nothing there): 0.
  EXPECT_EQ(junction_agreement(s, 0, true, b), -1);
  // Start to start: front 20 (back) meets stand 70 (back collar, sewn to the back): +1.
  EXPECT_EQ(junction_agreement(s, 0, false, b), 1);
}

TEST(OrientByJunctions, TurnsTheCollarStandOnly) {
  const auto b = boundaries();
  std::vector<Seam> s = collar();
  EXPECT_EQ(orient_by_junctions(s, b), 1);
  EXPECT_FALSE(s[0].reversed);
  for (size_t k = 1; k < s.size(); ++k) EXPECT_TRUE(s[k].reversed) << k;
  // Intervals and knots are unchanged.
  EXPECT_DOUBLE_EQ(s[0].a.start_cm, 0);
  EXPECT_DOUBLE_EQ(s[0].b.start_cm, 50);
  ASSERT_EQ(s[0].knots.size(), 2u);
}

TEST(OrientByJunctions, NeedsDisagreementStartToEnd) {
  // Without the centre-front seam nothing argues against start to end (agreement 0): kept.
  const auto b = boundaries();
  std::vector<Seam> s = collar(/*with_centre_front=*/false);
  EXPECT_EQ(junction_agreement(s, 0, true, b), 0);
  EXPECT_EQ(junction_agreement(s, 0, false, b), 1);
  EXPECT_EQ(orient_by_junctions(s, b), 0);
  DirectionOptions lenient;
  lenient.max_reverse_agreement = 0;
  // Leniently the back collar turns too: its start (5, at the stand) meets the back's 70 (the
  // shoulder, whose front is sewn to the stand), 0 against nothing at all start to end.
  EXPECT_EQ(orient_by_junctions(s, b, lenient), 2);
  EXPECT_FALSE(s[0].reversed);
  EXPECT_FALSE(s[3].reversed);
}

TEST(OrientByJunctions, BandsTurnWithoutDisagreement) {
  // As NeedsDisagreementStartToEnd (agreement 1 start to start, 0 start to end), but with the
  // panels marked as bands the limit is 0 for seams between two of them: the back collar's seam on
  // the stand's end turns, the stand's seam on the front torso (not two bands) does not.
  const auto b = boundaries();
  std::vector<Seam> s = collar(/*with_centre_front=*/false);
  std::vector<bool> bands(6, false);
  bands[kCollarFront] = bands[kCollarBack] = true;
  // Seam 2, stand end [70, 75] on back collar [0, 5], with the back collar's seam on the back's
  // neckline moved before it, to [80, 100): start to start, the stand's 70 (the front torso) meets
  // the back collar's 0 (the back, sewn to the front at the shoulder), +1; start to end nothing
  // meets anything, 0.
  s[3] = make_seam(kCollarBack, 80, 20, kBack, 70, 20);
  EXPECT_EQ(junction_agreement(s, 2, false, b), 1);
  EXPECT_EQ(junction_agreement(s, 2, true, b), 0);
  DirectionOptions strict;
  strict.max_reverse_agreement = strict.max_reverse_agreement_bands = strict.max_reverse_agreement_band_side = -1;
  std::vector<Seam> t = s;
  EXPECT_EQ(orient_by_junctions(t, b, strict, bands), 0);
  DirectionOptions two_bands_only;
  two_bands_only.max_reverse_agreement_band_side = -1;
  std::vector<Seam> u = s;
  EXPECT_EQ(orient_by_junctions(u, b, two_bands_only, bands), 1);
  EXPECT_FALSE(u[2].reversed);
  EXPECT_TRUE(u[0].reversed);  // front torso – stand: one band, limit −1 here
  // By default a seam with a band on one side has the limit 0 too: the stand turns on the front
  // torso, whose centre front has no seam (missed) to disagree with (rand_QRCFCEH8AY).
  EXPECT_EQ(orient_by_junctions(s, b, DirectionOptions(), bands), 2);
  EXPECT_FALSE(s[2].reversed);
  EXPECT_FALSE(s[0].reversed);
  EXPECT_TRUE(s[1].reversed);  // the shoulder: no band
}

TEST(OrientByJunctions, DisagreementAloneTurnsNothing) {
  // An open neckline: the two collar fronts are not sewn to each other at the centre front, so
  // start to end disagrees there (−1), but nothing agrees start to start: kept.
  const auto b = boundaries();
  std::vector<Seam> s = {make_seam(kFront, 0, 20, kCollarFront, 50, 20),
                         make_seam(kFront, 160, 20, kOtherFront, 0, 20),
                         make_seam(kCollarFront, 70, 5, kCollarBack, 0, 5)};
  EXPECT_EQ(junction_agreement(s, 0, true, b), -1);
  EXPECT_EQ(junction_agreement(s, 0, false, b), 0);
  EXPECT_EQ(orient_by_junctions(s, b), 0);
}

TEST(OrientByJunctions, SideSeamThatAgreesStartToEndIsKept) {
  // Front side [40, 90] on back side [90, 140]: the underarm ends (front 40, back 140) both lead to
  // the sleeve.
  const auto b = boundaries();
  std::vector<Seam> s = {make_seam(kFront, 40, 50, kBack, 90, 50), make_seam(kFront, 30, 10, kSleeve, 0, 10),
                         make_seam(kBack, 140, 10, kSleeve, 10, 10)};
  EXPECT_EQ(junction_agreement(s, 0, true, b), 1);
  EXPECT_EQ(orient_by_junctions(s, b), 0);
  EXPECT_TRUE(s[0].reversed);
}

TEST(OrientByJunctions, SeamsInPiecesAndSelfSeamsAreNeverTurned) {
  const auto b = boundaries();
  std::vector<Seam> s = collar();
  // The stand sewn in two pieces: turning one piece alone would cross them.
  s[0] = make_seam(kFront, 0, 10, kCollarFront, 60, 10);
  s.push_back(make_seam(kFront, 10, 10, kCollarFront, 50, 10));
  s.push_back(make_seam(kBack, 100, 10, kBack, 120, 10));  // a dart
  EXPECT_EQ(orient_by_junctions(s, b), 0);
}

TEST(OrientByJunctions, EndsWrapAroundTheLoop) {
  // The same collar with every position on the front shifted by −5 cm around its 180 cm loop: the
  // neckline [175, 195) wraps past 0.
  const auto b = boundaries();
  std::vector<Seam> s = collar();
  for (Seam& x : s) {
    if (x.panel_a == kFront) x.a.start_cm = b[kFront].wrap(x.a.start_cm - 5);
    if (x.panel_b == kFront) x.b.start_cm = b[kFront].wrap(x.b.start_cm - 5);
  }
  EXPECT_EQ(orient_by_junctions(s, b), 1);
  EXPECT_FALSE(s[0].reversed);
}

TEST(DropDisagreeingSeams, DropsShortSeamsThatDisagreeEitherWay) {
  // A 5 cm seam from the back collar [30, 35] to the sleeve [0, 5]: the collar's neighbours (back,
  // front collar) and the sleeve's (other front, front) are sewn to nothing in common whichever way.
  const auto b = boundaries();
  const std::vector<Seam> s = {make_seam(kCollarBack, 30, 5, kSleeve, 0, 5),
                               make_seam(kCollarBack, 10, 20, kBack, 70, 20),
                               make_seam(kCollarBack, 35, 5, kCollarFront, 60, 5),
                               make_seam(kSleeve, 90, 10, kOtherFront, 20, 10),
                               make_seam(kSleeve, 5, 10, kFront, 100, 10)};
  EXPECT_EQ(junction_agreement(s, 0, true, b), -2);
  EXPECT_EQ(junction_agreement(s, 0, false, b), -2);
  std::vector<Seam> kept = s;
  EXPECT_EQ(drop_disagreeing_seams(kept, b, 4.0), 0);  // longer than the limit
  EXPECT_EQ(drop_disagreeing_seams(kept, b, 10.0), 1);
  ASSERT_EQ(kept.size(), 4u);
  EXPECT_EQ(kept[0].panel_a, kCollarBack);
  EXPECT_EQ(kept[0].panel_b, kBack);
  // The collar stand agrees start to start: kept.
  std::vector<Seam> c = collar();
  EXPECT_EQ(drop_disagreeing_seams(c, b, 100.0), 0);
}

// A tube of two 40 × 50 pieces (loop: hem [0, 40], right side [40, 90], top [90, 130], left side
// [130, 180]), each top sewn to a band (collar_front, collar_back: 40 × 10), the two bands sewn to
// each other. Joined start to end, the front's right side belongs to the back's left side, top
// corner to top corner; `crossed` joins it to the back's right side (top to hem) and left to left.
std::vector<Seam> tube(bool crossed) {
  return {
      make_seam(kFront, 40, 50, kBack, crossed ? 40 : 130, 50),   // 0
      make_seam(kFront, 130, 50, kBack, crossed ? 130 : 40, 50),  // 1
      make_seam(kFront, 90, 40, kCollarFront, 0, 40),             // 2: the front's top on its band
      make_seam(kBack, 90, 40, kCollarBack, 0, 40),               // 3: the back's top on its band
      make_seam(kCollarFront, 40, 10, kCollarBack, 40, 10),       // 4: the bands' ends
  };
}

TEST(UncrossByJunctions, ExchangesCrossedSides) {
  const auto b = boundaries();
  std::vector<Seam> s = tube(/*crossed=*/true);
  // Crossed, no top corner meets a top corner (0 each); exchanged, both do (+1 each).
  EXPECT_EQ(junction_agreement(s, 0, true, b) + junction_agreement(s, 1, true, b), 0);
  EXPECT_EQ(uncross_by_junctions(s, b), 1);
  EXPECT_EQ(s[0].panel_a, kFront);
  EXPECT_DOUBLE_EQ(s[0].a.start_cm, 40);
  EXPECT_DOUBLE_EQ(s[0].b.start_cm, 130);
  EXPECT_DOUBLE_EQ(s[1].a.start_cm, 130);
  EXPECT_DOUBLE_EQ(s[1].b.start_cm, 40);
  EXPECT_TRUE(s[0].reversed && s[1].reversed);
  EXPECT_EQ(junction_agreement(s, 0, true, b) + junction_agreement(s, 1, true, b), 2);
  // Sewn right, nothing changes, and a second pass leaves the exchanged pair alone.
  std::vector<Seam> right = tube(/*crossed=*/false);
  EXPECT_EQ(uncross_by_junctions(right, b), 0);
  EXPECT_DOUBLE_EQ(right[0].b.start_cm, 130);
  EXPECT_EQ(uncross_by_junctions(s, b), 0);
}

TEST(UncrossByJunctions, FindsThePairWhicheverWayItsSeamsAreStored) {
  const auto b = boundaries();
  std::vector<Seam> s = tube(/*crossed=*/true);
  s[1] = flip_sides(s[1]);  // stored back to front
  EXPECT_EQ(uncross_by_junctions(s, b), 1);
  EXPECT_EQ(s[1].panel_a, kFront);
  EXPECT_DOUBLE_EQ(s[1].b.start_cm, 40);
  // Sewn right and stored back to front: left exactly as stored.
  std::vector<Seam> right = tube(/*crossed=*/false);
  right[1] = flip_sides(right[1]);
  EXPECT_EQ(uncross_by_junctions(right, b), 0);
  EXPECT_EQ(right[1].panel_a, kBack);
  EXPECT_DOUBLE_EQ(right[1].a.start_cm, 40);
}

TEST(UncrossByJunctions, LeavesUnequalSidesAndOtherPairsAlone) {
  const auto b = boundaries();
  // The back's sides differ by more than 10 %: exchanging them would change both gatherings.
  std::vector<Seam> unequal = tube(/*crossed=*/true);
  unequal[1].b.length_cm = 40;
  EXPECT_EQ(uncross_by_junctions(unequal, b), 0);
  // A third seam between the two pieces: not a two-seam tube.
  std::vector<Seam> three = tube(/*crossed=*/true);
  three.push_back(make_seam(kFront, 0, 10, kBack, 0, 10));
  EXPECT_EQ(uncross_by_junctions(three, b), 0);
  // The bands not sewn to each other: as sewn the top corners disagree (−1 each), exchanged they
  // meet nothing (0): no evidence for the exchange, kept.
  std::vector<Seam> open = tube(/*crossed=*/false);
  open.pop_back();
  EXPECT_EQ(junction_agreement(open, 0, true, b) + junction_agreement(open, 1, true, b), -2);
  EXPECT_EQ(uncross_by_junctions(open, b), 0);
  EXPECT_DOUBLE_EQ(open[0].b.start_cm, 130);
  // A margin above what the junctions can give: nothing exchanged.
  DirectionOptions strict;
  strict.uncross_margin = 3;
  std::vector<Seam> s = tube(/*crossed=*/true);
  EXPECT_EQ(uncross_by_junctions(s, b, strict), 0);
}

}  // namespace
}  // namespace seamnet
