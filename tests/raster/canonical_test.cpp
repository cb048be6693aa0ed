// Canonical boundaries: merging split edges, clockwise orientation, the canonical start, and the
// stored ↔ canonical position maps. Golden values worked out by hand in each test.
#include <gtest/gtest.h>

#include <cmath>

#include "test_patterns.h"
#include "seamnet/raster/canonical.h"

namespace seamnet::raster {
namespace {

constexpr double kPi = 3.14159265358979323846;

Panel panel_from_curves(const std::vector<Curve>& curves, const std::string& name = "p") {
  return testing_patterns::make_panel(name, curves);
}

Panel polygon(const std::vector<Vec2>& pts) { return testing_patterns::polygon("p", pts); }

bool same_bits(const Vec2& a, const Vec2& b) { return a.x() == b.x() && a.y() == b.y(); }

bool same_bits(const Curve& a, const Curve& b) {
  if (a.kind() != b.kind() || !same_bits(a.start(), b.start()) || !same_bits(a.end(), b.end())) return false;
  switch (a.kind()) {
    case CurveKind::kLine: return true;
    case CurveKind::kQuadratic: return same_bits(a.control(0), b.control(0));
    case CurveKind::kCubic: return same_bits(a.control(0), b.control(0)) && same_bits(a.control(1), b.control(1));
    case CurveKind::kArc:
      return same_bits(a.center(), b.center()) && a.radius() == b.radius() && a.angle0_rad() == b.angle0_rad() &&
             a.sweep_rad() == b.sweep_rad();
  }
  return false;
}

void expect_same_pieces(const CanonicalBoundary& a, const CanonicalBoundary& b) {
  ASSERT_EQ(a.piece_count(), b.piece_count());
  for (int j = 0; j < a.piece_count(); ++j)
    EXPECT_TRUE(same_bits(a.pieces()[j].curve, b.pieces()[j].curve)) << "piece " << j;
  EXPECT_EQ(a.corner_pieces(), b.corner_pieces());
  EXPECT_EQ(a.length(), b.length());
}

TEST(RasterCanonical, CounterClockwiseSquareBecomesClockwiseFromTopLeft) {
  // Stored CCW from the bottom-left corner.
  Panel sq = polygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  CanonicalBoundary b(sq);
  ASSERT_EQ(b.piece_count(), 4);
  EXPECT_TRUE(b.reversed());
  EXPECT_LT(b.signed_area(), 0);
  EXPECT_DOUBLE_EQ(b.signed_area(), -100.0);
  // Top-left corner first, then along the top to the right.
  EXPECT_TRUE(same_bits(b.pieces()[0].curve.start(), Vec2(0, 10)));
  EXPECT_TRUE(same_bits(b.pieces()[0].curve.end(), Vec2(10, 10)));
  EXPECT_EQ(b.corner_pieces(), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_NEAR(b.turn_deg(0), 90.0, 1e-9);
  EXPECT_DOUBLE_EQ(b.length(), 40.0);
  // Stored positions: the top-left corner is at s = 30 on the stored loop, and σ runs against s.
  EXPECT_NEAR(b.to_stored(0.0), 30.0, 1e-12);
  EXPECT_NEAR(b.to_stored(5.0), 25.0, 1e-12);   // middle of the top edge
  EXPECT_NEAR(b.to_stored(15.0), 15.0, 1e-12);  // middle of the right edge
  for (double s : {0.0, 3.0, 12.5, 29.0, 39.9}) EXPECT_NEAR(b.to_stored(b.from_stored(s)), s, 1e-9);
  // A stored interval on the bottom edge [2, 6] is σ ∈ [24, 28] clockwise.
  BoundaryInterval c = b.interval_from_stored({2.0, 4.0});
  EXPECT_NEAR(c.start_cm, 24.0, 1e-9);
  EXPECT_NEAR(c.length_cm, 4.0, 1e-9);
}

TEST(RasterCanonical, ClockwiseStoredLoopKeepsDirection) {
  Panel sq = polygon({{0, 10}, {10, 10}, {10, 0}, {0, 0}});  // already clockwise
  CanonicalBoundary b(sq);
  EXPECT_FALSE(b.reversed());
  EXPECT_NEAR(b.to_stored(5.0), 5.0, 1e-12);
  BoundaryInterval c = b.interval_from_stored({35.0, 10.0});  // wraps past vertex 0
  EXPECT_NEAR(c.start_cm, 35.0, 1e-9);
  EXPECT_NEAR(c.length_cm, 10.0, 1e-9);
}

TEST(RasterCanonical, CollinearSplitsMergeExactly) {
  Panel sq = polygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  Panel split = sq;
  split.split_edge(0, 0.3);
  split.split_edge(0, 0.5);
  split.split_edge(3, 0.25);  // the (former) right edge
  ASSERT_EQ(split.edges.size(), 7u);
  expect_same_pieces(CanonicalBoundary(sq), CanonicalBoundary(split));
}

TEST(RasterCanonical, ArcAndBezierSplitsMergeExactly) {
  // A panel with a line, an arc, a quadratic and a cubic, each split at an awkward parameter.
  std::vector<Curve> cs = {
      Curve::line({0, 0}, {30, 0}),
      Curve::arc_through({30, 0}, {30, 40}, 25.0, false, true),
      Curve::quadratic({30, 40}, {15, 52.3}, {0, 40}),
      Curve::cubic({0, 40}, {-6.1, 30}, {4.7, 12}, {0, 0}),
  };
  Panel p = panel_from_curves(cs);
  CanonicalBoundary ref(p);
  ASSERT_EQ(ref.piece_count(), 4);
  for (double t : {0.5, 0.3, 0.71}) {
    Panel s = p;
    // Highest index first so the indices of the others stay put.
    s.split_edge(3, t);
    s.split_edge(2, t);
    s.split_edge(1, t);
    s.split_edge(0, t);
    ASSERT_EQ(s.edges.size(), 8u);
    CanonicalBoundary b(s);
    expect_same_pieces(ref, b);
    EXPECT_NEAR(b.to_stored(3.0), ref.to_stored(3.0), 1e-9);
  }
}

TEST(RasterCanonical, DifferentCurvesDoNotMerge) {
  // Two lines at an angle, and two tangent-continuous quadratics that are not halves of one.
  std::vector<Curve> cs = {
      Curve::line({0, 0}, {10, 0}),
      Curve::line({10, 0}, {20, 1}),
      Curve::quadratic({20, 1}, {20, 10}, {10, 10}),
      Curve::quadratic({10, 10}, {0, 10}, {0, 0}),
  };
  CanonicalBoundary b(panel_from_curves(cs));
  EXPECT_EQ(b.piece_count(), 4);
  Curve m;
  EXPECT_FALSE(merge_curves(cs[2], cs[3], 1e-3, &m));
  EXPECT_FALSE(merge_curves(cs[0], cs[1], 1e-3, &m));
}

TEST(RasterCanonical, CircleStartsAtTopAndIsOneSegment) {
  // A circle of radius 10 stored as four CCW arcs starting at (10, 0).
  std::vector<Curve> cs;
  for (int k = 0; k < 4; ++k) cs.push_back(Curve::arc({0, 0}, 10.0, k * kPi / 2, kPi / 2));
  CanonicalBoundary b(panel_from_curves(cs));
  EXPECT_TRUE(b.corner_pieces().empty());
  EXPECT_EQ(b.piece_count(), 1);  // merged into one whole circle
  EXPECT_NEAR(b.length(), 2 * kPi * 10, 1e-9);
  Vec2 s = b.point_at(0.0);
  EXPECT_NEAR(s.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.y(), 10.0, 1e-12);
  // Clockwise at the top: heading +x.
  EXPECT_NEAR(b.tangent_at(0.0).x(), 1.0, 1e-9);
  EXPECT_NEAR(b.tangent_at(0.0).y(), 0.0, 1e-9);
  auto [lo, hi] = b.bbox();
  EXPECT_NEAR(lo.x(), -10, 1e-9);
  EXPECT_NEAR(hi.y(), 10, 1e-9);
}

TEST(RasterCanonical, CornerlessOvalStartsAtItsHighestPoint) {
  // Two different tangent-continuous cubics (an egg), stored starting at the bottom.
  std::vector<Curve> cs = {
      Curve::cubic({0, 0}, {8, 0}, {8, 14}, {0, 14}),
      Curve::cubic({0, 14}, {-5, 14}, {-5, 0}, {0, 0}),
  };
  CanonicalBoundary b(panel_from_curves(cs));
  EXPECT_TRUE(b.corner_pieces().empty());
  // The top is at (x, 14) where the first cubic's y' = 0: at t = 1 → (0, 14). Exactly a junction.
  Vec2 s = b.point_at(0.0);
  EXPECT_NEAR(s.y(), 14.0, 1e-9);
  EXPECT_LT(b.signed_area(), 0);
}

TEST(RasterCanonical, MirrorAndRotationKeepClockwiseAndCorners) {
  Panel p = polygon({{0, 0}, {30, 0}, {20, 40}, {0, 50}});
  CanonicalBoundary b(p);
  CanonicalBoundary m = b.transformed(1.0, 0.0, true);
  EXPECT_LT(m.signed_area(), 0);
  EXPECT_EQ(m.corner_pieces().size(), 4u);
  EXPECT_NE(m.reversed(), b.reversed());
  EXPECT_NEAR(m.length(), b.length(), 1e-9);
  // The mirrored top corner is (0, 50) again.
  EXPECT_NEAR(m.point_at(0).x(), 0.0, 1e-12);
  EXPECT_NEAR(m.point_at(0).y(), 50.0, 1e-12);
  // Stored positions survive the mirror: the same stored point maps to the same mirrored point.
  for (double s : {1.0, 17.0, 60.0, 120.0}) {
    Vec2 q = b.point_at(b.from_stored(s));
    Vec2 r = m.point_at(m.from_stored(s));
    EXPECT_NEAR(r.x(), -q.x(), 1e-9);
    EXPECT_NEAR(r.y(), q.y(), 1e-9);
  }
  CanonicalBoundary r = b.transformed(2.0, 0.3, false);
  EXPECT_NEAR(r.length(), 2 * b.length(), 1e-9);
  EXPECT_NEAR(r.signed_area(), 4 * b.signed_area(), 1e-6);
}

TEST(RasterCanonical, ResamplingKeepsCorners) {
  std::vector<Curve> cs = {
      Curve::line({0, 0}, {30, 0}),
      Curve::arc_through({30, 0}, {30, 40}, 25.0, false, true),
      Curve::line({30, 40}, {0, 40}),
      Curve::line({0, 40}, {0, 0}),
  };
  CanonOptions o;
  o.resample_spacing_cm = 1.0;
  CanonicalBoundary b(panel_from_curves(cs), o);
  CanonicalBoundary exact(panel_from_curves(cs));
  EXPECT_EQ(b.corner_pieces().size(), exact.corner_pieces().size());
  EXPECT_NEAR(b.length(), exact.length(), 0.05);
  EXPECT_GT(b.piece_count(), 100);
  for (double s : {5.0, 40.0, 100.0}) EXPECT_NEAR(b.to_stored(b.from_stored(s)), s, 1e-6);
}

TEST(RasterCanonical, AxisExtremaOfArcAndCubic) {
  Curve a = Curve::arc({0, 0}, 1.0, 0.0, kPi);  // upper half circle, CCW
  auto ty = axis_extrema(a, 1);
  ASSERT_EQ(ty.size(), 1u);
  EXPECT_NEAR(ty[0], 0.5, 1e-12);
  auto tx = axis_extrema(a, 0);
  EXPECT_TRUE(tx.empty());  // x extremes sit at the ends
  Curve c = Curve::cubic({0, 0}, {0, 3}, {3, 3}, {3, 0});
  auto cy = axis_extrema(c, 1);
  ASSERT_EQ(cy.size(), 1u);
  EXPECT_NEAR(cy[0], 0.5, 1e-12);
}

TEST(RasterCanonical, SplitMixIsDeterministic) {
  SplitMix a(42), b(42);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(a.next(), b.next());
  SplitMix c(7);
  double sum = 0, sq = 0;
  for (int i = 0; i < 20000; ++i) {
    double x = c.normal();
    sum += x;
    sq += x * x;
  }
  EXPECT_NEAR(sum / 20000, 0.0, 0.05);
  EXPECT_NEAR(sq / 20000, 1.0, 0.05);
}

TEST(RasterCanonical, SplitOnlyVerticesAreMergedAwayButTheStartStays) {
  // A 10 × 10 square split at three places and at its start: edge 0 is the second half of the
  // left edge, which ends at vertex 0 = (0, 4) inside it; one cubic split in two; an arc split.
  Panel p = testing_patterns::make_panel(
      "p", {Curve::line({0, 4}, {0, 0}), Curve::line({0, 0}, {10, 0}), Curve::line({10, 0}, {10, 10}),
            Curve::cubic({10, 10}, {7, 13}, {3, 7}, {0, 10}), Curve::line({0, 10}, {0, 4})});
  p.split_edge(1, 0.3);  // bottom
  p.split_edge(3, 0.5);  // right
  p.split_edge(5, 0.4);  // the cubic top
  Pattern pattern;
  pattern.panels = {p, testing_patterns::curved_panel("c")};
  pattern.panels[1].split_edge(3, 0.5);  // the arc
  pattern.stitches.push_back({{0, 1}, {1, 0}, false});
  const Pattern m = with_split_vertices_merged(pattern);
  ASSERT_EQ(m.panels.size(), 2u);
  // Square: left-lower, bottom, right, top, left-upper: the left edge stays split at the start.
  ASSERT_EQ(m.panels[0].edges.size(), 5u);
  ASSERT_EQ(m.panels[1].edges.size(), 4u);
  EXPECT_TRUE(m.stitches.empty());
  for (const Panel& q : m.panels) {
    EXPECT_NO_THROW(validate_panel(q));
    EXPECT_EQ(q.vertices.size(), q.edges.size());
  }
  EXPECT_EQ(m.panels[0].vertices[0], Vec2(0, 4));
  EXPECT_EQ(m.panels[0].edges[3].curve.kind(), CurveKind::kCubic);
  EXPECT_EQ(m.panels[1].edges[3].curve.kind(), CurveKind::kArc);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(m.panels[i].perimeter(), pattern.panels[i].perimeter(), 1e-9);
    expect_same_pieces(CanonicalBoundary(pattern.panels[i]), CanonicalBoundary(m.panels[i]));
  }
  // Positions keep their meaning: the point at each stored position is the same.
  const Boundary before(pattern.panels[0]), after(m.panels[0]);
  for (double s = 0; s < before.length(); s += 1.7) EXPECT_LT((before.point_at(s) - after.point_at(s)).norm(), 1e-9) << s;
}

TEST(RasterCanonical, WithCanonicalStartsRotatesEachLoopToItsHighestCorner) {
  Pattern p;
  // A 20 × 30 rectangle stored counter-clockwise from (20, 0): edges right, top, left, bottom.
  p.panels.push_back(polygon({{20, 0}, {20, 30}, {0, 30}, {0, 0}}));
  // The same stored clockwise from (0, 0): edges left, top, right, bottom; its highest corner,
  // (0, 30), is vertex 1.
  p.panels.push_back(polygon({{0, 0}, {0, 30}, {20, 30}, {20, 0}}));
  // A circle (no corner) keeps its start.
  std::vector<Curve> cs;
  for (int k = 0; k < 4; ++k) cs.push_back(Curve::arc({0, 0}, 10.0, k * kPi / 2, kPi / 2));
  p.panels.push_back(panel_from_curves(cs, "circle"));
  p.stitches.push_back({{0, 1}, {1, 3}, false});  // rectangle 0's top with rectangle 1's bottom
  std::vector<double> offset;
  const Pattern q = with_canonical_starts(p, &offset);
  ASSERT_EQ(q.panels.size(), 3u);
  ASSERT_EQ(offset.size(), 3u);
  // The canonical start is the corner with the largest y, then the smallest x: (0, 30).
  EXPECT_EQ(q.panels[0].vertices[static_cast<size_t>(q.panels[0].edges[0].v0)], Vec2(0, 30));
  EXPECT_NEAR(offset[0], 30 + 20, 1e-12);  // right and top come before it
  EXPECT_EQ(q.panels[1].vertices[static_cast<size_t>(q.panels[1].edges[0].v0)], Vec2(0, 30));
  EXPECT_NEAR(offset[1], 30, 1e-12);
  EXPECT_EQ(offset[2], 0.0);
  for (size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(q.panels[i].edges.size(), p.panels[i].edges.size());
    EXPECT_NO_THROW(validate_panel(q.panels[i]));
    EXPECT_NEAR(q.panels[i].perimeter(), p.panels[i].perimeter(), 1e-9);
  }
  EXPECT_EQ(q.panels[2].edges[0].v0, p.panels[2].edges[0].v0);
  // The stitch names the same edges: rectangle 0's top (edge 1, two before its new start) is now
  // its last edge, rectangle 1's bottom (edge 3) its edge 2.
  ASSERT_EQ(q.stitches.size(), 1u);
  EXPECT_EQ(q.stitches[0].a.edge, 3);
  EXPECT_EQ(q.stitches[0].b.edge, 2);
  // Already canonical: nothing moves.
  std::vector<double> again;
  const Pattern r = with_canonical_starts(q, &again);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(again[i], 0.0);
    EXPECT_EQ(r.panels[i].edges[0].v0, q.panels[i].edges[0].v0);
  }
  // The canonical loops themselves are the same whichever vertex the file starts at.
  for (size_t i = 0; i < 3; ++i) expect_same_pieces(CanonicalBoundary(p.panels[i]), CanonicalBoundary(q.panels[i]));
}

}  // namespace
}  // namespace seamnet::raster
