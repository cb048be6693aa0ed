// split_ring_tails: an armhole (torsos T1, T2) sewn proportionally onto a sleeve cap (halves H1, H2).
#include "seamnet/reconstruct/ring_tails.h"

#include <gtest/gtest.h>

#include "test_patterns.h"

namespace seamnet {
namespace {

using testing_patterns::rect;
using testing_patterns::square;

Seam seam(int pa, double a0, double la, int pb, double b0, double lb, bool reversed) {
  return testing_patterns::make_seam(pa, a0, la, pb, b0, lb, reversed, 0.9);
}

// Panels 0 = T1, 1 = T2, 2 = H1, 3 = H2 (40 cm squares, loops 160 cm). The ring: S1 sews T1
// [40, 40 + t1] to H1 [100, 100 + h1], S2 sews T2 [10, 10 + t2] to H2 [76 − h2, 76]. Its junctions:
// the shoulder (T1 at 40 + t1 = 66 meets T2 at 10, S3) with the cap top (H1 at 100 meets H2 at 76,
// the 30 cm over-arm seam S4), and the side seam (T1 at 40, T2 at 35) with the 10 cm underarm.
struct Ring {
  Pattern pattern;
  std::vector<Boundary> boundaries;
  std::vector<Seam> seams;
};

Ring ring(double t1, double h1, double t2, double h2) {
  Ring r;
  for (const char* name : {"t1", "t2", "h1", "h2"}) r.pattern.panels.push_back(square(name, 40));
  r.boundaries = make_boundaries(r.pattern);
  r.seams = {seam(0, 40, t1, 2, 100, h1, true),      // S1
             seam(1, 10, t2, 3, 76 - h2, h2, true),  // S2
             seam(0, 40 + t1, 5, 1, 5, 5, true),     // S3 shoulder: T1's start meets T2's end (10)
             seam(3, 76, 30, 2, 70, 30, true),       // S4 over-arm: H2 76 meets H1 100
             seam(0, 20, 20, 1, 35, 20, true),       // side seam: T1 40 (its end) meets T2 35
             seam(2, 100 + h1, 10, 3, 40 + 26 - h2, 10, true)};  // underarm
  return r;
}

const std::vector<bool> kTorso{true, true, false, false}, kSleeve{false, false, true, true};

TEST(SplitRingTails, FrontArmholeRunsPastTheCapTopOntoTheBackHalf) {
  // As stage 2 sees it: T1 26 cm against H1 25, T2 25 against H2 26 (g = 1): the last 1 cm of
  // T1 belongs to H2.
  Ring r = ring(26, 25, 25, 26);
  ASSERT_EQ(split_ring_tails(r.seams, kTorso, kSleeve, r.boundaries), 1);
  ASSERT_EQ(r.seams.size(), 7u);
  const Seam& tail = r.seams.back();
  EXPECT_EQ(tail.panel_a, 0);
  EXPECT_EQ(tail.panel_b, 3);
  EXPECT_NEAR(tail.a.start_cm, 65, 1e-9);
  EXPECT_NEAR(tail.a.length_cm, 1, 1e-9);
  EXPECT_NEAR(tail.b.start_cm, 75, 1e-9);
  EXPECT_NEAR(tail.b.length_cm, 1, 1e-9);
  // T1 at 65 (where S1 now ends, opposite the cap top) meets H2 at 76 (the cap top).
  EXPECT_TRUE(tail.reversed);
  EXPECT_NEAR(tail.confidence, 0.9, 1e-12);
  // S1 keeps T1 [40, 65] against all of H1; S2 keeps all of T2 against H2 [50, 75].
  EXPECT_NEAR(r.seams[0].a.start_cm, 40, 1e-9);
  EXPECT_NEAR(r.seams[0].a.length_cm, 25, 1e-9);
  EXPECT_NEAR(r.seams[0].b.length_cm, 25, 1e-9);
  EXPECT_NEAR(r.seams[1].b.start_cm, 50, 1e-9);
  EXPECT_NEAR(r.seams[1].b.length_cm, 25, 1e-9);
  EXPECT_NEAR(r.seams[1].a.length_cm, 25, 1e-9);
  // The others are untouched.
  EXPECT_NEAR(r.seams[3].a.length_cm, 30, 1e-9);
}

TEST(SplitRingTails, GatheredCapsShareOneRatio) {
  // Cap 1.5× the armhole: T1 26 → H1 37.5 and H2 39 ↔ T2 25 give g = 76.5 / 51 = 1.5 and
  // δ = 1.5 · 26 − 37.5 = 1.5 cm of H2 for 1 cm of T1.
  Ring r = ring(26, 37.5, 25, 39);
  ASSERT_EQ(split_ring_tails(r.seams, kTorso, kSleeve, r.boundaries), 1);
  const Seam& tail = r.seams.back();
  EXPECT_NEAR(tail.a.length_cm, 1.0, 1e-9);
  EXPECT_NEAR(tail.b.length_cm, 1.5, 1e-9);
  EXPECT_NEAR(r.seams[0].a.length_cm, 25, 1e-9);
  EXPECT_NEAR(r.seams[1].b.length_cm, 37.5, 1e-9);
}

TEST(SplitRingTails, LeavesAlignedRingsAndOtherPanelsAlone) {
  // Equal gathering on both sides: the shoulder lands on the cap top, nothing to move.
  Ring aligned = ring(26, 26, 25, 25);
  EXPECT_EQ(split_ring_tails(aligned.seams, kTorso, kSleeve, aligned.boundaries), 0);
  EXPECT_EQ(aligned.seams.size(), 6u);
  // A mismatch of 6 cm is a wrong prediction, not a tail.
  Ring far = ring(30, 24, 24, 30);
  EXPECT_EQ(split_ring_tails(far.seams, kTorso, kSleeve, far.boundaries), 0);
  // Without the roles (no sleeves named) nothing happens.
  Ring r = ring(26, 25, 25, 26);
  EXPECT_EQ(split_ring_tails(r.seams, kTorso, {false, false, false, false}, r.boundaries), 0);
  // Without the over-arm seam there is no junction at the cap top; the underarm junction is
  // used instead (the only one left).
  Ring no_overarm = ring(26, 25, 25, 26);
  no_overarm.seams.erase(no_overarm.seams.begin() + 3);
  ASSERT_EQ(split_ring_tails(no_overarm.seams, kTorso, kSleeve, no_overarm.boundaries), 1);
  EXPECT_NEAR(no_overarm.seams.back().a.start_cm, 40, 1e-9);  // T1's side-seam end
}

// close_junctions: two 40 cm squares T1, T2 (front and back torso) sewn along the first 10 cm of
// their tops (S3, meeting at T1 90 / T2 110, the neckline's shoulder point); a band H1 (collar
// front) sewn to T1 [90, 110] and H2 (collar back) to T2 [90, 110], both along their bottoms.
struct Band {
  Pattern pattern;
  std::vector<Boundary> boundaries;
  std::vector<Seam> seams;
};

Band band(double h1_height, double h2_height) {
  Band b;
  b.pattern.panels = {square("t1", 40), square("t2", 40), rect("h1", 0, 0, 20, h1_height),
                      rect("h2", 0, 0, 20, h2_height)};
  b.boundaries = make_boundaries(b.pattern);
  b.seams = {seam(0, 80, 10, 1, 110, 10, true),   // S3: T1 90 (its end) meets T2 110 (its start)
             seam(0, 90, 20, 2, 0, 20, true),     // S1: T1 90 meets H1's bottom end, vertex 1 (20)
             seam(1, 90, 20, 3, 0, 20, true)};    // S2: T2 110 meets H2's bottom start, vertex 0
  return b;
}

TEST(CloseJunctions, SewsTheBandHalvesWhereTheirPartnersMeet) {
  Band b = band(5, 5);
  ASSERT_EQ(close_junctions(b.seams, b.boundaries), 1);
  ASSERT_EQ(b.seams.size(), 4u);
  const Seam& c = b.seams.back();
  EXPECT_EQ(c.panel_a, 2);
  EXPECT_EQ(c.panel_b, 3);
  // H1's right edge leaves vertex 1 forward, H2's left edge leaves vertex 0 backward: the two
  // junction ends (H1 20, H2 50 ≡ 0) meet, so A read forward meets B read backward.
  EXPECT_NEAR(c.a.start_cm, 20, 1e-9);
  EXPECT_NEAR(c.a.length_cm, 5, 1e-9);
  EXPECT_NEAR(c.b.start_cm, 45, 1e-9);
  EXPECT_NEAR(c.b.length_cm, 5, 1e-9);
  EXPECT_TRUE(c.reversed);
  // Run again: closed already, nothing more.
  EXPECT_EQ(close_junctions(b.seams, b.boundaries), 0);
}

TEST(CloseJunctions, LeavesUnequalLongOrSewnEdgesOpen) {
  Band unequal = band(5, 8);
  EXPECT_EQ(close_junctions(unequal.seams, unequal.boundaries), 0);
  Band hood = band(40, 40);  // a face opening twice the neckline seam
  EXPECT_EQ(close_junctions(hood.seams, hood.boundaries), 0);
  Band sewn = band(5, 5);  // H1's end already sewn elsewhere (to T2, say)
  sewn.seams.push_back(seam(2, 20, 5, 1, 0, 5, true));
  EXPECT_EQ(close_junctions(sewn.seams, sewn.boundaries), 0);
}

// H1's two ends sewn to a copy of H1 drawn the same way (panel 4), as if the two were a cuff's
// tube: H1's loop runs bottom [0, 20], right [20, 25], top [25, 45], left [45, 50]. The junction
// says the right end meets H2; that copy seam goes, the one on the left end stays.
Band band_with_copy_tube(bool copy_clockwise) {
  Band b = band(5, 5);
  b.pattern.panels.push_back(rect("h1_copy", 0, 0, 20, 5, copy_clockwise));
  b.boundaries = make_boundaries(b.pattern);
  b.seams.push_back(seam(2, 20, 5, 4, 45, 5, true));  // H1 right – copy left
  b.seams.push_back(seam(2, 45, 5, 4, 20, 5, true));  // H1 left – copy right
  return b;
}

TEST(CloseJunctions, MovesAnEndSewnToASameWayCopyTwiceToTheBandsOtherHalf) {
  Band b = band_with_copy_tube(false);
  EXPECT_EQ(close_junctions(b.seams, b.boundaries), 2);  // one seam added, one removed
  ASSERT_EQ(b.seams.size(), 5u);
  int tube = 0, closure = 0;
  for (const Seam& s : b.seams) {
    if (s.panel_a == 2 && s.panel_b == 4) {
      ++tube;
      EXPECT_NEAR(s.a.start_cm, 45, 1e-9);  // the left end's seam stays
    }
    if (s.panel_a == 2 && s.panel_b == 3) {
      ++closure;
      EXPECT_NEAR(s.a.start_cm, 20, 1e-9);
      EXPECT_NEAR(s.b.start_cm, 45, 1e-9);
    }
  }
  EXPECT_EQ(tube, 1);
  EXPECT_EQ(closure, 1);

  JunctionClosureOptions keep;
  keep.displace_copies = false;
  Band kept = band_with_copy_tube(false);
  EXPECT_EQ(close_junctions(kept.seams, kept.boundaries, keep), 0);
}

TEST(CloseJunctions, KeepsATubeOfHalvesDrawnOppositeWaysAndASingleSeamToACopy) {
  Band tube = band_with_copy_tube(true);  // a front and a back half: a real tube
  EXPECT_EQ(close_junctions(tube.seams, tube.boundaries), 0);
  EXPECT_EQ(tube.seams.size(), 5u);
  Band once = band_with_copy_tube(false);
  once.seams.pop_back();  // only the right end sewn to the copy
  EXPECT_EQ(close_junctions(once.seams, once.boundaries), 0);
  EXPECT_EQ(once.seams.size(), 4u);
}

}  // namespace
}  // namespace seamnet
