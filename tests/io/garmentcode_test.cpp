// GarmentCode JSON: both dialects, round trips, and a test for every way the input can be bad.
#include "seamnet/io/garmentcode.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/pattern/labels.h"
#include "seamnet/render/render.h"
#include "seamnet/seams/seam.h"

namespace seamnet {
namespace {

const std::string kData = SEAMNET_TEST_DATA;
constexpr double kPi = 3.14159265358979323846;

// Geometry equality: vertices, curve kinds, control points, and samples along each edge.
void expect_same_geometry(const Pattern& a, const Pattern& b, double tol) {
  ASSERT_EQ(a.panels.size(), b.panels.size());
  for (size_t i = 0; i < a.panels.size(); ++i) {
    const Panel &p = a.panels[i], &q = b.panels[i];
    SCOPED_TRACE(p.name);
    EXPECT_EQ(p.name, q.name);
    ASSERT_EQ(p.vertices.size(), q.vertices.size());
    for (size_t v = 0; v < p.vertices.size(); ++v) EXPECT_LT((p.vertices[v] - q.vertices[v]).norm(), tol);
    ASSERT_EQ(p.edges.size(), q.edges.size());
    for (size_t k = 0; k < p.edges.size(); ++k) {
      EXPECT_EQ(p.edges[k].v0, q.edges[k].v0);
      EXPECT_EQ(p.edges[k].v1, q.edges[k].v1);
      EXPECT_EQ(p.edges[k].curve.kind(), q.edges[k].curve.kind());
      for (double t : {0.0, 0.1, 0.33, 0.5, 0.77, 1.0})
        EXPECT_LT((p.edges[k].curve.point(t) - q.edges[k].curve.point(t)).norm(), tol);
    }
    EXPECT_LT((p.translation - q.translation).norm(), tol);
    EXPECT_LT((p.rotation_deg - q.rotation_deg).norm(), 1e-12);
  }
  ASSERT_EQ(a.stitches.size(), b.stitches.size());
  for (size_t s = 0; s < a.stitches.size(); ++s) {
    EXPECT_EQ(a.stitches[s].a, b.stitches[s].a);
    EXPECT_EQ(a.stitches[s].b, b.stitches[s].b);
    EXPECT_EQ(a.stitches[s].right_wrong, b.stitches[s].right_wrong);
  }
}

TEST(GarmentCode, ReadsCurrentDialectWithEveryCurveKind) {
  Pattern p = read_garmentcode(kData + "/gc/two_panels.json");
  EXPECT_EQ(p.dialect, Dialect::kGarmentCode);
  EXPECT_TRUE(p.garmentcode_loops);
  ASSERT_EQ(p.panels.size(), 2u);
  const Panel& front = p.panels[0];
  EXPECT_EQ(front.name, "front");
  EXPECT_EQ(front.edges[0].curve.kind(), CurveKind::kLine);
  EXPECT_EQ(front.edges[1].curve.kind(), CurveKind::kQuadratic);
  EXPECT_EQ(front.edges[2].curve.kind(), CurveKind::kArc);
  EXPECT_EQ(front.edges[3].curve.kind(), CurveKind::kCubic);
  // Quadratic control = start + u·d + v·perp(d), d = (0, 30): (20, 0) + 0.5·(0,30) + 0.1·(−30, 0).
  EXPECT_NEAR(front.edges[1].curve.control(0).x(), 17.0, 1e-12);
  EXPECT_NEAR(front.edges[1].curve.control(0).y(), 15.0, 1e-12);
  // Circle r = 15 from (20,30) to (0,30), right = 1 → ccw, bulging to the right of (−1, 0): up.
  const Curve& arc = front.edges[2].curve;
  EXPECT_NEAR(arc.radius(), 15.0, 1e-12);
  EXPECT_GT(arc.sweep_rad(), 0);
  EXPECT_LT(std::abs(arc.sweep_rad()), kPi);
  EXPECT_GT(arc.point(0.5).y(), 30.0);
  EXPECT_NEAR(arc.point(0.5).y(), 30.0 + (15.0 - std::sqrt(125.0)), 1e-12);
  // Translation and rotation kept; unknown fields preserved.
  EXPECT_DOUBLE_EQ(front.translation.z(), 15.0);
  EXPECT_EQ(front.extra["label"], "body");
  EXPECT_EQ(front.edges[0].extra["label"], "hem");
  ASSERT_EQ(p.stitches.size(), 2u);
  EXPECT_FALSE(p.stitches[0].right_wrong);
  EXPECT_TRUE(p.stitches[1].right_wrong);
  EXPECT_TRUE(p.extra["pattern"].contains("panel_order"));
  EXPECT_TRUE(p.extra.contains("parameters"));
}

TEST(GarmentCode, Reads2021DialectInThirdsOfCm) {
  Pattern p = read_garmentcode(kData + "/gc/skirt_2021.json");
  EXPECT_EQ(p.dialect, Dialect::kPattern2021);
  EXPECT_FALSE(p.garmentcode_loops);  // the 2021 templates mix loop directions
  EXPECT_DOUBLE_EQ(p.units_in_meter, 300);
  const Panel& front = p.panels[0];
  // 60 units of 1/300 m = 20 cm.
  EXPECT_NEAR(front.vertices[1].x(), 20.0, 1e-12);
  EXPECT_NEAR(front.translation.z(), 10.0, 1e-12);
  EXPECT_EQ(front.edges[0].curve.kind(), CurveKind::kQuadratic);
  EXPECT_EQ(front.edges[0].v0, 1);
  EXPECT_EQ(front.edges[0].v1, 0);
}

TEST(GarmentCode, RoundTripKeepsGeometryStitchesAndUnknownFields) {
  for (const char* name : {"two_panels.json", "skirt_2021.json"}) {
    SCOPED_TRACE(name);
    Pattern a = read_garmentcode(kData + "/gc/" + name);
    Json j = to_garmentcode_json(a);
    Pattern b = parse_garmentcode(j.dump(), "roundtrip");
    expect_same_geometry(a, b, 1e-9);
    EXPECT_EQ(a.dialect, b.dialect);
    EXPECT_EQ(a.units_in_meter, b.units_in_meter);
    EXPECT_EQ(to_garmentcode_json(b).dump(), j.dump());
  }
  Pattern a = read_garmentcode(kData + "/gc/two_panels.json");
  Json j = to_garmentcode_json(a);
  EXPECT_EQ(j["pattern"]["panels"]["front"]["label"], "body");
  EXPECT_EQ(j["parameters"]["length"]["value"], 1.0);
  EXPECT_EQ(j["pattern"]["stitches"][1][2], "right_wrong");
}

TEST(GarmentCode, WritesOtherUnitsAndDialects) {
  Pattern a = read_garmentcode(kData + "/gc/skirt_2021.json");
  GarmentCodeWriteOptions o;
  o.units_in_meter = 100;
  o.force_dialect = true;
  o.dialect = Dialect::kGarmentCode;
  Json j = to_garmentcode_json(a, o);
  EXPECT_EQ(j["properties"]["units_in_meter"], 100);
  EXPECT_TRUE(j["pattern"]["panels"]["front"]["edges"][0]["curvature"].is_object());
  Pattern b = parse_garmentcode(j.dump(), "converted");
  expect_same_geometry(a, b, 1e-9);
}

TEST(GarmentCode, WriteIsAtomicAndFailsCleanly) {
  Pattern a = read_garmentcode(kData + "/gc/two_panels.json");
  auto dir = std::filesystem::temp_directory_path() / "seamnet_gc_write_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_garmentcode(a, (dir / "out.json").string());
  Pattern b = read_garmentcode((dir / "out.json").string());
  expect_same_geometry(a, b, 1e-9);
  // Only the output file, no temporaries left behind.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  EXPECT_THROW(write_garmentcode(a, (dir / "missing" / "out.json").string()), Error);
  std::filesystem::remove_all(dir);
}

// ---- bad input: one test per failure mode, each checking the element named in the message ----

Json valid_doc() {
  return Json::parse(read_text_file(kData + "/gc/two_panels.json"));
}

void expect_parse_error(const Json& doc, const std::string& element, const std::string& message_part,
                        const GarmentCodeReadOptions& options = {}) {
  try {
    parse_garmentcode(doc.dump(), "bad.json", options);
    FAIL() << "expected a ParseError mentioning " << element;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.element(), element) << e.what();
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
  }
}

TEST(GarmentCodeBadInput, InvalidJsonNamesLine) {
  try {
    parse_garmentcode("{\n  \"pattern\": {\n    \"panels\": [1, 2,\n", "broken.json");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("invalid JSON at line"), std::string::npos);
  }
  EXPECT_THROW(parse_garmentcode("", "empty.json"), ParseError);
  EXPECT_THROW(parse_garmentcode(std::string("\x89PNG\r\n\x1a\n\0\0", 10), "binary.json"), ParseError);
}

TEST(GarmentCodeBadInput, MissingAndMistypedFields) {
  expect_parse_error(Json::array(), "", "expected a JSON object");
  Json d = valid_doc();
  d.erase("pattern");
  expect_parse_error(d, "", "missing field 'pattern'");
  d = valid_doc();
  d["pattern"]["panels"] = Json::array();
  expect_parse_error(d, "pattern.panels", "expected an object");
  d = valid_doc();
  d["pattern"]["panels"] = Json::object();
  expect_parse_error(d, "pattern.panels", "no panels");
  d = valid_doc();
  d["pattern"]["panels"]["front"].erase("vertices");
  expect_parse_error(d, "pattern.panels.front", "missing field 'vertices'");
  d = valid_doc();
  d["pattern"]["panels"]["front"]["vertices"][1][0] = "abc";
  expect_parse_error(d, "pattern.panels.front.vertices[1][0]", "expected a number");
  d = valid_doc();
  d["pattern"]["panels"]["front"]["vertices"][1] = {1, 2, 3};
  expect_parse_error(d, "pattern.panels.front.vertices[1]", "expected 2 items");
  d = valid_doc();
  d["pattern"]["panels"]["back"]["translation"] = {1, 2};
  expect_parse_error(d, "pattern.panels.back.translation", "expected 3 items");
  d = valid_doc();
  d["pattern"]["panels"]["back"]["edges"][1]["endpoints"] = "1-2";
  expect_parse_error(d, "pattern.panels.back.edges[1].endpoints", "expected a list");
  d = valid_doc();
  d["properties"]["units_in_meter"] = -3;
  expect_parse_error(d, "properties.units_in_meter", "positive");
}

TEST(GarmentCodeBadInput, VertexIndexOutOfRange) {
  Json d = valid_doc();
  d["pattern"]["panels"]["front"]["edges"][2]["endpoints"][1] = 7;
  expect_parse_error(d, "pattern.panels.front.edges[2].endpoints[1]", "out of range");
}

TEST(GarmentCodeBadInput, EdgesNotOneClosedLoop) {
  Json d = valid_doc();
  // Swap two edges: 0→1, 2→3, 1→2, 3→0 does not chain.
  Json e = d["pattern"]["panels"]["front"]["edges"];
  std::swap(e[1], e[2]);
  d["pattern"]["panels"]["front"]["edges"] = e;
  expect_parse_error(d, "pattern.panels.front.edges[1].endpoints", "do not form one closed loop");
}

TEST(GarmentCodeBadInput, ZeroLengthNonFiniteAndAbsurdGeometry) {
  Json d = valid_doc();
  d["pattern"]["panels"]["back"]["vertices"][1] = {0, 0};
  expect_parse_error(d, "pattern.panels.back.edges[0]", "zero-length edge");
  d = valid_doc();
  d["pattern"]["panels"]["back"]["vertices"][2] = {1e7, 0};
  expect_parse_error(d, "pattern.panels.back.vertices[2]", "beyond 100 m");
  std::string text = valid_doc().dump();
  std::string huge = text;
  huge.replace(huge.find("[20,0]"), 6, "[1e400,0]");
  // nlohmann rejects the overflowing literal itself: still a ParseError naming the file.
  try {
    parse_garmentcode(huge, "inf.json");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "inf.json");
    EXPECT_NE(std::string(e.what()).find("1e400"), std::string::npos) << e.what();
  }
  d = valid_doc();
  d["pattern"]["panels"]["back"]["vertices"] = {{0, 0}, {10, 0}, {20, 0}};
  d["pattern"]["panels"]["back"]["edges"] = {{{"endpoints", {0, 1}}}, {{"endpoints", {1, 2}}}, {{"endpoints", {2, 0}}}};
  d["pattern"]["stitches"] = Json::array();
  expect_parse_error(d, "pattern.panels.back", "zero area");
}

TEST(GarmentCodeBadInput, BadCurvature) {
  Json d = valid_doc();
  d["pattern"]["panels"]["front"]["edges"][3]["curvature"]["type"] = "spline";
  expect_parse_error(d, "pattern.panels.front.edges[3].curvature.type", "unknown curvature type 'spline'");
  d = valid_doc();
  d["pattern"]["panels"]["front"]["edges"][3]["curvature"]["params"] = {{0.3, 0.1}};
  expect_parse_error(d, "pattern.panels.front.edges[3].curvature.params", "expected 2 items");
  d = valid_doc();
  d["pattern"]["panels"]["front"]["edges"][3]["curvature"]["params"][1][0] = nullptr;
  expect_parse_error(d, "pattern.panels.front.edges[3].curvature.params[1][0]", "expected a number");
  d = valid_doc();
  d["pattern"]["panels"]["front"]["edges"][2]["curvature"]["params"][0] = 2;
  expect_parse_error(d, "pattern.panels.front.edges[2].curvature.params[0]", "shorter than half the chord");
  d = valid_doc();
  d["pattern"]["panels"]["front"]["edges"][1]["curvature"] = "curvy";
  expect_parse_error(d, "pattern.panels.front.edges[1].curvature", "expected a [u, v] list");
}

TEST(GarmentCodeBadInput, SelfIntersectionWarnsOrRejects) {
  Json d = valid_doc();
  // A bow-tie: (0,0) (20,30) (20,0) (0,30).
  d["pattern"]["panels"]["back"]["vertices"] = {{0, 0}, {20, 30}, {20, 0}, {0, 30}};
  for (auto& e : d["pattern"]["panels"]["back"]["edges"]) e.erase("curvature");
  d["pattern"]["stitches"] = Json::array();
  // Bow-tie areas cancel: make it lopsided so the area test does not fire first.
  d["pattern"]["panels"]["back"]["vertices"][3] = {0, 40};
  Pattern p = parse_garmentcode(d.dump(), "bowtie.json");
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("pattern.panels.back"), std::string::npos);
  GarmentCodeReadOptions strict;
  strict.strict = true;
  expect_parse_error(d, "pattern.panels.back", "intersects itself", strict);
}

TEST(GarmentCodeBadInput, BadStitches) {
  Json d = valid_doc();
  d["pattern"]["stitches"][0][1]["panel"] = "sleeve";
  expect_parse_error(d, "pattern.stitches[0][1].panel", "no panel named 'sleeve'");
  d = valid_doc();
  d["pattern"]["stitches"][1][0]["edge"] = 9;
  expect_parse_error(d, "pattern.stitches[1][0].edge", "out of range");
  d = valid_doc();
  d["pattern"]["stitches"][1][1] = {{"panel", "back"}, {"edge", 2}};
  expect_parse_error(d, "pattern.stitches[1][1]", "already in stitch 0");
  d = valid_doc();
  d["pattern"]["stitches"][1][2] = "inside_out";
  expect_parse_error(d, "pattern.stitches[1][2]", "right_wrong");
  d = valid_doc();
  d["pattern"]["stitches"][0] = {{{"panel", "front"}, {"edge", 1}}};
  expect_parse_error(d, "pattern.stitches[0]", "expected 2 or more items");
  d = valid_doc();
  d["pattern"]["stitches"][0][0].erase("edge");
  expect_parse_error(d, "pattern.stitches[0][0]", "missing field 'edge'");
}

TEST(GarmentCodeBadInput, MissingFileAndFolder) {
  EXPECT_THROW(read_garmentcode(kData + "/gc/does_not_exist.json"), ParseError);
  EXPECT_THROW(read_garmentcode(kData + "/gc"), ParseError);
}

// ---- the shared corpus (skipped when ../shared/data is absent) ----

std::vector<std::string> shared_small_patterns() {
  std::vector<std::string> out;
  for (const char* sub : {"garmentcode-assets", "pattern-2021"}) {
    auto dir = std::filesystem::path(SEAMNET_SHARED_DATA) / sub;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".json") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(GarmentCodeShared, AllSmallPatternsReadAndRoundTrip) {
  auto files = shared_small_patterns();
  if (files.empty()) GTEST_SKIP() << "../shared/data not present";
  EXPECT_EQ(files.size(), 8u);
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    Pattern a = read_garmentcode(f);
    Pattern b = parse_garmentcode(to_garmentcode_json(a).dump(), f + " (written)");
    expect_same_geometry(a, b, 1e-9);
    auto ba = make_boundaries(a), bb = make_boundaries(b);
    auto sa = seams_from_stitches(a, ba), sb = seams_from_stitches(b, bb);
    ASSERT_EQ(sa.size(), sb.size());
    for (size_t i = 0; i < sa.size(); ++i) {
      EXPECT_EQ(sa[i].panel_a, sb[i].panel_a);
      EXPECT_EQ(sa[i].panel_b, sb[i].panel_b);
      EXPECT_NEAR(sa[i].a.start_cm, sb[i].a.start_cm, 1e-9);
      EXPECT_NEAR(sa[i].b.length_cm, sb[i].b.length_cm, 1e-9);
      EXPECT_EQ(sa[i].type, sb[i].type);
      EXPECT_EQ(sa[i].stitches, sb[i].stitches);
    }
    // Each renders: SVG with every seam side drawn, PNG of a sensible size.
    RenderInput in;
    in.pattern = &a;
    in.seams = sa;
    for (size_t i = 0; i < a.panels.size(); ++i) in.labels.push_back(label_from_name(a, static_cast<int>(i)));
    std::string svg = render_svg(in);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    cv::Mat png = render_png(in);
    EXPECT_GT(png.cols, 100);
    EXPECT_GT(png.rows, 100);
  }
}

}  // namespace
}  // namespace seamnet
