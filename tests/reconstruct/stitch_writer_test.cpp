// The stitched GarmentCode output: exact splits, valid stitches, and the same seams read back.
#include "seamnet/reconstruct/stitch_writer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "seamnet/core/error.h"
#include "seamnet/eval/stitch_metrics.h"
#include "seamnet/io/garmentcode.h"
#include "seamnet/reconstruct/reconstruct.h"
#include "test_patterns.h"

namespace seamnet {
namespace {

using testing_patterns::rect;

// Writes `seams` into `input`, reads the JSON back, and checks geometry and correspondence.
void expect_faithful(const Pattern& input, const std::vector<Seam>& seams) {
  StitchedPattern sp = apply_seams(input, seams);
  Json j = to_stitched_json(sp, {});
  Pattern back = parse_garmentcode(j.dump(), "stitched.json");  // validates every stitch
  ASSERT_EQ(back.panels.size(), input.panels.size());
  for (size_t i = 0; i < input.panels.size(); ++i) {
    Boundary b0(input.panels[i]), b1(back.panels[i]);
    ASSERT_NEAR(b0.length(), b1.length(), 1e-9);
    for (int k = 0; k < 97; ++k) {
      double s = b0.length() * k / 97.0;
      EXPECT_LT((b0.point_at(s) - b1.point_at(s)).norm(), 1e-9);
    }
    EXPECT_EQ(back.panels[i].name, input.panels[i].name);
    EXPECT_EQ(back.panels[i].edges[0].v0, input.panels[i].edges[0].v0);
  }
  auto bs_in = make_boundaries(input);
  auto bs_back = make_boundaries(back);
  auto again = seams_from_stitches(back, bs_back);
  StitchScores s = score(evaluate_stitches(bs_in, seams, again));
  EXPECT_GT(s.point_f1, 0.999);
  EXPECT_DOUBLE_EQ(s.conn_f1, 1.0);
  EXPECT_TRUE(j.contains("seamnet"));
  EXPECT_EQ(j["seamnet"]["seams"].size(), seams.size());
}

TEST(StitchWriter, SplitsEdgesAtSeamEndsAndGathers) {
  Pattern p;
  p.panels = {rect("A", 0, 0, 10, 20), rect("B", 12, 0, 10, 10)};
  // A (10 × 20): bottom 0..10, right 10..30, top 30..40, left 40..60. s1 takes A's 25..35 — the
  // top 5 cm of the right edge and 5 cm of the top, across the corner — to B's whole left edge;
  // s2 gathers B's bottom (10 cm) onto 4 cm of A's bottom. Ends lie inside edges on both sides.
  Seam s1;
  s1.panel_a = 0;
  s1.panel_b = 1;
  s1.a = {25, 10};
  s1.b = {30, 10};
  Seam s2 = s1;
  s2.a = {3, 4};
  s2.b = {0, 10};
  expect_faithful(p, {s1, s2});
  StitchedPattern sp = apply_seams(p, {s1, s2});
  EXPECT_EQ(sp.pattern.stitches.size(), 3u);  // s1 is cut at A's corner: two stitches
  EXPECT_EQ(sp.pattern.panels[0].edges.size(), 8u);  // four new vertices on A
  EXPECT_EQ(sp.pattern.panels[1].edges.size(), 5u);  // the corner's partner on B
}

TEST(StitchWriter, ManyToOneBecomesSeveralStitches) {
  // B's edge is one piece; A's interval crosses a vertex: two stitches, B split at the partner.
  Pattern p;
  p.panels = {rect("A", 0, 0, 10, 10), rect("B", 12, 0, 10, 40)};
  Seam s;
  s.panel_a = 0;
  s.panel_b = 1;
  s.a = {5, 10};   // half of A's bottom and half of its right edge
  s.b = {90, 10};  // part of B's left edge
  StitchedPattern sp = apply_seams(p, {s});
  EXPECT_EQ(sp.pattern.stitches.size(), 2u);
  expect_faithful(p, {s});
}

TEST(StitchWriter, SameDirectionIsRightWrong) {
  Pattern p;
  p.panels = {rect("A", 0, 0, 10, 10), rect("B", 12, 0, 10, 10)};
  Seam s;
  s.panel_a = 0;
  s.panel_b = 1;
  s.a = {10, 10};
  s.b = {10, 10};
  s.reversed = false;
  StitchedPattern sp = apply_seams(p, {s});
  ASSERT_EQ(sp.pattern.stitches.size(), 1u);
  EXPECT_TRUE(sp.pattern.stitches[0].right_wrong);
  expect_faithful(p, {s});
}

TEST(StitchWriter, KnotsSewVertexToVertex) {
  // A (10 × 20: bottom 0..10, right 10..30) sewn along bottom and right edge to B (6 × 26: bottom
  // 0..6, right 6..32, top 32..38, left 38..64) along its left edge and bottom, read backwards from
  // the bottom's end: a knot at A's corner (10, u 1/3) and B's (64 ≡ 0, 6 cm from the end). Two
  // stitches, each edge whole onto its partner, and no new vertex on either.
  Pattern p;
  p.panels = {rect("A", 0, 0, 10, 20), rect("B", 12, 0, 6, 26)};
  Seam s;
  s.panel_a = 0;
  s.panel_b = 1;
  s.a = {0, 30};
  s.b = {38, 32};
  s.knots = {{0.0, 0.0}, {1.0 / 3.0, 6.0 / 32.0}, {1.0, 1.0}};
  StitchedPattern sp = apply_seams(p, {s});
  EXPECT_EQ(sp.pattern.stitches.size(), 2u);
  EXPECT_EQ(sp.pattern.panels[0].edges.size(), 4u);
  EXPECT_EQ(sp.pattern.panels[1].edges.size(), 4u);
  expect_faithful(p, {s});
}

TEST(StitchWriter, OverlappingSeamsAreRefused) {
  Pattern p;
  p.panels = {rect("A", 0, 0, 10, 10), rect("B", 12, 0, 10, 10)};
  Seam s;
  s.panel_a = 0;
  s.panel_b = 1;
  s.a = {10, 10};
  s.b = {30, 10};
  EXPECT_THROW(apply_seams(p, {s, s}), Error);
}

TEST(StitchWriterShared, GroundTruthAndOracleSeamsRoundTrip) {
  auto dir = std::filesystem::path(SEAMNET_SHARED_DATA) / "garmentcode-assets";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "../shared/data not present";
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(e.path().string());
    Pattern truth = read_garmentcode(e.path().string());
    auto bs = make_boundaries(truth);
    auto gt = seams_from_stitches(truth, bs);
    Pattern input = truth;
    input.stitches.clear();
    expect_faithful(input, gt);
    auto bin = make_boundaries(input);
    auto pred = reconstruct_seams(input, bin, evidence_from_seams(gt, bin, 2)).seams;
    expect_faithful(input, pred);
  }
}

}  // namespace
}  // namespace seamnet
