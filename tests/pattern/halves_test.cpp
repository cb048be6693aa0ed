// Cut-on-fold pieces as halves (halves.h) and turning a pattern (pattern.h `rotated`).
#include "seamnet/pattern/halves.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include <cmath>

#include "test_patterns.h"
#include "seamnet/geometry/boundary.h"
#include "seamnet/pattern/labels.h"

namespace seamnet {
namespace {

using testing_patterns::make_panel;
using testing_patterns::polygon;
using testing_patterns::rect;

// A T-shirt-front-like piece symmetric about x = 0, counter-clockwise: hem (0), side, armhole,
// shoulder, a cubic neckline symmetric about the axis, shoulder, armhole, side. The axis crosses
// the hem at its middle (t = ½) and the neckline at t = ½, where the cubic is at y = 44.
Panel front(const std::string& name = "front") {
  const Vec2 a(-20, 0), b(20, 0), c(20, 30), c2(15, 40), d(8, 50), e(-8, 50), f2(-15, 40), f(-20, 30);
  return make_panel(name, {Curve::line(a, b), Curve::line(b, c), Curve::line(c, c2), Curve::line(c2, d),
                           Curve::cubic(d, {4, 42}, {-4, 42}, e), Curve::line(e, f2), Curve::line(f2, f),
                           Curve::line(f, a)});
}

TEST(SplitHalves, CutsASymmetricPieceIntoTwoHalvesThatTraceItsOutline) {
  Pattern p;
  p.panels = {front(), rect("band", 30, 0, 40, 6)};
  const HalvedPattern h = split_halves(p);
  ASSERT_EQ(h.split_count, 1);
  ASSERT_EQ(h.pattern.panels.size(), 3u);
  EXPECT_EQ(h.pattern.panels[0].name, "front#1");
  EXPECT_EQ(h.pattern.panels[1].name, "front#2");
  EXPECT_EQ(h.pattern.panels[2].name, "band");  // a rectangle stays whole
  EXPECT_FALSE(h.origin[2].is_half);
  EXPECT_EQ(h.origin[2].whole, 1);

  const Boundary whole(p.panels[0]);
  double area = 0;
  for (int k = 0; k < 2; ++k) {
    const Panel& half = h.pattern.panels[k];
    const HalfOrigin& o = h.origin[k];
    EXPECT_TRUE(o.is_half);
    EXPECT_EQ(o.whole, 0);
    EXPECT_NO_THROW(validate_panel(half));
    const Boundary hb(half);
    // The outline part is the whole's, position for position; the rest is the cut, 44 cm.
    EXPECT_NEAR(hb.length() - o.length_cm, 44.0, 1e-6);
    for (double u : {0.0, 0.1, 0.37, 0.5, 0.9, 0.999}) {
      const double s = u * o.length_cm;
      EXPECT_LT((hb.point_at(s) - whole.point_at(o.from_cm + s)).norm(), 1e-7) << "half " << k << " at " << s;
    }
    EXPECT_EQ(hb.is_clockwise(), whole.is_clockwise());  // loop direction kept
    area += std::abs(half.signed_area());
  }
  EXPECT_NEAR(area, std::abs(p.panels[0].signed_area()), 1e-6);
  EXPECT_NEAR(h.origin[0].length_cm + h.origin[1].length_cm, whole.length(), 1e-9);
  // The first crossing along the loop is the hem's middle (20 cm from vertex 0).
  EXPECT_NEAR(h.origin[0].from_cm, 20.0, 1e-9);
}

TEST(SplitHalves, LaysSleeveHalvesAsGarmentCodeDoes) {
  // A one-piece sleeve standing on its cuff, its cap's top (a vertex on the axis) the highest point.
  Pattern p;
  p.panels = {polygon("sleeve", {{-12, 0}, {12, 0}, {18, 40}, {8, 52}, {0, 56}, {-8, 52}, {-18, 40}})};
  const HalvedPattern h = split_halves(p);
  ASSERT_EQ(h.split_count, 1);
  EXPECT_EQ(h.sleeve_count, 1);
  const Boundary whole(p.panels[0]);
  for (int k = 0; k < 2; ++k) {
    const Panel& half = h.pattern.panels[k];
    EXPECT_TRUE(h.origin[k].sleeve);
    EXPECT_NO_THROW(validate_panel(half));
    // The cut (the last edge, 56 cm: the top of the arm) lies on top, the cap toward +x.
    const auto [lo, hi] = half.bbox();
    const Curve& cut = half.edges.back().curve;
    EXPECT_NEAR(cut.length(), 56.0, 1e-6);
    EXPECT_NEAR(cut.start().y(), hi.y(), 1e-9);
    EXPECT_NEAR(cut.end().y(), hi.y(), 1e-9);
    EXPECT_NEAR(std::max(cut.start().x(), cut.end().x()), hi.x(), 1e-9);
    // Congruent to its part of the whole: distances between positions agree.
    const Boundary hb(half);
    const HalfOrigin& o = h.origin[k];
    for (double u : {0.2, 0.5, 0.8}) {
      const double s = u * o.length_cm;
      EXPECT_NEAR((hb.point_at(s) - hb.point_at(0)).norm(), (whole.point_at(o.from_cm + s) - whole.point_at(o.from_cm)).norm(),
                  1e-7);
    }
  }
  HalvesOptions upright;
  upright.sleeves = false;
  EXPECT_EQ(split_halves(p, upright).sleeve_count, 0);
  EXPECT_EQ(split_halves(Pattern{"", {front()}}).sleeve_count, 0);  // a neckline is no cap
}

TEST(SplitHalves, LeavesAsymmetricNarrowAndChosenPiecesWhole) {
  Pattern p;
  p.panels = {polygon("skewed", {{0, 0}, {30, 0}, {40, 30}, {0, 35}}),  // no vertical mirror axis
              polygon("narrow", {{0, 0}, {8, 0}, {6, 30}, {2, 30}}),     // symmetric, 8 cm wide
              front()};
  HalvesOptions o;
  o.keep_whole = {false, false, true};
  const HalvedPattern h = split_halves(p, o);
  EXPECT_EQ(h.split_count, 0);
  ASSERT_EQ(h.pattern.panels.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(h.origin[i].is_half);
    EXPECT_EQ(h.origin[i].whole, i);
  }
  EXPECT_EQ(split_halves(p).split_count, 1);  // the front, when not held back
}

TEST(SplitHalves, DenseOutlinesAreHalvedToo) {
  // A 20,000-point ellipse (a dense CAD polyline): measured on a thinned outline.
  std::vector<Vec2> pts;
  for (int k = 0; k < 20000; ++k) {
    const double a = 2 * M_PI * k / 20000;
    pts.emplace_back(30 * std::cos(a), 45 * std::sin(a));
  }
  Pattern p;
  p.panels = {polygon("dense", pts)};
  EXPECT_LT(mirror_asymmetry_cm(p.panels[0], 0.0), 0.05);
  const HalvedPattern h = split_halves(p);
  ASSERT_EQ(h.split_count, 1);
  EXPECT_NEAR(h.origin[0].length_cm + h.origin[1].length_cm, Boundary(p.panels[0]).length(), 1e-6);
}

TEST(MirrorAsymmetry, IsZeroForAMirrorImageAndGrowsWithTheDefect) {
  EXPECT_LT(mirror_asymmetry_cm(front(), 0.0), 1e-3);
  EXPECT_GT(mirror_asymmetry_cm(front(), 2.0), 1.0);  // the wrong axis
  const Panel bent = polygon("bent", {{-20, 0}, {20, 0}, {20, 40}, {-20, 44}});
  EXPECT_GT(mirror_asymmetry_cm(bent, 0.0), 0.3);
}

Seam seam(int pa, double sa, double la, int pb, double sb, double lb) {
  return testing_patterns::make_seam(pa, sa, la, pb, sb, lb);
}

TEST(SeamsOnWholes, MapsPositionsDropsTheFoldAndJoinsHalvesIntoSelfStitches) {
  Pattern p;
  p.panels = {front(), rect("band", 30, 0, 40, 6)};
  const HalvedPattern h = split_halves(p);
  ASSERT_EQ(h.split_count, 1);
  const double l1 = h.origin[0].length_cm, l2 = h.origin[1].length_cm;
  const double perimeter = Boundary(p.panels[0]).length();
  const std::vector<Seam> in = {
      seam(0, 5.0, 10.0, 2, 0.0, 10.0),               // half 1 to the band
      seam(0, l1 + 1.0, 40.0, 1, l2 + 2.0, 40.0),     // along the cut on both halves: the fold
      seam(0, l1 - 12.0, 12.0, 1, 0.0, 12.0),         // half 1 to half 2: a self-stitch
      seam(1, l2 - 10.5, 11.0, 2, 20.0, 11.0),        // 0.5 cm onto the cut: trimmed
  };
  const std::vector<Seam> out = seams_on_wholes(h, p, in);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].panel_a, 0);
  EXPECT_EQ(out[0].panel_b, 1);
  EXPECT_NEAR(out[0].a.start_cm, h.origin[0].from_cm + 5.0, 1e-9);
  EXPECT_NEAR(out[0].a.length_cm, 10.0, 1e-9);
  EXPECT_NEAR(out[0].b.start_cm, 0.0, 1e-9);  // a whole panel's side is left as it is
  EXPECT_EQ(out[1].panel_a, 0);
  EXPECT_EQ(out[1].panel_b, 0);
  EXPECT_EQ(out[1].type, SeamType::kSelf);
  EXPECT_NEAR(out[1].a.start_cm, h.origin[0].from_cm + l1 - 12.0, 1e-9);
  EXPECT_NEAR(out[1].b.start_cm, std::fmod(h.origin[1].from_cm, perimeter), 1e-9);
  EXPECT_NEAR(out[2].a.start_cm, std::fmod(h.origin[1].from_cm + l2 - 10.5, perimeter), 1e-9);
  EXPECT_NEAR(out[2].a.length_cm, 10.5, 1e-9);
}

TEST(OnWholes, NamesHalvesByTheirPiece) {
  Pattern p;
  p.panels = {front(), rect("band", 30, 0, 40, 6)};
  const HalvedPattern h = split_halves(p);
  ASSERT_EQ(h.split_count, 1);
  EXPECT_EQ(on_wholes("panels 'front#2' and 'band': sewn lengths differ 4.00x (dropped)", h, p),
            "panels 'front' (half) and 'band': sewn lengths differ 4.00x (dropped)");
  EXPECT_EQ(on_wholes("'front#1' and 'front#2'", h, p), "'front' (half) and 'front' (half)");
  EXPECT_EQ(on_wholes("front#1 unquoted, 'band' whole", h, p), "front#1 unquoted, 'band' whole");
}

TEST(Rotated, TurnsGeometryAndMarksAndKeepsLengths) {
  Pattern p;
  p.panels = {front()};
  p.panels[0].marks.grain_line = {Vec2(0, 5), Vec2(10, 5)};
  p.panels[0].marks.notches = {Vec2(20, 10)};
  const Pattern r = rotated(p, 90.0);
  const Panel& q = r.panels[0];
  EXPECT_LT((q.vertices[1] - Vec2(0, 20)).norm(), 1e-12);  // (20, 0) → (0, 20)
  EXPECT_LT((q.edges[1].curve.start() - Vec2(0, 20)).norm(), 1e-12);
  EXPECT_LT((q.marks.grain_line[1] - Vec2(-5, 10)).norm(), 1e-12);
  EXPECT_LT((q.marks.notches[0] - Vec2(-10, 20)).norm(), 1e-12);
  EXPECT_NEAR(q.perimeter(), p.panels[0].perimeter(), 1e-9);
  EXPECT_NEAR(q.signed_area(), p.panels[0].signed_area(), 1e-9);
  for (size_t k = 0; k < q.edges.size(); ++k)
    EXPECT_NEAR(q.edges[k].curve.length(), p.panels[0].edges[k].curve.length(), 1e-9);
  EXPECT_NO_THROW(validate_panel(q));
}

TEST(Mirrored, ReflectsAcrossYAndKeepsVertexOrderAndLengths) {
  Pattern p;
  p.panels = {front(), testing_patterns::curved_panel("curved")};
  p.panels[1].marks.grain_line = {Vec2(1, 2), Vec2(3, 9)};
  const Pattern m = mirrored(p);
  for (size_t i = 0; i < p.panels.size(); ++i) {
    const Panel &a = p.panels[i], &b = m.panels[i];
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (size_t k = 0; k < a.vertices.size(); ++k) EXPECT_LT((b.vertices[k] - Vec2(-a.vertices[k].x(), a.vertices[k].y())).norm(), 1e-12);
    for (size_t k = 0; k < a.edges.size(); ++k) {
      EXPECT_NEAR(b.edges[k].curve.length(), a.edges[k].curve.length(), 1e-9);
      EXPECT_LT((b.edges[k].curve.point(0.3) - Vec2(-a.edges[k].curve.point(0.3).x(), a.edges[k].curve.point(0.3).y())).norm(), 1e-9);
    }
    EXPECT_NEAR(b.signed_area(), -a.signed_area(), 1e-9);
    EXPECT_NO_THROW(validate_panel(b));
  }
  EXPECT_LT((m.panels[1].marks.grain_line[1] - Vec2(-3, 9)).norm(), 1e-12);
  // Only the panels asked for: the same reflection, the others untouched.
  const Pattern one = with_panels_mirrored(p, {1});
  EXPECT_EQ(one.panels[0].vertices, p.panels[0].vertices);
  EXPECT_EQ(one.panels[1].vertices, m.panels[1].vertices);
  EXPECT_THROW(with_panels_mirrored(p, {2}), std::out_of_range);
}

TEST(Scaled, ScalesGeometryMarksAndLengths) {
  Pattern p;
  p.panels = {front(), testing_patterns::curved_panel("curved")};
  p.panels[0].marks.notches = {Vec2(20, 10)};
  const Pattern s = scaled(p, 1.5);
  for (size_t i = 0; i < p.panels.size(); ++i) {
    const Panel &a = p.panels[i], &b = s.panels[i];
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (size_t k = 0; k < a.vertices.size(); ++k) EXPECT_LT((b.vertices[k] - 1.5 * a.vertices[k]).norm(), 1e-12);
    for (size_t k = 0; k < a.edges.size(); ++k) {
      EXPECT_NEAR(b.edges[k].curve.length(), 1.5 * a.edges[k].curve.length(), 1e-9);
      EXPECT_LT((b.edges[k].curve.point(0.3) - 1.5 * a.edges[k].curve.point(0.3)).norm(), 1e-9);
    }
    EXPECT_NEAR(b.signed_area(), 2.25 * a.signed_area(), 1e-9);
    EXPECT_NO_THROW(validate_panel(b));
  }
  EXPECT_LT((s.panels[0].marks.notches[0] - Vec2(30, 15)).norm(), 1e-12);
}

TEST(FromCadOrSvg, NamedByTheSourceFormat) {
  Pattern p;
  EXPECT_FALSE(from_cad_or_svg(p));
  p.extra["properties"]["source_format"] = "SVG";
  EXPECT_TRUE(from_cad_or_svg(p));
  p.extra["properties"]["source_format"] = "DXF-ASTM";
  EXPECT_TRUE(from_cad_or_svg(p));
  p.extra["properties"]["source_format"] = "GarmentCode";
  EXPECT_FALSE(from_cad_or_svg(p));
}

// --- join_halves ---------------------------------------------------------------------------------

// GarmentCode-style front halves: the right one counter-clockwise with its centre line x = 0 as
// edge 4 (top to bottom); the left one its mirror image, also counter-clockwise, with the centre
// line as edge 1 (bottom to top), and laid out elsewhere, turned. Edge 0 is the hem of both, the
// side is edge 1 of the right half and edge 4 of the left.
Panel right_front() {
  return polygon("right_ftorso", {{0, 0}, {20, 0}, {20, 30}, {8, 50}, {0, 46}});
}
Panel left_front() {
  Panel p = polygon("left_ftorso", {{-20, 0}, {0, 0}, {0, 46}, {-8, 50}, {-20, 30}});
  p.transform(0.5, Vec2(100, 5));
  return p;
}
Pattern fronts_and_band() {
  Pattern p;
  p.panels = {right_front(), rect("wb_front", 0, -20, 40, 6), left_front()};
  p.stitches = {{{0, 4}, {2, 1}, false},   // centre front
                {{0, 0}, {1, 2}, false},   // right hem to the band
                {{2, 0}, {1, 0}, false},   // left hem to the band
                {{0, 1}, {2, 4}, false}};  // the sides to each other: a tube
  return p;
}
double edge_length(const Pattern& p, const EdgeRef& r) {
  return p.panels[static_cast<size_t>(r.panel)].edges[static_cast<size_t>(r.edge)].curve.length();
}

TEST(JoinHalves, JoinsMirrorHalvesIntoOneSymmetricPieceAndMovesTheirStitches) {
  const Pattern in = fronts_and_band();
  const JoinedPattern j = join_halves(in);
  ASSERT_EQ(j.joined_count, 1);
  const Pattern& out = j.pattern;
  ASSERT_EQ(out.panels.size(), 2u);
  const Panel& whole = out.panels[0];
  EXPECT_EQ(whole.name, "right_ftorso");
  EXPECT_EQ(out.panels[1].name, "wb_front");
  EXPECT_NO_THROW(validate_panel(whole));
  ASSERT_EQ(whole.edges.size(), 8u);  // 4 + 4: the centre edges are gone
  EXPECT_NEAR(whole.perimeter(), in.panels[0].perimeter() + in.panels[2].perimeter() - 2 * 46, 1e-9);
  EXPECT_NEAR(whole.signed_area(), in.panels[0].signed_area() + in.panels[2].signed_area(), 1e-9);
  EXPECT_GT(whole.signed_area(), 0);  // the first half's loop direction
  // The right half did not move, and the left one lies as its mirror image about x = 0.
  for (const Vec2& v : whole.vertices) {
    bool mirrored = false;
    for (const Vec2& w : whole.vertices) mirrored = mirrored || (w - Vec2(-v.x(), v.y())).norm() < 1e-9;
    EXPECT_TRUE(mirrored) << v.transpose();
  }
  EXPECT_EQ(whole.vertices[0], Vec2(0, 0));  // the loop starts where the centre line ended
  for (size_t k = 0; k < whole.edges.size(); ++k)
    EXPECT_LT((whole.edges[k].curve.start() - whole.vertices[static_cast<size_t>(whole.edges[k].v0)]).norm(), 1e-9);
  // The three other stitches, in order, on the same stretches (equal lengths); the sides' stitch
  // is now a self-stitch of the whole piece.
  ASSERT_EQ(out.stitches.size(), 3u);
  for (size_t t = 0; t < 3; ++t) {
    EXPECT_NEAR(edge_length(out, out.stitches[t].a), edge_length(in, in.stitches[t + 1].a), 1e-9) << t;
    EXPECT_NEAR(edge_length(out, out.stitches[t].b), edge_length(in, in.stitches[t + 1].b), 1e-9) << t;
  }
  // Whole edges 0–3: the right half's 0–3; 4–7: the left half's 2, 3, 4, 0.
  EXPECT_EQ(out.stitches[0].a, (EdgeRef{0, 0}));
  EXPECT_EQ(out.stitches[0].b, (EdgeRef{1, 2}));
  EXPECT_EQ(out.stitches[1].a, (EdgeRef{0, 7}));
  EXPECT_EQ(out.stitches[2].a, (EdgeRef{0, 1}));
  EXPECT_EQ(out.stitches[2].b, (EdgeRef{0, 6}));
  EXPECT_EQ(label_from_name(out, 0), label_from_name(in, 0));
}

TEST(JoinHalves, LeavesCurvedUnequalOverlappingAndDifferentlyLabelledPairsApart) {
  // Without the sides' stitch (itself straight and equal: it would join the halves instead).
  auto fronts_and_band = []() {
    Pattern p = seamnet::fronts_and_band();
    p.stitches.pop_back();
    EXPECT_EQ(join_halves(p).joined_count, 1);
    return p;
  };
  {  // the centre line curved
    Pattern p = fronts_and_band();
    Edge& e = p.panels[0].edges[4];
    e.curve = Curve::quadratic(e.curve.start(), Vec2(-2, 23), e.curve.end());
    EXPECT_EQ(join_halves(p).joined_count, 0);
  }
  {  // a sleeve and a torso
    Pattern p = fronts_and_band();
    p.panels[2].name = "left_sleeve_f";
    EXPECT_EQ(join_halves(p).joined_count, 0);
  }
  {  // the edges' lengths differ
    Pattern p = fronts_and_band();
    p.panels[0] = polygon("right_ftorso", {{0, 0}, {20, 0}, {20, 30}, {8, 50}, {0, 47}});
    EXPECT_EQ(join_halves(p).joined_count, 0);
  }
  {  // the right half reaches across its centre line: the joined outline would overlap itself
    Pattern p = fronts_and_band();
    p.panels[0] = polygon("right_ftorso", {{0, 0}, {20, 0}, {20, 30}, {-3, 50}, {0, 46}});
    EXPECT_EQ(join_halves(p).joined_count, 0);
  }
  {  // probability 0
    JoinOptions o;
    o.probability = 0;
    EXPECT_EQ(join_halves(fronts_and_band(), o).joined_count, 0);
  }
}

TEST(JoinHalves, JoinsEachPanelOnceAndTheSeedDecides) {
  // Two tubes' worth of halves: each pair joins, a joined piece is not joined again.
  Pattern p = fronts_and_band();
  Pattern q = fronts_and_band();
  for (Panel& panel : q.panels) panel.name = "back_" + panel.name;
  for (Panel& panel : q.panels) panel.name = panel.name == "back_right_ftorso" ? "right_btorso"
                                           : panel.name == "back_left_ftorso"  ? "left_btorso" : "wb_back";
  for (Stitch s : q.stitches) {
    s.a.panel += 3;
    s.b.panel += 3;
    p.stitches.push_back(s);
  }
  p.panels.insert(p.panels.end(), q.panels.begin(), q.panels.end());
  EXPECT_EQ(join_halves(p).joined_count, 2);
  JoinOptions o;
  o.probability = 0.5;
  int joined = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    o.seed = seed;
    const int n = join_halves(p, o).joined_count;
    EXPECT_EQ(n, join_halves(p, o).joined_count);  // same seed, same joins
    joined += n;
  }
  EXPECT_GT(joined, 5);
  EXPECT_LT(joined, 35);
}

// --- cut_panels ----------------------------------------------------------------------------------

// A skirt front 50 × 60 (counter-clockwise: hem, right side, waist, left side) under a band 50 × 5;
// the waist (edge 2, right to left) is sewn to the band's lower edge (edge 0, left to right).
Pattern skirt_and_band() {
  Pattern p;
  p.panels = {rect("skirt_front", 0, 0, 50, 60), rect("wb_front", 0, 70, 50, 5)};
  p.stitches = {{{0, 2}, {1, 0}, false}};
  return p;
}

TEST(CutPanels, CutsASkirtInTwoAndDividesItsSeamAtTheCorrespondingPoint) {
  const Pattern in = skirt_and_band();
  const std::vector<Seam> seams = seams_from_stitches(in, make_boundaries(in));
  ASSERT_EQ(seams.size(), 1u);
  CutOptions o;
  o.probability = 1;
  o.min_fraction = o.max_fraction = 0.3;  // the cut at x = 15
  const CutPattern c = cut_panels(in, seams, o);
  ASSERT_EQ(c.cut_count, 1);
  ASSERT_EQ(c.pattern.panels.size(), 3u);
  EXPECT_EQ(c.pattern.panels[0].name, "skirt_front#1");
  EXPECT_EQ(c.pattern.panels[1].name, "skirt_front#2");
  EXPECT_EQ(c.pattern.panels[2].name, "wb_front");
  EXPECT_TRUE(c.pattern.stitches.empty());
  for (int k = 0; k < 2; ++k) EXPECT_EQ(label_from_name(c.pattern, k), label_from_name(in, 0));
  const std::vector<Boundary> b = make_boundaries(c.pattern);
  // The waist seam in two pieces (35 + 15 cm), each sewn to the stretch of the band right above
  // it; then the cut, 60 cm each side.
  ASSERT_EQ(c.seams.size(), 3u);
  double waist = 0;
  for (size_t k = 0; k < 2; ++k) {
    const Seam& s = c.seams[k];
    EXPECT_LT(s.panel_a, 2);
    EXPECT_EQ(s.panel_b, 2);
    EXPECT_NEAR(s.a.length_cm, s.b.length_cm, 1e-9);
    waist += s.a.length_cm;
    const Boundary& ba = b[static_cast<size_t>(s.panel_a)];
    const Boundary& bb = b[static_cast<size_t>(s.panel_b)];
    for (double u : {0.0, 0.5, 1.0}) {
      const Vec2 pa = ba.point_at(s.a.start_cm + u * s.a.length_cm);
      const Vec2 pb = bb.point_at(s.partner_position(u, bb));
      EXPECT_NEAR(pa.y(), 60.0, 1e-9);
      EXPECT_NEAR(pa.x(), pb.x(), 1e-9) << "seam " << k << " at u = " << u;
    }
  }
  EXPECT_NEAR(waist, 50.0, 1e-9);
  std::vector<double> lengths = {c.seams[0].a.length_cm, c.seams[1].a.length_cm};
  std::sort(lengths.begin(), lengths.end());
  EXPECT_NEAR(lengths[0], 15.0, 1e-9);
  EXPECT_NEAR(lengths[1], 35.0, 1e-9);
  const Seam& cut = c.seams[2];
  EXPECT_EQ(cut.panel_a, 0);
  EXPECT_EQ(cut.panel_b, 1);
  EXPECT_NEAR(cut.a.length_cm, 60.0, 1e-9);
  EXPECT_NEAR(cut.b.length_cm, 60.0, 1e-9);
  for (double u : {0.0, 0.25, 1.0}) {  // the two sides of the cut lie on each other
    const Vec2 pa = b[0].point_at(cut.a.start_cm + u * cut.a.length_cm);
    const Vec2 pb = b[1].point_at(cut.partner_position(u, b[1]));
    EXPECT_LT((pa - pb).norm(), 1e-9);
    EXPECT_NEAR(pa.x(), 15.0, 1e-9);
  }
  // The pieces together are the skirt.
  EXPECT_NEAR(c.pattern.panels[0].signed_area() + c.pattern.panels[1].signed_area(), 3000.0, 1e-9);
}

TEST(CutPanels, LeavesSleevesNarrowPanelsAndUnluckyOnesWhole) {
  const Pattern in = skirt_and_band();
  const std::vector<Seam> seams = seams_from_stitches(in, make_boundaries(in));
  CutOptions o;
  o.probability = 0;
  EXPECT_EQ(cut_panels(in, seams, o).cut_count, 0);
  o.probability = 1;
  o.min_width_cm = 60;
  EXPECT_EQ(cut_panels(in, seams, o).cut_count, 0);
  o.min_width_cm = 30;
  Pattern sleeve = in;
  sleeve.panels[0].name = "left_sleeve_f";
  const CutPattern c = cut_panels(sleeve, seams, o);
  EXPECT_EQ(c.cut_count, 0);
  ASSERT_EQ(c.seams.size(), 1u);  // seams of panels left whole pass unchanged
  EXPECT_EQ(c.seams[0].a.start_cm, seams[0].a.start_cm);
  EXPECT_EQ(c.seams[0].b.length_cm, seams[0].b.length_cm);
}

}  // namespace
}  // namespace seamnet
