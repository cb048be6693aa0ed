// Stitch-level metrics on hand-computed cases.
#include "seamnet/eval/stitch_metrics.h"

#include <gtest/gtest.h>

#include "seamnet/core/error.h"
#include "test_patterns.h"

namespace seamnet {
namespace {

using testing_patterns::rect;

// A (0..10 square) right edge, positions 10..20, sewn to B (12..22 square) left edge, positions
// 30..40 running downwards: A's (10, y) meets B's (12, y).
struct Fixture {
  Pattern p;
  std::vector<Boundary> bs;
  Seam gt;
  Fixture() {
    p.panels = {rect("A", 0, 0, 10, 10), rect("B", 12, 0, 10, 10), rect("C", 0, 12, 10, 10)};
    bs = make_boundaries(p);
    gt.panel_a = 0;
    gt.panel_b = 1;
    gt.a = {10, 10};
    gt.b = {30, 10};
    gt.reversed = true;
    gt.type = SeamType::kOneToOneSingle;
  }
};

TEST(StitchMetrics, PerfectPredictionScoresOne) {
  Fixture f;
  StitchScores s = score(evaluate_stitches(f.bs, {f.gt}, {f.gt}));
  EXPECT_DOUBLE_EQ(s.point_precision, 1.0);
  EXPECT_DOUBLE_EQ(s.point_recall, 1.0);
  EXPECT_DOUBLE_EQ(s.seam_f1, 1.0);
  EXPECT_DOUBLE_EQ(s.conn_f1, 1.0);
  EXPECT_DOUBLE_EQ(s.rle, 0.0);
  EXPECT_DOUBLE_EQ(s.overlap_ratio, 0.0);
  EXPECT_DOUBLE_EQ(s.boundary_dice, 1.0);
  EXPECT_DOUBLE_EQ(s.success_rate, 1.0);
  // Described from B's side, the same seam is still perfect.
  StitchScores t = score(evaluate_stitches(f.bs, {f.gt}, {flip_sides(f.gt)}));
  EXPECT_DOUBLE_EQ(t.point_f1, 1.0);
  EXPECT_DOUBLE_EQ(t.seam_f1, 1.0);
}

TEST(StitchMetrics, HalfSeamByHand) {
  Fixture f;
  Seam half = f.gt;
  half.a = {10, 5};  // A's y ∈ [0, 5]
  half.b = {35, 5};  // B's y ∈ [5, 0]
  StitchCounts c = evaluate_stitches(f.bs, {f.gt}, {half});
  EXPECT_EQ(c.point_gt, 20);  // 10 samples on each side
  EXPECT_EQ(c.point_gt_right, 10);
  EXPECT_EQ(c.point_pred, 10);
  EXPECT_EQ(c.point_pred_right, 10);
  StitchScores s = score(c);
  EXPECT_NEAR(s.point_f1, 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.seam_f1, 1.0);  // IoU 0.5 on both sides
  EXPECT_NEAR(s.rle, 0.5, 1e-12);
  EXPECT_NEAR(s.boundary_dice, 20.0 / 30.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.0);
}

TEST(StitchMetrics, WrongDirectionOnlyRightNearTheMiddle) {
  Fixture f;
  Seam flipped_dir = f.gt;
  flipped_dir.reversed = false;  // A's y meets B's 10 − y: within 2 cm only for y ∈ [4, 6]
  StitchCounts c = evaluate_stitches(f.bs, {f.gt}, {flipped_dir});
  EXPECT_EQ(c.point_gt, 20);
  EXPECT_EQ(c.point_gt_right, 4);  // samples at 4.5 and 5.5 on each side
  StitchScores s = score(c);
  EXPECT_DOUBLE_EQ(s.seam_f1, 1.0);  // intervals are right, only the direction is not
  EXPECT_DOUBLE_EQ(s.conn_f1, 1.0);
}

TEST(StitchMetrics, WrongPartnerAndOverlaps) {
  Fixture f;
  Seam to_c;
  to_c.panel_a = 0;
  to_c.panel_b = 2;
  to_c.a = {17, 6};  // overlaps the next one on A by 3 cm
  to_c.b = {0, 6};
  Seam to_b = f.gt;
  to_b.a = {10, 10};
  StitchScores s = score(evaluate_stitches(f.bs, {f.gt}, {to_c, to_b}));
  EXPECT_DOUBLE_EQ(s.conn_precision, 0.5);
  EXPECT_DOUBLE_EQ(s.conn_recall, 1.0);
  EXPECT_DOUBLE_EQ(s.overlap_ratio, 1.0);
  EXPECT_DOUBLE_EQ(s.seam_precision, 0.5);
  EXPECT_DOUBLE_EQ(s.point_recall, 1.0);
}

// With panel labels, the samples are also counted per pair of labels: A (label 3) – B (label 1)
// has the ground truth's 20 samples, half of them found, and the half seam's 10 right ones;
// A – C (labels 3, 5) only a predicted seam of 6 cm, 12 samples, none right.
TEST(StitchMetrics, SamplesByLabelPairByHand) {
  Fixture f;
  Seam half = f.gt;
  half.a = {10, 5};
  half.b = {35, 5};
  Seam to_c;
  to_c.panel_a = 0;
  to_c.panel_b = 2;
  to_c.a = {0, 6};
  to_c.b = {0, 6};
  StitchMetricsOptions o;
  EXPECT_TRUE(evaluate_stitches(f.bs, {f.gt}, {half, to_c}, o).by_labels.empty());
  o.panel_labels = {3, 1, 5};
  StitchCounts c = evaluate_stitches(f.bs, {f.gt}, {half, to_c}, o);
  ASSERT_EQ(c.by_labels.size(), 2u);
  EXPECT_EQ(c.by_labels.at({1, 3}), (std::array<long, 4>{20, 10, 10, 10}));
  EXPECT_EQ(c.by_labels.at({3, 5}), (std::array<long, 4>{0, 0, 12, 0}));
  StitchCounts sum = c;
  sum.add(c);
  EXPECT_EQ(sum.by_labels.at({1, 3}), (std::array<long, 4>{40, 20, 20, 20}));
  o.panel_labels = {3, 1};
  EXPECT_THROW(evaluate_stitches(f.bs, {f.gt}, {half}, o), Error);
}

TEST(StitchMetrics, NothingPredicted) {
  Fixture f;
  StitchScores s = score(evaluate_stitches(f.bs, {f.gt}, {}));
  EXPECT_DOUBLE_EQ(s.point_recall, 0.0);
  EXPECT_DOUBLE_EQ(s.point_precision, 0.0);
  EXPECT_DOUBLE_EQ(s.seam_f1, 0.0);
  EXPECT_DOUBLE_EQ(s.rle, 1.0);
}

TEST(SeamIntervals, OverlapAndCoverOnALoop) {
  EXPECT_DOUBLE_EQ(interval_overlap({8, 4}, {0, 1}, 10), 1.0);  // [8, 12) wraps to [0, 2)
  EXPECT_DOUBLE_EQ(interval_overlap({8, 4}, {1, 5}, 10), 1.0);
  EXPECT_DOUBLE_EQ(interval_overlap({2, 3}, {6, 1}, 10), 0.0);
  EXPECT_TRUE(interval_covers({8, 4}, 1.5, 10));
  EXPECT_FALSE(interval_covers({8, 4}, 2.5, 10));
}

// Interchangeable panels. A, B, C are ccw 10 cm squares, D a clockwise one at (0, 24): all four
// congruent. The ground truth sews A's right edge to B's left edge (the Fixture seam); the
// prediction sews D's right edge instead — stored [20, 30] on the clockwise square, running down
// from D's top right corner, so its start meets B's start (12, 10): not reversed.
TEST(StitchMetrics, CongruentPanelsAreInterchangeable) {
  Fixture f;
  f.p.panels.push_back(rect("D", 0, 24, 10, 10, /*clockwise=*/true));
  f.bs = make_boundaries(f.p);
  const auto canon = raster::canonicalise(f.p);
  const auto group = raster::congruent_panels(canon);
  EXPECT_EQ(group, (std::vector<int>{0, 0, 0, 0}));
  Seam pred = f.gt;
  pred.panel_a = 3;
  pred.a = {20, 10};
  pred.reversed = false;
  EXPECT_DOUBLE_EQ(score(evaluate_stitches(f.bs, {f.gt}, {pred})).point_recall, 0.0);
  std::vector<int> perm;
  const StitchScores s =
      score(evaluate_stitches_interchangeable(f.bs, canon, group, {f.gt}, {pred}, {}, &perm));
  EXPECT_DOUBLE_EQ(s.point_recall, 1.0);
  EXPECT_DOUBLE_EQ(s.point_precision, 1.0);
  EXPECT_DOUBLE_EQ(s.seam_f1, 1.0);
  EXPECT_DOUBLE_EQ(s.conn_f1, 1.0);
  EXPECT_EQ(perm[3], 0);  // D is read as A
  // The renamed seam is the ground truth seam itself.
  const Seam back = permute_seams({pred}, perm, canon)[0];
  EXPECT_EQ(back.panel_a, 0);
  EXPECT_NEAR(back.a.start_cm, 10, 1e-9);
  EXPECT_NEAR(back.a.length_cm, 10, 1e-9);
  EXPECT_TRUE(back.reversed);
}

TEST(StitchMetrics, MovingTheSecondSideToAnOppositeLoopFlipsOnlyTheDirection) {
  // B replaced by a clockwise copy E at (24, 0): B's left edge [30, 40] (down) is E's left edge
  // [0, 10] (up), so the seam A–E joins starts: not reversed.
  Fixture f;
  f.p.panels.push_back(rect("E", 24, 0, 10, 10, /*clockwise=*/true));
  f.bs = make_boundaries(f.p);
  const auto canon = raster::canonicalise(f.p);
  const Seam moved = permute_seams({f.gt}, {0, 3, 2, 1}, canon)[0];
  EXPECT_EQ(moved.panel_b, 3);
  EXPECT_NEAR(moved.b.start_cm, 0, 1e-9);
  EXPECT_NEAR(moved.b.length_cm, 10, 1e-9);
  EXPECT_FALSE(moved.reversed);
  // Same stitch, shifted by E − B = (12, 0): A's (10, y) meets E's (24, y).
  const StitchScores s = score(evaluate_stitches_interchangeable(f.bs, canon, raster::congruent_panels(canon),
                                                                   {f.gt}, {moved}));
  EXPECT_DOUBLE_EQ(s.point_f1, 1.0);
}

// A ring of six equal gores (10 × 30, ccw from the bottom left: bottom [0, 10), right [10, 40), top
// [40, 50), left [50, 80)) on a waistband (60 × 5, bottom [0, 60)): gore i's right side to gore
// i + 1's left, gore i's top to the band's [10 i, 10 i + 10).
struct GoreRing {
  Pattern p;
  std::vector<Boundary> bs;
  std::vector<Seam> gt;
  static constexpr int kGores = 6;
  GoreRing() {
    for (int i = 0; i < kGores; ++i) p.panels.push_back(rect("g" + std::to_string(i), 0, 0, 10, 30));
    p.panels.push_back(rect("band", 0, 40, 60, 5));
    bs = make_boundaries(p);
    for (int i = 0; i < kGores; ++i) {
      Seam side;
      side.panel_a = i;
      side.panel_b = (i + 1) % kGores;
      side.a = {10, 30};
      side.b = {50, 30};
      gt.push_back(side);
      Seam top;
      top.panel_a = i;
      top.panel_b = kGores;
      top.a = {40, 10};
      top.b = {10.0 * i, 10};
      gt.push_back(top);
    }
  }
  // The truth with gore i called perm[i].
  std::vector<Seam> renamed(const std::vector<int>& perm, bool tops = true) const {
    std::vector<Seam> out;
    for (Seam s : gt) {
      if (!tops && s.panel_b == kGores) continue;
      s.panel_a = perm[static_cast<size_t>(s.panel_a)];
      if (s.panel_b < kGores) s.panel_b = perm[static_cast<size_t>(s.panel_b)];
      out.push_back(s);
    }
    return out;
  }
};

TEST(StitchMetrics, RingsOfEqualGoresAreFoundUnderAnyNaming) {
  // Turning a ring takes many swaps that each help nothing on their own; the starts (votes from
  // the band, every turn and reflection of the ring) find the naming.
  GoreRing r;
  const auto canon = raster::canonicalise(r.p);
  const auto group = raster::congruent_panels(canon);
  ASSERT_EQ(group[0], group[5]);
  ASSERT_NE(group[0], group[6]);
  const std::vector<std::vector<int>> namings = {
      {3, 5, 0, 2, 4, 1, 6}, {1, 2, 3, 4, 5, 0, 6}, {5, 4, 3, 2, 1, 0, 6}, {2, 0, 4, 1, 5, 3, 6}};
  for (const auto& perm : namings)
    for (bool tops : {true, false}) {
      const std::vector<Seam> pred = r.renamed(perm, tops);
      const std::vector<Seam> truth = tops ? r.gt : r.renamed({0, 1, 2, 3, 4, 5, 6}, false);
      std::vector<int> back;
      const StitchScores s =
          score(evaluate_stitches_interchangeable(r.bs, canon, group, truth, pred, {}, &back));
      EXPECT_DOUBLE_EQ(s.point_f1, 1.0) << perm[0] << perm[1] << perm[2] << " tops " << tops;
      if (tops)  // with the band the naming is unique: the inverse of perm
        for (int i = 0; i < GoreRing::kGores; ++i) EXPECT_EQ(back[static_cast<size_t>(perm[static_cast<size_t>(i)])], i);
    }
}

TEST(StitchMetrics, RenamingStartsVoteByOutsidePanels) {
  GoreRing r;
  const auto group = raster::congruent_panels(raster::canonicalise(r.p));
  const std::vector<int> perm = {2, 0, 4, 1, 5, 3, 6};
  const auto starts = renaming_starts(r.bs, group, r.gt, r.renamed(perm));
  ASSERT_FALSE(starts.empty());
  for (int i = 0; i < GoreRing::kGores; ++i) EXPECT_EQ(starts[0][static_cast<size_t>(perm[static_cast<size_t>(i)])], i);
  EXPECT_EQ(starts.size(), 1u + 2u * GoreRing::kGores);  // votes, then 6 turns × 2 directions
  // Without a cycle (one side seam missing) there are only the votes.
  std::vector<Seam> broken = r.renamed(perm);
  broken.erase(broken.begin());
  EXPECT_EQ(renaming_starts(r.bs, group, r.gt, broken).size(), 1u);
}

TEST(StitchMetrics, ChainsOfCongruentGroupsAreRenamedThroughEachOther) {
  // Like cuffs on a sleeve and cuff skirts on the cuffs: a band A (80 × 10) carries two tubes of
  // squares (B0 B1, B2 B3; 10 × 10, each sewn along its bottom to A's top, [90, 100), [110, 120),
  // …), and under each square hangs a tube of 8 × 6 strips (C0 C1 under B0 B1, C2 C3 under B2 B3,
  // sewn 8 cm). The prediction is the truth with both tubes of B and of C swapped. Votes through A
  // rename B; votes through the unrenamed B leave C as it is, and then no single swap of two
  // strips helps (it breaks a strip tube for each B–C seam it mends): the chained votes find it.
  Pattern p;
  p.panels = {rect("A", 0, 0, 80, 10)};
  for (int i = 0; i < 4; ++i) p.panels.push_back(rect("B" + std::to_string(i), 0, 20, 10, 10));
  for (int i = 0; i < 4; ++i) p.panels.push_back(rect("C" + std::to_string(i), 0, 40, 8, 6));
  const auto bs = make_boundaries(p);
  const auto canon = raster::canonicalise(p);
  const auto group = raster::congruent_panels(canon);
  ASSERT_EQ(group, (std::vector<int>{0, 1, 1, 1, 1, 2, 2, 2, 2}));
  auto seam = [](int a, double as, int b, double bs, double len) {
    return testing_patterns::make_seam(a, as, len, b, bs, len);
  };
  std::vector<Seam> truth;
  for (int t = 0; t < 2; ++t) {
    const int b0 = 1 + 2 * t, b1 = b0 + 1, c0 = 5 + 2 * t, c1 = c0 + 1;
    truth.push_back(seam(b0, 10, b1, 30, 10));  // right to left, both tubes
    truth.push_back(seam(b1, 10, b0, 30, 10));
    truth.push_back(seam(c0, 8, c1, 22, 6));
    truth.push_back(seam(c1, 8, c0, 22, 6));
    for (int k = 0; k < 2; ++k) {
      truth.push_back(seam(0, 90 + 20 * (2 * t + k), b0 + k, 0, 10));  // A's top to the squares
      truth.push_back(seam(b0 + k, 21, c0 + k, 0, 8));                // squares' tops to the strips
    }
  }
  const std::vector<int> swap_tubes = {0, 3, 4, 1, 2, 7, 8, 5, 6};
  std::vector<Seam> pred = truth;
  for (Seam& s : pred) {
    s.panel_a = swap_tubes[static_cast<size_t>(s.panel_a)];
    s.panel_b = swap_tubes[static_cast<size_t>(s.panel_b)];
  }
  ASSERT_LT(score(evaluate_stitches(bs, truth, pred)).point_f1, 0.9);
  const auto starts = renaming_starts(bs, group, truth, pred);
  EXPECT_EQ(starts.front(), (std::vector<int>{0, 3, 4, 1, 2, 5, 6, 7, 8}));  // the votes rename B only
  std::vector<int> back;
  const StitchScores s = score(evaluate_stitches_interchangeable(bs, canon, group, truth, pred, {}, &back));
  EXPECT_DOUBLE_EQ(s.point_f1, 1.0);
  EXPECT_EQ(back, swap_tubes);  // the swap is its own inverse
}

TEST(StitchMetrics, DifferentShapesAreNotInterchangeable) {
  Pattern p;
  p.panels = {rect("A", 0, 0, 10, 10), rect("B", 0, 0, 10, 10.5), rect("C", 30, 30, 10, 10, true)};
  EXPECT_EQ(raster::congruent_panels(raster::canonicalise(p)), (std::vector<int>{0, 1, 0}));
}

}  // namespace
}  // namespace seamnet
