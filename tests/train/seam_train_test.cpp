// The stage-2 trainer on the two-garment test cache: candidate pairs and targets, both phases,
// the best model with metadata, resume, and the evaluator's observations.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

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
    // One per test process (ctest runs the cases in parallel processes).
    const std::string d = ::testing::TempDir() + "seamnet_seamtrain_cache_" + std::to_string(::getpid());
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

TEST(SeamSample, HardPairsBecomeFalseCandidatesBeforeTheRandomOnes) {
  const auto train = load_cache(cache_file(cache_dir(), "train"));
  // tiny_a sews all three of its panel pairs: forget the seams of one pair so that it is free.
  raster::CachedGarment g = train[0];
  const int n = g.panel_count();
  ASSERT_GE(n, 3);
  const auto first = std::find_if(g.seams.begin(), g.seams.end(), [](const auto& e) { return e.panel != e.partner; });
  ASSERT_NE(first, g.seams.end());
  const auto a0 = first->panel, b0 = first->partner;
  g.seams.erase(std::remove_if(g.seams.begin(), g.seams.end(),
                               [&](const auto& e) { return (e.panel == a0 && e.partner == b0) || (e.panel == b0 && e.partner == a0); }),
                g.seams.end());
  const SeamSample gt = seam_sample(g, nullptr);
  const int64_t p = gt.inputs.pairs.size(0);
  std::set<std::pair<int, int>> gt_pairs;
  for (int64_t k = 0; k < p; ++k)
    gt_pairs.insert({static_cast<int>(gt.inputs.pairs[k][0].item<int64_t>()), static_cast<int>(gt.inputs.pairs[k][1].item<int64_t>())});
  // Every unordered pair offered as hard: the GT ones are skipped, the others come in both orders.
  std::vector<std::pair<int, int>> hard;
  int free = 0;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      hard.emplace_back(a, b);
      free += !gt_pairs.count({a, b});
    }
  ASSERT_GT(free, 0);
  SeamSampleOptions o;
  o.false_pair_ratio = 0;
  o.false_self_pairs = 0;
  std::mt19937 rng(3);
  const torch::Tensor sem = torch::full({n, 12}, 1.0f / 12);
  const SeamSample s = seam_sample(g, &rng, o, sem, hard);
  ASSERT_EQ(s.inputs.pairs.size(0), p + 2 * free);
  std::set<std::pair<int, int>> seen;
  for (int64_t k = p; k < s.inputs.pairs.size(0); ++k) {
    const std::pair<int, int> e{static_cast<int>(s.inputs.pairs[k][0].item<int64_t>()), static_cast<int>(s.inputs.pairs[k][1].item<int64_t>())};
    EXPECT_FALSE(gt_pairs.count(e));
    EXPECT_TRUE(seen.insert(e).second) << "duplicate candidate pair";
    EXPECT_FALSE(s.has_truth[k]);
    EXPECT_EQ(s.targets[k].sum().item<float>(), 0.0f);
  }
  EXPECT_NO_THROW(nn::reverse_pair_index(s.inputs.pairs, n));
  EXPECT_TRUE(torch::equal(s.inputs.semantics, sem));  // given semantics are used as they are
  // Random false pairs are drawn from what is left: with every pair hard, none remain.
  o.false_pair_ratio = 10;
  const SeamSample more = seam_sample(g, &rng, o, sem, hard);
  EXPECT_EQ(more.inputs.pairs.size(0), p + 2 * free);
  // Without rng (evaluation), hard pairs are not added; a malformed one is an error.
  EXPECT_EQ(seam_sample(g, nullptr, o, sem, hard).inputs.pairs.size(0), p);
  EXPECT_THROW(seam_sample(g, &rng, o, sem, {{1, 0}}), Error);
  EXPECT_THROW(seam_sample(g, &rng, o, sem, {{0, n}}), Error);
}

// Rare seams: a garment's weight is its rarest label pair's (f_max / f)^power, capped.
TEST(RareSeamWeights, RarerLabelPairsWeighMore) {
  const auto train = load_cache(cache_file(cache_dir(), "train"));
  ASSERT_EQ(train.size(), 1u);
  std::vector<raster::CachedGarment> gs{train[0], train[0], train[0], train[0]};
  EXPECT_EQ(rare_seam_weights(gs, 0.0), std::vector<double>(4, 1.0));
  EXPECT_EQ(rare_seam_weights(gs, 0.5), std::vector<double>(4, 1.0));  // every pair in every garment
  // Relabel one garment's first sewn panel: its pairs become rare (1 garment of 4).
  int8_t& l = gs[3].panels.at(gs[3].seams.at(0).panel).label;
  l = static_cast<int8_t>((l + 1) % 12);
  const std::vector<double> w = rare_seam_weights(gs, 0.5);
  // The relabelled panel's old pairs are now in 3 of the 4 garments, its new ones in 1.
  EXPECT_NEAR(w[0], std::sqrt(4.0 / 3.0), 1e-12);
  EXPECT_NEAR(w[3], 2.0, 1e-12);
  EXPECT_NEAR(rare_seam_weights(gs, 2.0, 3.0)[3], 3.0, 1e-12);  // 16, capped
}

// Made copies (`dataset build --joined` / `--cuts`: ids with '#') weigh `copy_weight`.
TEST(CopyWeights, MadeCopiesWeighTheGivenWeight) {
  std::vector<raster::CachedGarment> gs(3);
  gs[0].id = "rand_A";
  gs[1].id = "rand_A#joined";
  gs[2].id = "rand_A#cut";
  EXPECT_EQ(copy_weights(gs, 1.0), std::vector<double>(3, 1.0));
  EXPECT_EQ(copy_weights(gs, 0.25), (std::vector<double>{1.0, 0.25, 0.25}));
  EXPECT_THROW(copy_weights(gs, 0.0), Error);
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
  o.keep_epochs = true;  // from now on every fine-tuning epoch is written beside the best
  EXPECT_EQ(train_seam(o).epochs_done, 3);
  EXPECT_FALSE(fs::exists(dir + "/seam.epoch1.pt"));  // pre-training, and before keep_epochs
  EXPECT_FALSE(fs::exists(dir + "/seam.epoch2.pt"));
  ASSERT_TRUE(fs::exists(dir + "/seam.epoch3.pt"));
  std::string epoch_meta;
  nn::load_seam_net(dir + "/seam.epoch3.pt", &epoch_meta);
  EXPECT_EQ(nlohmann::json::parse(epoch_meta)["trained"]["epoch"], 3);
  o.epochs = 3;
  o.net.use_gnn(false);
  EXPECT_THROW(train_seam(o), Error);
}

}  // namespace
}  // namespace seamnet::train
