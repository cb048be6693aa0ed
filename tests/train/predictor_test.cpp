// The whole pipeline with tiny untrained nets: loads models by path, reads their raster options,
// predicts without looking at names or stitches, and writes a stitched pattern that re-reads.
#include "seamnet/predict/predictor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <nlohmann/json.hpp>

#include "nn/nn_test_util.h"
#include "test_patterns.h"
#include "seamnet/core/error.h"
#include "seamnet/io/garmentcode.h"
#include "seamnet/pattern/labels.h"
#include "seamnet/raster/dataset.h"
#include "seamnet/reconstruct/stitch_writer.h"

namespace seamnet {
namespace {

namespace fs = std::filesystem;

std::string make_models(const std::string& name, double threshold) {
  const std::string dir = ::testing::TempDir() + "seamnet_predictor_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  raster::GarmentInputOptions in;
  in.raster.res_px = 32;
  in.raster.samples = 64;
  nlohmann::json meta{{"raster", nlohmann::json::parse(raster::options_to_json(in))},
                      {"connectivity_threshold", threshold}};
  nn::TopologyNet t(nn::TopologyNetOptions()
                        .cnn(nn::EfficientNetOptions().width_mult(0.25).depth_mult(0.25).num_stages(3).embed_dim(16).mlp_hidden(16))
                        .hidden_dim(16).heads(2).head_dim(4).head_hidden(16).pair_dim(8));
  nn::save_topology_net(t, dir + "/topology.pt", meta.dump());
  nn::SeamNet s(nn::SeamNetOptions().widths({4, 8}).bottleneck_dim(16).descriptor_dim(8).pair_dim(16).edge_dim(32)
                    .context_widths({4, 8}).hidden_dim(16).heads(2).head_dim(4));
  nn::save_seam_net(s, dir + "/seam.pt", meta.dump());
  return dir;
}

// Options that load the models in `dir` and keep every candidate pair, self pair and seam (the
// untrained nets' readings are weak).
PredictorOptions keep_everything(const std::string& dir) {
  PredictorOptions o;
  o.topology_model = dir + "/topology.pt";
  o.seam_model = dir + "/seam.pt";
  o.connectivity_threshold = 0.0;
  o.self_pair_min_confidence = 0.0;
  o.reconstruct.min_seam_confidence = 0.0;
  return o;
}

class PredictorTest : public ::testing::Test {
 protected:
  void SetUp() override { nn::test::set_up(7); }
};

TEST_F(PredictorTest, RunsEndToEndAndWritesALoadablePattern) {
  const std::string dir = make_models("e2e", 0.0);  // threshold 0: every pair is a candidate
  PredictorOptions o;
  o.topology_model = dir + "/topology.pt";
  o.seam_model = dir + "/seam.pt";
  o.connectivity_threshold = -1;  // the model's
  Predictor predictor(o);
  Pattern p = read_garmentcode(std::string(SEAMNET_TEST_DATA) + "/raster/skirt_dart.json");
  const int n = static_cast<int>(p.panels.size());
  const Prediction pred = predictor.predict(p);
  ASSERT_EQ(static_cast<int>(pred.labels.size()), n);
  ASSERT_EQ(static_cast<int>(pred.connectivity.size()), n);
  EXPECT_EQ(pred.connectivity_threshold, 0.0);
  EXPECT_EQ(static_cast<int>(pred.candidate_pairs.size()), n + n * (n - 1) / 2);
  for (double c : pred.label_confidence) EXPECT_TRUE(c > 0 && c <= 1);
  const StitchedPattern st = apply_seams(p, pred.seams);
  PredictionInfo info;
  info.labels = pred.labels;
  const std::string json = to_stitched_json(st, info).dump();
  EXPECT_NO_THROW(parse_garmentcode(json, "predicted.json"));

  // The same pattern with panel names and stitches removed gives the same prediction.
  Pattern anon = p;
  anon.stitches.clear();
  for (int i = 0; i < n; ++i) anon.panels[i].name = "panel" + std::to_string(n - i);
  const Prediction again = predictor.predict(anon);
  EXPECT_EQ(again.labels, pred.labels);
  EXPECT_EQ(again.seams.size(), pred.seams.size());
}

// Where a file starts each loop (a CAD export's choice, an anonymiser's) changes nothing: the seams
// of the pattern with every panel's edges rotated are the original seams, moved along the loops.
TEST_F(PredictorTest, SeamsDoNotDependOnWhereTheFileStartsEachLoop) {
  const std::string dir = make_models("starts", 0.0);
  PredictorOptions o = keep_everything(dir);
  const Predictor predictor(o);
  const Pattern p = read_garmentcode(std::string(SEAMNET_TEST_DATA) + "/raster/skirt_dart.json");
  Pattern turned = p;
  turned.stitches.clear();
  std::vector<double> shift;
  for (size_t i = 0; i < p.panels.size(); ++i) {
    auto& edges = turned.panels[i].edges;
    const int k = static_cast<int>((i + 1) % edges.size());
    std::rotate(edges.begin(), edges.begin() + k, edges.end());
    shift.push_back(Boundary(p.panels[i]).edge_start(k));
  }
  const Prediction a = predictor.predict(p), b = predictor.predict(turned);
  ASSERT_FALSE(a.seams.empty());
  ASSERT_EQ(a.seams.size(), b.seams.size());
  auto key = [&](const Seam& s, bool moved) {
    auto at = [&](int panel, double x) {
      const Boundary loop(p.panels[static_cast<size_t>(panel)]);
      const double y = loop.wrap(x + (moved ? shift[static_cast<size_t>(panel)] : 0.0));
      return std::round(1e4 * (y > loop.length() - 1e-5 ? 0.0 : y));
    };
    return std::array<double, 6>{double(s.panel_a), double(s.panel_b), at(s.panel_a, s.a.start_cm),
                                 std::round(1e4 * s.a.length_cm), at(s.panel_b, s.b.start_cm), std::round(1e4 * s.b.length_cm)};
  };
  std::vector<std::array<double, 6>> ka, kb;
  for (const Seam& s : a.seams) ka.push_back(key(s, false));
  for (const Seam& s : b.seams) kb.push_back(key(s, true));
  std::sort(ka.begin(), ka.end());
  std::sort(kb.begin(), kb.end());
  EXPECT_EQ(ka, kb);
  EXPECT_EQ(a.labels, b.labels);
}

// Excluded pairs (the CAD halves path passes a bodice's two halves) are never candidates, while
// every other pair above the threshold stays one.
TEST_F(PredictorTest, ExcludedPairsAreNeverCandidates) {
  const std::string dir = make_models("excluded", 0.0);
  PredictorOptions o;
  o.topology_model = dir + "/topology.pt";
  o.seam_model = dir + "/seam.pt";
  o.connectivity_threshold = 0.0;
  const Predictor predictor(o);
  const Pattern p = read_garmentcode(std::string(SEAMNET_TEST_DATA) + "/raster/skirt_dart.json");
  const int n = static_cast<int>(p.panels.size());
  ASSERT_GE(n, 3);
  OracleHints hints;
  hints.excluded_pairs = {{0, 1}};
  const Prediction pred = predictor.predict(p, &hints);
  EXPECT_EQ(static_cast<int>(pred.candidate_pairs.size()), n + n * (n - 1) / 2 - 1);
  for (const auto& [a, b] : pred.candidate_pairs) EXPECT_FALSE(a == 0 && b == 1);
  for (const Seam& s : pred.seams)
    EXPECT_FALSE(std::min(s.panel_a, s.panel_b) == 0 && std::max(s.panel_a, s.panel_b) == 1);
}

// CAD input (grain lines along x): seen turned upright, the symmetric piece as halves; the result
// is on the input's panels and geometry.
TEST_F(PredictorTest, CadPiecesAreSeenUprightAndAsHalvesButReportedWhole) {
  const std::string dir = make_models("cad", 0.0);
  PredictorOptions o = keep_everything(dir);
  o.unsewn_halves_whole = false;  // the untrained nets may leave the halves unsewn: see below
  const Predictor predictor(o);
  Pattern p;
  // A symmetric body piece lying on its side (top toward +x) and a band.
  p.panels = {testing_patterns::polygon("body", {{0, -20}, {30, -20}, {40, -15}, {50, -8}, {50, 8}, {40, 15}, {30, 20}, {0, 20}}),
              testing_patterns::rect("band", 0, 30, 40, 6)};
  for (Panel& panel : p.panels) panel.marks.grain_line = {Vec2(5, 0), Vec2(25, 0)};
  const Prediction pred = predictor.predict(p);
  EXPECT_DOUBLE_EQ(pred.turn_deg, 90.0);
  EXPECT_EQ(pred.halved_pieces, 1);
  ASSERT_EQ(pred.labels.size(), 2u);
  ASSERT_EQ(pred.connectivity.size(), 2u);
  for (const auto& [a, b] : pred.candidate_pairs) EXPECT_TRUE(a <= b && b < 2);
  for (const Seam& s : pred.seams) {
    EXPECT_TRUE(s.panel_a >= 0 && s.panel_b < 2);
    EXPECT_LE(s.a.length_cm, p.panels[s.panel_a].perimeter());
  }
  EXPECT_NO_THROW(apply_seams(p, pred.seams));

  PredictorOptions plain = o;
  plain.orientation = Orientation::kAsRead;
  const Prediction as_read = Predictor(plain).predict(p);
  EXPECT_EQ(as_read.turn_deg, 0.0);
  EXPECT_EQ(as_read.halved_pieces, 0);

  // Halved pieces left unsewn are read again whole; that reading is kept only when it leaves
  // fewer pieces unsewn than the halves reading.
  PredictorOptions retry = o;
  retry.unsewn_halves_whole = true;
  retry.rescale_factors.clear();
  auto unsewn = [](const Prediction& q, size_t n) {
    std::vector<bool> sewn(n, false);
    for (const Seam& s : q.seams) sewn[static_cast<size_t>(s.panel_a)] = sewn[static_cast<size_t>(s.panel_b)] = true;
    return std::count(sewn.begin(), sewn.end(), false);
  };
  PredictorOptions halves_only = retry;
  halves_only.unsewn_halves_whole = false;
  const Prediction first = Predictor(halves_only).predict(p);
  const Prediction second = Predictor(retry).predict(p);
  EXPECT_EQ(first.halved_pieces, 1);
  EXPECT_LE(unsewn(second, 2), unsewn(first, 2));
  if (unsewn(second, 2) == unsewn(first, 2)) {
    EXPECT_EQ(second.halved_pieces, 1);
  } else {
    EXPECT_EQ(second.halved_pieces, 0);  // read whole
  }
  EXPECT_NO_THROW(apply_seams(p, second.seams));
}

// Mirror averaging: a mirror-symmetric garment reads the same either way, so averaging changes
// nothing but left/right, and the pipeline still gives a writable result.
TEST_F(PredictorTest, MirrorAveragingRunsAndKeepsTheResultWritable) {
  const std::string dir = make_models("mirror", 0.0);
  PredictorOptions o;
  o.topology_model = dir + "/topology.pt";
  o.seam_model = dir + "/seam.pt";
  o.mirror_average = true;
  const Predictor predictor(o);
  const Pattern p = read_garmentcode(std::string(SEAMNET_TEST_DATA) + "/raster/skirt_dart.json");
  const Prediction pred = predictor.predict(p);
  ASSERT_EQ(pred.labels.size(), p.panels.size());
  for (size_t i = 0; i < p.panels.size(); ++i) {
    EXPECT_TRUE(pred.label_confidence[i] > 0 && pred.label_confidence[i] <= 1);
    for (size_t j = 0; j < p.panels.size(); ++j) EXPECT_NEAR(pred.connectivity[i][j], pred.connectivity[j][i], 1e-5);
  }
  EXPECT_NO_THROW(apply_seams(p, pred.seams));
}

// An upright bodice symmetric about x = 0 whose neckline dips `neck` cm below its shoulders.
Panel bodice(const std::string& name, double neck) {
  return testing_patterns::polygon(name, {{-25, 0}, {25, 0}, {25, 35}, {17, 45}, {15, 60}, {8, 65}, {0, 65 - neck},
                                          {-8, 65}, {-15, 60}, {-17, 45}, {-25, 35}});
}

// A body (a sleeve sewn to a bodice) and a cuff tube left apart: the cuffs (10 cm long edges, their
// short edges sewn to each other) are paired with the sleeve, whose unsewn hem (12 cm) is within
// 1.6x of their long edges, but not with the bodice (its unsewn stretches 30 cm and more), not
// with each other (copies) and the body's panels not among themselves.
TEST(JoiningPairs, PanelsOutsideTheBodyMeetUnsewnStretchesOfTheirLength) {
  using testing_patterns::make_seam;
  using testing_patterns::rect;
  Pattern p;
  p.panels.push_back(rect("bodice", 0, 0, 40, 60));      // 0: loop 200 cm
  p.panels.push_back(rect("sleeve", 50, 0, 12, 50));     // 1: hem [0, 12]
  p.panels.push_back(rect("cuff_a", 70, 0, 10, 3));      // 2: long edges [0, 10], [13, 23]
  p.panels.push_back(rect("cuff_b", 70, 10, 10, 3));     // 3: a copy of 2
  std::vector<Seam> seams{make_seam(0, 40, 60, 1, 12, 112),  // the sleeve sewn all round but its hem
                          make_seam(2, 10, 3, 3, 23, 3), make_seam(2, 23, 3, 3, 10, 3)};
  const std::vector<std::pair<int, int>> pairs = joining_pairs(p, seams, RejoinOptions());
  EXPECT_EQ(pairs, (std::vector<std::pair<int, int>>{{1, 2}, {1, 3}}));
  // A stricter length ratio (12 / 10 = 1.2 > 1.1) leaves none.
  RejoinOptions strict;
  strict.max_length_ratio = 1.1;
  EXPECT_TRUE(joining_pairs(p, seams, strict).empty());
  // One group: nothing to join.
  seams.push_back(make_seam(1, 0, 12, 2, 0, 10));
  seams.push_back(make_seam(1, 0, 12, 3, 0, 10));
  EXPECT_TRUE(joining_pairs(p, seams, RejoinOptions()).empty());
}

// A panel no seam touches offers each of its edges.
TEST(JoiningPairs, AnUnsewnPanelOffersItsEdges) {
  using testing_patterns::make_seam;
  using testing_patterns::rect;
  Pattern p;
  p.panels.push_back(rect("body", 0, 0, 40, 12));  // 0: sewn but for its 12 cm edges
  p.panels.push_back(rect("band", 50, 0, 10, 2));   // 1: no seam; edges 10, 2, 10, 2
  const std::vector<Seam> seams{make_seam(0, 0, 40, 0, 52, 40)};
  const std::vector<std::pair<int, int>> pairs = joining_pairs(p, seams, RejoinOptions());
  EXPECT_EQ(pairs, (std::vector<std::pair<int, int>>{{0, 1}}));
}

TEST(BodicesByNeckline, TheDeeperNecklineIsTheFront) {
  Pattern p;
  p.panels = {bodice("back", 2.0), bodice("front", 9.0), testing_patterns::rect("band", 40, 0, 40, 5)};
  const HalvedPattern h = split_halves(p);
  ASSERT_EQ(h.split_count, 2);
  const int front = static_cast<int>(PanelLabel::kFrontBodice), back = static_cast<int>(PanelLabel::kBackBodice);
  std::vector<int> labels(h.pattern.panels.size(), back);  // stage 1 calls every half a back
  labels.back() = static_cast<int>(PanelLabel::kWaistband);
  EXPECT_EQ(bodices_by_neckline(p, h, labels), (std::vector<int>{back, front, kUnknownLabel}));
  labels[0] = labels[1] = front;  // the labels' side does not matter, only that both are bodices
  EXPECT_EQ(bodices_by_neckline(p, h, labels), (std::vector<int>{back, front, kUnknownLabel}));
  // Not applied: necklines within 1 cm, a half that is no bodice, a single bodice.
  Pattern close = p;
  close.panels[1] = bodice("front", 2.5);
  EXPECT_EQ(bodices_by_neckline(close, split_halves(close), labels), std::vector<int>(3, kUnknownLabel));
  std::vector<int> sleeve = labels;
  sleeve[2] = static_cast<int>(PanelLabel::kLeftSleeve);
  EXPECT_EQ(bodices_by_neckline(p, h, sleeve), std::vector<int>(3, kUnknownLabel));
}

TEST(LabelPairPlausibility, PairsOfKindsNeverSewnScoreLow) {
  auto one_hot = [](PanelLabel l) {
    std::vector<float> p(kNumLabels, 0.0f);
    p[static_cast<size_t>(l)] = 1.0f;
    return p;
  };
  EXPECT_DOUBLE_EQ(label_pair_plausibility(one_hot(PanelLabel::kLeftSleeve), one_hot(PanelLabel::kFrontBodice)), 1.0);
  EXPECT_DOUBLE_EQ(label_pair_plausibility(one_hot(PanelLabel::kFrontBodice), one_hot(PanelLabel::kLeftSleeve)), 1.0);
  EXPECT_DOUBLE_EQ(label_pair_plausibility(one_hot(PanelLabel::kLeftSleeve), one_hot(PanelLabel::kRightSleeve)), 0.0);
  EXPECT_DOUBLE_EQ(label_pair_plausibility(one_hot(PanelLabel::kCollar), one_hot(PanelLabel::kLeftSleeve)), 0.0);
  // Half a sleeve, half a bodice against a right sleeve: only the bodice half can be sewn to it.
  std::vector<float> mixed(kNumLabels, 0.0f);
  mixed[static_cast<size_t>(PanelLabel::kLeftSleeve)] = 0.5f;
  mixed[static_cast<size_t>(PanelLabel::kBackBodice)] = 0.5f;
  EXPECT_NEAR(label_pair_plausibility(mixed, one_hot(PanelLabel::kRightSleeve)), 0.5, 1e-7);
  // Uniform beliefs: the share of the 12 × 12 ordered label pairs that are ever sewn (40 unordered
  // pairs, 12 of them a label with itself: 2 · 28 + 12 = 68 ordered).
  const std::vector<float> uniform(kNumLabels, 1.0f / kNumLabels);
  EXPECT_NEAR(label_pair_plausibility(uniform, uniform), 68.0 / 144.0, 1e-6);
}

TEST(GrainTurn, StandsTheDominantGrainUpright) {
  Pattern p;
  p.panels = {testing_patterns::square("a", 10), testing_patterns::square("b", 10)};
  EXPECT_TRUE(std::isnan(grain_turn(p)));  // no grain lines (GarmentCode): no turn
  p.panels[0].marks.grain_line = {Vec2(0, 0), Vec2(10, 0)};
  EXPECT_DOUBLE_EQ(grain_turn(p), 90.0);  // along x: the top toward +x goes up
  p.panels[0].marks.grain_line = {Vec2(10, 0), Vec2(0, 0)};
  EXPECT_DOUBLE_EQ(grain_turn(p), 90.0);  // a line has no direction
  p.panels[0].marks.grain_line = {Vec2(0, 0), Vec2(0, 10)};
  EXPECT_NEAR(grain_turn(p), 0.0, 1e-12);
  p.panels[0].marks.grain_line = {Vec2(0, 0), Vec2(10, 10)};
  EXPECT_NEAR(grain_turn(p), 45.0, 1e-9);
  // The longer line dominates.
  p.panels[0].marks.grain_line = {Vec2(0, 0), Vec2(30, 0)};
  p.panels[1].marks.grain_line = {Vec2(0, 0), Vec2(0, 10)};
  EXPECT_NEAR(grain_turn(p), 90.0, 1e-9);
}

TEST_F(PredictorTest, MissingModelNamesTheFile) {
  PredictorOptions o;
  o.topology_model = "/nonexistent/topology.pt";
  try {
    Predictor predictor(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/topology.pt"), std::string::npos);
  }
  EXPECT_THROW(input_options_from_json("{}"), Error);
  EXPECT_EQ(input_options_from_json(R"({"raster":{"raster":{"res_px":48}}})").raster.res_px, 48);
}

// A reading with one sample per cm and the given probabilities.
BoundaryEvidence reading(std::vector<float> p) {
  BoundaryEvidence e;
  for (size_t k = 0; k < p.size(); ++k) e.position_cm.push_back(static_cast<double>(k));
  e.prob = std::move(p);
  return e;
}

TEST(KeepStrongestPerSample, EachSampleKeepsOnlyItsStrongestMap) {
  // Panel 0 is read by the self pair (0,0), by (0,1) as `a` and by (0,2) as `a`; panel 1 by (0,1)
  // as `b` only; panel 2 by (0,2) as `b` and by (1,2) as `b`.
  std::vector<PairEvidence> ev(4);
  ev[0].panel_a = ev[0].panel_b = 0;
  ev[0].a = reading({0.9f, 0.1f, 0.2f, 0.0f});
  ev[1].panel_a = 0, ev[1].panel_b = 1;
  ev[1].a = reading({0.8f, 0.7f, 0.6f, 0.0f});
  ev[1].b = reading({0.3f, 0.4f, 0.5f});
  ev[2].panel_a = 0, ev[2].panel_b = 2;
  ev[2].a = reading({0.2f, 0.9f, 0.6f, 0.0f});
  ev[2].b = reading({0.6f, 0.1f});
  ev[3].panel_a = 1, ev[3].panel_b = 2;
  ev[3].a = reading({0.9f, 0.9f, 0.9f});
  ev[3].b = reading({0.5f, 0.5f});
  keep_strongest_per_sample(ev, 3);
  EXPECT_EQ(ev[0].a.prob, (std::vector<float>{0.9f, 0.0f, 0.0f, 0.0f}));
  EXPECT_EQ(ev[1].a.prob, (std::vector<float>{0.0f, 0.0f, 0.6f, 0.0f}));  // tie at sample 2: earlier pair
  EXPECT_EQ(ev[2].a.prob, (std::vector<float>{0.0f, 0.9f, 0.0f, 0.0f}));
  EXPECT_EQ(ev[1].b.prob, (std::vector<float>{0.0f, 0.0f, 0.0f}));  // panel 1 read twice: (0,1).b, (1,2).a
  EXPECT_EQ(ev[3].a.prob, (std::vector<float>{0.9f, 0.9f, 0.9f}));
  EXPECT_EQ(ev[2].b.prob, (std::vector<float>{0.6f, 0.0f}));
  EXPECT_EQ(ev[3].b.prob, (std::vector<float>{0.0f, 0.5f}));
  // Positions are untouched; readings of different lengths for one panel are an error.
  EXPECT_EQ(ev[1].a.position_cm.size(), 4u);
  ev[3].b.prob.push_back(0.1f);
  EXPECT_THROW(keep_strongest_per_sample(ev, 3), Error);
}

TEST(KeepStrongestPerSample, PairExponentFavoursLikelyPairs) {
  // Panel 0 read by (0,1) (p_pair 0.9) and (0,2) (p_pair 0.3): by value alone (0,2) wins sample 0
  // (0.8 > 0.6); with α = 1 it is 0.8·0.3 = 0.24 against 0.6·0.9 = 0.54, so (0,1) keeps it.
  auto make = [&]() {
    std::vector<PairEvidence> ev(2);
    ev[0].panel_a = 0, ev[0].panel_b = 1, ev[0].pair_probability = 0.9;
    ev[0].a = reading({0.6f, 0.1f});
    ev[0].b = reading({0.5f});
    ev[1].panel_a = 0, ev[1].panel_b = 2, ev[1].pair_probability = 0.3;
    ev[1].a = reading({0.8f, 0.9f});
    ev[1].b = reading({0.5f});
    return ev;
  };
  auto plain = make();
  keep_strongest_per_sample(plain, 3);
  EXPECT_EQ(plain[0].a.prob, (std::vector<float>{0.0f, 0.0f}));
  auto weighted = make();
  keep_strongest_per_sample(weighted, 3, 1.0);
  EXPECT_EQ(weighted[0].a.prob, (std::vector<float>{0.6f, 0.0f}));  // values kept, not scaled
  EXPECT_EQ(weighted[1].a.prob, (std::vector<float>{0.0f, 0.9f}));  // 0.27 > 0.09 at sample 1
}


// Two torsos T1, T2 (panels 0, 1) and a sleeve's two identical halves S1, S2 (2, 3): every pair
// claims samples 0–4 of both its panels, with values that cross when each panel is decided alone.
std::vector<PairEvidence> crossed_claims() {
  auto side = [](float v) { return reading({v, v, v, v, v, 0, 0, 0, 0, 0}); };
  std::vector<PairEvidence> ev(4);
  const int pairs[4][2] = {{0, 2}, {0, 3}, {1, 2}, {1, 3}};
  const float values[4][2] = {{0.93f, 0.88f}, {0.92f, 0.89f}, {0.90f, 0.89f}, {0.91f, 0.90f}};
  for (int k = 0; k < 4; ++k) {
    ev[k].panel_a = pairs[k][0], ev[k].panel_b = pairs[k][1];
    ev[k].a = side(values[k][0]);
    ev[k].b = side(values[k][1]);
  }
  return ev;
}

bool on(const BoundaryEvidence& e) { return e.prob[0] > 0 && e.prob[4] > 0; }
bool off(const BoundaryEvidence& e) {
  return std::all_of(e.prob.begin(), e.prob.end(), [](float v) { return v == 0.0f; });
}

TEST(KeepConsistentPerSample, CrossedClaimsBecomeTwoWholePairs) {
  // Alone, T1 keeps (T1, S1) (0.93 > 0.92) but S1 keeps (T2, S1) (0.89 > 0.88): (T1, S1) and
  // (T2, S1) are left with one side each and only (T2, S2) is a seam.
  auto alone = crossed_claims();
  keep_strongest_per_sample(alone, 4);
  EXPECT_TRUE(on(alone[0].a) && off(alone[0].b));
  EXPECT_TRUE(off(alone[2].a) && on(alone[2].b));
  EXPECT_TRUE(on(alone[3].a) && on(alone[3].b));
  // One round is the same; in rounds (T2, S2) is committed first, (T2, S1) and (T1, S2) have lost
  // a side to it, and (T1, S1) gets both of its sides.
  auto one = crossed_claims();
  EXPECT_EQ(keep_consistent_per_sample(one, 4, 0.2, 0.5, 1), 1);
  for (size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one[k].a.prob, alone[k].a.prob) << k;
    EXPECT_EQ(one[k].b.prob, alone[k].b.prob) << k;
  }
  auto ev = crossed_claims();
  EXPECT_EQ(keep_consistent_per_sample(ev, 4, 0.2), 2);  // commits in rounds 1 and 2, none in 3
  EXPECT_TRUE(on(ev[0].a) && on(ev[0].b));
  EXPECT_TRUE(off(ev[1].a) && off(ev[1].b));
  EXPECT_TRUE(off(ev[2].a) && off(ev[2].b));
  EXPECT_TRUE(on(ev[3].a) && on(ev[3].b));
  EXPECT_EQ(ev[0].a.prob[0], 0.93f);  // values kept
  EXPECT_EQ(ev[0].a.position_cm.size(), 10u);
  ev[3].b.prob.push_back(0.5f);
  EXPECT_THROW(keep_consistent_per_sample(ev, 4, 0.2), Error);
}

// Sleeve halves (panels 0 .. h − 1) and `copies` identical cuffs after them; every half claims
// samples 0–4 of its own reading and of every cuff's (the cuff's top), and, with `tubes`, every two
// cuffs claim samples 5–9 of each other (their sides). Ten samples per reading.
std::vector<PairEvidence> cuff_claims(int halves, int copies, bool tubes) {
  auto top = [] { return reading({0.8f, 0.8f, 0.8f, 0.8f, 0.8f, 0, 0, 0, 0, 0}); };
  auto sides = [] { return reading({0, 0, 0, 0, 0, 0.6f, 0.6f, 0.6f, 0.6f, 0.6f}); };
  std::vector<PairEvidence> ev;
  for (int h = 0; h < halves; ++h)
    for (int c = halves; c < halves + copies; ++c) ev.push_back({h, c, top(), top(), 0.9});
  if (tubes)
    for (int c = halves; c < halves + copies; ++c)
      for (int d = c + 1; d < halves + copies; ++d) ev.push_back({c, d, sides(), sides(), 0.6});
  return ev;
}

bool has_pair(const std::vector<PairEvidence>& ev, int a, int b) {
  for (const auto& e : ev)
    if (e.panel_a == a && e.panel_b == b) return true;
  return false;
}

// The pair probability of (a, b) in `ev`; −1 where the pair is not there.
double probability_of(const std::vector<PairEvidence>& ev, int a, int b) {
  for (const auto& e : ev)
    if (e.panel_a == a && e.panel_b == b) return e.pair_probability;
  return -1.0;
}

TEST(AssignInterchangeable, EachPartnerGetsItsOwnCopy) {
  // Two sleeve halves, four equal cuffs: the halves' claims on the same stretch of the cuffs go to
  // two different cuffs, and their pairs with the other cuffs are removed.
  auto ev = cuff_claims(2, 4, false);
  const std::vector<int> group = {0, 1, 2, 2, 2, 2};
  EXPECT_EQ(assign_interchangeable(ev, group, 0.2), 6);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_TRUE(has_pair(ev, 0, 2));
  EXPECT_TRUE(has_pair(ev, 1, 3));
  EXPECT_EQ(ev[0].a.prob[0], 0.8f);  // readings unchanged
  // Groups above max_members are left alone, and so are pairs with a single panel.
  auto big = cuff_claims(2, 4, false);
  EXPECT_EQ(assign_interchangeable(big, group, 0.2, {}, 3), 0);
  EXPECT_EQ(big.size(), 8u);
  auto single = cuff_claims(2, 1, false);
  EXPECT_EQ(assign_interchangeable(single, {0, 1, 2}, 0.2), 0);
  EXPECT_EQ(single.size(), 2u);
}

// Panel 0 is a hem with two V cuts (samples 2–11 and 14–23 of 30, 1 cm apart), panel 3 a hem with
// one (samples 0–9); panels 1 and 2 are two equal inserts, each sewn along its whole outline of 10
// samples. Every insert's map lights both cuts of panel 0 and the cut of panel 3.
std::vector<PairEvidence> godet_claims() {
  auto hem = [](std::initializer_list<std::pair<int, int>> cuts) {
    std::vector<float> p(30, 0.0f);
    for (auto [from, to] : cuts)
      for (int i = from; i <= to; ++i) p[static_cast<size_t>(i)] = 0.8f;
    return reading(p);
  };
  auto insert = [] { return reading(std::vector<float>(10, 0.9f)); };
  std::vector<PairEvidence> ev;
  for (int c = 1; c <= 2; ++c) {
    ev.push_back({0, c, hem({{2, 11}, {14, 23}}), insert(), 0.8});
    ev.push_back({c, 3, insert(), hem({{0, 9}}), 0.9});
  }
  return ev;
}

TEST(AssignInterchangeable, CopiesShareOutThePartnersSeparateStretches) {
  const std::vector<int> group = {0, 1, 1, 2};
  auto ev = godet_claims();
  EXPECT_EQ(assign_interchangeable(ev, group, 0.2, {}, 0, 0.5, {}, false, true), 2);
  ASSERT_EQ(ev.size(), 2u);  // one insert per cut of panel 0; none left for panel 3
  std::set<int> copies;
  std::vector<bool> lit(30, false);
  for (const PairEvidence& e : ev) {
    ASSERT_EQ(e.panel_a, 0);
    copies.insert(e.panel_b);
    size_t on = 0;
    for (size_t i = 0; i < 30; ++i)
      if (e.a.prob[i] >= 0.2f) {
        ++on;
        EXPECT_FALSE(lit[i]) << "sample " << i << " given twice";
        lit[i] = true;
      }
    EXPECT_EQ(on, 10u);                         // exactly one cut
    EXPECT_EQ(e.b.prob, std::vector<float>(10, 0.9f));  // the insert's own side unchanged
  }
  EXPECT_EQ(copies, (std::set<int>{1, 2}));
  // Without it each partner keeps one copy: panel 0 both cuts with one insert, panel 3 the other.
  auto plain = godet_claims();
  EXPECT_EQ(assign_interchangeable(plain, group, 0.2, {}, 0, 0.5, {}, false, false), 2);
  ASSERT_EQ(plain.size(), 2u);
  EXPECT_TRUE(has_pair(plain, 0, 1) != has_pair(plain, 0, 2));
}

TEST(AssignInterchangeable, CutsSideBySideAreSplitAtTheirCorners) {
  // GarmentCode's GodetSkirt fills a hem with V cuts side by side: panel 0's corners 5, 10, 15
  // and 16, 21, 26 are two cuts with sides of 5 cm, and the maps light the samples 5–26 as one
  // run for both equal inserts (panels 1 and 2, each 10 cm sewn).
  const std::vector<int> group = {0, 1, 1};
  auto claims = [] {
    std::vector<float> hem(40, 0.0f);
    for (int i = 5; i <= 26; ++i) hem[static_cast<size_t>(i)] = 0.8f;
    std::vector<PairEvidence> ev;
    for (int c = 1; c <= 2; ++c) ev.push_back({0, c, reading(hem), reading(std::vector<float>(10, 0.9f)), 0.8});
    return ev;
  };
  const std::vector<std::vector<double>> corners = {{0, 5, 10, 15, 16, 21, 26, 33}, {}, {}};
  auto ev = claims();
  EXPECT_EQ(assign_interchangeable(ev, group, 0.2, {}, 0, 0.5, {}, false, true, false, &corners), 0);
  ASSERT_EQ(ev.size(), 2u);  // one insert per cut
  std::vector<int> owner(40, -1);
  for (const PairEvidence& e : ev)
    for (size_t i = 0; i < 40; ++i)
      if (e.a.prob[i] >= 0.2f) {
        EXPECT_EQ(owner[i], -1) << "sample " << i << " given twice";
        owner[i] = e.panel_b;
      }
  EXPECT_NE(owner[5], -1);
  EXPECT_EQ(owner[15], owner[5]);  // the first cut, corner to corner
  EXPECT_NE(owner[16], -1);
  EXPECT_EQ(owner[26], owner[16]);
  EXPECT_NE(owner[5], owner[16]);
  // Without the corners the run is no slot: one insert keeps it all.
  auto plain = claims();
  EXPECT_EQ(assign_interchangeable(plain, group, 0.2, {}, 0, 0.5, {}, false, true, false), 1);
  EXPECT_EQ(plain.size(), 1u);
}

TEST(FrontBackByLoopDirection, MergesFrontAndBackIntoTheLabelTheLoopNames) {
  namespace tp = testing_patterns;
  Pattern p;
  p.panels = {tp::rect("a", 0, 0, 10, 10), tp::rect("b", 0, 0, 10, 10, /*clockwise=*/true)};
  torch::Tensor probs = torch::zeros({2, kNumLabels});
  for (int i = 0; i < 2; ++i) {
    probs[i][static_cast<int>(PanelLabel::kFrontBodice)] = 0.3f;
    probs[i][static_cast<int>(PanelLabel::kBackBodice)] = 0.5f;
    probs[i][static_cast<int>(PanelLabel::kLeftBackPants)] = 0.1f;
    probs[i][static_cast<int>(PanelLabel::kFrontSkirt)] = 0.1f;
  }
  const torch::Tensor out = front_back_by_loop_direction(probs, p);
  auto at = [&](int i, PanelLabel l) { return out[i][static_cast<int>(l)].item<float>(); };
  // Counter-clockwise: a front piece.
  EXPECT_NEAR(at(0, PanelLabel::kFrontBodice), 0.8f, 1e-6);
  EXPECT_EQ(at(0, PanelLabel::kBackBodice), 0.0f);
  EXPECT_NEAR(at(0, PanelLabel::kLeftFrontPants), 0.1f, 1e-6);
  EXPECT_EQ(at(0, PanelLabel::kLeftBackPants), 0.0f);
  // Clockwise: a back piece.
  EXPECT_NEAR(at(1, PanelLabel::kBackBodice), 0.8f, 1e-6);
  EXPECT_EQ(at(1, PanelLabel::kFrontBodice), 0.0f);
  EXPECT_NEAR(at(1, PanelLabel::kLeftBackPants), 0.1f, 1e-6);
  // Skirts untouched; rows still sum to 1; the input unchanged.
  EXPECT_NEAR(at(1, PanelLabel::kFrontSkirt), 0.1f, 1e-6);
  EXPECT_NEAR(out.sum(1)[1].item<float>(), 1.0f, 1e-6);
  EXPECT_NEAR(probs[0][static_cast<int>(PanelLabel::kBackBodice)].item<float>(), 0.5f, 1e-6);
  EXPECT_THROW(front_back_by_loop_direction(torch::zeros({3, kNumLabels}), p), Error);
}

TEST(LoopsFollowGarmentCode, OnlyGarmentCodeFilesWithLoopsBothWays) {
  namespace tp = testing_patterns;
  Pattern p;
  p.panels = {tp::rect("front", 0, 0, 10, 10), tp::rect("back", 0, 0, 10, 10, /*clockwise=*/true)};
  EXPECT_TRUE(loops_follow_garmentcode(p));
  p.garmentcode_loops = false;  // DXF, SVG, the 2021 dialect
  EXPECT_FALSE(loops_follow_garmentcode(p));
  Pattern svg = p;
  svg.extra["properties"]["source_format"] = "SVG";
  EXPECT_FALSE(loops_tell_mirroring(svg));
  svg.extra["properties"]["source_format"] = "DXF-AAMA";
  EXPECT_FALSE(loops_tell_mirroring(svg));
  EXPECT_TRUE(loops_tell_mirroring(p));
  Pattern one_way;
  one_way.panels = {tp::rect("front", 0, 0, 10, 10), tp::rect("back", 0, 0, 10, 10)};
  EXPECT_FALSE(loops_follow_garmentcode(one_way));
}

// Fronts must run counter-clockwise and backs clockwise (GarmentCode draws backs mirrored): the
// pieces that run the other way are the ones to mirror. Trouser pieces go by area (the larger are
// the backs) when it splits them, whatever stage 1 says; pieces stage 1 is unsure of stay.
TEST(PiecesToMirror, FrontsCounterClockwiseBacksClockwiseTrousersByArea) {
  namespace tp = testing_patterns;
  using L = PanelLabel;
  Pattern p;
  p.panels = {tp::rect("front", 0, 0, 20, 30),                         // ccw front: stays
              tp::rect("back", 0, 0, 20, 30),                          // ccw back: mirrored
              tp::rect("back_cw", 0, 0, 20, 30, /*clockwise=*/true),   // cw back: stays
              tp::rect("leg_f", 0, 0, 20, 90),                         // ccw, smaller: a front, stays
              tp::rect("leg_b", 0, 0, 25, 90),                         // ccw, larger: a back, mirrored
              tp::rect("unsure", 0, 0, 20, 30)};
  torch::Tensor probs = torch::zeros({6, kNumLabels});
  auto set = [&](int i, L l, float v) { probs[i][static_cast<int>(l)] = v; };
  set(0, L::kFrontBodice, 0.9f);
  set(1, L::kBackBodice, 0.9f);
  set(2, L::kBackBodice, 0.9f);
  set(3, L::kLeftBackPants, 0.9f);   // stage 1 says back; the area says front
  set(4, L::kLeftFrontPants, 0.9f);  // stage 1 says front; the area says back
  set(5, L::kBackBodice, 0.4f);      // below 0.5
  EXPECT_EQ(pieces_to_mirror(p, probs), (std::vector<int>{1, 4}));
  // Loops that tell nothing (SVG, converted DXF): every back is mirrored, whatever its loop.
  EXPECT_EQ(pieces_to_mirror(p, probs, 0.5, /*by_loops=*/false), (std::vector<int>{1, 2, 4}));
  // Trouser pieces of one size: stage 1 decides.
  p.panels[4] = tp::rect("leg_b", 0, 0, 20, 90);
  EXPECT_EQ(pieces_to_mirror(p, probs), (std::vector<int>{1, 3}));
  EXPECT_THROW(pieces_to_mirror(p, torch::zeros({2, kNumLabels})), Error);
}

// After the torsos: a sleeve half, collar or waistband takes the loop direction of the torso or
// trouser piece it shares its longest seam with; short seams, seams among followers and pieces
// of other labels decide nothing.
TEST(PiecesToMirrorBySeams, FollowersRunAsTheTorsoTheyAreSewnTo) {
  namespace tp = testing_patterns;
  using L = PanelLabel;
  Pattern p;
  p.panels = {tp::rect("back", 0, 0, 20, 30, /*clockwise=*/true),  // 0 seed, cw
              tp::rect("front", 0, 0, 20, 30),                       // 1 seed, ccw
              tp::rect("sleeve_b", 0, 0, 20, 30),                    // 2 ccw, sewn mostly to the back: mirrored
              tp::rect("sleeve_f", 0, 0, 20, 30),                    // 3 ccw, sewn to the front: stays
              tp::rect("collar", 0, 0, 20, 5, /*clockwise=*/true),   // 4 cw, sewn 3 cm to the front: too short
              tp::rect("skirt", 0, 0, 20, 30)};                      // 5 not a follower
  const std::vector<int> labels = {static_cast<int>(L::kBackBodice), static_cast<int>(L::kFrontBodice),
                                   static_cast<int>(L::kLeftSleeve), static_cast<int>(L::kLeftSleeve),
                                   static_cast<int>(L::kCollar), static_cast<int>(L::kBackSkirt)};
  auto seam = [](int a, int b, double len) {
    Seam s;
    s.panel_a = a;
    s.panel_b = b;
    s.a.length_cm = s.b.length_cm = len;
    return s;
  };
  const std::vector<Seam> seams = {seam(2, 0, 20), seam(1, 2, 8), seam(3, 1, 20), seam(2, 3, 30),
                                   seam(4, 1, 3),  seam(5, 0, 30)};
  EXPECT_EQ(pieces_to_mirror_by_seams(p, labels, seams), (std::vector<int>{2}));
  // Loops that tell nothing: a follower is mirrored when its torso was (here the back, 0).
  const std::vector<bool> mirrored = {true, false, false, false, false, false};
  EXPECT_EQ(pieces_to_mirror_by_seams(p, labels, seams, 5.0, mirrored), (std::vector<int>{2}));
  const std::vector<bool> none(6, false);
  EXPECT_TRUE(pieces_to_mirror_by_seams(p, labels, seams, 5.0, none).empty());
  EXPECT_THROW(pieces_to_mirror_by_seams(p, {0, 1}, seams), Error);
}

TEST(AssignInterchangeable, LoopDirectionsPickTheCopy) {
  // The same two halves and four cuffs with loop directions: half 0 and cuffs 3, 5 clockwise (as
  // GarmentCode draws back pieces), half 1 and cuffs 2, 4 counter-clockwise. Each half (equal
  // claims: half 0 first) takes the first free cuff drawn its own way.
  auto ev = cuff_claims(2, 4, false);
  const std::vector<int> group = {0, 1, 2, 2, 2, 2};
  const std::vector<bool> clockwise = {true, false, false, true, false, true};
  EXPECT_EQ(assign_interchangeable(ev, group, 0.2, {}, 0, 0.5, clockwise), 6);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_TRUE(has_pair(ev, 0, 3));  // the first clockwise cuff, not cuff 2
  EXPECT_TRUE(has_pair(ev, 1, 2));
  // Without directions: the first copies, as before.
  auto plain = cuff_claims(2, 4, false);
  EXPECT_EQ(assign_interchangeable(plain, group, 0.2, {}, 0, 0.5, {}), 6);
  EXPECT_TRUE(has_pair(plain, 0, 2));
  EXPECT_TRUE(has_pair(plain, 1, 3));
}

TEST(AssignInterchangeable, CopiesFormTubesWhereTheirPartnersAreLinked) {
  // Two sleeves of two halves each (0–1 and 2–3 sewn: p 0.9), four equal cuffs (4–7) that all claim
  // each other's sides. Each half gets a cuff, and only the cuffs of one sleeve stay paired.
  auto ev = cuff_claims(4, 4, true);
  const std::vector<int> group = {0, 1, 2, 3, 4, 4, 4, 4};
  std::vector<std::vector<double>> conn(8, std::vector<double>(8, 0.1));
  conn[0][1] = conn[1][0] = conn[2][3] = conn[3][2] = 0.9;
  EXPECT_EQ(assign_interchangeable(ev, group, 0.2, conn, 0, 0.7), 12 + 4);
  ASSERT_EQ(ev.size(), 6u);
  for (int h = 0; h < 4; ++h) EXPECT_TRUE(has_pair(ev, h, 4 + h)) << h;
  EXPECT_TRUE(has_pair(ev, 4, 5));
  EXPECT_TRUE(has_pair(ev, 6, 7));
  EXPECT_FALSE(has_pair(ev, 4, 6));
  EXPECT_FALSE(has_pair(ev, 5, 7));
  // Without links (all halves unrelated) the in-group pairs stay undecided.
  auto loose = cuff_claims(4, 4, true);
  const std::vector<std::vector<double>> none(8, std::vector<double>(8, 0.1));
  EXPECT_EQ(assign_interchangeable(loose, group, 0.2, none, 0, 0.7), 12);
  EXPECT_EQ(loose.size(), 4u + 6u);
}

TEST(AssignInterchangeable, TubesOfOppositelyDrawnCopiesTakeTheCopysWholeBelief) {
  // As above, with stage 1 spreading each cuff's one tube partner over its three copies (p 0.5
  // each). Raised, each kept tube takes 1 − 0.5³; the decided cuffs' other in-group pairs go.
  const std::vector<int> group = {0, 1, 2, 3, 4, 4, 4, 4};
  std::vector<std::vector<double>> conn(8, std::vector<double>(8, 0.1));
  conn[0][1] = conn[1][0] = conn[2][3] = conn[3][2] = 0.9;
  for (int c = 4; c < 8; ++c)
    for (int d = 4; d < 8; ++d)
      if (c != d) conn[c][d] = 0.5;
  // Halves and cuffs alternate clockwise / counter-clockwise: each tube joins a cuff of each way.
  const std::vector<bool> clockwise = {true, false, true, false, true, false, true, false};
  auto ev = cuff_claims(4, 4, true);
  assign_interchangeable(ev, group, 0.2, conn, 0, 0.7, clockwise, true);
  ASSERT_EQ(ev.size(), 6u);
  EXPECT_NEAR(probability_of(ev, 4, 5), 0.875, 1e-9);
  EXPECT_NEAR(probability_of(ev, 6, 7), 0.875, 1e-9);
  EXPECT_NEAR(probability_of(ev, 0, 4), 0.9, 1e-9);  // other pairs unchanged
  // Not raised: without the option; where the tube's copies are drawn the same way; where a
  // cuff's strongest partner is not clear.
  auto plain = cuff_claims(4, 4, true);
  assign_interchangeable(plain, group, 0.2, conn, 0, 0.7, clockwise, false);
  EXPECT_NEAR(probability_of(plain, 4, 5), 0.6, 1e-9);
  auto same_way = cuff_claims(4, 4, true);
  assign_interchangeable(same_way, group, 0.2, conn, 0, 0.7, std::vector<bool>(8, true), true);
  for (const auto& e : same_way)
    if (e.panel_a >= 4 && e.panel_b >= 4) EXPECT_NEAR(e.pair_probability, 0.6, 1e-9);
  auto unclear = cuff_claims(4, 4, true);  // cuff 4 also read as sewn to a ninth piece, nearly as likely
  unclear.push_back({4, 8, reading({0, 0, 0, 0, 0, 0, 0, 0, 0, 0.5f}), reading({0, 0, 0, 0, 0, 0, 0, 0, 0, 0.5f}), 0.88});
  std::vector<int> group9 = group;
  group9.push_back(5);
  std::vector<std::vector<double>> conn9(9, std::vector<double>(9, 0.1));
  for (int c = 0; c < 8; ++c)
    for (int d = 0; d < 8; ++d) conn9[c][d] = conn[c][d];
  std::vector<bool> clockwise9 = clockwise;
  clockwise9.push_back(true);
  assign_interchangeable(unclear, group9, 0.2, conn9, 0, 0.7, clockwise9, true);
  EXPECT_NEAR(probability_of(unclear, 4, 5), 0.6, 1e-9);
}

TEST(AssignInterchangeable, TubesOfCopiesOnTubesOfCopies) {
  // Two trouser legs of two halves (0–1, 2–3: p 0.9), four equal cuffs (4–7) on them and four equal
  // cuff skirts (8–11) on the cuffs; every pair of copies claims the other's sides. Readings of 15
  // samples: a cuff's top 0–4 (to a half), sides 5–9, bottom 10–14 (to a skirt's top 0–4). Stage 1
  // rates every pair of cuffs alike and high (0.8), skirts 0.5; a cuff's skirt nearly as likely
  // as its half (0.88 against 0.9). Halves, cuffs and skirts alternate clockwise and
  // counter-clockwise, so each half takes the cuff drawn its way, and each cuff the skirt.
  auto r = [](int from, int to, float v) {
    std::vector<float> p(15, 0.0f);
    for (int k = from; k < to; ++k) p[static_cast<size_t>(k)] = v;
    return reading(p);
  };
  auto claims = [&]() {
    std::vector<PairEvidence> ev;
    for (int h = 0; h < 4; ++h)
      for (int c = 4; c < 8; ++c) ev.push_back({h, c, r(0, 5, 0.8f), r(0, 5, 0.8f), 0.9});
    for (int c = 4; c < 8; ++c)
      for (int d = c + 1; d < 8; ++d) ev.push_back({c, d, r(5, 10, 0.6f), r(5, 10, 0.6f), 0.6});
    for (int c = 4; c < 8; ++c)
      for (int k = 8; k < 12; ++k) ev.push_back({c, k, r(10, 15, 0.8f), r(0, 5, 0.8f), 0.88});
    for (int k = 8; k < 12; ++k)
      for (int l = k + 1; l < 12; ++l) ev.push_back({k, l, r(5, 10, 0.6f), r(5, 10, 0.6f), 0.5});
    return ev;
  };
  const std::vector<int> group = {0, 1, 2, 3, 4, 4, 4, 4, 5, 5, 5, 5};
  std::vector<std::vector<double>> conn(12, std::vector<double>(12, 0.1));
  conn[0][1] = conn[1][0] = conn[2][3] = conn[3][2] = 0.9;
  for (int c = 4; c < 12; ++c)
    for (int d = 4; d < 12; ++d)
      if (c != d && group[static_cast<size_t>(c)] == group[static_cast<size_t>(d)]) conn[c][d] = c < 8 ? 0.8 : 0.5;
  std::vector<bool> clockwise;
  for (int i = 0; i < 12; ++i) clockwise.push_back(i % 2 == 0);
  auto ev = claims();
  assign_interchangeable(ev, group, 0.2, conn, 0, 0.7, clockwise, true, false, true);
  for (int h = 0; h < 4; ++h) EXPECT_TRUE(has_pair(ev, h, 4 + h)) << h;
  for (int c = 4; c < 8; ++c) EXPECT_TRUE(has_pair(ev, c, c + 4)) << c;
  // The skirts' tubes follow the cuffs' tubes, not stage 1's rating of two cuffs; the cuffs'
  // tubes, whose strongest partner is not clear (0.9 against 0.88), are raised for being sewn to
  // the skirts' tubes: 1 − 0.2³.
  EXPECT_NEAR(probability_of(ev, 4, 5), 1 - 0.2 * 0.2 * 0.2, 1e-9);
  EXPECT_NEAR(probability_of(ev, 6, 7), 1 - 0.2 * 0.2 * 0.2, 1e-9);
  EXPECT_TRUE(has_pair(ev, 8, 9));
  EXPECT_TRUE(has_pair(ev, 10, 11));
  for (auto [a, b] : {std::make_pair(4, 6), std::make_pair(4, 7), std::make_pair(5, 6), std::make_pair(5, 7),
                      std::make_pair(8, 10), std::make_pair(8, 11), std::make_pair(9, 10), std::make_pair(9, 11)})
    EXPECT_FALSE(has_pair(ev, a, b)) << a << "-" << b;
  // Without chained tubes, two cuffs rated 0.8 link any two skirts, and the cuffs' tubes keep
  // their own probability.
  auto plain = claims();
  assign_interchangeable(plain, group, 0.2, conn, 0, 0.7, clockwise, true, false, false);
  EXPECT_TRUE(has_pair(plain, 8, 10));
  EXPECT_NEAR(probability_of(plain, 4, 5), 0.6, 1e-9);
}

TEST(EdgeLengths, StretchesBetweenCornersAroundTheLoop) {
  const auto lengths = edge_lengths({{30, 0, 10}, {}}, {50, 20});
  ASSERT_EQ(lengths.size(), 2u);
  EXPECT_EQ(lengths[0], (std::vector<double>{10, 20, 20}));  // 0–10, 10–30, 30–50 (wrapping)
  EXPECT_TRUE(lengths[1].empty());
}

TEST(BelieveCollarsByEdgeLength, CollarAndBodiceWithAnEqualEdge) {
  // Panels: 0 collar, 1 front bodice, 2 back bodice, 3 sleeve. The collar's 35.45 cm edge matches
  // the front's (within 0.2 cm), not the back's 22.9 cm; a sleeve is never raised.
  const int collar = static_cast<int>(PanelLabel::kCollar), front = static_cast<int>(PanelLabel::kFrontBodice),
            back = static_cast<int>(PanelLabel::kBackBodice), sleeve = static_cast<int>(PanelLabel::kLeftSleeve);
  const std::vector<int> labels = {collar, front, back, sleeve};
  const std::vector<std::vector<double>> lengths = {{4, 35.45, 4, 35.3}, {35.6, 60, 20}, {22.9, 50}, {35.45, 30}};
  auto ev = std::vector<PairEvidence>{{0, 1, reading({0}), reading({0}), 0.25},
                                      {0, 2, reading({0}), reading({0}), 0.52},
                                      {0, 3, reading({0}), reading({0}), 0.3},
                                      {1, 0, reading({0}), reading({0}), 0.9}};
  EXPECT_EQ(believe_collars_by_edge_length(ev, labels, lengths, 0.7), 1);
  EXPECT_DOUBLE_EQ(ev[0].pair_probability, 0.7);
  EXPECT_DOUBLE_EQ(ev[1].pair_probability, 0.52);  // no equal edge
  EXPECT_DOUBLE_EQ(ev[2].pair_probability, 0.3);   // not a bodice
  EXPECT_DOUBLE_EQ(ev[3].pair_probability, 0.9);   // already believed more
  // Edges under min_cm do not count: the collar's 4 cm ends against a 4 cm edge.
  auto short_edges = std::vector<PairEvidence>{{0, 2, reading({0}), reading({0}), 0.2}};
  EXPECT_EQ(believe_collars_by_edge_length(short_edges, labels, {{4, 10}, {}, {4, 50}, {}}, 0.7), 0);
}

// `k` identical 10 × 30 rectangles (loop of 80 cm from the bottom-left corner, counter-clockwise:
// bottom [0, 10), right [10, 40), top [40, 50), left [50, 80)), sampled every cm; every in-group
// pair reads 0.4 on both long sides of both panels. Panel k is another piece sewn to panel 0.
struct RingCase {
  Pattern pattern;
  std::vector<Boundary> boundaries;
  std::vector<PairEvidence> evidence;
  std::vector<int> group;
  std::vector<std::vector<double>> connectivity;
};

RingCase ring_case(int k) {
  namespace tp = testing_patterns;
  RingCase c;
  for (int i = 0; i < k; ++i) c.pattern.panels.push_back(tp::rect("g" + std::to_string(i), 0, 0, 10, 30));
  c.pattern.panels.push_back(tp::rect("other", 0, 0, 20, 20));
  c.boundaries = make_boundaries(c.pattern);
  c.group.assign(static_cast<size_t>(k), 0);
  c.group.push_back(1);
  c.connectivity.assign(static_cast<size_t>(k + 1), std::vector<double>(static_cast<size_t>(k + 1), 0.3));
  auto sides = [](int from1, int to1, int from2, int to2) {
    std::vector<float> p(80, 0.0f);
    for (int x = from1; x < to1; ++x) p[static_cast<size_t>(x)] = 0.4f;
    for (int x = from2; x < to2; ++x) p[static_cast<size_t>(x)] = 0.4f;
    return reading(p);
  };
  for (int a = 0; a < k; ++a)
    for (int b = a + 1; b < k; ++b) {
      PairEvidence e;
      e.panel_a = a, e.panel_b = b, e.pair_probability = 0.3;
      e.a = sides(11, 39, 51, 79);
      e.b = sides(11, 39, 51, 79);
      c.evidence.push_back(e);
    }
  PairEvidence other;
  other.panel_a = 0, other.panel_b = k, other.pair_probability = 0.9;
  other.a = sides(0, 10, 0, 0);
  other.b = reading(std::vector<float>(80, 0.9f));
  c.evidence.push_back(other);
  return c;
}

TEST(RingInterchangeable, IdenticalGoresBecomeOneRing) {
  RingCase c = ring_case(5);
  ASSERT_EQ(ring_interchangeable(c.evidence, c.group, c.boundaries, c.connectivity, 0.2, 2.0), 1);
  ASSERT_EQ(c.evidence.size(), 6u);  // the other pair and five ring pairs
  EXPECT_EQ(c.evidence[0].panel_b, 5);
  auto lit = [](const BoundaryEvidence& e, int from, int to) {  // exactly [from, to) on
    for (int x = 0; x < 80; ++x)
      if ((e.prob[static_cast<size_t>(x)] > 0) != (x >= from && x < to)) return false;
    return true;
  };
  const float value = 1.0f - 0.6f * 0.6f * 0.6f * 0.6f;  // four in-group readings of 0.4 per panel
  const double probability = 1.0 - std::pow(0.7, 10 * 2.0 / 5);
  for (int i = 0; i < 5; ++i) {
    const PairEvidence& e = c.evidence[static_cast<size_t>(i + 1)];
    const int u = i, v = (i + 1) % 5;  // u's right side with v's left side
    EXPECT_EQ(e.panel_a, std::min(u, v));
    EXPECT_EQ(e.panel_b, std::max(u, v));
    const BoundaryEvidence& right = u < v ? e.a : e.b;
    const BoundaryEvidence& left = u < v ? e.b : e.a;
    EXPECT_TRUE(lit(right, 11, 39)) << i;
    EXPECT_TRUE(lit(left, 51, 79)) << i;
    EXPECT_NEAR(right.prob[20], value, 1e-6);
    EXPECT_NEAR(e.pair_probability, probability, 1e-9);
  }
  // The ring sews every gore's two sides once each.
  const ReconstructOptions ro = PredictorOptions().reconstruct;
  const ReconstructResult rec = reconstruct_seams(c.pattern, c.boundaries, c.evidence, ro);
  int ring_seams = 0;
  for (const Seam& s : rec.seams) ring_seams += s.panel_a < 5 && s.panel_b < 5;
  EXPECT_EQ(ring_seams, 5);
}

TEST(RingInterchangeable, LeavesSmallGroupsAndOtherShapesAlone) {
  {  // four identical panels: below min_members (cuffs come in fours and are two tubes)
    RingCase c = ring_case(4);
    const size_t before = c.evidence.size();
    EXPECT_EQ(ring_interchangeable(c.evidence, c.group, c.boundaries, c.connectivity, 0.2, 2.0), 0);
    EXPECT_EQ(c.evidence.size(), before);
    EXPECT_EQ(ring_interchangeable(c.evidence, c.group, c.boundaries, c.connectivity, 0.2, 2.0, 4), 1);
  }
  {  // a member whose in-group maps show a third run (on the top edge)
    RingCase c = ring_case(5);
    for (int x = 41; x < 49; ++x) c.evidence[0].a.prob[static_cast<size_t>(x)] = 0.5f;
    const size_t before = c.evidence.size();
    EXPECT_EQ(ring_interchangeable(c.evidence, c.group, c.boundaries, c.connectivity, 0.2, 2.0), 0);
    EXPECT_EQ(c.evidence.size(), before);
  }
  {  // mismatched inputs are an error
    RingCase c = ring_case(5);
    c.group.pop_back();
    EXPECT_THROW(ring_interchangeable(c.evidence, c.group, c.boundaries, c.connectivity, 0.2, 2.0), Error);
  }
}

// Five gores of ring_case with a waistband (50 × 5, loop of 110 cm: bottom [0, 50), right [50, 55),
// top [55, 105), left [105, 110)) in place of the other piece: every gore–band pair reads 0.5 on
// the gore's top [41, 49] and on the band's bottom, lit only on [band_from, band_to] (the seam net
// cannot tell which gore takes which part).
RingCase band_case(int band_from, int band_to) {
  namespace tp = testing_patterns;
  RingCase c = ring_case(5);
  c.pattern.panels.back() = tp::rect("band", 0, 40, 50, 5);
  c.boundaries = make_boundaries(c.pattern);
  c.evidence.pop_back();
  for (int g = 0; g < 5; ++g) {
    PairEvidence e;
    e.panel_a = g, e.panel_b = 5, e.pair_probability = 0.3;
    std::vector<float> top(80, 0.0f), bottom(110, 0.0f);
    for (int x = 41; x <= 49; ++x) top[static_cast<size_t>(x)] = 0.5f;
    for (int x = band_from; x <= band_to; ++x) bottom[static_cast<size_t>(x)] = 0.5f;
    e.a = reading(top);
    e.b = reading(bottom);
    c.evidence.push_back(e);
  }
  return c;
}

TEST(ShareRingPartners, TheBandIsSharedOutAlongTheRing) {
  RingCase c = band_case(10, 40);
  std::vector<InterchangeableRing> rings;
  ASSERT_EQ(ring_interchangeable(c.evidence, c.group, c.boundaries, c.connectivity, 0.2, 2.0, 5, &rings), 1);
  ASSERT_EQ(rings.size(), 1u);
  EXPECT_EQ(rings[0].members, (std::vector<int>{0, 1, 2, 3, 4}));
  const auto corners = real_vertices(raster::canonicalise(c.pattern), 20.0);
  ASSERT_EQ(share_ring_partners(c.evidence, rings, c.boundaries, c.connectivity, corners, 0.2, 2.0), 1);
  // Gore g's right side meets gore g + 1's left; its top runs right to left, the band's bottom left
  // to right: along the band the gores come 0, 1, …, 4, each on a fifth of the whole bottom edge
  // (grown from the lit [10, 40] to the corners 0 and 50).
  int band_pairs = 0;
  std::vector<int> covered(110, 0);
  for (const PairEvidence& e : c.evidence) {
    if (e.panel_b != 5) continue;
    ++band_pairs;
    EXPECT_NEAR(e.pair_probability, 1 - std::pow(0.7, 5), 1e-9);
    int lo = 200, hi = -1;
    for (int x = 0; x < 110; ++x)
      if (e.b.prob[static_cast<size_t>(x)] > 0) {
        lo = std::min(lo, x), hi = std::max(hi, x);
        ++covered[static_cast<size_t>(x)];
      }
    EXPECT_NEAR(0.5 * (lo + hi), 10 * e.panel_a + 5, 1.5) << "gore " << e.panel_a;
    for (int x = 41; x <= 49; ++x) EXPECT_GT(e.a.prob[static_cast<size_t>(x)], 0) << "gore " << e.panel_a;
  }
  EXPECT_EQ(band_pairs, 5);
  for (int x = 0; x <= 50; ++x) EXPECT_EQ(covered[static_cast<size_t>(x)], 1) << x;
  for (int x = 51; x < 110; ++x) EXPECT_EQ(covered[static_cast<size_t>(x)], 0) << x;
  // Reconstruction sews each gore's top to its own stretch of the band.
  const ReconstructResult rec = reconstruct_seams(c.pattern, c.boundaries, c.evidence, PredictorOptions().reconstruct);
  std::set<int> on_band;
  for (const Seam& s : rec.seams)
    if (s.panel_b == 5) {
      on_band.insert(s.panel_a);
      EXPECT_NEAR(s.b.start_cm, 10 * s.panel_a, 2.0);
      EXPECT_NEAR(s.b.length_cm, 10, 3.0);
      EXPECT_TRUE(s.reversed);
    }
  EXPECT_EQ(on_band.size(), 5u);
}

TEST(ShareRingPartners, LeavesPartnersWhoseLengthDoesNotMatch) {
  // The band lit on [20, 24] only: grown by at most its own length it stays far shorter than the
  // gores' tops together, so sharing would misplace every gore.
  RingCase c = band_case(20, 24);
  std::vector<InterchangeableRing> rings;
  ASSERT_EQ(ring_interchangeable(c.evidence, c.group, c.boundaries, c.connectivity, 0.2, 2.0, 5, &rings), 1);
  const auto before = c.evidence;
  EXPECT_EQ(share_ring_partners(c.evidence, rings, c.boundaries, c.connectivity,
                                real_vertices(raster::canonicalise(c.pattern), 20.0), 0.2, 2.0),
            0);
  ASSERT_EQ(c.evidence.size(), before.size());
  for (size_t k = 0; k < before.size(); ++k) EXPECT_EQ(c.evidence[k].b.prob, before[k].b.prob);
  // No rings, nothing to share.
  EXPECT_EQ(share_ring_partners(c.evidence, {}, c.boundaries, c.connectivity, {}, 0.2, 2.0), 0);
}

TEST(ShareRingPartners, StepsOverTheDartsInAPartnersWaist) {
  // The band's bottom lit on [0, 20] and [30, 50] only, the 8 samples between them lit by the
  // band's own self-pair map (a dart, as in a bodice's bottom edge): the two runs are one waist
  // of 42 samples for the five gores; the dart's stretch goes to none of them.
  auto make = [](bool dart) {
    RingCase c = band_case(0, 50);
    std::vector<float> self(110, 0.0f);
    for (int g = 0; g < 5; ++g)
      for (int x = 21; x <= 29; ++x) c.evidence[c.evidence.size() - 5 + g].b.prob[static_cast<size_t>(x)] = 0;
    for (int x = 21; x <= 29; ++x) self[static_cast<size_t>(x)] = 0.9f;
    if (dart) c.evidence.push_back({5, 5, reading(self), {}, 1.0});
    return c;
  };
  const auto corners_of = [](const RingCase& c) { return real_vertices(raster::canonicalise(c.pattern), 20.0); };
  RingCase c = make(true);
  std::vector<InterchangeableRing> rings;
  ASSERT_EQ(ring_interchangeable(c.evidence, c.group, c.boundaries, c.connectivity, 0.2, 2.0, 5, &rings), 1);
  ASSERT_EQ(share_ring_partners(c.evidence, rings, c.boundaries, c.connectivity, corners_of(c), 0.2, 2.0), 1);
  std::vector<int> covered(110, 0);
  int band_pairs = 0;
  for (const PairEvidence& e : c.evidence) {
    if (e.panel_a == 5 || e.panel_b != 5) continue;
    ++band_pairs;
    for (int x = 0; x < 110; ++x) covered[static_cast<size_t>(x)] += e.b.prob[static_cast<size_t>(x)] > 0;
  }
  EXPECT_EQ(band_pairs, 5);
  for (int x = 0; x < 110; ++x) EXPECT_EQ(covered[static_cast<size_t>(x)], (x <= 20 || (x >= 30 && x <= 50)) ? 1 : 0) << x;

  // Without the dart's map, or with stepping over darts off, the longest run alone is too short.
  for (bool dart : {false, true}) {
    RingCase d = make(dart);
    std::vector<InterchangeableRing> r;
    ASSERT_EQ(ring_interchangeable(d.evidence, d.group, d.boundaries, d.connectivity, 0.2, 2.0, 5, &r), 1);
    EXPECT_EQ(share_ring_partners(d.evidence, r, d.boundaries, d.connectivity, corners_of(d), 0.2, 2.0, 1.6, 3.0,
                                  /*step_over_darts=*/!dart),
              0)
        << dart;
  }
}

TEST(ShareRingPartners, ThePathStartsAtASideSeamNotBetweenTwins) {
  namespace tp = testing_patterns;
  // The five gores of ring_case under three partners, every gore–partner pair reading 0.5 on the
  // gore's top and on the partner's bottom: front halves A (21 × 9) and A' (22 × 8, the same loop
  // length: A's mirror twin) and a back B (11 × 9). The partners' own pairs link A's run end to
  // A''s start, A''s end to B's start and B's end to A's start: along the waist A, A', B.
  RingCase c = ring_case(5);
  c.pattern.panels.back() = tp::rect("a", 0, 0, 21, 9);
  c.pattern.panels.push_back(tp::rect("a2", 0, 0, 22, 8));
  c.pattern.panels.push_back(tp::rect("b", 0, 0, 11, 9));
  c.boundaries = make_boundaries(c.pattern);
  c.group = {0, 0, 0, 0, 0, 1, 2, 3};
  c.connectivity.assign(8, std::vector<double>(8, 0.3));
  c.evidence.pop_back();
  const int a = 5, a2 = 6, b = 7;
  const std::map<int, int> loop = {{a, 60}, {a2, 60}, {b, 40}}, bottom = {{a, 21}, {a2, 22}, {b, 11}};
  for (int g = 0; g < 5; ++g)
    for (int q : {a, a2, b}) {
      std::vector<float> top(80, 0.0f), under(static_cast<size_t>(loop.at(q)), 0.0f);
      for (int x = 41; x <= 49; ++x) top[static_cast<size_t>(x)] = 0.5f;
      for (int x = 0; x < bottom.at(q); ++x) under[static_cast<size_t>(x)] = 0.5f;
      c.evidence.push_back({g, q, reading(top), reading(under), 0.3});
    }
  auto link = [&](int x, int y) {  // x's run end meets y's run start
    std::vector<float> px(static_cast<size_t>(loop.at(x)), 0.0f), py(static_cast<size_t>(loop.at(y)), 0.0f);
    for (int d = -1; d <= 2; ++d) px[static_cast<size_t>(bottom.at(x) + d)] = 0.9f;
    for (int d = -2; d <= 1; ++d) py[static_cast<size_t>((d + loop.at(y)) % loop.at(y))] = 0.9f;
    if (x < y) c.evidence.push_back({x, y, reading(px), reading(py), 0.9});
    else c.evidence.push_back({y, x, reading(py), reading(px), 0.9});
  };
  link(a, a2);
  link(a2, b);
  link(b, a);
  std::vector<InterchangeableRing> rings;
  ASSERT_EQ(ring_interchangeable(c.evidence, c.group, c.boundaries, c.connectivity, 0.2, 2.0, 5, &rings), 1);
  ASSERT_EQ(share_ring_partners(c.evidence, rings, c.boundaries, c.connectivity,
                                real_vertices(raster::canonicalise(c.pattern), 20.0), 0.2, 2.0),
            1);
  // A' lights the longest run, but it follows its twin: the first member starts where A's run
  // starts (the side seam after B), not at A''s (the centre front after A).
  bool first_on_a = false;
  for (const PairEvidence& e : c.evidence) {
    if (e.panel_a == 0 && e.panel_b == a) first_on_a = e.b.prob[1] > 0;
    if (e.panel_a == 0 && e.panel_b == a2) EXPECT_EQ(e.b.prob[1], 0.0f);
  }
  EXPECT_TRUE(first_on_a);
}

// Twin claims. P (20 × 30) has its bottom edge [0, 20] claimed by two pairs: with Q1 (20 × 10), whose
// top edge [30, 50] is 20 cm long, and with Q2, whose top edge is `q2_width` long. Both readings are
// sampled every ½ cm and read 0.9 on the claimed stretch.
struct TwinCase {
  Pattern pattern;
  std::vector<Boundary> boundaries;
  std::vector<PairEvidence> evidence;
  std::vector<double> perimeter, area;
  std::vector<std::vector<double>> vertices;
};

BoundaryEvidence stretch(double loop, double from, double to) {
  BoundaryEvidence e;
  for (double x = 0; x < loop - 1e-9; x += 0.5) {
    e.position_cm.push_back(x);
    e.prob.push_back(x >= from - 1e-9 && x <= to + 1e-9 ? 0.9f : 0.0f);
  }
  return e;
}

TwinCase twin_case(double q2_width, double p_from = 0, double p_to = 20) {
  namespace tp = testing_patterns;
  TwinCase c;
  c.pattern.panels = {tp::rect("p", 0, 0, 20, 30), tp::rect("q1", 0, 0, 20, 10), tp::rect("q2", 0, 0, q2_width, 10)};
  c.boundaries = make_boundaries(c.pattern);
  c.vertices = real_vertices(raster::canonicalise(c.pattern), 3.0);
  c.perimeter = {100, 60, 20 + 2 * q2_width};
  c.area = {600, 200, 10 * q2_width};
  for (int q : {1, 2}) {
    PairEvidence e;
    e.panel_a = 0, e.panel_b = q, e.pair_probability = 0.9;
    e.a = stretch(100, q == 1 ? 0 : p_from, q == 1 ? 20 : p_to);
    const double w = q == 1 ? 20 : q2_width;
    e.b = stretch(2 * w + 20, w + 10, 2 * w + 10);  // the top edge
    c.evidence.push_back(e);
  }
  return c;
}

TEST(RealVertices, SplitOnlyVerticesAreNotVertices) {
  namespace tp = testing_patterns;
  Pattern p;
  // A 20 × 30 rectangle whose bottom edge is split at x = 10, counter-clockwise and clockwise.
  p.panels = {tp::polygon("ccw", {{0, 0}, {10, 0}, {20, 0}, {20, 30}, {0, 30}}),
              tp::polygon("cw", {{0, 0}, {0, 30}, {20, 30}, {20, 0}, {10, 0}})};
  const auto v = real_vertices(raster::canonicalise(p), 3.0);
  ASSERT_EQ(v.size(), 2u);
  const std::vector<double> ccw{0, 20, 50, 70}, cw{0, 30, 50, 80};
  ASSERT_EQ(v[0].size(), ccw.size());
  ASSERT_EQ(v[1].size(), cw.size());
  for (size_t k = 0; k < ccw.size(); ++k) {
    EXPECT_NEAR(v[0][k], ccw[k], 1e-9);
    EXPECT_NEAR(v[1][k], cw[k], 1e-9);
  }
}

TEST(RealVertices, TheCornerAtTheLoopStartNextToARoundedBezier) {
  namespace tp = testing_patterns;
  // A 20 × 30 panel whose bottom is a cubic: rounding its control points to the canonical grid
  // makes the canonical loop 1.8e-6 cm shorter than the stored one, and the corner at stored 0
  // (bottom-left) used to be lost in that difference.
  Pattern p;
  const double c = 0.5772157;
  p.panels = {tp::make_panel("p", {Curve::cubic({0, 0}, {7 + c, -3 - c}, {14 - c, 3 + c}, {20, 0}),
                                   Curve::line({20, 0}, {20, 30}), Curve::line({20, 30}, {0, 30}),
                                   Curve::line({0, 30}, {0, 0})})};
  const auto canon = raster::canonicalise(p);
  ASSERT_GT(canon[0].stored_length() - canon[0].length(), 1e-6);
  const auto v = real_vertices(canon, 20.0);
  ASSERT_EQ(v.size(), 1u);
  const double bottom = Boundary(p.panels[0]).edge_length(0);
  const std::vector<double> want{0, bottom, bottom + 30, bottom + 50};
  ASSERT_EQ(v[0].size(), want.size());
  for (size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(v[0][k], want[k], 1e-6);
  // Its edge lengths are the four sides.
  const auto lengths = edge_lengths(v, {Boundary(p.panels[0]).length()});
  ASSERT_EQ(lengths[0].size(), 4u);
  EXPECT_NEAR(lengths[0][0], bottom, 1e-6);
  EXPECT_NEAR(lengths[0][3], 30, 1e-6);
}

TEST(ResolveTwinClaims, DropsTheTwinWhoseSidesDisagreeInLength) {
  TwinCase c = twin_case(20.6);  // 0.6 cm longer: mismatch 0.6 / 20.6 = 0.029 against 0
  const ReconstructOptions ro = PredictorOptions().reconstruct;
  TwinOptions wide;
  wide.margin = 0.03;  // 0.029 is not decisive with this margin
  TwinCase undecided = c;
  EXPECT_EQ(resolve_twin_claims(undecided.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro, wide), 0);
  EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro), 1);
  ASSERT_EQ(c.evidence.size(), 1u);
  EXPECT_EQ(c.evidence[0].panel_b, 1);
}

TEST(ResolveTwinClaims, TheWinnerTakesTheDroppedRivalsPairProbabilityOnAWaistband) {
  // Stage 1 believed the rival (panel 2, 0.6 cm too long) more. Where the claimed panel is a
  // waistband the winner carries the rival's 0.8 as rival_probability, unless
  // winner_takes_probability is off; its own probability stays. Elsewhere nothing changes.
  const ReconstructOptions ro = PredictorOptions().reconstruct;
  const int wb = static_cast<int>(PanelLabel::kWaistband), skirt = static_cast<int>(PanelLabel::kFrontSkirt);
  for (bool band : {true, false})
    for (bool takes : {true, false}) {
      TwinCase c = twin_case(20.6);
      c.evidence[0].pair_probability = 0.5;
      c.evidence[1].pair_probability = 0.8;
      TwinOptions o;
      o.winner_takes_probability = takes;
      const std::vector<int> labels{band ? wb : skirt, skirt, skirt};
      EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro, o, {},
                                    nullptr, labels),
                1);
      ASSERT_EQ(c.evidence.size(), 1u);
      EXPECT_EQ(c.evidence[0].panel_b, 1);
      EXPECT_DOUBLE_EQ(c.evidence[0].pair_probability, 0.5);
      EXPECT_DOUBLE_EQ(c.evidence[0].rival_probability, band && takes ? 0.8 : 0.0);
    }
}

TEST(ResolveTwinClaims, ThePairLeftOverByAWaistbandDecisionPassesTheFloorToo) {
  // Two waistband halves (bottoms 20 and 21 cm) and two skirt pieces (tops 20 and 20.6 cm), each
  // skirt read as sewn to each half. (B1, S1) agree exactly and win on B1 and on S1; (B2, S2),
  // 21 against 20.6, is decided by no competition of its own, and stage 1 gave it 0.3. It is the
  // other half of the decision: it carries the losers' 0.7 and 0.8.
  namespace tp = testing_patterns;
  const ReconstructOptions ro = PredictorOptions().reconstruct;
  for (bool takes : {true, false}) {
    TwinCase c;
    c.pattern.panels = {tp::rect("b1", 0, 0, 20, 5), tp::rect("b2", 0, 0, 21, 5), tp::rect("s1", 0, 0, 20, 30),
                        tp::rect("s2", 0, 0, 20.6, 30)};
    c.boundaries = make_boundaries(c.pattern);
    c.vertices = real_vertices(raster::canonicalise(c.pattern), 3.0);
    c.perimeter = {50, 52, 100, 101.2};
    c.area = {100, 105, 600, 618};
    const double band[2] = {20, 21}, top[2] = {20, 20.6}, p[2][2] = {{0.9, 0.7}, {0.8, 0.3}};
    for (int b = 0; b < 2; ++b)
      for (int k = 0; k < 2; ++k) {
        PairEvidence e;
        e.panel_a = b, e.panel_b = 2 + k, e.pair_probability = p[b][k];
        e.a = stretch(2 * band[b] + 10, 0, band[b]);
        e.b = stretch(2 * top[k] + 60, top[k] + 30, 2 * top[k] + 30);
        c.evidence.push_back(e);
      }
    TwinOptions o;
    o.tolerance = 0.06;
    o.winner_takes_probability = takes;
    const int wb = static_cast<int>(PanelLabel::kWaistband), skirt = static_cast<int>(PanelLabel::kFrontSkirt);
    EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro, o, {},
                                  nullptr, {wb, wb, skirt, skirt}),
              2);
    ASSERT_EQ(c.evidence.size(), 2u);
    for (const PairEvidence& e : c.evidence) {
      if (e.panel_a == 0) {
        EXPECT_EQ(e.panel_b, 2);
        EXPECT_DOUBLE_EQ(e.rival_probability, takes ? 0.7 : 0.0);  // its rival on the waistband
      } else {
        EXPECT_EQ(e.panel_b, 3);
        EXPECT_DOUBLE_EQ(e.pair_probability, 0.3);
        EXPECT_DOUBLE_EQ(e.rival_probability, takes ? 0.8 : 0.0);
      }
    }
  }
}

TEST(ResolveTwinClaims, TwinsDrawnFromOppositeFacesAreDecidedByLoopDirection) {
  // Q1 redrawn clockwise (GarmentCode's back pieces): equal lengths cannot decide, the loop can —
  // P runs counter-clockwise, so Q2 (counter-clockwise) keeps the claim.
  const ReconstructOptions ro = PredictorOptions().reconstruct;
  TwinCase c = twin_case(20.0);
  c.pattern.panels[1] = testing_patterns::rect("q1", 0, 0, 20, 10, /*clockwise=*/true);
  c.boundaries = make_boundaries(c.pattern);
  ASSERT_TRUE(c.boundaries[1].is_clockwise());
  ASSERT_FALSE(c.boundaries[2].is_clockwise());
  TwinCase by_length = c;
  TwinOptions off;
  off.by_loop_direction = false;
  EXPECT_EQ(resolve_twin_claims(by_length.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro, off), 0);
  EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro), 1);
  ASSERT_EQ(c.evidence.size(), 1u);
  EXPECT_EQ(c.evidence[0].panel_b, 2);
  // Loop direction comes before length: Q2 0.6 cm longer still wins.
  TwinCase longer = twin_case(20.6);
  longer.pattern.panels[1] = testing_patterns::rect("q1", 0, 0, 20, 10, /*clockwise=*/true);
  longer.boundaries = make_boundaries(longer.pattern);
  EXPECT_EQ(resolve_twin_claims(longer.evidence, longer.perimeter, longer.area, longer.vertices, longer.pattern,
                                longer.boundaries, ro),
            1);
  ASSERT_EQ(longer.evidence.size(), 1u);
  EXPECT_EQ(longer.evidence[0].panel_b, 2);
}

TEST(ResolveTwinClaims, TheLoserKeepsTheRestOfItsClaimWhenItIsASeamOfItsOwnLength) {
  // Q1 (clockwise) loses P to Q2 by loop direction, but claims [0, 40] of P where Q2 claims
  // [0, 20]: the rest [20, 40] is as long as Q1's own lit top edge (20 cm), so Q1 keeps it — a
  // waistband whose front half the front takes and whose back half only the back claims.
  const ReconstructOptions ro = PredictorOptions().reconstruct;
  auto make = [](double q1_to) {
    TwinCase c = twin_case(20.0);
    c.pattern.panels[1] = testing_patterns::rect("q1", 0, 0, 20, 10, /*clockwise=*/true);
    c.boundaries = make_boundaries(c.pattern);
    c.evidence[0].a = stretch(100, 0, q1_to);
    return c;
  };
  TwinCase c = make(40);
  EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro), 1);
  ASSERT_EQ(c.evidence.size(), 2u);
  const PairEvidence& q1 = c.evidence[0].panel_b == 1 ? c.evidence[0] : c.evidence[1];
  const PairEvidence& q2 = c.evidence[0].panel_b == 1 ? c.evidence[1] : c.evidence[0];
  ASSERT_EQ(q1.panel_b, 1);
  for (size_t k = 0; k < q1.a.prob.size(); ++k) {
    const double x = q1.a.position_cm[k];
    EXPECT_EQ(q1.a.prob[k] >= 0.5f, x > 20 + 1e-9 && x <= 40 + 1e-9) << x;  // Q2's stretch cleared
    EXPECT_EQ(q2.a.prob[k] >= 0.5f, x <= 20 + 1e-9) << x;                    // the winner untouched
  }
  // A rest shorter than remainder_min_cm (4 cm), or one far longer than Q1's own side (60 cm
  // against 20), is no seam of Q1's: the loser is dropped, as without keep_remainder.
  TwinOptions off;
  off.keep_remainder = false;
  for (auto [to, options] : std::vector<std::pair<double, TwinOptions>>{{24, {}}, {80, {}}, {40, off}}) {
    TwinCase d = make(to);
    EXPECT_EQ(resolve_twin_claims(d.evidence, d.perimeter, d.area, d.vertices, d.pattern, d.boundaries, ro, options), 1);
    ASSERT_EQ(d.evidence.size(), 1u) << to;
    EXPECT_EQ(d.evidence[0].panel_b, 2);
  }
}

TEST(ResolveTwinClaims, TwinsSplitAStretchAsLongAsTheirTwoSidesTogether) {
  // Both twins light [0, 40] of P (a one-piece waistband lit whole for a skirt's front and back),
  // each with a 20 cm side of its own: Q2 (the winner by loop direction) keeps 20 cm of it, Q1 the
  // other 20 — the end Q1 reads more strongly.
  const ReconstructOptions ro = PredictorOptions().reconstruct;
  auto make = [] {
    TwinCase c = twin_case(20.0);
    c.pattern.panels[1] = testing_patterns::rect("q1", 0, 0, 20, 10, /*clockwise=*/true);
    c.boundaries = make_boundaries(c.pattern);
    for (PairEvidence& e : c.evidence) {
      e.a = stretch(100, 0, 40);
      if (e.panel_b == 1)
        for (size_t k = 0; k < e.a.prob.size(); ++k)
          if (e.a.position_cm[k] < 20 - 1e-9) e.a.prob[k] = 0.6f;
    }
    return c;
  };
  using L = PanelLabel;
  const std::vector<int> band = {static_cast<int>(L::kWaistband), static_cast<int>(L::kBackSkirt),
                                 static_cast<int>(L::kFrontSkirt)};
  auto resolve = [&](TwinCase& t, const TwinOptions& o, const std::vector<int>& labels,
                     const std::vector<PairEvidence>* context = nullptr) {
    return resolve_twin_claims(t.evidence, t.perimeter, t.area, t.vertices, t.pattern, t.boundaries, ro, o, {},
                               context, labels);
  };
  TwinCase c = make();
  EXPECT_EQ(resolve(c, {}, band), 1);
  ASSERT_EQ(c.evidence.size(), 2u);
  const PairEvidence& q1 = c.evidence[0].panel_b == 1 ? c.evidence[0] : c.evidence[1];
  const PairEvidence& q2 = c.evidence[0].panel_b == 1 ? c.evidence[1] : c.evidence[0];
  double q1_cm = 0, q2_cm = 0;
  for (size_t k = 0; k < q1.a.prob.size(); ++k) {
    const double x = q1.a.position_cm[k];
    EXPECT_FALSE(q1.a.prob[k] >= 0.5f && q2.a.prob[k] >= 0.5f) << x;  // no sample in both
    if (q1.a.prob[k] >= 0.5f) EXPECT_GT(x, 19.9) << x;
    if (q2.a.prob[k] >= 0.5f) EXPECT_LT(x, 20.1) << x;
    q1_cm += (q1.a.prob[k] >= 0.5f) * 0.5;
    q2_cm += (q2.a.prob[k] >= 0.5f) * 0.5;
  }
  EXPECT_NEAR(q1_cm, 20, 1.0);
  EXPECT_NEAR(q2_cm, 20, 1.0);
  // The loser is dropped instead without split_shared; where P is no waistband (a bodice's neckline
  // lit for both collar halves) or no labels are given; where another pair claims Q1's own side
  // (Q1 a band half gathered onto the other skirt half, here in the context, as for a made pair's
  // duel); and where the stretch is far longer than the two sides (Q1's unlit but for 5 cm).
  TwinOptions off;
  off.split_shared = false;
  std::vector<int> bodice = band;
  bodice[0] = static_cast<int>(L::kFrontBodice);
  const std::vector<PairEvidence> other = {{3, 1, stretch(40, 0, 20), stretch(60, 30, 50), 0.9}};
  TwinCase shorter = make();
  for (PairEvidence& x : shorter.evidence)
    if (x.panel_b == 1) x.b = stretch(60, 30, 35);
  for (auto [t, o, labels, context] : std::vector<std::tuple<TwinCase, TwinOptions, std::vector<int>, const std::vector<PairEvidence>*>>{
           {make(), off, band, nullptr}, {make(), {}, bodice, nullptr}, {make(), {}, {}, nullptr},
           {make(), {}, band, &other}, {shorter, {}, band, nullptr}}) {
    EXPECT_EQ(resolve(t, o, labels, context), 1);
    ASSERT_EQ(t.evidence.size(), 1u);
    EXPECT_EQ(t.evidence[0].panel_b, 2);
  }
}

TEST(ResolveTwinClaims, CollarPiecesThatAreNoTwinsAreDecidedByLength) {
  // Q1's top edge (20 cm) and Q2's (30 cm) both claim P's 20 cm bottom: no twins (perimeters 60 and
  // 80), but as collar pieces, never gathered in GarmentCode, the one whose length agrees wins.
  using L = PanelLabel;
  const ReconstructOptions ro = PredictorOptions().reconstruct;
  const int collar = static_cast<int>(L::kCollar), bodice = static_cast<int>(L::kFrontBodice);
  TwinCase c = twin_case(30.0);
  EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro, {}, {},
                                nullptr, {bodice, collar, collar}),
            1);
  ASSERT_EQ(c.evidence.size(), 1u);
  EXPECT_EQ(c.evidence[0].panel_b, 1);
  // Not when one of them is no collar, nor with collar_lengths off.
  TwinOptions off;
  off.collar_lengths = false;
  for (auto [labels, o] : std::vector<std::pair<std::vector<int>, TwinOptions>>{
           {{bodice, collar, static_cast<int>(L::kLeftSleeve)}, {}}, {{bodice, collar, collar}, off}}) {
    TwinCase d = twin_case(30.0);
    EXPECT_EQ(resolve_twin_claims(d.evidence, d.perimeter, d.area, d.vertices, d.pattern, d.boundaries, ro, o, {},
                                  nullptr, labels),
              0);
    EXPECT_EQ(d.evidence.size(), 2u);
  }
}

TEST(ExchangeCollarPartners, CollarPiecesSewnToEachOthersNecklinesAreExchanged) {
  // 0 a front bodice (neckline lit 25 cm), 1 a back bodice (40 cm), 2 a collar front (25 cm edge),
  // 3 a collar back (40 cm edge) read as trousers, its copy 4 labelled collar. Stage 2 sewed the
  // collar front to the back and the collar back to the front: exchanged, each side keeping its reading.
  using L = PanelLabel;
  auto lit = [](size_t n, size_t on) {
    std::vector<float> p(n, 0.0f);
    std::fill(p.begin(), p.begin() + static_cast<long>(on), 0.9f);
    return reading(p);
  };
  const std::vector<int> labels = {static_cast<int>(L::kFrontBodice), static_cast<int>(L::kBackBodice),
                                   static_cast<int>(L::kCollar), static_cast<int>(L::kLeftBackPants),
                                   static_cast<int>(L::kCollar)};
  const std::vector<int> groups = {0, 1, 2, 3, 3};
  const std::vector<PairEvidence> wrong = {{1, 2, lit(100, 40), lit(60, 25), 0.8},   // back – collar front
                                           {0, 3, lit(100, 25), lit(90, 40), 0.7}};  // front – collar back
  std::vector<PairEvidence> ev = wrong;
  EXPECT_EQ(exchange_collar_partners(ev, labels, groups), 1);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].panel_a, 0);  // front – collar front
  EXPECT_EQ(ev[0].panel_b, 2);
  EXPECT_EQ(ev[0].a.prob, wrong[1].a.prob);  // the front's own reading
  EXPECT_EQ(ev[0].b.prob, wrong[0].b.prob);  // the collar front's
  EXPECT_EQ(ev[1].panel_a, 1);  // back – collar back
  EXPECT_EQ(ev[1].panel_b, 3);
  EXPECT_EQ(ev[1].a.prob, wrong[0].a.prob);
  EXPECT_EQ(ev[1].b.prob, wrong[1].b.prob);
  EXPECT_DOUBLE_EQ(ev[0].pair_probability, 0.8);  // the stronger belief moves with the evidence
  EXPECT_DOUBLE_EQ(ev[1].pair_probability, 0.8);
  // Without the copy's label panel 3 is no collar; lengths that would not agree after the exchange,
  // or that agree already, leave the pairs alone.
  ev = wrong;
  EXPECT_EQ(exchange_collar_partners(ev, labels), 0);
  std::vector<PairEvidence> off = wrong;
  off[1].a = lit(100, 32);  // the front's neckline 32 cm: 32 against 25 after the exchange
  EXPECT_EQ(exchange_collar_partners(off, labels, groups), 0);
  std::vector<PairEvidence> right = {{0, 2, lit(100, 25), lit(60, 25), 0.8}, {1, 3, lit(100, 40), lit(90, 40), 0.7}};
  EXPECT_EQ(exchange_collar_partners(right, labels, groups), 0);
  EXPECT_EQ(right[0].panel_b, 2);
}

TEST(AddTwinCandidates, TheOppositelyDrawnTwinOfAPartnerBecomesACandidate) {
  // 0 front bodice (ccw), 1 front skirt (ccw), 2 back skirt (cw, the twin of 1), 3 back bodice (cw,
  // 0's twin if bodices had twins), 4 a sleeve (cw) as large as the skirts: stage 1 sews the front
  // bodice to the back skirt (0.95) and not to the front one (0.05).
  using L = PanelLabel;
  const std::vector<int> labels = {static_cast<int>(L::kFrontBodice), static_cast<int>(L::kFrontSkirt),
                                   static_cast<int>(L::kBackSkirt), static_cast<int>(L::kBackBodice),
                                   static_cast<int>(L::kLeftSleeve)};
  const std::vector<double> perimeter = {150, 200, 190, 148, 195}, area = {1000, 1900, 1950, 1010, 1900};
  const std::vector<bool> clockwise = {false, false, true, true, true};
  std::vector<std::vector<double>> p(5, std::vector<double>(5, 0.05));
  auto set = [&](int a, int b, double v) { p[a][b] = p[b][a] = v; };
  set(0, 2, 0.95);  // front bodice – back skirt, read the wrong way round
  set(1, 2, 0.9);   // the skirts' side seams: twins of each other, no twin pair made from them
  const TwinSources src = add_twin_candidates(p, 0.25, perimeter, area, clockwise, labels, 0.25);
  // Only (0, 1), from (0, 2): nothing with the sleeve (another kind), nothing from (1, 2), whose
  // panels are each other's twins, and no twin pair of the bodices ((2, 3) from (2, 0)): only
  // skirts and waistbands have twins here.
  ASSERT_EQ(src.size(), 1u);
  ASSERT_EQ(src.count({0, 1}), 1u);
  EXPECT_EQ(src.at({0, 1}), (std::vector<std::pair<int, int>>{{0, 2}}));
  EXPECT_DOUBLE_EQ(p[0][1], 0.95);
  EXPECT_DOUBLE_EQ(p[1][0], 0.95);
  EXPECT_DOUBLE_EQ(p[2][3], 0.05);
  EXPECT_DOUBLE_EQ(p[0][4], 0.05);
  EXPECT_DOUBLE_EQ(p[1][2], 0.9);  // candidates keep stage 1's belief
  // A pair already a candidate is not made again.
  std::vector<std::vector<double>> q(5, std::vector<double>(5, 0.05));
  q[0][2] = q[2][0] = 0.95;
  q[0][1] = q[1][0] = 0.3;
  const TwinSources again = add_twin_candidates(q, 0.25, perimeter, area, clockwise, labels, 0.25);
  EXPECT_EQ(again.count({0, 1}), 0u);
  EXPECT_DOUBLE_EQ(q[0][1], 0.3);
}

TEST(TwinExchanges, EachMadePairExchangesItsTwinsLabelsOnce) {
  // (0, 1) made from (0, 2): panels 1 and 2 exchange; (3, 1) made from (3, 4) would exchange 1
  // with 4, but 1 is taken; (5, 6) from (6, 7): 5 and 7 exchange (the shared panel is 6).
  const TwinSources sources = {{{0, 1}, {{0, 2}}}, {{1, 3}, {{3, 4}}}, {{5, 6}, {{6, 7}}}};
  const std::vector<int> partner = twin_exchanges(sources, 8);
  EXPECT_EQ(partner, (std::vector<int>{-1, 2, 1, -1, -1, 7, -1, 5}));
  EXPECT_EQ(twin_exchanges({}, 3), (std::vector<int>{-1, -1, -1}));
}

TEST(TakeTwinPlaces, AMadePairReplacesItsSourceOnlyWhereItWinsAndIsAsStrong) {
  // Panel 0 claimed by (0, 2) — stage 1's pair — and by the made pair (0, 1).
  std::vector<PairEvidence> evidence = {{0, 2, reading({0.9f, 0.9f, 0.9f, 0.9f}), reading({0.9f, 0.9f}), 0.95},
                                        {3, 4, reading({0.8f}), reading({0.8f}), 0.9}};
  const TwinSources sources = {{{0, 1}, {{0, 2}}}};
  const PairEvidence made{0, 1, reading({0.8f, 0.8f, 0.8f, 0.1f}), reading({0.8f, 0.8f}), 0.95};
  auto keep_made = [](std::vector<PairEvidence>& duel) { duel.erase(duel.begin()); };
  auto keep_source = [](std::vector<PairEvidence>& duel) { duel.pop_back(); };
  auto keep_both = [](std::vector<PairEvidence>&) {};
  // Both kept, the source's claim trimmed (TwinOptions::keep_remainder): the made pair joins it.
  auto trim_source = [](std::vector<PairEvidence>& duel) { duel[0].a.prob[3] = 0.0f; };
  for (auto& [resolve, replaced] : std::vector<std::pair<std::function<void(std::vector<PairEvidence>&)>, bool>>{
           {keep_made, true}, {keep_source, false}, {keep_both, false}}) {
    std::vector<PairEvidence> ev = evidence;
    EXPECT_EQ(take_twin_places(ev, {made}, sources, resolve), replaced ? 1 : 0);
    ASSERT_EQ(ev.size(), 2u);
    EXPECT_EQ(ev[0].panel_b, replaced ? 1 : 2);
    EXPECT_EQ(ev[1].panel_a, 3);
  }
  {
    std::vector<PairEvidence> ev = evidence;
    EXPECT_EQ(take_twin_places(ev, {made}, sources, trim_source), 1);
    ASSERT_EQ(ev.size(), 3u);
    EXPECT_EQ(ev[0].panel_b, 2);
    EXPECT_EQ(ev[0].a.prob[3], 0.0f);
    EXPECT_EQ(ev[1].panel_a, 3);
    EXPECT_EQ(ev[2].panel_b, 1);
  }
  // A made pair with under half the source's samples on panel 0 does not even meet it.
  const PairEvidence weak{0, 1, reading({0.8f, 0.1f, 0.1f, 0.1f}), reading({0.8f, 0.8f}), 0.95};
  std::vector<PairEvidence> ev = evidence;
  bool met = false;
  EXPECT_EQ(take_twin_places(ev, {weak}, sources, [&](std::vector<PairEvidence>& duel) { met = true; keep_made(duel); }), 0);
  EXPECT_FALSE(met);
  EXPECT_EQ(ev[0].panel_b, 2);
  // Without its source in the evidence, a made pair is dropped.
  std::vector<PairEvidence> alone = {evidence[1]};
  EXPECT_EQ(take_twin_places(alone, {made}, sources, keep_made), 0);
  EXPECT_EQ(alone.size(), 1u);
}

// A tube: P, its copy Q1 (drawn the same way) and Q2 (the same outline drawn clockwise, a back half)
// all claim each other's top edge. Among copies (one interchangeable group) the oppositely drawn
// twin keeps P's claim; without the groups the same-direction rule gives it to the copy.
TEST(ResolveTwinClaims, TubesJoinAFrontAndABackHalfNotTwoCopies) {
  namespace tp = testing_patterns;
  const ReconstructOptions ro = PredictorOptions().reconstruct;
  TwinCase c;
  c.pattern.panels = {tp::rect("p", 0, 0, 20, 10), tp::rect("q1", 0, 0, 20, 10),
                      tp::rect("q2", 0, 0, 20, 10, /*clockwise=*/true)};
  c.boundaries = make_boundaries(c.pattern);
  c.vertices = real_vertices(raster::canonicalise(c.pattern), 3.0);
  c.perimeter = {60, 60, 60};
  c.area = {200, 200, 200};
  for (int q : {1, 2}) {
    PairEvidence e;
    e.panel_a = 0, e.panel_b = q, e.pair_probability = 0.9;
    e.a = stretch(60, 30, 50);
    e.b = stretch(60, 30, 50);
    c.evidence.push_back(e);
  }
  TwinCase plain = c;
  EXPECT_EQ(resolve_twin_claims(plain.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro), 1);
  ASSERT_EQ(plain.evidence.size(), 1u);
  EXPECT_EQ(plain.evidence[0].panel_b, 1);
  const std::vector<int> copies{0, 0, 0};
  EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro, {}, copies), 1);
  ASSERT_EQ(c.evidence.size(), 1u);
  EXPECT_EQ(c.evidence[0].panel_b, 2);
}

// Partners drawn opposite ways count as twins within TwinOptions::loop_tolerance (a sleeve's back
// half is a few per cent smaller): Q1 (20 × 10, clockwise) and Q2 (22 × 10: 6 % longer, 10 % larger)
// are decided by the loop; with the plain 3 % tolerance they are not twins and nothing is decided.
TEST(ResolveTwinClaims, OppositelyDrawnPartnersMayDifferMore) {
  const ReconstructOptions ro = PredictorOptions().reconstruct;
  TwinCase c = twin_case(22.0);
  c.pattern.panels[1] = testing_patterns::rect("q1", 0, 0, 20, 10, /*clockwise=*/true);
  c.boundaries = make_boundaries(c.pattern);
  TwinCase strict = c;
  TwinOptions narrow;
  narrow.loop_tolerance = 0.03;
  EXPECT_EQ(resolve_twin_claims(strict.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro, narrow), 0);
  EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro), 1);
  ASSERT_EQ(c.evidence.size(), 1u);
  EXPECT_EQ(c.evidence[0].panel_b, 2);  // drawn counter-clockwise, as P
}

TEST(ResolveTwinClaims, LeavesUndecidableAndUnrelatedClaimsAlone) {
  const ReconstructOptions ro = PredictorOptions().reconstruct;
  {  // identical copies: equal lengths, nothing to decide
    TwinCase c = twin_case(20.0);
    EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro), 0);
    EXPECT_EQ(c.evidence.size(), 2u);
  }
  {  // partners that are not twins (perimeters 60 and 80)
    TwinCase c = twin_case(30.0);
    EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro), 0);
  }
  {  // twins, but claiming different stretches of P (bottom and top edge)
    TwinCase c = twin_case(20.6, 50, 70);
    EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro), 0);
  }
  {  // a pair with no seam of its own (Q2's reading empty) is not compared
    TwinCase c = twin_case(20.6);
    std::fill(c.evidence[1].b.prob.begin(), c.evidence[1].b.prob.end(), 0.0f);
    EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro), 0);
  }
  {  // both mismatched (neither within `exact`): undecided
    TwinCase c = twin_case(20.6);
    c.evidence[0].b = stretch(60, 30, 48);  // Q1's claim 18 cm, P's 20 cm (no vertex within reach)
    TwinOptions o;
    o.max_end_shift_cm = 1.0;
    o.min_end_shift_cm = 1.0;
    EXPECT_EQ(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro, o), 0);
  }
  {  // per-panel inputs must fit the pattern
    TwinCase c = twin_case(20.6);
    c.area.pop_back();
    EXPECT_THROW(resolve_twin_claims(c.evidence, c.perimeter, c.area, c.vertices, c.pattern, c.boundaries, ro), Error);
  }
}

}  // namespace
}  // namespace seamnet
