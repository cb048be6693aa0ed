// Seam reconstruction from synthetic seam evidence: every correspondence type and self-stitches.
#include "seamnet/reconstruct/reconstruct.h"

#include <gtest/gtest.h>

#include "seamnet/eval/stitch_metrics.h"
#include "seamnet/reconstruct/stitch_writer.h"
#include "test_patterns.h"

namespace seamnet {
namespace {

using testing_patterns::polygon;
using testing_patterns::rect;

Stitch stitch(int pa, int ea, int pb, int eb) {
  Stitch s;
  s.a = {pa, ea};
  s.b = {pb, eb};
  return s;
}

// Ground truth → evidence → reconstruction must give the ground truth back (point F1 1).
void expect_round_trip(const Pattern& p, int expected_seams) {
  auto bs = make_boundaries(p);
  auto gt = seams_from_stitches(p, bs);
  ASSERT_EQ(static_cast<int>(gt.size()), expected_seams);
  auto res = reconstruct_seams(p, bs, evidence_from_seams(gt, bs, 4));
  StitchScores s = score(evaluate_stitches(bs, gt, res.seams));
  EXPECT_GT(s.point_f1, 0.97);
  EXPECT_DOUBLE_EQ(s.seam_f1, 1.0);
  EXPECT_DOUBLE_EQ(s.conn_f1, 1.0);
  EXPECT_DOUBLE_EQ(s.overlap_ratio, 0.0);
  ASSERT_EQ(res.seams.size(), gt.size());
  for (size_t i = 0; i < gt.size(); ++i) EXPECT_TRUE(res.seams[i].reversed);
}

TEST(Reconstruct, OneToOne) {
  Pattern p;
  p.panels = {rect("A", 0, 0, 10, 10), rect("B", 12, 0, 10, 10)};
  p.stitches = {stitch(0, 1, 1, 3)};
  expect_round_trip(p, 1);
}

TEST(Reconstruct, OneToOneMultipleWithDistinctShapes) {
  // A trapezoid front and back sewn at both sides; the two sides differ in length.
  Pattern p;
  p.panels = {polygon("F", {{0, 0}, {30, 0}, {25, 20}, {0, 20}}), polygon("B", {{0, 0}, {0, 20}, {25, 20}, {30, 0}})};
  // F edges: 0 bottom, 1 slanted right (≈20.6), 2 top, 3 left (20). B (clockwise): 0 left, 1 top, 2 slanted, 3 bottom.
  p.stitches = {stitch(0, 1, 1, 2), stitch(0, 3, 1, 0)};
  expect_round_trip(p, 2);
}

TEST(Reconstruct, ManyToOneAcrossADart) {
  // A skirt whose waist holds a dart: the two waist halves are sewn to one waistband edge.
  Panel skirt = polygon("skirt", {{0, 0}, {20, 0}, {20, 20}, {12, 20}, {10, 12}, {8, 20}, {0, 20}});
  Panel wb = rect("wb", 0, 25, 16, 4);
  Pattern p;
  p.panels = {skirt, wb};
  p.panels[1].split_edge(0, 0.5);  // the waistband's lower edge in two, one per waist half
  // Waist halves: edge 2 ((20,20)→(12,20)) and edge 5 ((8,20)→(0,20)); dart legs 3 and 4.
  p.stitches = {stitch(0, 2, 1, 1), stitch(0, 5, 1, 0), stitch(0, 4, 0, 3)};
  auto bs = make_boundaries(p);
  auto gt = seams_from_stitches(p, bs);
  // Evidence without the split vertex: the reconstruction finds one waistband stretch and cuts it
  // where the dart's proportion says.
  Pattern plain;
  plain.panels = {skirt, rect("wb", 0, 25, 16, 4)};
  auto pb = make_boundaries(plain);
  auto res = reconstruct_seams(plain, pb, evidence_from_seams(gt, bs, 4));
  StitchScores s = score(evaluate_stitches(pb, gt, res.seams));
  EXPECT_GT(s.point_f1, 0.97);
  EXPECT_DOUBLE_EQ(s.conn_f1, 1.0);
  int self = 0, other = 0;
  for (const Seam& seam : res.seams) (seam.panel_a == seam.panel_b ? self : other)++;
  EXPECT_EQ(self, 1);
  EXPECT_EQ(other, 2);
}

TEST(Reconstruct, SelfStitchDartAndTube) {
  // A dart folding at its tip, and a cuff whose two ends are sewn into a tube.
  Pattern p;
  p.panels = {polygon("skirt", {{0, 0}, {20, 0}, {20, 20}, {12, 20}, {10, 12}, {8, 20}, {0, 20}}),
              rect("cuff", 30, 0, 20, 6)};
  p.stitches = {stitch(0, 4, 0, 3), stitch(1, 3, 1, 1)};
  expect_round_trip(p, 2);
}

TEST(Reconstruct, ThresholdGapsAndShortRuns) {
  Pattern p;
  p.panels = {rect("A", 0, 0, 10, 10), rect("B", 12, 0, 10, 10)};
  auto bs = make_boundaries(p);
  PairEvidence ev;
  ev.panel_a = 0;
  ev.panel_b = 1;
  ev.a.position_cm = uniform_positions(bs[0].length(), 160);  // 0.25 cm spacing
  ev.b.position_cm = uniform_positions(bs[1].length(), 160);
  ev.a.prob.assign(160, 0.1f);
  ev.b.prob.assign(160, 0.1f);
  for (int i = 40; i < 80; ++i) ev.a.prob[i] = 0.9f;  // A's right edge, positions 10..20
  ev.a.prob[60] = 0.2f;                              // a one-sample dropout is closed
  ev.a.prob[120] = 0.9f;                             // an isolated blip is dropped
  for (int i = 120; i < 160; ++i) ev.b.prob[i] = 0.8f;  // B's left edge, 30..40
  auto res = reconstruct_seams(p, bs, {ev});
  ASSERT_EQ(res.seams.size(), 1u);
  const Seam& s = res.seams[0];
  EXPECT_NEAR(s.a.start_cm, 10.0, 0.2);  // snapped to the corner
  EXPECT_NEAR(s.a.length_cm, 10.0, 0.3);
  EXPECT_NEAR(s.b.start_cm, 30.0, 0.2);
  EXPECT_NEAR(s.confidence, 0.85, 0.05);
  EXPECT_TRUE(s.reversed);
}

TEST(Reconstruct, AShortEdgeLitForMostOfItsLengthIsKeptWhole) {
  // Two collar pieces sewn by their 2 cm tips; the maps light 1.75 cm of each tip, under the
  // 2 cm floor for runs. Snapped to the tip's corners the runs are the whole edge: kept, unless
  // short_whole_edges is off. A 1.75 cm run in the middle of a long edge stays dropped.
  Pattern p;
  p.panels = {rect("A", 0, 0, 2, 10), rect("B", 4, 0, 2, 10)};  // edges 2, 10, 2, 10 cm
  auto bs = make_boundaries(p);
  PairEvidence ev;
  ev.panel_a = 0;
  ev.panel_b = 1;
  ev.a.position_cm = uniform_positions(bs[0].length(), 96);  // 0.25 cm spacing
  ev.b.position_cm = uniform_positions(bs[1].length(), 96);
  ev.a.prob.assign(96, 0.1f);
  ev.b.prob.assign(96, 0.1f);
  for (int i = 1; i < 8; ++i) ev.a.prob[i] = 0.9f;    // A's bottom edge 0..2: 0.375..1.875 lit
  for (int i = 49; i < 56; ++i) ev.b.prob[i] = 0.9f;  // B's top edge 12..14
  ReconstructOptions o;
  o.min_segment_cm = 2.0;
  auto res = reconstruct_seams(p, bs, {ev}, o);
  ASSERT_EQ(res.seams.size(), 1u);
  EXPECT_NEAR(res.seams[0].a.start_cm, 0.0, 1e-6);
  EXPECT_NEAR(res.seams[0].a.length_cm, 2.0, 1e-6);
  EXPECT_NEAR(res.seams[0].b.start_cm, 12.0, 1e-6);
  EXPECT_NEAR(res.seams[0].b.length_cm, 2.0, 1e-6);
  o.short_whole_edges = false;
  EXPECT_TRUE(reconstruct_seams(p, bs, {ev}, o).seams.empty());
  // The same run inside A's 10 cm right edge snaps to no corner at both ends.
  PairEvidence mid = ev;
  mid.a.prob.assign(96, 0.1f);
  for (int i = 20; i < 27; ++i) mid.a.prob[i] = 0.9f;  // 5..6.75 on the right edge (2..12)
  o.short_whole_edges = true;
  EXPECT_TRUE(reconstruct_seams(p, bs, {mid}, o).seams.empty());
}

TEST(Reconstruct, OverlapsResolvedByConfidence) {
  // Two pairs claim A's right edge; the more confident one keeps it.
  Pattern p;
  p.panels = {rect("A", 0, 0, 10, 10), rect("B", 12, 0, 10, 10), rect("C", 12, 12, 10, 10)};
  auto bs = make_boundaries(p);
  auto make = [&](int other, float prob) {
    PairEvidence ev;
    ev.panel_a = 0;
    ev.panel_b = other;
    ev.a.position_cm = uniform_positions(40, 160);
    ev.b.position_cm = uniform_positions(40, 160);
    ev.a.prob.assign(160, 0.0f);
    ev.b.prob.assign(160, 0.0f);
    for (int i = 40; i < 80; ++i) ev.a.prob[i] = prob;
    for (int i = 120; i < 160; ++i) ev.b.prob[i] = prob;
    return ev;
  };
  auto res = reconstruct_seams(p, bs, {make(1, 0.7f), make(2, 0.95f)});
  ASSERT_EQ(res.seams.size(), 1u);
  EXPECT_EQ(res.seams[0].panel_b, 2);
}

TEST(Reconstruct, LowConfidenceAndOverGatheredSeamsCanBeDropped) {
  // A's right edge (10 cm, probability 0.6) against B's left edge: a normal seam. Pair
  // probability 0.5 gives confidence ≈ 0.6·0.5 = 0.3.
  Pattern p;
  p.panels = {rect("A", 0, 0, 10, 10), rect("B", 12, 0, 40, 40)};
  auto bs = make_boundaries(p);
  auto make = [&](int b_from, int b_to) {
    PairEvidence ev;
    ev.panel_a = 0;
    ev.panel_b = 1;
    ev.pair_probability = 0.5;
    ev.a.position_cm = uniform_positions(bs[0].length(), 160);  // 0.25 cm
    ev.b.position_cm = uniform_positions(bs[1].length(), 640);  // 0.25 cm
    ev.a.prob.assign(160, 0.0f);
    ev.b.prob.assign(640, 0.0f);
    for (int i = 40; i < 80; ++i) ev.a.prob[i] = 0.6f;
    for (int i = b_from; i < b_to; ++i) ev.b.prob[i] = 0.6f;
    return ev;
  };
  ReconstructOptions o;
  EXPECT_EQ(reconstruct_seams(p, bs, {make(600, 640)}, o).seams.size(), 1u);  // 10 cm vs 10 cm
  o.min_seam_confidence = 0.35;
  EXPECT_TRUE(reconstruct_seams(p, bs, {make(600, 640)}, o).seams.empty());
  // A pair that beat a rival stage 1 believed at 0.9 passes the floor as the rival would have,
  // its confidence still its own.
  PairEvidence winner = make(600, 640);
  winner.rival_probability = 0.9;
  auto passed = reconstruct_seams(p, bs, {winner}, o);
  ASSERT_EQ(passed.seams.size(), 1u);
  EXPECT_NEAR(passed.seams[0].confidence, 0.3, 1e-6);
  // 10 cm against 40 cm (B's whole left edge): reported; dropped only when asked.
  o.min_seam_confidence = 0;
  auto kept = reconstruct_seams(p, bs, {make(480, 640)}, o);
  EXPECT_EQ(kept.seams.size(), 1u);
  ASSERT_FALSE(kept.warnings.empty());
  EXPECT_NE(kept.warnings[0].find("differ"), std::string::npos);
  o.drop_over_gathering = true;
  auto dropped = reconstruct_seams(p, bs, {make(480, 640)}, o);
  EXPECT_TRUE(dropped.seams.empty());
  ASSERT_FALSE(dropped.warnings.empty());
  EXPECT_NE(dropped.warnings[0].find("(dropped)"), std::string::npos);
}

TEST(Reconstruct, AClusterShortOfItsPartnerTakesInItsSidesOtherClusters) {
  // A's right edge (positions 10..40) is lit with a 6 cm dip in the middle (two clusters, 10 and
  // 14 cm) against B's whole left edge (50..80, 30 cm): ratio 2.1. Balanced, A's side is the whole
  // edge, the dip filled; without, it is the longer cluster alone.
  Pattern p;
  p.panels = {rect("A", 0, 0, 10, 30), rect("B", 12, 0, 10, 30), rect("C", -12, 0, 10, 30)};
  auto bs = make_boundaries(p);
  auto reading = [](const Boundary& b, double from, double to, float value) {
    BoundaryEvidence e;
    e.position_cm = uniform_positions(b.length(), 320);  // 0.25 cm
    e.prob.assign(320, 0.0f);
    for (size_t i = 0; i < e.prob.size(); ++i)
      if (e.position_cm[i] >= from && e.position_cm[i] < to) e.prob[i] = value;
    return e;
  };
  PairEvidence ab;
  ab.panel_a = 0;
  ab.panel_b = 1;
  ab.a = reading(bs[0], 10, 20, 0.9f);
  for (size_t i = 0; i < ab.a.prob.size(); ++i)
    if (ab.a.position_cm[i] >= 26 && ab.a.position_cm[i] < 40) ab.a.prob[i] = 0.9f;
  ab.b = reading(bs[1], 50, 80, 0.9f);
  ReconstructOptions o;
  o.balance_clusters = true;
  auto res = reconstruct_seams(p, bs, {ab}, o);
  ASSERT_EQ(res.seams.size(), 1u);
  EXPECT_NEAR(res.seams[0].a.start_cm, 10.0, 0.3);
  EXPECT_NEAR(res.seams[0].a.length_cm, 30.0, 0.3);
  EXPECT_NEAR(res.seams[0].b.length_cm, 30.0, 0.3);
  o.balance_clusters = false;
  res = reconstruct_seams(p, bs, {ab}, o);
  ASSERT_EQ(res.seams.size(), 1u);
  EXPECT_NEAR(res.seams[0].a.start_cm, 26.0, 0.3);
  EXPECT_NEAR(res.seams[0].a.length_cm, 14.0, 0.3);
  // The dip sewn to C by a sure run: A keeps its longer cluster, C its stretch.
  PairEvidence ac;
  ac.panel_a = 0;
  ac.panel_b = 2;
  ac.a = reading(bs[0], 20, 26, 0.9f);
  ac.b = reading(bs[2], 10, 16, 0.9f);
  o.balance_clusters = true;
  res = reconstruct_seams(p, bs, {ab, ac}, o);
  ASSERT_EQ(res.seams.size(), 2u);
  for (const Seam& s : res.seams) {
    if (s.panel_b == 1) EXPECT_NEAR(s.a.length_cm, 14.0, 0.3);
    else EXPECT_NEAR(s.a.length_cm, 6.0, 0.3);
  }
  // … but a weak run there (under balance_block_confidence) does not stop it.
  ac.a = reading(bs[0], 20, 26, 0.4f);
  ac.b = reading(bs[2], 10, 16, 0.4f);
  o.threshold = 0.3;
  res = reconstruct_seams(p, bs, {ab, ac}, o);
  bool whole = false;
  for (const Seam& s : res.seams) whole |= s.panel_b == 1 && std::abs(s.a.length_cm - 30.0) < 0.3;
  EXPECT_TRUE(whole);
}

TEST(Reconstruct, SmallEndOverlapsAreTrimmedSoStitchesCanBeWritten) {
  // A's bottom edge [0, 10] goes to B and [9.5, 20] (over the corner) to C: the 0.5 cm overlap is
  // trimmed off the less confident seam and apply_seams accepts the result.
  Pattern p;
  p.panels = {rect("A", 0, 0, 10, 10), rect("B", 0, -12, 10, 10), rect("C", 12, 0, 10, 10)};
  auto bs = make_boundaries(p);
  auto make = [&](int other, double from, double to, float prob) {
    PairEvidence ev;
    ev.panel_a = 0;
    ev.panel_b = other;
    ev.a.position_cm = uniform_positions(40, 400);
    ev.b.position_cm = uniform_positions(40, 400);
    ev.a.prob.assign(400, 0.0f);
    ev.b.prob.assign(400, 0.0f);
    for (int i = 0; i < 400; ++i) {
      const double x = ev.a.position_cm[i];
      if (x >= from && x <= to) ev.a.prob[i] = prob;
    }
    for (int i = 200; i < 300; ++i) ev.b.prob[i] = prob;
    return ev;
  };
  ReconstructOptions o;
  o.snap_corner_cm = 0;  // keep the overlap where it was drawn
  auto res = reconstruct_seams(p, bs, {make(1, 0.0, 10.0, 0.9f), make(2, 9.5, 20.0, 0.8f)}, o);
  ASSERT_EQ(res.seams.size(), 2u);
  EXPECT_LE(interval_overlap(res.seams[0].a, res.seams[1].a, 40.0), 1e-9);
  EXPECT_NO_THROW(apply_seams(p, res.seams));
}

TEST(Reconstruct, CornersAndVertexTurns) {
  Panel sq = rect("sq", 0, 0, 10, 10);
  sq.split_edge(0, 0.5);  // a split-only vertex is no corner
  Boundary b(sq);
  auto corners = corner_positions(sq, b, 20);
  ASSERT_EQ(corners.size(), 4u);
  EXPECT_DOUBLE_EQ(corners[0], 0.0);
  EXPECT_DOUBLE_EQ(corners[1], 10.0);
}

}  // namespace
}  // namespace seamnet
