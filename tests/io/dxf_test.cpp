// DXF-AAMA / ASTM reader: hand-written fixtures with golden values worked out by hand, one test
// per bad-input failure mode, a seeded fuzz test, and the 16 real exports in ../shared/data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <string>

#include "fuzz.h"
#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/io/dxf.h"
#include "seamnet/io/garmentcode.h"
#include "seamnet/io/load.h"

namespace seamnet {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kData = std::string(SEAMNET_TEST_DATA) + "/dxf/";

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

// ---- a tiny DXF writer for the bad-input cases -------------------------------------------------
std::string g(int code, const std::string& value) { return std::to_string(code) + "\n" + value + "\n"; }
std::string text(const std::string& s, const std::string& layer = "1") {
  return g(0, "TEXT") + g(8, layer) + g(10, "0") + g(20, "0") + g(1, s);
}
std::string poly(const std::vector<std::pair<std::string, std::string>>& pts, const std::string& layer = "1",
                 bool closed = true) {
  std::string s = g(0, "POLYLINE") + g(8, layer) + g(66, "1") + g(70, closed ? "1" : "0");
  for (auto& [x, y] : pts) s += g(0, "VERTEX") + g(8, layer) + g(10, x) + g(20, y);
  return s + g(0, "SEQEND");
}
std::string square(const std::string& layer = "1") {
  return poly({{"0", "0"}, {"100", "0"}, {"100", "100"}, {"0", "100"}}, layer);
}
std::string block(const std::string& name, const std::string& body) {
  return g(0, "BLOCK") + g(8, "0") + g(2, name) + g(70, "64") + g(10, "0") + g(20, "0") + body + g(0, "ENDBLK");
}
std::string doc(const std::string& blocks, const std::string& entities = text("Units: METRIC")) {
  return g(0, "SECTION") + g(2, "BLOCKS") + blocks + g(0, "ENDSEC") + g(0, "SECTION") + g(2, "ENTITIES") + entities +
         g(0, "ENDSEC") + g(0, "EOF");
}

/// Runs the parser and returns the ParseError's message ("" when nothing was thrown).
std::string parse_error(const std::string& text, const DxfReadOptions& o = {}) {
  try {
    parse_dxf(text, "bad.dxf", o);
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "bad.dxf");
    return e.what();
  }
  return "";
}

// ---- the hand-written fixtures -----------------------------------------------------------------

TEST(DxfRead, GradedMetricTakesTheSampleSize) {
  Pattern p = read_dxf(kData + "graded_metric.dxf");
  EXPECT_EQ(names(p), (std::vector<std::string>{"FRONT", "SLEEVE", "SLEEVE_mirror"}));
  EXPECT_DOUBLE_EQ(p.units_in_meter, 1000);  // METRIC = mm
  EXPECT_TRUE(p.stitches.empty());
  EXPECT_EQ(p.extra["properties"]["size"], "M");
  EXPECT_EQ(p.extra["properties"]["sample_size"], "M");
  EXPECT_EQ(p.extra["properties"]["source_format"], "DXF-AAMA");
  // Sleeve M: (0,0) (0,400) (200,400) (300,0) mm, clockwise: a trapezoid of 1000 cm².
  const Panel& s = panel(p, "SLEEVE");
  EXPECT_NEAR(s.signed_area(), -1000.0, 1e-9);
  ASSERT_EQ(s.vertices.size(), 4u);
  EXPECT_NEAR(s.vertices[2].x(), 20.0, 1e-12);
  EXPECT_NEAR(s.vertices[2].y(), 40.0, 1e-12);
  EXPECT_EQ(s.translation, Vec3::Zero());
  EXPECT_EQ(s.rotation_deg, Vec3::Zero());
  for (const Edge& e : s.edges) EXPECT_EQ(e.curve.kind(), CurveKind::kLine);
  EXPECT_TRUE(has_warning(p, "seam allowance included"));
}

TEST(DxfRead, MirrorLineUnfoldsTheHalfPiece) {
  // FRONT M is the half (0..200) x (0..500) mm with its mirror line on x = 0.
  Pattern p = read_dxf(kData + "graded_metric.dxf");
  const Panel& f = panel(p, "FRONT");
  EXPECT_NEAR(f.signed_area(), 2000.0, 1e-9);  // 40 x 50 cm, counter-clockwise as drawn
  auto [lo, hi] = f.bbox();
  EXPECT_NEAR(lo.x(), -20.0, 1e-12);
  EXPECT_NEAR(hi.x(), 20.0, 1e-12);
  EXPECT_NEAR(hi.y(), 50.0, 1e-12);
  validate_panel(f);
  // Marks: the notch at (200,250) is mirrored, the one on the fold (0,100) is not.
  ASSERT_EQ(f.marks.notches.size(), 3u);
  EXPECT_NEAR(f.marks.notches[0].x(), 20.0, 1e-12);
  EXPECT_NEAR(f.marks.notches[2].x(), -20.0, 1e-12);
  EXPECT_NEAR(f.marks.notches[2].y(), 25.0, 1e-12);
  ASSERT_EQ(f.marks.drill_holes.size(), 2u);
  EXPECT_NEAR(f.marks.drill_holes[1].x(), -10.0, 1e-12);
  EXPECT_EQ(f.marks.internal_lines.size(), 2u);
  ASSERT_EQ(f.marks.grain_line.size(), 2u);
  EXPECT_NEAR(f.marks.grain_line[1].y(), 40.0, 1e-12);
  // Turn points: the 4 corners of the half, 2 of them mirrored (the other 2 are on the fold).
  EXPECT_EQ(f.extra["dxf_turn_points"].size(), 6u);

  DxfReadOptions o;
  o.unfold_mirror_lines = false;
  EXPECT_NEAR(panel(read_dxf(kData + "graded_metric.dxf", o), "FRONT").signed_area(), 1000.0, 1e-9);
}

TEST(DxfRead, QuantityTwoGivesAMirroredPair) {
  Pattern p = read_dxf(kData + "graded_metric.dxf");
  const Panel &a = panel(p, "SLEEVE"), &b = panel(p, "SLEEVE_mirror");
  EXPECT_NEAR(b.signed_area(), 1000.0, 1e-9);  // same shape, the other way round
  EXPECT_FALSE(p.garmentcode_loops);  // so loop directions say nothing of front and back
  // Nor once converted to GarmentCode JSON: the properties name the source format.
  EXPECT_FALSE(parse_garmentcode(to_garmentcode_json(p).dump(), "converted.json").garmentcode_loops);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) {  // x ↦ 30 − x (bounding box 0..30 cm)
    EXPECT_NEAR(b.vertices[i].x(), 30.0 - a.vertices[i].x(), 1e-12);
    EXPECT_NEAR(b.vertices[i].y(), a.vertices[i].y(), 1e-12);
  }
  for (size_t k = 0; k < b.edges.size(); ++k)
    EXPECT_NEAR((b.edges[k].curve.start() - b.vertices[b.edges[k].v0]).norm(), 0.0, 1e-12);
  EXPECT_NEAR(b.marks.grain_line[0].x(), 30.0 - a.marks.grain_line[0].x(), 1e-12);

  DxfReadOptions o;
  o.expand_quantity = false;
  EXPECT_EQ(names(read_dxf(kData + "graded_metric.dxf", o)), (std::vector<std::string>{"FRONT", "SLEEVE"}));
}

TEST(DxfRead, MirroredCopyKeepsItsGrainAndItsTop) {
  // A trapezoid lying on its side (top toward +x, grain line along x), cut twice: the copy is
  // reflected across the grain (y ↦ 10 − y over the 0..100 mm box), so its top stays toward +x.
  const std::string body = text("Piece Name: P") + text("Quantity: 2") +
                           poly({{"0", "0"}, {"100", "30"}, {"100", "70"}, {"0", "100"}}) +
                           poly({{"10", "50"}, {"90", "50"}}, "7", false);
  const Pattern p = parse_dxf(doc(block("P", body)), "t.dxf");
  const Panel &a = panel(p, "P"), &b = panel(p, "P_mirror");
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_NEAR(b.vertices[i].x(), a.vertices[i].x(), 1e-12);
    EXPECT_NEAR(b.vertices[i].y(), 10.0 - a.vertices[i].y(), 1e-12);
  }
  for (size_t k = 0; k < b.edges.size(); ++k) {
    EXPECT_NEAR((b.edges[k].curve.start() - b.vertices[b.edges[k].v0]).norm(), 0.0, 1e-12);
    EXPECT_NEAR((b.edges[k].curve.end() - b.vertices[b.edges[k].v1]).norm(), 0.0, 1e-12);
  }
  EXPECT_NEAR(b.signed_area(), -a.signed_area(), 1e-9);
  ASSERT_EQ(b.marks.grain_line.size(), 2u);
  EXPECT_NEAR(b.marks.grain_line[0].y(), 5.0, 1e-12);
}

TEST(DxfRead, OtherSizeOnRequestWithQuantityFromTheSampleBlock) {
  DxfReadOptions o;
  o.size = "s";  // sizes match without regard to case
  Pattern p = read_dxf(kData + "graded_metric.dxf", o);
  EXPECT_EQ(p.extra["properties"]["size"], "S");
  // Only the sample block says "Quantity: 2"; size S inherits it.
  EXPECT_EQ(names(p), (std::vector<std::string>{"FRONT", "SLEEVE", "SLEEVE_mirror"}));
  EXPECT_NEAR(panel(p, "FRONT").signed_area(), 38.0 * 48.0, 1e-9);   // 2 x 190 by 480 mm
  EXPECT_NEAR(panel(p, "SLEEVE").signed_area(), -810.0, 1e-9);       // (180 + 270)/2 x 360 mm

  LoadOptions lo;
  lo.size = "S";
  EXPECT_EQ(load_pattern(kData + "graded_metric.dxf", lo).extra["properties"]["size"], "S");
}

TEST(DxfRead, UnknownSizeIsAnError) {
  DxfReadOptions o;
  o.size = "XL";
  try {
    read_dxf(kData + "graded_metric.dxf", o);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("'XL'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("S, M"), std::string::npos) << e.what();
  }
}

TEST(DxfRead, EntityKindsInches) {
  Pattern p = read_dxf(kData + "entities_english.dxf");
  EXPECT_EQ(names(p), (std::vector<std::string>{"PANEL_A", "PANEL_A_mirror", "PANEL_B"}));  // UNUSED is not inserted
  EXPECT_NEAR(p.units_in_meter, 100 / 2.54, 1e-12);
  EXPECT_EQ(p.extra["properties"]["source_format"], "DXF-ASTM");
  const double in2 = 2.54 * 2.54;
  // PANEL_A: cut line of 4 LINEs (one reversed), sew line an LWPOLYLINE 8 x 8 in square whose top
  // edge bulges into a half circle of radius 4 in: the sew line is the boundary.
  const Panel& a = panel(p, "PANEL_A");
  EXPECT_NEAR(a.signed_area(), (64 + 8 * kPi) * in2, 1e-9);
  ASSERT_EQ(a.edges.size(), 4u);
  EXPECT_EQ(a.edges[2].curve.kind(), CurveKind::kArc);
  EXPECT_NEAR(a.edges[2].curve.radius(), 4 * 2.54, 1e-12);
  EXPECT_NEAR(a.edges[2].curve.point(0.5).y(), 13 * 2.54, 1e-9);
  EXPECT_NEAR(a.edges[2].curve.end().x(), 1 * 2.54, 1e-12);
  // "Quantity: 1,1" (ASTM): one as drawn, one mirrored.
  EXPECT_NEAR(panel(p, "PANEL_A_mirror").signed_area(), -(64 + 8 * kPi) * in2, 1e-9);
  // Notches: a T-notch slit (layer 80) from (5,0) on the cut line inwards, a castle notch point (81).
  ASSERT_EQ(a.marks.notches.size(), 2u);
  EXPECT_NEAR(a.marks.notches[1].x(), 5 * 2.54, 1e-12);
  EXPECT_NEAR(a.marks.notches[1].y(), 0.0, 1e-12);
  // PANEL_B: a closed LWPOLYLINE 4 x 2 in with a half-circle bulge on its right edge, inserted
  // rotated by 90° at (100, 0).
  const Panel& b = panel(p, "PANEL_B");
  EXPECT_NEAR(b.signed_area(), (8 + kPi / 2) * in2, 1e-9);
  auto [lo, hi] = b.bbox();
  EXPECT_NEAR(lo.x(), 98 * 2.54, 1e-9);
  EXPECT_NEAR(hi.x(), 100 * 2.54, 1e-9);
  EXPECT_NEAR(lo.y(), 0, 1e-9);
  EXPECT_NEAR(hi.y(), 5 * 2.54, 1e-9);
  ASSERT_EQ(b.marks.drill_holes.size(), 1u);  // a CIRCLE on layer 13 at (1,1) → (99, 1)
  EXPECT_NEAR(b.marks.drill_holes[0].x(), 99 * 2.54, 1e-9);
  EXPECT_NEAR(b.marks.drill_holes[0].y(), 1 * 2.54, 1e-9);
  EXPECT_EQ(b.marks.internal_lines.size(), 1u);  // an ARC on layer 8
  EXPECT_TRUE(has_warning(p, "no sew line (layer 14) in block(s) PANEL_B"));
  EXPECT_FALSE(has_warning(p, "PANEL_A:"));

  DxfReadOptions o;
  o.use_sew_line = false;
  EXPECT_NEAR(panel(read_dxf(kData + "entities_english.dxf", o), "PANEL_A").signed_area(), 100 * in2, 1e-9);
}

TEST(DxfRead, BoundaryStretchesAreChainedAndDuplicatesDropped) {
  // Three open stretches in scrambled order and direction, with a repeated point.
  std::string body = text("Piece Name: P") +
                     poly({{"100", "100"}, {"0", "100"}}, "1", false) +
                     poly({{"0", "0"}, {"100", "0"}, {"100", "0"}}, "1", false) +
                     poly({{"100", "100"}, {"100", "0"}}, "1", false) +
                     poly({{"0", "100"}, {"0", "0"}}, "1", false);
  Pattern p = parse_dxf(doc(block("P", body)), "t.dxf");
  ASSERT_EQ(p.panels.size(), 1u);
  EXPECT_EQ(p.panels[0].edges.size(), 4u);
  EXPECT_NEAR(std::abs(p.panels[0].signed_area()), 100.0, 1e-9);
  EXPECT_NEAR(p.panels[0].vertices[0].x(), 10.0, 1e-12);  // starts where the file's first stretch does
}

TEST(DxfRead, UnitsMetricEnglishOverrideAndInsunits) {
  std::string blocks = block("P", text("Piece Name: P") + square());
  EXPECT_NEAR(parse_dxf(doc(blocks), "t").panels[0].signed_area(), 100.0, 1e-9);                     // mm
  EXPECT_NEAR(parse_dxf(doc(blocks, text("Units: ENGLISH")), "t").panels[0].signed_area(), 100 * 100 * 6.4516, 1e-6);
  DxfReadOptions o;
  o.units = "cm";
  EXPECT_NEAR(parse_dxf(doc(blocks), "t", o).panels[0].signed_area(), 10000.0, 1e-9);
  std::string header = g(0, "SECTION") + g(2, "HEADER") + g(9, "$INSUNITS") + g(70, "4") + g(0, "ENDSEC");
  EXPECT_NEAR(parse_dxf(header + doc(blocks, ""), "t").panels[0].signed_area(), 100.0, 1e-9);
}

TEST(DxfRead, LoadPatternDispatchesByExtensionAndFormat) {
  EXPECT_TRUE(is_pattern_file("a/b/GLX.DXF"));
  EXPECT_TRUE(is_pattern_file("x.svg"));
  EXPECT_EQ(load_pattern(kData + "graded_metric.dxf").panels.size(), 3u);
  // A .txt copy read with an explicit format.
  const std::string tmp = (std::filesystem::temp_directory_path() / "seamnet_dxf_test_copy.txt").string();
  write_file_atomic(tmp, read_text_file(kData + "entities_english.dxf"));
  LoadOptions o;
  o.format = "DXF";
  EXPECT_EQ(load_pattern(tmp, o).panels.size(), 3u);
  EXPECT_THROW(load_pattern(tmp), ParseError);  // "txt" is not a pattern format
  std::filesystem::remove(tmp);
  EXPECT_THROW(load_pattern(kData + "no_such_file.dxf"), ParseError);
}

// ---- every bad-input failure mode --------------------------------------------------------------

TEST(DxfBadInput, Truncated) {
  const std::string full = read_text_file(kData + "graded_metric.dxf");
  // Cut after a whole group inside a block (the file has CRLF line ends).
  const size_t cut = full.find("\r\n  0\r\nVERTEX", full.size() / 2);
  ASSERT_NE(cut, std::string::npos);
  const std::string msg = parse_error(full.substr(0, cut + 2));
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
  EXPECT_NE(msg.find("block '"), std::string::npos) << msg;  // names the open block
  // A group code without its value.
  EXPECT_NE(parse_error(doc(block("P", square())).substr(0, 10)).find("truncated"), std::string::npos);
  EXPECT_NE(parse_error("0\nSECTION\n2\nBLOCKS\n0\n").find("truncated"), std::string::npos);
}

TEST(DxfBadInput, BinaryGarbage) {
  std::string bin = "AutoCAD Binary DXF\r\n\x1a";
  bin.push_back('\0');
  EXPECT_NE(parse_error(bin).find("binary DXF"), std::string::npos);
  std::mt19937 rng(7);
  std::string junk;
  for (int i = 0; i < 256; ++i) junk.push_back(static_cast<char>(rng() & 0xff));
  EXPECT_NE(parse_error(junk), "");
  EXPECT_NE(parse_error("hello world\nthis is not DXF\n").find("line 1"), std::string::npos);
  EXPECT_NE(parse_error("").find("empty"), std::string::npos);
  EXPECT_NE(parse_error("0\nLINE\n").find("SECTION"), std::string::npos);
}

TEST(DxfBadInput, HugeAndNonFiniteNumbers) {
  for (const char* v : {"nan", "NaN", "inf", "-inf", "1e300", "1e9", "12abc", ""}) {
    std::string body = text("Piece Name: P") + poly({{"0", "0"}, {v, "0"}, {"100", "100"}});
    const std::string msg = parse_error(doc(block("P", body)));
    EXPECT_NE(msg.find("block 'P', line "), std::string::npos) << v << ": " << msg;
  }
  // Bulges too.
  std::string body = text("Piece Name: P") + g(0, "LWPOLYLINE") + g(8, "1") + g(70, "1") + g(10, "0") + g(20, "0") +
                     g(42, "1e300") + g(10, "1") + g(20, "0") + g(10, "1") + g(20, "1");
  EXPECT_NE(parse_error(doc(block("P", body))).find("block 'P'"), std::string::npos);
}

TEST(DxfBadInput, BlockWithoutBoundary) {
  std::string body = text("Piece Name: P") + square("8");  // an internal line only
  const std::string msg = parse_error(doc(block("PIECE_M", body)));
  EXPECT_NE(msg.find("block 'PIECE_M'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no boundary"), std::string::npos) << msg;
}

TEST(DxfBadInput, FewerThanThreePoints) {
  std::string body = text("Piece Name: P") + poly({{"0", "0"}, {"100", "0"}});
  std::string msg = parse_error(doc(block("TWO", body)));
  EXPECT_NE(msg.find("block 'TWO'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fewer than 3 points"), std::string::npos) << msg;
  // Three points of which two are the same.
  body = poly({{"0", "0"}, {"100", "0"}, {"100", "0"}});
  EXPECT_NE(parse_error(doc(block("DUP", body))).find("fewer than 3 points"), std::string::npos);
  // Three points on one line.
  body = poly({{"0", "0"}, {"50", "0"}, {"100", "0"}});
  EXPECT_NE(parse_error(doc(block("FLAT", body))).find("zero area"), std::string::npos);
}

TEST(DxfBadInput, OpenOutline) {
  std::string body = poly({{"0", "0"}, {"100", "0"}, {"100", "100"}, {"0", "100"}}, "1", /*closed=*/false) +
                     poly({{"0", "50"}, {"0", "10"}}, "1", false);
  const std::string msg = parse_error(doc(block("GAP", body)));
  EXPECT_NE(msg.find("not closed"), std::string::npos) << msg;
  // A gap under 1 % of the piece is closed with a warning.
  body = poly({{"0", "0"}, {"100", "0"}, {"100", "100"}, {"0", "100"}, {"0", "0.5"}}, "1", false);
  Pattern p = parse_dxf(doc(block("SMALLGAP", body)), "t");
  EXPECT_TRUE(has_warning(p, "closed a gap"));
}

TEST(DxfBadInput, UnknownOrMissingUnits) {
  std::string blocks = block("P", square());
  std::string msg = parse_error(doc(blocks, text("Units: FURLONGS")));
  EXPECT_NE(msg.find("unknown units"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line "), std::string::npos) << msg;
  EXPECT_NE(parse_error(doc(blocks, "")).find("no units"), std::string::npos);
  DxfReadOptions o;
  o.units = "parsec";
  EXPECT_NE(parse_error(doc(blocks), o).find("unknown units"), std::string::npos);
}

TEST(DxfBadInput, NoPieces) {
  EXPECT_NE(parse_error(doc("")).find("no pattern pieces"), std::string::npos);
  // Blocks, but none inserted.
  EXPECT_NE(parse_error(doc(block("P", square()), text("Units: METRIC") + g(0, "INSERT") + g(2, "OTHER"))).find("no pattern pieces"),
            std::string::npos);
  // Only an empty block.
  EXPECT_NE(parse_error(doc(block("EMPTY", ""))).find("no pattern pieces"), std::string::npos);
}

TEST(DxfBadInput, BadQuantity) {
  std::string body = text("Piece Name: P") + text("Quantity: lots") + square();
  EXPECT_NE(parse_error(doc(block("P", body))).find("Quantity"), std::string::npos);
  body = text("Piece Name: P") + text("Quantity: 100000") + square();
  EXPECT_NE(parse_error(doc(block("P", body))).find("Quantity"), std::string::npos);
}

TEST(DxfBadInput, SelfIntersectionWarnsOrFailsWhenStrict) {
  std::string bowtie = doc(block("BOW", poly({{"0", "0"}, {"100", "100"}, {"100", "0"}, {"0", "120"}})));
  Pattern p = parse_dxf(bowtie, "t");
  EXPECT_TRUE(has_warning(p, "intersects itself"));
  DxfReadOptions o;
  o.strict = true;
  EXPECT_NE(parse_error(bowtie, o).find("intersects itself"), std::string::npos);
}

// ---- fuzz: only seamnet::Error may ever come out -----------------------------------------------

TEST(DxfFuzz, TruncationsAndByteFlipsOnlyThrowSeamnetErrors) {
  for (const char* name : {"graded_metric.dxf", "entities_english.dxf"})
    testing_fuzz::fuzz_reader(name, read_text_file(kData + name), "0123456789-.eE\n ", /*trials=*/400,
                              [](const std::string& text) { parse_dxf(text, "fuzz.dxf"); });
}

// ---- the real exports in ../shared/data/dxf ----------------------------------------------------

const std::string kShared = std::string(SEAMNET_SHARED_DATA) + "/dxf/";

TEST(DxfRealData, AllSixteenImport) {
  if (!std::filesystem::is_directory(kShared)) GTEST_SKIP() << kShared << " not found";
  // file → (panels, units): the sample size, quantities expanded, mirror lines unfolded.
  const std::map<std::string, std::pair<size_t, std::string>> expected = {
      {"GLX0924S16_NEW.DXF", {3, "in"}},  {"GLX4802S19_AAMA.DXF", {6, "mm"}}, {"GLX4802S19_ASTM.DXF", {6, "mm"}},
      {"GMH1004F15-2.DXF", {8, "in"}},    {"GMH1006F18_AAMA.DXF", {7, "mm"}}, {"GMH1006F18_ASTM.DXF", {7, "mm"}},
      {"GMX731XS17_AAMA.DXF", {11, "mm"}}, {"ORILEGWB_AAMA.DXF", {3, "mm"}},  {"ORILEGWB_ASTM.DXF", {3, "mm"}},
      {"WM SLIM TANK.DXF", {2, "in"}},    {"annotation.DXF", {17, "mm"}},     {"clo-box.dxf", {1, "in"}},
      {"clo-pattern.dxf", {9, "mm"}},     {"drill-holes.DXF", {9, "mm"}},     {"mirrored.DXF", {17, "mm"}},
      {"simple.DXF", {4, "in"}}};
  size_t seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kShared)) {
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    Pattern p = load_pattern(entry.path().string());
    ++seen;
    auto it = expected.find(name);
    ASSERT_NE(it, expected.end());
    EXPECT_EQ(p.panels.size(), it->second.first);
    EXPECT_EQ(p.extra["properties"]["source_units"], it->second.second);
    for (const Panel& q : p.panels) {
      validate_panel(q);
      auto [lo, hi] = q.bbox();
      // Garment pieces: between 1 cm and 3.5 m across (the CLO box is 3 x 2 m) — a units check.
      EXPECT_GT((hi - lo).maxCoeff(), 1.0) << q.name;
      EXPECT_LT((hi - lo).maxCoeff(), 350.0) << q.name;
    }
  }
  EXPECT_EQ(seen, 16u);
  // Every size of a graded file imports too.
  for (const char* size : {"26", "52"}) {
    LoadOptions o;
    o.size = size;
    EXPECT_EQ(load_pattern(kShared + "GLX4802S19_AAMA.DXF", o).panels.size(), 6u);
  }
  // The CLO box is 300 x 200 cm drawn in inches: ENGLISH really is inches.
  auto [lo, hi] = load_pattern(kShared + "clo-box.dxf").panels[0].bbox();
  EXPECT_NEAR(hi.x() - lo.x(), 300.0, 0.5);
  EXPECT_NEAR(hi.y() - lo.y(), 200.0, 0.5);
}

TEST(DxfRealData, AamaAndAstmExportsGiveTheSamePieces) {
  if (!std::filesystem::is_directory(kShared)) GTEST_SKIP() << kShared << " not found";
  for (const char* style : {"GLX4802S19", "GMH1006F18", "ORILEGWB"}) {
    SCOPED_TRACE(style);
    Pattern aama = read_dxf(kShared + style + "_AAMA.DXF");
    Pattern astm = read_dxf(kShared + style + "_ASTM.DXF");
    EXPECT_EQ(aama.extra["properties"]["source_format"], "DXF-AAMA");
    EXPECT_EQ(astm.extra["properties"]["source_format"], "DXF-ASTM");
    ASSERT_EQ(names(aama), names(astm));
    for (size_t i = 0; i < aama.panels.size(); ++i) {
      const double a = aama.panels[i].signed_area(), b = astm.panels[i].signed_area();
      EXPECT_LT(std::abs(a - b), 0.005 * std::abs(a)) << aama.panels[i].name << ": " << a << " vs " << b;
    }
  }
}

}  // namespace
}  // namespace seamnet
