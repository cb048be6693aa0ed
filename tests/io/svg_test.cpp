// SVG reader: hand-written fixtures and inline drawings with golden values worked out by hand,
// one test per bad-input failure mode, and a seeded fuzz test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "fuzz.h"
#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/io/load.h"
#include "seamnet/io/svg.h"

namespace seamnet {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kData = std::string(SEAMNET_TEST_DATA) + "/svg/";

const Panel& panel(const Pattern& p, const std::string& name) {
  int i = p.panel_index(name);
  if (i < 0) throw Error("no panel " + name);
  return p.panels[i];
}

std::vector<std::string> names(const Pattern& p) {
  std::vector<std::string> out;
  for (const Panel& q : p.panels) out.push_back(q.name);
  return out;
}

bool has_warning(const Pattern& p, const std::string& part) {
  return std::any_of(p.warnings.begin(), p.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

/// A drawing in which one user unit is one millimetre, 100 x 100 mm.
std::string mm(const std::string& body) {
  return "<svg xmlns='http://www.w3.org/2000/svg' width='100mm' height='100mm' viewBox='0 0 100 100'>" + body +
         "</svg>";
}

Pattern svg(const std::string& text) { return parse_svg(text, "t.svg"); }
double area(const std::string& text) { return svg(text).panels.at(0).signed_area(); }

std::string parse_error(const std::string& text, const SvgReadOptions& o = {}) {
  try {
    parse_svg(text, "bad.svg", o);
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "bad.svg");
    return e.what();
  }
  return "";
}

// ---- the fixtures ------------------------------------------------------------------------------

TEST(SvgRead, PatternInMillimetres) {
  Pattern p = read_svg(kData + "pattern_mm.svg");
  // Names: inkscape:label over id, a duplicate id made unique, an anonymous circle, an entity.
  EXPECT_EQ(names(p), (std::vector<std::string>{"front", "sleeve", "cuff", "cuff_2", "panel_4", "back & yoke"}));
  EXPECT_NEAR(p.units_in_meter, 1000, 1e-9);
  EXPECT_EQ(p.extra["properties"]["source_format"], "SVG");
  EXPECT_TRUE(p.stitches.empty());
  EXPECT_FALSE(p.garmentcode_loops);  // loops run as drawn
  // Clockwise on screen stays clockwise in the Y-up panel: negative areas.
  EXPECT_NEAR(panel(p, "front").signed_area(), -150.0, 1e-9);                                // 10 x 15 cm
  EXPECT_NEAR(panel(p, "sleeve").signed_area(), -(48.0 + 0.6 * 8.0 * 3.0), 1e-9);           // rect + cubic hem
  EXPECT_NEAR(panel(p, "cuff").signed_area(), -(12.0 - (4 - kPi) * 0.25), 1e-9);            // rounded corners
  EXPECT_NEAR(panel(p, "cuff_2").signed_area(), -10.0, 1e-9);                                // triangle
  EXPECT_NEAR(panel(p, "panel_4").signed_area(), -kPi * 4.0, 1e-9);                          // r = 2 cm
  // The ellipse becomes 4 cubics, which run up to 2.7e-4 of the radius outside it.
  EXPECT_NEAR(panel(p, "back & yoke").signed_area(), -kPi * 3.0 * 1.5, 5e-4 * kPi * 4.5);
  // Placement: translate(10,20) mm, then y ↦ 30 cm − y.
  auto [lo, hi] = panel(p, "front").bbox();
  EXPECT_NEAR(lo.x(), 1.0, 1e-12);
  EXPECT_NEAR(hi.x(), 11.0, 1e-12);
  EXPECT_NEAR(lo.y(), 13.0, 1e-12);
  EXPECT_NEAR(hi.y(), 28.0, 1e-12);
  // Curve kinds kept: the hem is a cubic, the rounded corners and the circle are arcs.
  const Panel& sl = panel(p, "sleeve");
  EXPECT_EQ(sl.edges.size(), 4u);
  EXPECT_EQ(sl.edges[2].curve.kind(), CurveKind::kCubic);
  int arcs = 0;
  for (const Edge& e : panel(p, "cuff").edges) arcs += e.curve.kind() == CurveKind::kArc;
  EXPECT_EQ(arcs, 4);
  for (const Edge& e : panel(p, "panel_4").edges) {
    EXPECT_EQ(e.curve.kind(), CurveKind::kArc);
    EXPECT_NEAR(e.curve.radius(), 2.0, 1e-12);
  }
  EXPECT_EQ(panel(p, "back & yoke").edges[0].curve.kind(), CurveKind::kCubic);
  // Skipped: the open path, the line, the hidden group, <defs>, <text>.
  EXPECT_TRUE(has_warning(p, "open (sub)path"));
  EXPECT_TRUE(has_warning(p, "<line>"));
  EXPECT_TRUE(has_warning(p, "hidden"));
  EXPECT_EQ(p.panel_index("template"), -1);
  EXPECT_EQ(p.panel_index("hidden"), -1);
  for (const Panel& q : p.panels) validate_panel(q);
}

TEST(SvgRead, TransformsCompose) {
  Pattern p = read_svg(kData + "transforms_in.svg");
  EXPECT_EQ(names(p), (std::vector<std::string>{"strip", "oval", "skewed", "disc", "nested"}));
  const double in2 = 2.54 * 2.54;
  EXPECT_NEAR(panel(p, "strip").signed_area(), -0.5 * in2, 1e-9);      // rotate(90 100 100)
  auto [lo, hi] = panel(p, "strip").bbox();                            // rotated: 0.5 in wide, 1 in tall
  EXPECT_NEAR(hi.x() - lo.x(), 0.5 * 2.54, 1e-9);
  EXPECT_NEAR(hi.y() - lo.y(), 1.0 * 2.54, 1e-9);
  EXPECT_NEAR(panel(p, "oval").signed_area(), -kPi / 2 * in2, 5e-4 * kPi / 2 * in2);  // scale(2,1): cubics
  for (const Edge& e : panel(p, "oval").edges) EXPECT_EQ(e.curve.kind(), CurveKind::kCubic);
  EXPECT_NEAR(panel(p, "skewed").signed_area(), -1.0 * in2, 1e-9);     // a shear keeps the area
  // scale(0.5) · rotate(45) is a similarity: two exact arcs of radius 0.5 in, drawn counter-clockwise.
  const Panel& d = panel(p, "disc");
  ASSERT_EQ(d.edges.size(), 2u);
  for (const Edge& e : d.edges) {
    EXPECT_EQ(e.curve.kind(), CurveKind::kArc);
    EXPECT_NEAR(e.curve.radius(), 0.5 * 2.54, 1e-12);
  }
  EXPECT_NEAR(d.signed_area(), kPi * 0.25 * in2, 1e-9);
  // A nested <svg> viewport with its own viewBox; the polyline ends where it starts.
  EXPECT_NEAR(panel(p, "nested").signed_area(), -2.0 * in2, 1e-9);
  auto [nlo, nhi] = panel(p, "nested").bbox();
  EXPECT_NEAR(nlo.x(), 5.0 * 2.54, 1e-9);
  EXPECT_NEAR(nhi.y(), 2.0 * 2.54, 1e-9);  // 6 in − 4 in from the top
}

// ---- units ---------------------------------------------------------------------------------------

TEST(SvgUnits, MillimetresInchesPixelsPointsAndViewBox) {
  EXPECT_NEAR(area("<svg width='100mm' height='50mm' viewBox='0 0 100 50'><rect width='100' height='50'/></svg>"), -50.0, 1e-9);
  EXPECT_NEAR(area("<svg width='10cm' height='5cm' viewBox='0 0 100 50'><rect width='100' height='50'/></svg>"), -50.0, 1e-9);
  EXPECT_NEAR(area("<svg width='2in' height='1in' viewBox='0 0 2 1'><rect width='2' height='1'/></svg>"), -2 * 6.4516, 1e-9);
  // No viewBox: a user unit is a px, 1/96 in, whatever the width says.
  EXPECT_NEAR(area("<svg width='10in' height='10in'><rect width='96' height='96'/></svg>"), -6.4516, 1e-9);
  EXPECT_NEAR(area("<svg><rect width='96' height='192'/></svg>"), -2 * 6.4516, 1e-9);
  EXPECT_NEAR(area("<svg width='72pt' height='72pt' viewBox='0 0 72 72'><rect width='72' height='72'/></svg>"), -6.4516, 1e-9);
  // viewBox scaling, and lengths with units inside the drawing (96 px per inch).
  EXPECT_NEAR(area("<svg width='200mm' height='100mm' viewBox='0 0 100 50'><rect width='100' height='50'/></svg>"), -200.0, 1e-9);
  EXPECT_NEAR(area("<svg width='100' height='100'><rect width='1in' height='2.54cm'/></svg>"), -6.4516, 1e-9);
  // preserveAspectRatio: meet (default) scales by the smaller ratio and centres; none stretches.
  Pattern m = svg("<svg width='100mm' height='50mm' viewBox='0 0 100 100'><rect width='100' height='100'/></svg>");
  EXPECT_NEAR(m.panels[0].signed_area(), -25.0, 1e-9);
  EXPECT_NEAR(m.panels[0].bbox().first.x(), 2.5, 1e-12);
  EXPECT_NEAR(area("<svg width='100mm' height='50mm' viewBox='0 0 100 100' preserveAspectRatio='none'>"
                   "<rect width='100' height='100'/></svg>"),
              -50.0, 1e-9);
  EXPECT_NEAR(svg("<svg width='100mm' height='50mm' viewBox='0 0 100 100' preserveAspectRatio='xMinYMax slice'>"
                  "<rect width='100' height='100'/></svg>")
                  .panels[0]
                  .signed_area(),
              -100.0, 1e-9);
  // The Y flip: y ↦ height − y.
  Pattern f = svg(mm("<rect x='10' y='0' width='10' height='20'/>"));
  EXPECT_NEAR(f.panels[0].bbox().second.y(), 10.0, 1e-12);
  EXPECT_NEAR(f.panels[0].bbox().first.y(), 8.0, 1e-12);
  EXPECT_NEAR(svg("<svg width='1in' height='1in'><rect width='1' height='1'/></svg>").units_in_meter, 100 / 2.54, 1e-9);
}

// ---- path data -----------------------------------------------------------------------------------

TEST(SvgPath, LinesAbsoluteAndRelative) {
  EXPECT_NEAR(area(mm("<path d='M 0 0 L 10 0 H 20 V 10 H 0 Z'/>")), -2.0, 1e-12);
  EXPECT_NEAR(area(mm("<path d='m 0 0 l 10 0 h 10 v 10 h -20 z'/>")), -2.0, 1e-12);
  // Implicit line-tos after M/m, numbers run together, commas.
  EXPECT_NEAR(area(mm("<path d='M0,0 10,0 10,10 0,10z'/>")), -1.0, 1e-12);
  EXPECT_NEAR(area(mm("<path d='m0 0 10 0 0 10-10 0z'/>")), -1.0, 1e-12);
  EXPECT_NEAR(area(mm("<path d='M0-0L.5e1,0,5 5,0,5Z'/>")), -0.25, 1e-12);
  // Without Z but ending at the start point: closed.
  EXPECT_EQ(svg(mm("<path d='M0 0H10V10H0V0'/>")).panels[0].edges.size(), 4u);
}

TEST(SvgPath, CubicAndSmoothCubic) {
  // A cubic bump of width w = 20, height h = 10 mm encloses 0.6 w h with its chord.
  Pattern p = svg(mm("<path d='M0 50 C 0 40 20 40 20 50 Z'/>"));
  ASSERT_EQ(p.panels[0].edges.size(), 2u);
  EXPECT_EQ(p.panels[0].edges[0].curve.kind(), CurveKind::kCubic);
  EXPECT_NEAR(p.panels[0].signed_area(), -1.2, 1e-12);
  // S reflects the previous second control point (10,40) about (10,50): (10,60) → (1.0, 4.0) cm.
  Pattern s = svg(mm("<path d='M0 50 C 0 40 10 40 10 50 S 20 40 20 50 L 20 60 L 0 60 Z'/>"));
  const Curve& c = s.panels[0].edges[1].curve;
  ASSERT_EQ(c.kind(), CurveKind::kCubic);
  EXPECT_NEAR(c.control(0).x(), 1.0, 1e-12);
  EXPECT_NEAR(c.control(0).y(), 4.0, 1e-12);
  // Relative c and s.
  Pattern r = svg(mm("<path d='m0 50 c 0 -10 10 -10 10 0 s 10 -10 10 0 l 0 10 l -20 0 z'/>"));
  EXPECT_NEAR(r.panels[0].edges[1].curve.control(0).y(), 4.0, 1e-12);
  EXPECT_NEAR(r.panels[0].signed_area(), s.panels[0].signed_area(), 1e-12);
}

TEST(SvgPath, QuadraticAndSmoothQuadratic) {
  // T reflects (10,40) about (20,50): (30,60) → (3.0, 4.0) cm.
  Pattern p = svg(mm("<path d='M0 50 Q 10 40 20 50 T 40 50 L 40 70 L 0 70 Z'/>"));
  const Curve& t = p.panels[0].edges[1].curve;
  ASSERT_EQ(t.kind(), CurveKind::kQuadratic);
  EXPECT_NEAR(t.control(0).x(), 3.0, 1e-12);
  EXPECT_NEAR(t.control(0).y(), 4.0, 1e-12);
  // A quadratic bump encloses 2/3 w h with its chord: the two cancel, leaving the 40 x 20 box.
  EXPECT_NEAR(p.panels[0].signed_area(), -8.0, 1e-12);
  Pattern r = svg(mm("<path d='m0 50 q 10 -10 20 0 t 20 0 l 0 20 l -40 0 z'/>"));
  EXPECT_NEAR(r.panels[0].signed_area(), -8.0, 1e-12);
}

TEST(SvgPath, Arcs) {
  // A half circle of radius 10 mm over the chord (0,50)–(20,50), sweep 1 = clockwise on screen.
  Pattern p = svg(mm("<path d='M 0 50 A 10 10 0 0 1 20 50 Z'/>"));
  ASSERT_EQ(p.panels[0].edges.size(), 2u);
  const Curve& a = p.panels[0].edges[0].curve;
  ASSERT_EQ(a.kind(), CurveKind::kArc);
  EXPECT_NEAR(a.radius(), 1.0, 1e-12);
  EXPECT_NEAR(a.center().x(), 1.0, 1e-12);
  EXPECT_NEAR(a.center().y(), 5.0, 1e-12);
  EXPECT_NEAR(a.point(0.5).y(), 6.0, 1e-12);  // over the top
  EXPECT_NEAR(p.panels[0].signed_area(), -kPi / 2, 1e-12);
  // Radii too small are scaled up; flags may run together; relative arcs.
  EXPECT_NEAR(area(mm("<path d='M 0 50 A 1 1 0 0 1 20 50 Z'/>")), -kPi / 2, 1e-12);
  EXPECT_NEAR(area(mm("<path d='M0 50a10 10 0 0120 0z'/>")), -kPi / 2, 1e-12);
  // Sweep 0 bulges the other way: counter-clockwise on screen.
  EXPECT_NEAR(area(mm("<path d='M 0 50 A 10 10 0 0 0 20 50 Z'/>")), kPi / 2, 1e-12);
  // The large arc: 3/4 of a circle of radius 10 around (10,10) from (10,0) to (0,10), plus the chord.
  EXPECT_NEAR(std::abs(area(mm("<path d='M 10 0 A 10 10 0 1 1 0 10 L 10 10 Z'/>"))), 0.75 * kPi, 1e-12);
  // Elliptical arcs, and circular ones under a non-uniform scale, become cubics.
  Pattern e = svg(mm("<path d='M 0 50 A 20 10 0 0 1 40 50 Z'/>"));
  EXPECT_EQ(e.panels[0].edges[0].curve.kind(), CurveKind::kCubic);
  EXPECT_NEAR(e.panels[0].signed_area(), -kPi, 5e-4 * kPi);
  Pattern s = svg(mm("<path transform='scale(2 1)' d='M 0 50 A 10 10 0 0 1 20 50 Z'/>"));
  EXPECT_EQ(s.panels[0].edges[0].curve.kind(), CurveKind::kCubic);
  EXPECT_NEAR(s.panels[0].signed_area(), -kPi, 5e-4 * kPi);
  // A zero radius draws a line.
  EXPECT_NEAR(area(mm("<path d='M 0 0 A 0 5 0 0 1 10 0 L 10 10 Z'/>")), -0.5, 1e-12);
}

TEST(SvgPath, SeveralSubpathsAndOpenOnes) {
  Pattern p = svg(mm("<path id='pair' d='M0 0h10v10h-10z M20 0h10v10h-10z M40 0 h10'/>"));
  EXPECT_EQ(names(p), (std::vector<std::string>{"pair", "pair_2"}));
  EXPECT_TRUE(has_warning(p, "1 open (sub)path"));
  // After Z, a drawing command starts the next subpath at the same start point.
  Pattern q = svg(mm("<path d='M0 0h10v10h-10z h-10v10h10z'/>"));
  EXPECT_EQ(q.panels.size(), 2u);
  EXPECT_NEAR(q.panels[1].bbox().first.x(), -1.0, 1e-12);
  // A single curve from a point back to itself becomes two edges.
  Pattern loop = svg(mm("<path d='M0 50 C 0 30 20 30 0 50 Z'/>"));
  EXPECT_EQ(loop.panels[0].edges.size(), 2u);
  validate_panel(loop.panels[0]);
}

// ---- shapes, names, transforms -------------------------------------------------------------------

TEST(SvgShapes, RectCircleEllipsePolygonPolyline) {
  // Elliptical corners are cubics (≤ 2.7e-4 of the radius outside the ellipse).
  EXPECT_NEAR(area(mm("<rect x='5' y='5' width='20' height='10' rx='2' ry='4'/>")), -(2.0 - (4 - kPi) * 0.08), 5e-4 * 0.08 * kPi);
  EXPECT_NEAR(area(mm("<rect width='20' height='10' ry='100'/>")), -kPi * 0.5, 5e-4 * kPi * 0.5);  // clamped: an ellipse
  EXPECT_NEAR(area(mm("<circle cx='50' cy='50' r='10'/>")), -kPi, 1e-12);
  EXPECT_NEAR(area(mm("<ellipse cx='50' cy='50' rx='10' ry='10'/>")), -kPi, 1e-12);
  EXPECT_NEAR(area(mm("<polygon points='0,0 10,0 10,10'/>")), -0.5, 1e-12);
  EXPECT_NEAR(area(mm("<polyline points='0,0 10,0 10,10 0,0'/>")), -0.5, 1e-12);
  Pattern open = svg(mm("<polyline points='0,0 10,0 10,10'/><rect width='1' height='1'/>"));
  EXPECT_EQ(open.panels.size(), 1u);
  EXPECT_TRUE(has_warning(open, "open"));
  Pattern zero = svg(mm("<rect width='0' height='10'/><circle r='0'/><rect width='1' height='1'/>"));
  EXPECT_EQ(zero.panels.size(), 1u);
  EXPECT_TRUE(has_warning(zero, "<rect>"));
}

TEST(SvgShapes, NamesLabelIdDuplicatesAnonymous) {
  Pattern p = svg(mm("<rect id='a' width='1' height='1'/>"
                     "<rect id='a' width='1' height='1'/>"
                     "<rect width='1' height='1'/>"
                     "<rect id='x' inkscape:label='front' width='1' height='1'/>"
                     "<rect id='panel_2' width='1' height='1'/>"
                     "<rect width='1' height='1'/>"));
  EXPECT_EQ(names(p), (std::vector<std::string>{"a", "a_2", "panel_2", "front", "panel_2_2", "panel_5"}));
}

TEST(SvgShapes, TransformFunctions) {
  const std::string sq = "<rect width='10' height='10'/>";
  EXPECT_NEAR(area(mm("<g transform='scale(2)'>" + sq + "</g>")), -4.0, 1e-12);
  EXPECT_NEAR(area(mm("<g transform='scale(2,3)'>" + sq + "</g>")), -6.0, 1e-12);
  EXPECT_NEAR(area(mm("<g transform='skewY(30)'>" + sq + "</g>")), -1.0, 1e-12);
  // matrix(0 1 -1 0 0 0) is rotate(90): the square lands on x ∈ [−10, 0] mm.
  Pattern r = svg(mm("<g transform='matrix(0,1,-1,0,0,0)'>" + sq + "</g>"));
  EXPECT_NEAR(r.panels[0].bbox().first.x(), -1.0, 1e-12);
  EXPECT_NEAR(r.panels[0].signed_area(), -1.0, 1e-12);
  // Nested groups compose outer first: translate(10) · scale(2) puts the square at x ∈ [1, 3] cm.
  Pattern n = svg(mm("<g transform='translate(10,0)'><g transform='scale(2)'>" + sq + "</g></g>"));
  EXPECT_NEAR(n.panels[0].bbox().first.x(), 1.0, 1e-12);
  EXPECT_NEAR(n.panels[0].bbox().second.x(), 3.0, 1e-12);
  // A list applies right to left to the points: translate then rotate ≠ rotate then translate.
  Pattern tr = svg(mm("<rect transform='translate(50 0) rotate(90)' width='10' height='10'/>"));
  EXPECT_NEAR(tr.panels[0].bbox().first.x(), 4.0, 1e-12);
  // A mirror (negative determinant) keeps arcs exact and flips their direction.
  Pattern m = svg(mm("<circle transform='scale(-1,1)' cx='-50' cy='50' r='10'/>"));
  EXPECT_EQ(m.panels[0].edges[0].curve.kind(), CurveKind::kArc);
  EXPECT_NEAR(m.panels[0].signed_area(), kPi, 1e-12);
}

TEST(SvgXml, CommentsCdataEntitiesSelfClosingQuotes) {
  Pattern p = svg(
      "<?xml version='1.0'?>\n<!-- a comment with <svg> inside -->\n"
      "<!DOCTYPE svg [ <!ENTITY ns 'http://www.w3.org/2000/svg'> <!ENTITY name \"A&#38;B\"> ]>\n"
      "<svg:svg xmlns:svg='&ns;' width='10mm' height='10mm' viewBox='0 0 10 10'>"
      "<svg:style><![CDATA[ a > b { } ]]></svg:style>"
      "<svg:rect id=\"&name;&#x2d;&lt;1&gt;&quot;&apos;\" width='1' height='1' />"
      "<svg:g><!-- --></svg:g>"
      "</svg:svg>\n");
  ASSERT_EQ(p.panels.size(), 1u);
  EXPECT_EQ(p.panels[0].name, "A&B-<1>\"'");
}

TEST(SvgXml, LoadPatternDispatch) {
  EXPECT_EQ(load_pattern(kData + "pattern_mm.svg").panels.size(), 6u);
  LoadOptions o;
  o.size = "M";
  EXPECT_TRUE(has_warning(load_pattern(kData + "pattern_mm.svg", o), "DXF files only"));
}

// ---- bad input -----------------------------------------------------------------------------------

TEST(SvgBadInput, NotXml) {
  EXPECT_NE(parse_error("").find("empty"), std::string::npos);
  std::string bin = "<svg>";
  bin.push_back('\0');
  EXPECT_NE(parse_error(bin).find("binary"), std::string::npos);
  EXPECT_NE(parse_error("just text").find("not an SVG"), std::string::npos);
  EXPECT_NE(parse_error("<svg><g></svg>").find("does not match"), std::string::npos);
  EXPECT_NE(parse_error("<svg></svg><svg></svg>").find("second root"), std::string::npos);
  EXPECT_NE(parse_error("<svg a=1></svg>").find("not quoted"), std::string::npos);
  EXPECT_NE(parse_error("<svg a='1' a='2'></svg>").find("twice"), std::string::npos);
  EXPECT_NE(parse_error("<svg a='&nbsp;'></svg>").find("unknown entity"), std::string::npos);
  EXPECT_NE(parse_error("<svg a='&#0;'></svg>").find("character reference"), std::string::npos);
  EXPECT_NE(parse_error("<svg a='x & y'></svg>").find("entity"), std::string::npos);
  EXPECT_NE(parse_error("<svg><!-- never closed").find("truncated"), std::string::npos);
  EXPECT_NE(parse_error("<html><body/></html>").find("not <svg>"), std::string::npos);
  std::mt19937 rng(3);
  std::string junk;
  for (int i = 0; i < 256; ++i) junk.push_back(static_cast<char>(rng() & 0xff));
  EXPECT_NE(parse_error(junk), "");
}

TEST(SvgBadInput, Truncated) {
  const std::string full = read_text_file(kData + "pattern_mm.svg");
  const std::string msg = parse_error(full.substr(0, full.find("<circle")));
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line "), std::string::npos) << msg;
  EXPECT_NE(parse_error(full.substr(0, full.find("points=") + 12)).find("truncated"), std::string::npos);
  EXPECT_NE(parse_error("<svg><rect width='1'").find("truncated"), std::string::npos);
}

TEST(SvgBadInput, UnknownUnits) {
  std::string msg = parse_error("<svg width='10furlong' height='1mm'><rect width='1' height='1'/></svg>");
  EXPECT_NE(msg.find("unknown unit"), std::string::npos) << msg;
  EXPECT_NE(msg.find("<svg> (line 1)"), std::string::npos) << msg;
  EXPECT_NE(parse_error(mm("<rect width='5em' height='1'/>")).find("unknown unit"), std::string::npos);
  EXPECT_NE(parse_error(mm("<rect width='50%' height='1'/>")).find("percentage"), std::string::npos);
  EXPECT_NE(parse_error("<svg width='-5mm'><rect width='1' height='1'/></svg>").find("positive"), std::string::npos);
  EXPECT_NE(parse_error("<svg viewBox='0 0 0 10'><rect width='1' height='1'/></svg>").find("viewBox"), std::string::npos);
}

TEST(SvgBadInput, BadPathDataAndTransforms) {
  std::string msg = parse_error(mm("\n<path id='p1' d='M 0 0 L 10'/>"));
  EXPECT_NE(msg.find("<path id=\"p1\"> (line 2)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("bad path data"), std::string::npos) << msg;
  EXPECT_NE(parse_error(mm("<path d='L 0 0 10 10'/>")).find("start with M"), std::string::npos);
  EXPECT_NE(parse_error(mm("<path d='M 0 0 X 10 10'/>")).find("unknown path command"), std::string::npos);
  EXPECT_NE(parse_error(mm("<path d='M 0 0 A 1 1 0 2 1 10 10'/>")).find("flag"), std::string::npos);
  EXPECT_NE(parse_error(mm("<path d='M 0 0 Z 5 5'/>")).find("after Z"), std::string::npos);
  EXPECT_NE(parse_error(mm("<rect transform='rotate(1,2)' width='1' height='1'/>")).find("rotate"), std::string::npos);
  EXPECT_NE(parse_error(mm("<rect transform='spin(9)' width='1' height='1'/>")).find("unknown transform"), std::string::npos);
  EXPECT_NE(parse_error(mm("<rect transform='scale(2' width='1' height='1'/>")).find("')'"), std::string::npos);
  EXPECT_NE(parse_error(mm("<polygon points='0,0 1,x'/>")).find("points"), std::string::npos);
}

TEST(SvgBadInput, HugeAndNonFiniteNumbers) {
  EXPECT_NE(parse_error(mm("<path d='M 0 0 L 1e300 0 L 5 5 Z'/>")).find("beyond"), std::string::npos);
  EXPECT_NE(parse_error(mm("<path d='M 0 0 L nan 0 L 5 5 Z'/>")).find("bad path data"), std::string::npos);
  EXPECT_NE(parse_error(mm("<path d='M 0 0 L inf 0 L 5 5 Z'/>")).find("bad path data"), std::string::npos);
  EXPECT_NE(parse_error(mm("<rect width='1e999' height='1'/>")).find("beyond"), std::string::npos);
  // Transforms that overflow when composed.
  std::string deep = "<rect width='1' height='1'/>";
  for (int i = 0; i < 3; ++i) deep = "<g transform='scale(1e8)'>" + deep + "</g>";
  EXPECT_NE(parse_error(mm(deep)).find("overflows"), std::string::npos);
  std::string nest;
  for (int i = 0; i < 300; ++i) nest += "<g>";
  EXPECT_NE(parse_error("<svg>" + nest).find("nested"), std::string::npos);
}

TEST(SvgBadInput, NoClosedShapes) {
  EXPECT_NE(parse_error(mm("")).find("no closed shape"), std::string::npos);
  EXPECT_NE(parse_error(mm("<path d='M0 0 L 10 10'/><line x2='5'/>")).find("no closed shape"), std::string::npos);
  EXPECT_NE(parse_error(mm("<path d='M0 0 L 10 10 L 20 20 Z'/>")).find("no closed shape"), std::string::npos);  // zero area
  EXPECT_NE(parse_error(mm("<defs><rect width='1' height='1'/></defs>")).find("no closed shape"), std::string::npos);
}

TEST(SvgBadInput, SelfIntersectionWarnsOrFailsWhenStrict) {
  const std::string bow = mm("<polygon points='0,0 10,10 10,0 0,12'/>");
  EXPECT_TRUE(has_warning(svg(bow), "intersects itself"));
  SvgReadOptions o;
  o.strict = true;
  EXPECT_NE(parse_error(bow, o).find("intersects itself"), std::string::npos);
}

// ---- fuzz ----------------------------------------------------------------------------------------

TEST(SvgFuzz, TruncationsAndByteFlipsOnlyThrowSeamnetErrors) {
  for (const char* name : {"pattern_mm.svg", "transforms_in.svg"})
    testing_fuzz::fuzz_reader(name, read_text_file(kData + name), "<>/='\"&;#0123456789.-eEMLCQAZz ", /*trials=*/500,
                              [](const std::string& text) { parse_svg(text, "fuzz.svg"); });
}

}  // namespace
}  // namespace seamnet
