// The stage-1 trainer on a two-garment cache built from the test corpus: epochs, CSV log, best
// model with metadata, resume continuing the same run, mismatched resume rejected.
#include <gtest/gtest.h>
#include <unistd.h>

#include <set>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "nn/nn_test_util.h"
#include "seamnet/core/error.h"
#include "seamnet/raster/dataset.h"
#include "seamnet/train/epoch.h"
#include "seamnet/train/progress.h"
#include "seamnet/train/topology_train.h"

namespace seamnet::train {
namespace {

namespace fs = std::filesystem;
const std::string kCorpus = std::string(SEAMNET_TEST_DATA) + "/raster/corpus";

std::string temp_dir(const std::string& name) {
  std::string d = ::testing::TempDir() + "seamnet_train_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// train.snc = tiny_a, val.snc = tiny_b, at R = 32.
std::string tiny_cache() {
  static const std::string dir = [] {
    // One per test process: ctest runs the cases of this file in parallel processes, and a shared
    // folder would be removed under another case's feet (a flaky CI failure, session 18).
    const std::string d = temp_dir("cache_" + std::to_string(::getpid()));
    raster::Split split;
    split.train = {"tiny_a"};
    split.val = {"tiny_b"};
    raster::DatasetBuildOptions o;
    o.input.raster.res_px = 32;
    o.input.raster.samples = 32;
    raster::build_dataset(raster::read_corpus(kCorpus), &split, d, o);
    return d;
  }();
  return dir;
}

int csv_rows(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n - 1;
}

TopologyTrainOptions tiny_run(const std::string& out) {
  TopologyTrainOptions o;
  o.train_cache = cache_file(tiny_cache(), "train");
  o.val_cache = cache_file(tiny_cache(), "val");
  o.out = out;
  o.net.cnn(nn::EfficientNetOptions().width_mult(0.25).depth_mult(0.25).num_stages(3).embed_dim(16).mlp_hidden(16))
      .hidden_dim(16).heads(2).head_dim(4).head_hidden(16).pair_dim(8);
  o.epochs = 2;
  o.batch = 1;
  o.lr = 1e-3;
  o.warmup_steps = 0;
  o.threads = nn::test::threads();
  o.progress = false;
  return o;
}

TEST(TopologyTrain, EpochsLogBestModelAndResume) {
  const std::string dir = temp_dir("run");
  TopologyTrainOptions o = tiny_run(dir + "/topo.pt");
  const TopologyTrainResult r = train_topology(o);
  EXPECT_EQ(r.epochs_done, 2);
  EXPECT_GE(r.best_epoch, 1);
  EXPECT_EQ(csv_rows(o.out + ".csv"), 2);
  ASSERT_TRUE(fs::exists(o.out + ".ckpt"));

  std::string meta;
  nn::TopologyNet net = nn::load_topology_net(o.out, &meta);
  const nlohmann::json m = nlohmann::json::parse(meta);
  EXPECT_EQ(m["raster"]["raster"]["res_px"], 32);
  EXPECT_TRUE(m.contains("connectivity_threshold"));
  const auto val = load_cache(o.val_cache);
  const TopologyMetrics::Scores s = evaluate_topology(net, val);
  EXPECT_EQ(s.panels, 2);  // tiny_b: two labelled panels
  EXPECT_NEAR(s.label_accuracy, m["trained"]["val"]["label_accuracy"].get<double>(), 1e-9);

  // Resume to 3 epochs: one more CSV row, epochs 1–2 not repeated.
  o.epochs = 3;
  o.resume = true;
  const TopologyTrainResult r2 = train_topology(o);
  EXPECT_EQ(r2.epochs_done, 3);
  EXPECT_EQ(csv_rows(o.out + ".csv"), 3);

  // Resuming with other network options is refused with a message naming the checkpoint.
  o.epochs = 4;
  o.net.use_gnn(false);
  try {
    train_topology(o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("topo.pt.ckpt"), std::string::npos) << e.what();
  }
}

// A warm start begins from the given weights (zero epochs of a zero learning rate leave them as
// they were), every epoch's weights are kept with --keep-epochs, --epoch-size draws fewer
// garments per epoch, and a model with other network options is refused by name.
TEST(TopologyTrain, WarmStartKeepEpochsAndEpochSize) {
  const std::string dir = temp_dir("init");
  TopologyTrainOptions base = tiny_run(dir + "/base.pt");
  base.epochs = 1;
  train_topology(base);

  TopologyTrainOptions warm = tiny_run(dir + "/warm.pt");
  warm.init_model = base.out;
  warm.lr = 0.0;
  warm.epochs = 2;
  warm.keep_epochs = true;
  warm.epoch_size = 1;
  const TopologyTrainResult r = train_topology(warm);
  EXPECT_EQ(r.epochs_done, 2);
  ASSERT_TRUE(fs::exists(dir + "/warm.epoch1.pt"));
  ASSERT_TRUE(fs::exists(dir + "/warm.epoch2.pt"));
  nn::TopologyNet a = nn::load_topology_net(base.out);
  std::string meta;
  nn::TopologyNet b = nn::load_topology_net(dir + "/warm.epoch2.pt", &meta);
  auto pa = a->parameters(), pb = b->parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i])) << i;
  const nlohmann::json m = nlohmann::json::parse(meta);
  EXPECT_EQ(m["trained"]["epoch_garments"], 1);
  EXPECT_EQ(m["trained"]["init"]["model"], base.out);

  TopologyTrainOptions other = tiny_run(dir + "/other.pt");
  other.init_model = base.out;
  other.net.use_gnn(false);
  try {
    train_topology(other);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("base.pt"), std::string::npos) << e.what();
  }
}

TEST(TopologyTrain, SameSeedSameModel) {
  const std::string dir = temp_dir("seed");
  TopologyTrainOptions a = tiny_run(dir + "/a.pt"), b = tiny_run(dir + "/b.pt");
  a.threads = b.threads = 1;
  a.epochs = b.epochs = 1;
  train_topology(a);
  train_topology(b);
  nn::TopologyNet na = nn::load_topology_net(a.out), nb = nn::load_topology_net(b.out);
  auto pa = na->parameters(), pb = nb->parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i])) << i;
}

TEST(TopologyTrain, MissingCacheIsAClearError) {
  EXPECT_THROW(cache_file("/nonexistent/cache", "train"), Error);
  const std::string dir = temp_dir("nocache");
  EXPECT_THROW(cache_file(dir, "train"), Error);  // folder without train.snc
}

TEST(TrainEpoch, DrawsTheSameOrderPerSeedAndStepsOncePerBatch) {
  const EpochDraw a = draw_epoch(5, 2, 10), b = draw_epoch(5, 2, 10), c = draw_epoch(5, 3, 10);
  EXPECT_EQ(a.order, b.order);
  EXPECT_NE(a.order, c.order);
  std::vector<size_t> sorted = a.order;
  std::sort(sorted.begin(), sorted.end());
  for (size_t k = 0; k < sorted.size(); ++k) EXPECT_EQ(sorted[k], k);  // a permutation
  const EpochDraw cut = draw_epoch(5, 2, 10, 4);
  EXPECT_EQ(cut.order, std::vector<size_t>(a.order.begin(), a.order.begin() + 4));

  // Fit w to 3 on 7 garments in batches of 3 (3 + 3 + 1): three steps, batch k gets lr_at(k), the
  // reported loss is the per-garment mean over the epoch.
  torch::Tensor w = torch::zeros({1}, torch::requires_grad());
  torch::optim::AdamW opt({w}, torch::optim::AdamWOptions(0.1).weight_decay(0));
  std::vector<std::pair<int64_t, int64_t>> batches;
  std::vector<double> rates;
  double expected = 0;
  int64_t step = 10;
  const EpochStats e = train_epoch(
      opt, {w}, draw_epoch(1, 1, 7).order, 3, [&](int64_t b) { rates.push_back(0.1 / (b + 1)); return rates.back(); },
      [&](int64_t begin, int64_t end) {
        batches.emplace_back(begin, end);
        torch::Tensor loss = (w - 3).pow(2).sum();
        expected += loss.item<double>() * static_cast<double>(end - begin);
        return loss;
      },
      1.0, "test", false, step);
  EXPECT_EQ(step, 13);
  EXPECT_EQ(batches, (std::vector<std::pair<int64_t, int64_t>>{{0, 3}, {3, 6}, {6, 7}}));
  EXPECT_EQ(e.garments, 7);
  EXPECT_DOUBLE_EQ(e.last_lr, rates.back());
  EXPECT_NEAR(e.mean_loss, expected / 7, 1e-9);
  EXPECT_GT(w.item<double>(), 0.0);  // it moved toward 3
  EXPECT_FALSE(over_budget(100, 0, false));
  EXPECT_FALSE(over_budget(100, 2, false));
  EXPECT_TRUE(over_budget(121, 2, false));
}

// Weighted draws: distinct garments, the same per seed, and a garment of weight 4 drawn about four
// times as often as one of weight 1 when few are taken.
TEST(TrainEpoch, WeightedDrawsFavourHeavyGarments) {
  std::vector<double> w(20, 1.0);
  for (size_t k = 0; k < 5; ++k) w[k] = 4.0;
  const EpochDraw a = draw_epoch_weighted(5, 2, w, 6), b = draw_epoch_weighted(5, 2, w, 6);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(std::set<size_t>(a.order.begin(), a.order.end()).size(), 6u);
  EXPECT_EQ(draw_epoch_weighted(5, 2, w, 0).order.size(), 20u);
  long heavy = 0, light = 0;
  for (int64_t epoch = 1; epoch <= 400; ++epoch)
    for (size_t k : draw_epoch_weighted(1, epoch, w, 2).order) (k < 5 ? heavy : light)++;
  // Per garment, heavy ones are drawn ~4× as often (exactly 4× only as the share taken → 0).
  const double ratio = (heavy / 5.0) / (light / 15.0);
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.0);
  EXPECT_THROW(draw_epoch_weighted(1, 1, {1.0, 0.0}, 1), Error);
}

TEST(TrainProgress, CosineScheduleAndCsvHeaderCheck) {
  EXPECT_DOUBLE_EQ(cosine_lr(1.0, 0.0, 0, 10), 1.0);
  EXPECT_NEAR(cosine_lr(1.0, 0.0, 5, 10), 0.5, 1e-12);
  EXPECT_NEAR(cosine_lr(1.0, 0.1, 10, 10), 0.1, 1e-12);
  EXPECT_NEAR(cosine_lr(1.0, 0.0, 0, 10, 4), 0.25, 1e-12);  // warm-up: (step + 1) / warmup
  EXPECT_EQ(format_duration(3725), "1h02m");
  EXPECT_EQ(format_duration(187), "3m07s");
  const std::string dir = temp_dir("csv");
  { CsvLog log(dir + "/a.csv", {"x", "y"}, false); log.row({1, 2}); }
  { CsvLog log(dir + "/a.csv", {"x", "y"}, true); log.row({3, 4}); }
  EXPECT_EQ(csv_rows(dir + "/a.csv"), 2);
  EXPECT_THROW(CsvLog(dir + "/a.csv", {"x", "z"}, true), Error);
  CsvLog log(dir + "/b.csv", {"x"}, false);
  EXPECT_THROW(log.row({1, 2}), Error);
}

}  // namespace
}  // namespace seamnet::train
