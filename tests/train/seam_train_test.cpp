// The stage-2 trainer on the two-garment test cache: candidate pairs and targets, both phases,
// the best model with metadata, resume, and the evaluator's observations.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "nn/nn_test_util.h"
#include "seamnet/core/error.h"
#include "seamnet/raster/dataset.h"
#include "seamnet/train/seam_train.h"
#include "seamnet/train/topology_train.h"

namespace seamnet::train {
namespace {

namespace fs = std::filesystem;

std::string cache_dir() {
  static const std::string dir = [] {
    const std::string d = ::testing::TempDir() + "seamnet_seamtrain_cache";
    fs::remove_all(d);
    raster::Split split;
    split.train = {"tiny_a"};
    split.val = {"tiny_b"};
    raster::DatasetBuildOptions o;
    o.input.raster.res_px = 32;
    o.input.raster.samples = 32;
    raster::build_dataset(raster::read_corpus(std::string(SEAMNET_TEST_DATA) + "/raster/corpus"), &split, d, o);
    return d;
  }();
  return dir;
}

nn::SeamNetOptions tiny_net() {
  return nn::SeamNetOptions().widths({4, 8}).bottleneck_dim(16).descriptor_dim(8).pair_dim(16).edge_dim(32)
      .context_widths({4, 8}).hidden_dim(16).heads(2).head_dim(4);
}

TEST(SeamSample, GroundTruthPairsBothOrdersAndFalsePairs) {
  const auto train = load_cache(cache_file(cache_dir(), "train"));
  ASSERT_EQ(train.size(), 1u);
  const raster::CachedGarment& g = train[0];
  const SeamSample gt = seam_sample(g, nullptr);
  const int64_t p = gt.inputs.pairs.size(0);
  ASSERT_GT(p, 0);
  EXPECT_EQ(p, static_cast<int64_t>(g.seams.size()));  // the cache lists both sides of every seam
  for (int64_t k = 0; k < p; ++k) {
    EXPECT_TRUE(gt.has_truth[k]);
    EXPECT_GT(gt.targets[k].sum().item<float>(), 0.0f);
  }
  EXPECT_NO_THROW(nn::reverse_pair_index(gt.inputs.pairs, g.panel_count()));
  // Semantics: one-hot ground truth.
  EXPECT_NEAR(gt.inputs.semantics.sum(1).min().item<float>(), 1.0f, 1e-6);

  std::mt19937 rng(3);
  SeamSampleOptions o;
  o.false_pair_ratio = 10;  // all free pairs
  o.false_self_pairs = 100;
  const SeamSample with_false = seam_sample(g, &rng, o);
  EXPECT_GT(with_false.inputs.pairs.size(0), p);
  for (int64_t k = p; k < with_false.inputs.pairs.size(0); ++k) {
    EXPECT_FALSE(with_false.has_truth[k]);
    EXPECT_EQ(with_false.targets[k].sum().item<float>(), 0.0f);
  }
  EXPECT_NO_THROW(nn::reverse_pair_index(with_false.inputs.pairs, g.panel_count()));
  // Sample pixels are boundary pixels.
  const std::vector<int> px = sample_pixels(g, 0);
  const torch::Tensor boundary = gt.inputs.boundary[0].flatten();
  for (int x : px) EXPECT_GT(boundary[x].item<float>(), 0.5f);
}

TEST(SeamTrain, BothPhasesBestModelAndResume) {
  nn::test::set_up(5);
  const std::string dir = ::testing::TempDir() + "seamnet_seamtrain_run";
  fs::remove_all(dir);
  SeamTrainOptions o;
  o.train_cache = cache_file(cache_dir(), "train");
  o.val_cache = cache_file(cache_dir(), "val");
  o.out = dir + "/seam.pt";
  o.net = tiny_net();
  o.pretrain_epochs = 1;
  o.epochs = 1;
  o.batch = 1;
  o.warmup_steps = 0;
  o.threads = nn::test::threads();
  o.progress = false;
  const SeamTrainResult r = train_seam(o);
  EXPECT_EQ(r.epochs_done, 2);
  EXPECT_EQ(r.best_epoch, 2);  // pre-training epochs never become the shipped model
  std::string meta;
  nn::SeamNet net = nn::load_seam_net(o.out, &meta);
  EXPECT_EQ(nlohmann::json::parse(meta)["raster"]["raster"]["res_px"], 32);
  const auto val = load_cache(o.val_cache);
  const SeamMetrics::Scores s = evaluate_seam(net, val);
  EXPECT_EQ(s.garments, 1);
  EXPECT_GT(s.gt_pairs, 0);
  EXPECT_NEAR(s.arc_dice, nlohmann::json::parse(meta)["trained"]["val"]["arc_dice"].get<double>(), 1e-9);

  o.epochs = 2;
  o.resume = true;
  EXPECT_EQ(train_seam(o).epochs_done, 3);
  o.epochs = 3;
  o.net.use_gnn(false);
  EXPECT_THROW(train_seam(o), Error);
}

}  // namespace
}  // namespace seamnet::train
