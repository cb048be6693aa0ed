// The whole pipeline with tiny untrained nets: loads models by path, reads their raster options,
// predicts without looking at names or stitches, and writes a stitched pattern that re-reads.
#include "seamnet/predict/predictor.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "nn/nn_test_util.h"
#include "seamnet/core/error.h"
#include "seamnet/io/garmentcode.h"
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

class PredictorTest : public ::testing::Test {
 protected:
  void SetUp() override { nn::test::set_up(7); }
};

TEST_F(PredictorTest, RunsEndToEndAndWritesALoadablePattern) {
  const std::string dir = make_models("e2e", 0.0);  // threshold 0: every pair is a candidate
  PredictorOptions o;
  o.topology_model = dir + "/topology.pt";
  o.seam_model = dir + "/seam.pt";
  Predictor predictor(o);
  Pattern p = read_garmentcode(std::string(SEAMNET_TEST_DATA) + "/raster/skirt_dart.json");
  const int n = static_cast<int>(p.panels.size());
  const Prediction pred = predictor.predict(p);
  ASSERT_EQ(static_cast<int>(pred.labels.size()), n);
  ASSERT_EQ(static_cast<int>(pred.connectivity.size()), n);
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

}  // namespace
}  // namespace seamnet
