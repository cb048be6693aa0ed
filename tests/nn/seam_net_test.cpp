// Tests of the stage-2 seam network (seamnet/nn/seam_net.h): shapes and boundary masking, the
// complement maps and pair bookkeeping on hand examples, a finite-difference gradient check of the
// edge refinement layer, permutation equivariance, ablation switches, batching, the loss on hand
// values, options JSON, save/load, and an overfit run on synthetic garments whose seams follow a
// rule (which also checks that false candidate pairs decode to empty maps).

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <unistd.h>

#include "nn_test_util.h"
#include "seamnet/core/error.h"
#include "seamnet/nn/archive.h"
#include "seamnet/nn/seam_net.h"
#include "seamnet/nn/topology_net.h"

namespace seamnet::nn {
namespace {

class SeamNetTest : public ::testing::Test {
 protected:
  void SetUp() override { test::set_up(/*seed=*/2468); }
};

SeamNetOptions tiny_options() {
  return SeamNetOptions()
      .widths({8, 16, 16, 32})
      .bottleneck_dim(32)
      .descriptor_dim(8)
      .pair_dim(16)
      .edge_dim(32)
      .context_widths({8, 16})
      .hidden_dim(32)
      .heads(2)
      .head_dim(8);
}

torch::Tensor pair_tensor(const std::vector<std::pair<int64_t, int64_t>>& pairs) {
  torch::Tensor t = torch::empty({static_cast<int64_t>(pairs.size()), 2}, torch::kLong);
  for (size_t k = 0; k < pairs.size(); ++k) {
    t[k][0] = pairs[k].first;
    t[k][1] = pairs[k].second;
  }
  return t;
}

// Random images whose channel 1 is the (random, ~30 % dense) boundary mask.
SeamGarmentTensors random_garment(int64_t n, int64_t r, const torch::Tensor& pairs) {
  SeamGarmentTensors g;
  g.images = torch::rand({n, 5, r, r});
  g.boundary = (torch::rand({n, r, r}) < 0.3).to(torch::kFloat);
  g.images.select(1, 1).copy_(g.boundary);
  g.descriptors = torch::randn({n, 5});
  g.semantics = torch::softmax(torch::randn({n, 12}), 1);
  g.pairs = pairs;
  return g;
}

SeamOutput run(SeamNet& net, const SeamGarmentTensors& g) {
  return net->forward(g.images, g.descriptors, g.semantics, g.boundary, g.pairs);
}

// Every entry off the boundary of the pair's panel a is exactly kOffBoundaryLogit.
bool masked_off_boundary(const torch::Tensor& logits, const SeamGarmentTensors& g) {
  torch::Tensor off = g.boundary.index_select(0, g.pairs.select(1, 0)) <= 0.5;
  return (logits.masked_select(off) == kOffBoundaryLogit).all().item<bool>();
}

// --- shapes --------------------------------------------------------------------------------------

TEST_F(SeamNetTest, DefaultNetShapesForThreePanelsWithASelfPair) {
  SeamNet net;  // paper dimensions: f_p 332, f_s 128, f_e 256
  EXPECT_EQ(net->node_dim(), 256 + 64 + 12);
  EXPECT_EQ(net->gnn().size(), 2u);
  EXPECT_EQ(net->channels(), (std::vector<int64_t>{0, 1, 2, 3, 4}));
  const auto g = random_garment(3, 32, pair_tensor({{0, 1}, {1, 0}, {1, 2}, {2, 1}, {2, 2}}));
  SeamOutput out = run(net, g);
  EXPECT_EQ(out.initial_logits.sizes(), (std::vector<int64_t>{5, 32, 32}));
  EXPECT_EQ(out.logits.sizes(), (std::vector<int64_t>{5, 32, 32}));
  EXPECT_EQ(out.edge_embeddings.sizes(), (std::vector<int64_t>{5, 256}));
  EXPECT_TRUE(torch::isfinite(out.logits).all().item<bool>());
  EXPECT_TRUE(masked_off_boundary(out.initial_logits, g));
  EXPECT_TRUE(masked_off_boundary(out.logits, g));
  // On the boundary the maps are the decoders' own (not the constant).
  torch::Tensor on = g.boundary.index_select(0, g.pairs.select(1, 0)) > 0.5;
  EXPECT_TRUE((out.logits.masked_select(on) != kOffBoundaryLogit).all().item<bool>());

  EXPECT_EQ(SeamNet(SeamNetOptions().image_only(true))->node_dim(), 256);
}

// --- pair bookkeeping ----------------------------------------------------------------------------

TEST_F(SeamNetTest, ComplementMapsAreTheMaximumOverThePanelsOtherPairs) {
  // Panel 0 has three pairs, panel 1 one, panel 2 none. Maps are 1 × 2 pixels.
  const torch::Tensor pairs = pair_tensor({{0, 1}, {1, 0}, {0, 2}, {0, 0}});
  torch::Tensor probs =
      torch::tensor({0.9, 0.1, /*(1,0)*/ 0.7, 0.8, /*(0,2)*/ 0.3, 0.4, /*(0,0)*/ 0.2, 0.6},
                    torch::kDouble)
          .view({4, 1, 2})
          .requires_grad_(true);
  torch::Tensor j = complement_maps(probs, pairs, 3);
  torch::Tensor expected =
      torch::tensor({0.3, 0.6, /*alone on panel 1*/ 0.0, 0.0, 0.9, 0.6, 0.9, 0.4}, torch::kDouble)
          .view({4, 1, 2});
  EXPECT_TRUE(torch::equal(j.detach(), expected));
  // The gradient goes to the maximising row of every pixel.
  j.sum().backward();
  torch::Tensor grad =
      torch::tensor({2.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 2.0}, torch::kDouble).view({4, 1, 2});
  EXPECT_TRUE(torch::equal(probs.grad(), grad));
}

TEST_F(SeamNetTest, ReversePairIndexAndPairChecks) {
  const torch::Tensor rev =
      reverse_pair_index(pair_tensor({{0, 1}, {2, 2}, {1, 0}, {1, 2}, {2, 1}}), 3);
  EXPECT_TRUE(torch::equal(rev, torch::tensor({2, 1, 0, 4, 3}, torch::kLong)));
  EXPECT_THROW(reverse_pair_index(pair_tensor({{0, 1}, {1, 0}, {0, 2}}), 3), c10::Error);
  EXPECT_THROW(reverse_pair_index(pair_tensor({{0, 1}, {1, 0}, {0, 1}}), 3), c10::Error);
  EXPECT_THROW(check_pairs(pair_tensor({{0, 3}}), 3), c10::Error);
  EXPECT_THROW(check_pairs(pair_tensor({{-1, 0}}), 3), c10::Error);
  EXPECT_THROW(check_pairs(torch::zeros({2, 2}), 3), c10::Error);  // float
  EXPECT_THROW(check_pairs(torch::zeros({2, 3}, torch::kLong), 3), c10::Error);
}

// --- edge refinement layer: gradient check -------------------------------------------------------

TEST_F(SeamNetTest, EdgeUpdateAttentionGradientsMatchFiniteDifferences) {
  const int64_t n = 4, din = 5, dout = 6, f = 7;
  EdgeUpdateAttention layer(EdgeUpdateAttentionOptions(din, dout, f).heads(2).head_dim(3));
  layer->to(torch::kDouble);
  auto dopt = torch::TensorOptions().dtype(torch::kDouble);
  // A sparse graph with a self pair (3, 3) and node 3 otherwise isolated.
  const torch::Tensor pairs = pair_tensor({{0, 1}, {1, 0}, {1, 2}, {2, 1}, {0, 2}, {2, 0}, {3, 3}});
  const int64_t p = pairs.size(0);
  torch::Tensor h = torch::randn({n, din}, dopt).requires_grad_(true);
  torch::Tensor e = torch::randn({p, f}, dopt).requires_grad_(true);
  // Fixed random read-outs: the plain sum of a LayerNorm output is ~constant.
  torch::Tensor wh = torch::randn({n, dout}, dopt), we = torch::randn({p, f}, dopt);
  auto objective = [&] {
    EdgeUpdateOutput out = layer->forward(h, e, pairs);
    return (out.nodes * wh).sum() + (out.edges * we).sum();
  };

  auto params = layer->named_parameters();
  std::vector<std::string> names{"node.attn", "node.edge_score.weight", "node.edge_value.weight",
                                 "node.query.weight", "node.residual.weight", "edge_mlp.0.weight",
                                 "edge_mlp.2.bias", "edge_norm.weight"};
  std::vector<torch::Tensor> inputs{h, e};
  for (const auto& name : names) {
    ASSERT_TRUE(params.contains(name)) << name;
    inputs.push_back(params[name]);
  }
  auto grads = torch::autograd::grad({objective()}, inputs);
  auto value = [&] { return objective().item<double>(); };
  for (size_t k = 0; k < inputs.size(); ++k) {
    // Every entry of h and e, 10 random entries of each parameter.
    const int64_t count = k < 2 ? inputs[k].numel() : std::min<int64_t>(10, inputs[k].numel());
    torch::Tensor idx = torch::randperm(inputs[k].numel()).slice(0, 0, count);
    const std::vector<int64_t> which(idx.data_ptr<int64_t>(), idx.data_ptr<int64_t>() + count);
    const torch::Tensor autograd = grads[k].reshape({-1}).index_select(0, idx);
    const torch::Tensor numeric = test::finite_difference(value, inputs[k].detach(), which, 1e-6);
    const std::string what = k == 0 ? "nodes" : k == 1 ? "edges" : names[k - 2];
    const double rel =
        (autograd - numeric).norm().item<double>() / std::max(numeric.norm().item<double>(), 1e-12);
    EXPECT_LT(rel, 1e-5) << what << ": relative gradient error " << rel;
    EXPECT_GT(numeric.abs().max().item<double>(), 1e-6) << what << ": degenerate (zero) gradient";
    const torch::Tensor bound = 1e-5 * numeric.abs().max(autograd.abs()) + 1e-8;
    EXPECT_TRUE(((autograd - numeric).abs() <= bound).all().item<bool>())
        << what << ": worst entrywise error " << (autograd - numeric).abs().max().item<double>();
  }
}

TEST_F(SeamNetTest, EdgeUpdateAttentionOnlyListensToCandidatePairs) {
  EdgeUpdateAttention layer(EdgeUpdateAttentionOptions(6, 6, 4).heads(2).head_dim(3));
  const torch::Tensor pairs = pair_tensor({{0, 1}, {1, 0}, {2, 3}, {3, 2}});
  torch::Tensor h = torch::randn({4, 6}), e = torch::randn({4, 4});
  EdgeUpdateOutput a = layer->forward(h, e, pairs);
  EXPECT_EQ(a.nodes.sizes(), (std::vector<int64_t>{4, 6}));
  EXPECT_EQ(a.edges.sizes(), (std::vector<int64_t>{4, 4}));
  // Changing the other component (nodes 2, 3 and their edges) leaves nodes 0, 1 and edge 0→1 alone.
  torch::Tensor h2 = h.clone(), e2 = e.clone();
  h2.slice(0, 2, 4).normal_();
  e2.slice(0, 2, 4).normal_();
  EdgeUpdateOutput b = layer->forward(h2, e2, pairs);
  EXPECT_TRUE(torch::allclose(a.nodes.slice(0, 0, 2), b.nodes.slice(0, 0, 2)));
  EXPECT_TRUE(torch::allclose(a.edges.slice(0, 0, 2), b.edges.slice(0, 0, 2)));
  EXPECT_FALSE(torch::allclose(a.nodes.slice(0, 2, 4), b.nodes.slice(0, 2, 4)));
  EXPECT_THROW(layer->forward(h, e, pair_tensor({{0, 1}, {0, 1}, {2, 3}, {3, 2}})), c10::Error);
}

// --- the network ---------------------------------------------------------------------------------

TEST_F(SeamNetTest, PermutingPanelsAndPairsPermutesTheMaps) {
  const int64_t n = 4;
  const std::vector<std::pair<int64_t, int64_t>> list{{0, 1}, {1, 0}, {0, 2}, {2, 0}, {1, 3},
                                                      {3, 1}, {2, 2}, {0, 3}, {3, 0}};
  const torch::Tensor pairs = pair_tensor(list);
  const int64_t p = pairs.size(0);
  for (bool use_gnn : {true, false}) {
    SeamNet net(tiny_options().use_gnn(use_gnn));
    torch::NoGradGuard no_grad;
    const auto g = random_garment(n, 32, pairs);
    const SeamOutput a = run(net, g);

    // New panel i is old panel perm[i]; new pair row k is old row rows[k], renumbered.
    const torch::Tensor perm = torch::randperm(n), rows = torch::randperm(p);
    torch::Tensor inverse = torch::empty({n}, torch::kLong);
    inverse.index_put_({perm}, torch::arange(n));
    SeamGarmentTensors h;
    h.images = g.images.index_select(0, perm);
    h.boundary = g.boundary.index_select(0, perm);
    h.descriptors = g.descriptors.index_select(0, perm);
    h.semantics = g.semantics.index_select(0, perm);
    h.pairs = inverse.index({pairs.index_select(0, rows)});
    const SeamOutput b = run(net, h);
    EXPECT_TRUE(
        torch::allclose(b.initial_logits, a.initial_logits.index_select(0, rows), 1e-4, 1e-4));
    EXPECT_TRUE(torch::allclose(b.logits, a.logits.index_select(0, rows), 1e-4, 1e-4));
    EXPECT_TRUE(
        torch::allclose(b.edge_embeddings, a.edge_embeddings.index_select(0, rows), 1e-4, 1e-4));
  }
}

TEST_F(SeamNetTest, AblationSwitches) {
  const auto g = random_garment(3, 32, pair_tensor({{0, 1}, {1, 0}, {2, 2}}));
  const SeamNetOptions base = tiny_options();
  const int64_t p_full = parameter_count(*SeamNet(base));

  // --image-only: f_p is the bottleneck; descriptors and semantics are neither read nor needed.
  SeamNet image_only(SeamNetOptions(base).image_only(true));
  EXPECT_EQ(image_only->node_dim(), 32);
  EXPECT_FALSE(image_only->named_parameters().contains("descriptor_mlp.0.weight"));
  EXPECT_EQ(image_only->forward(g.images, {}, {}, g.boundary, g.pairs).logits.sizes(),
            (std::vector<int64_t>{3, 32, 32}));

  // --no-gnn: no refinement layers.
  SeamNet no_gnn(SeamNetOptions(base).use_gnn(false));
  EXPECT_TRUE(no_gnn->gnn().empty());
  EXPECT_LT(parameter_count(*no_gnn), p_full);
  EXPECT_EQ(run(no_gnn, g).edge_embeddings.sizes(), (std::vector<int64_t>{3, 32}));

  // --plain-cnn: the decoders read no encoder features; only the xy projection of the lowest
  // level remains, so their maps depend on the images only through the codes.
  SeamNet plain(SeamNetOptions(base).use_skips(false));
  auto plain_params = plain->named_parameters();
  EXPECT_EQ(plain_params["d1.skip3.weight"].size(1), 2);
  EXPECT_FALSE(plain_params.contains("d1.skip0.weight"));
  EXPECT_EQ(SeamNet(base)->named_parameters()["d1.skip3.weight"].size(1), 32 + 2);
  EXPECT_EQ(run(plain, g).logits.sizes(), (std::vector<int64_t>{3, 32, 32}));

  // Channel ablations: the first conv loses 9 · w_0 weights per dropped channel, and a dropped
  // channel does not change the output.
  struct Case {
    bool boundary, tangent;
    std::vector<int64_t> channels;
  };
  for (const Case& c :
       {Case{false, true, {0, 2, 3, 4}}, Case{true, false, {0, 1}}, Case{false, false, {0}}}) {
    SeamNet net(SeamNetOptions(base).use_boundary_mask(c.boundary).use_tangent_uniform(c.tangent));
    EXPECT_EQ(net->channels(), c.channels);
    EXPECT_EQ(p_full - parameter_count(*net),
              (5 - static_cast<int64_t>(c.channels.size())) * 9 * 8);
    torch::NoGradGuard no_grad;
    SeamGarmentTensors changed = g;
    changed.images = g.images.clone();
    if (!c.boundary) changed.images.select(1, 1).normal_();
    if (!c.tangent) changed.images.slice(1, 2, 5).normal_();
    EXPECT_TRUE(torch::equal(run(net, g).logits, run(net, changed).logits));
  }
}

TEST_F(SeamNetTest, ForwardBatchEqualsOneGarmentAtATime) {
  SeamNet net(tiny_options());
  torch::NoGradGuard no_grad;
  const auto g1 = random_garment(3, 32, pair_tensor({{0, 1}, {1, 0}, {1, 1}}));
  const auto g2 =
      random_garment(5, 32, pair_tensor({{0, 4}, {4, 0}, {2, 3}, {3, 2}, {1, 2}, {2, 1}}));
  const auto batch = net->forward_batch({g1, g2});
  ASSERT_EQ(batch.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const SeamOutput one = run(net, k == 0 ? g1 : g2);
    EXPECT_TRUE(torch::allclose(batch[k].initial_logits, one.initial_logits, 1e-5, 1e-5));
    EXPECT_TRUE(torch::allclose(batch[k].logits, one.logits, 1e-5, 1e-5));
    EXPECT_TRUE(torch::allclose(batch[k].edge_embeddings, one.edge_embeddings, 1e-5, 1e-5));
  }
}

// Without gradients the per-pair decoders run in chunks of 16 pairs (speed); the values must be
// those of the one-batch pass that training runs.
TEST_F(SeamNetTest, ChunkedInferenceEqualsOneBatch) {
  SeamNet net(tiny_options());
  net->eval();
  std::vector<std::pair<int64_t, int64_t>> all;
  for (int64_t a = 0; a < 6; ++a)
    for (int64_t b = 0; b < 6; ++b) all.emplace_back(a, b);  // 36 pairs, self pairs included
  const auto g = random_garment(6, 32, pair_tensor(all));
  const SeamOutput one_batch = run(net, g);  // gradients on: no chunking
  torch::NoGradGuard no_grad;
  const SeamOutput chunked = run(net, g);
  EXPECT_TRUE(torch::allclose(chunked.initial_logits, one_batch.initial_logits, 1e-5, 1e-5));
  EXPECT_TRUE(torch::allclose(chunked.logits, one_batch.logits, 1e-5, 1e-5));
  EXPECT_TRUE(torch::allclose(chunked.edge_embeddings, one_batch.edge_embeddings, 1e-5, 1e-5));
}

TEST_F(SeamNetTest, PairwiseForwardIsTheInitialMapAndPredictGivesProbabilities) {
  SeamNet net(tiny_options());
  torch::NoGradGuard no_grad;
  const auto g = random_garment(3, 32, pair_tensor({{0, 1}, {1, 0}, {0, 2}, {2, 0}, {2, 2}}));
  const SeamOutput out = run(net, g);
  torch::Tensor pairwise =
      net->forward_pairwise(g.images, g.descriptors, g.semantics, g.boundary, g.pairs);
  EXPECT_TRUE(torch::allclose(pairwise, out.initial_logits, 1e-5, 1e-5));
  // Pre-training takes any pair list, e.g. true pairs of one direction only.
  EXPECT_EQ(
      net->forward_pairwise(g.images, g.descriptors, g.semantics, g.boundary, pair_tensor({{0, 2}}))
          .sizes(),
      (std::vector<int64_t>{1, 32, 32}));

  torch::Tensor probs = net->predict(g.images, g.descriptors, g.semantics, g.boundary, g.pairs);
  torch::Tensor on = g.boundary.index_select(0, g.pairs.select(1, 0)) > 0.5;
  EXPECT_TRUE(
      torch::allclose(probs.masked_select(on), torch::sigmoid(out.logits).masked_select(on)));
  EXPECT_EQ(probs.masked_select(on.logical_not()).abs().max().item<float>(), 0.0f);
  EXPECT_FALSE(probs.requires_grad());
}

TEST_F(SeamNetTest, BadInputsThrow) {
  SeamNet net(tiny_options());
  const auto g = random_garment(3, 32, pair_tensor({{0, 1}, {1, 0}}));
  auto forward = [&](const SeamGarmentTensors& x) { return run(net, x); };
  SeamGarmentTensors bad = g;
  bad.pairs = pair_tensor({{0, 1}});  // reverse missing
  EXPECT_THROW(forward(bad), c10::Error);
  bad.pairs = pair_tensor({{0, 3}, {3, 0}});
  EXPECT_THROW(forward(bad), c10::Error);
  bad = g;
  bad.semantics = torch::Tensor();
  EXPECT_THROW(forward(bad), c10::Error);
  bad = g;
  bad.boundary = torch::zeros({3, 16, 16});
  EXPECT_THROW(forward(bad), c10::Error);
  bad = random_garment(3, 36, g.pairs);  // 36 is not divisible by 2^3
  EXPECT_THROW(forward(bad), c10::Error);
  bad = g;
  bad.images = torch::rand({3, 4, 32, 32});
  EXPECT_THROW(forward(bad), c10::Error);
  EXPECT_THROW(SeamNet(tiny_options().edge_dim(31)), c10::Error);
  EXPECT_THROW(SeamNet(tiny_options().widths({})), c10::Error);
}

// --- loss ----------------------------------------------------------------------------------------

TEST_F(SeamNetTest, LossMatchesHandValues) {
  // Two panels, 2 × 2 pixels; pair (0, 1) has a seam on two of panel 0's three boundary pixels,
  // pair (1, 0) is a false pair (targets off panel 1's boundary are ignored).
  const torch::Tensor boundary =
      torch::tensor({1, 1, 0, 1, /*panel 1*/ 1, 0, 0, 0}, torch::kFloat).view({2, 2, 2});
  const torch::Tensor pairs = pair_tensor({{0, 1}, {1, 0}});
  const double l3 = std::log(3.0);
  const torch::Tensor logits =
      torch::tensor({0.0, l3, 5.0, -l3, /*(1,0)*/ 0.0, 1.0, 2.0, 3.0}).view({2, 2, 2});
  const torch::Tensor targets = torch::tensor({1, 0, 1, 1, /*(1,0)*/ 0, 1, 1, 1}).view({2, 2, 2});
  const SeamMapLossTerms terms = seam_map_loss(logits, targets, boundary, pairs);
  // BCE (w⁺ = 4): 4 ln 2 + ln 4 + 4 ln 4 + ln 2 over 4 pixels. Dice of pair (0, 1):
  // 1 − 2 (0.5 + 0.25) / (1.5 + 2 + 1) = 2/3; pair (1, 0) has no seam and is left out.
  const double bce = 15 * std::log(2.0) / 4;
  EXPECT_NEAR(terms.bce.item<double>(), bce, 1e-5);
  EXPECT_NEAR(terms.dice.item<double>(), 2.0 / 3.0, 1e-5);
  EXPECT_NEAR(terms.total.item<double>(), bce + 2.0 / 3.0, 1e-5);

  const SeamOutput out{logits, logits, torch::zeros({2, 4})};
  const SeamLossTerms both = seam_loss(out, targets, boundary, pairs);
  EXPECT_NEAR(both.total.item<double>(), 1.5 * (bce + 2.0 / 3.0), 1e-5);
  EXPECT_NEAR(seam_loss(out, targets, boundary, pairs, SeamLossOptions().initial_weight(0))
                  .total.item<double>(),
              bce + 2.0 / 3.0, 1e-5);

  // No seam anywhere: Dice is 0 (not NaN); no boundary at all: everything 0.
  EXPECT_EQ(seam_map_loss(logits, torch::zeros({2, 2, 2}), boundary, pairs).dice.item<double>(),
            0.0);
  const SeamMapLossTerms empty = seam_map_loss(logits, targets, torch::zeros({2, 2, 2}), pairs);
  EXPECT_EQ(empty.total.item<double>(), 0.0);
}

TEST_F(SeamNetTest, ExclusiveTermPenalisesOnlyPixelsClaimedTwice) {
  // Panel 0 has boundary pixels {0, 1, 3} and two pairs, (0, 1) and the self pair (0, 0); panel 1
  // has pixel 0 and the false pair (1, 0). Pixel 0 of panel 0 is sewn by both of its pairs in the
  // ground truth (two seams meet there), so claiming it twice is allowed.
  const torch::Tensor boundary =
      torch::tensor({1, 1, 0, 1, /*panel 1*/ 1, 0, 0, 0}, torch::kFloat).view({2, 2, 2});
  const torch::Tensor pairs = pair_tensor({{0, 1}, {0, 0}, {1, 0}});
  const double l3 = std::log(3.0);
  const torch::Tensor logits = torch::tensor({l3, l3, l3, l3, /*(0,0)*/ l3, 0.0, 0.0, l3,
                                              /*(1,0)*/ 0.0, 0.0, 0.0, 0.0})
                                   .view({3, 2, 2})
                                   .requires_grad_(true);
  const torch::Tensor targets =
      torch::tensor({1, 1, 0, 0, /*(0,0)*/ 1, 0, 0, 0, /*(1,0)*/ 0, 0, 0, 0}).view({3, 2, 2});
  // Claimed S on panel 0: 1.5, 1.25, –, 1.5 against allowed C = 2, 1, –, 1; panel 1: 0.5 vs 1.
  // relu(S − C) = 0, 0.25, 0.5 and 0 over the 4 boundary pixels: 0.1875.
  const SeamMapLossTerms plain = seam_map_loss(logits, targets, boundary, pairs);
  EXPECT_EQ(plain.exclusive.item<double>(), 0.0);
  const SeamMapLossTerms with =
      seam_map_loss(logits, targets, boundary, pairs, SeamLossOptions().exclusive_weight(2.0));
  EXPECT_NEAR(with.exclusive.item<double>(), 0.1875, 1e-6);
  EXPECT_NEAR(with.total.item<double>() - plain.total.item<double>(), 2 * 0.1875, 1e-5);

  // Gradient of the added term: 2 σ'(z) / 4 at every pixel over its allowance, 0 elsewhere.
  const torch::Tensor g_with = torch::autograd::grad({with.total}, {logits})[0];
  const torch::Tensor g_plain = torch::autograd::grad({plain.total}, {logits})[0];
  const torch::Tensor diff = (g_with - g_plain).view({3, 4});
  EXPECT_NEAR(diff[0][3].item<double>(), 2 * 0.75 * 0.25 / 4, 1e-6);
  EXPECT_NEAR(diff[1][3].item<double>(), 2 * 0.75 * 0.25 / 4, 1e-6);
  EXPECT_NEAR(diff[1][1].item<double>(), 2 * 0.5 * 0.5 / 4, 1e-6);
  EXPECT_NEAR(diff[0][0].item<double>(), 0.0, 1e-7);  // allowed double claim
  EXPECT_NEAR(diff[2][0].item<double>(), 0.0, 1e-7);  // panel 1: one claim only

  // seam_loss: the pairwise initial maps never carry the term, the final maps do.
  const SeamOutput out{logits, logits, torch::zeros({3, 4})};
  const SeamLossTerms both =
      seam_loss(out, targets, boundary, pairs, SeamLossOptions().exclusive_weight(2.0));
  EXPECT_EQ(both.initial_maps.exclusive.item<double>(), 0.0);
  EXPECT_NEAR(both.total.item<double>(), 1.5 * plain.total.item<double>() + 2 * 0.1875, 1e-5);
}

// --- options, save/load --------------------------------------------------------------------------

TEST_F(SeamNetTest, OptionsJsonRoundTripAndErrors) {
  SeamNetOptions o = tiny_options()
                         .use_skips(false)
                         .image_only(true)
                         .use_tangent_uniform(false)
                         .dropout(0.25)
                         .gnn_layers(3);
  const std::string json = seam_net_options_to_json(o);
  const SeamNetOptions back = seam_net_options_from_json(json);
  EXPECT_EQ(seam_net_options_to_json(back), json);
  EXPECT_EQ(back.widths(), (std::vector<int64_t>{8, 16, 16, 32}));
  EXPECT_EQ(back.context_widths(), (std::vector<int64_t>{8, 16}));
  EXPECT_FALSE(back.use_skips());
  EXPECT_TRUE(back.image_only());
  EXPECT_EQ(back.gnn_layers(), 3);
  EXPECT_DOUBLE_EQ(back.dropout(), 0.25);
  // Missing keys take the defaults.
  EXPECT_EQ(seam_net_options_from_json("{}").widths(), SeamNetOptions().widths());
  EXPECT_EQ(seam_net_options_from_json("{\"pair_dim\": 64}").pair_dim(), 64);
  EXPECT_THROW(seam_net_options_from_json("{\"pair_dims\": 64}"), seamnet::Error);
  EXPECT_THROW(seam_net_options_from_json("{\"use_gnn\": 1}"), seamnet::Error);
  EXPECT_THROW(seam_net_options_from_json("{\"widths\": [8, 16.5]}"), seamnet::Error);
  EXPECT_THROW(seam_net_options_from_json("{\"widths\": 8}"), seamnet::Error);
  EXPECT_THROW(seam_net_options_from_json("[1, 2]"), seamnet::Error);
  EXPECT_THROW(seam_net_options_from_json("{nope"), seamnet::Error);
}

TEST_F(SeamNetTest, SaveLoadRebuildsTheNetWithItsMetadata) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("seamnet_seam_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "seam.pt").string();

  const SeamNetOptions o = tiny_options().use_tangent_uniform(false).gnn_layers(1);
  SeamNet net(o);
  const auto g = random_garment(3, 32, pair_tensor({{0, 1}, {1, 0}, {0, 2}, {2, 0}, {1, 1}}));
  torch::NoGradGuard no_grad;
  const SeamOutput a = run(net, g);
  const std::string metadata = R"({"run": "test", "epoch": 3})";
  save_seam_net(net, path, metadata);

  std::string read_back;
  SeamNet loaded = load_seam_net(path, &read_back);
  EXPECT_EQ(read_back, metadata);
  EXPECT_EQ(seam_net_options_to_json(loaded->options), seam_net_options_to_json(o));
  EXPECT_EQ(parameter_count(*loaded), parameter_count(*net));
  const SeamOutput b = run(loaded, g);
  EXPECT_TRUE(torch::equal(a.initial_logits, b.initial_logits));
  EXPECT_TRUE(torch::equal(a.logits, b.logits));
  EXPECT_TRUE(torch::equal(a.edge_embeddings, b.edge_embeddings));
  EXPECT_NO_THROW(load_seam_net(path));  // metadata not wanted

  EXPECT_THROW(save_seam_net(net, (dir / "x.pt").string(), "{not json"), seamnet::Error);
  EXPECT_FALSE(fs::exists(dir / "x.pt"));
  EXPECT_THROW(load_seam_net((dir / "missing.pt").string()), seamnet::Error);
  {
    std::ofstream bad(dir / "bad.pt", std::ios::binary);
    bad << "not a torch archive";
  }
  EXPECT_THROW(load_seam_net((dir / "bad.pt").string()), seamnet::Error);
  // A plain torch::save of the module and a topology net archive are rejected.
  torch::save(net, (dir / "plain.pt").string());
  EXPECT_THROW(load_seam_net((dir / "plain.pt").string()), seamnet::Error);
  save_topology_net(TopologyNet(TopologyNetOptions().cnn(EfficientNetOptions().num_stages(1))),
                    (dir / "topology.pt").string());
  EXPECT_THROW(load_seam_net((dir / "topology.pt").string()), seamnet::Error);
  fs::remove_all(dir);
}

// Weight averaging (nn/archive.h): every float tensor becomes the mean over the models; a model
// averaged with copies of itself is unchanged; models of other shapes are refused by name.
TEST_F(SeamNetTest, AverageIntoTakesTheMeanOfEveryTensor) {
  const SeamNetOptions o = tiny_options();
  SeamNet a(o), b(o), c(o), a_copy(o);
  torch::NoGradGuard no_grad;
  auto copy_weights = [](SeamNet& to, const SeamNet& from) {
    auto src = from->named_parameters();
    for (auto& p : to->named_parameters()) p.value().copy_(src[p.key()]);
    auto bsrc = from->named_buffers();
    for (auto& q : to->named_buffers()) q.value().copy_(bsrc[q.key()]);
  };
  copy_weights(a_copy, a);
  SeamNet mean(o);
  copy_weights(mean, a);
  average_into(*mean, {b.get(), c.get()});
  const auto pa = a->named_parameters(), pb = b->named_parameters(), pc = c->named_parameters();
  for (const auto& p : mean->named_parameters())
    EXPECT_TRUE(torch::allclose(p.value(), (pa[p.key()] + pb[p.key()] + pc[p.key()]) / 3.0, 1e-6, 1e-6)) << p.key();

  SeamNet self(o);
  copy_weights(self, a);
  average_into(*self, {a_copy.get(), a.get()});
  for (const auto& p : self->named_parameters())
    EXPECT_TRUE(torch::allclose(p.value(), pa[p.key()], 1e-6, 1e-6)) << p.key();

  SeamNet wider(tiny_options().edge_dim(64));
  EXPECT_THROW(average_into(*mean, {wider.get()}), seamnet::Error);
}

// --- overfit on synthetic garments ---------------------------------------------------------------

// Shapes: 0 square, 1 equilateral triangle, 2 disc. Seam rule, by the shapes of (a, b): the part
// of a's boundary on one side of a's centre (image axes) —
//   square→triangle: left, square→disc: right, triangle→square: bottom, disc→square: top,
//   disc→disc (self pair): bottom; every other candidate pair is false (no seam).
// The seams of one panel never overlap.
enum Side { kNone, kLeft, kRight, kTop, kBottom };

Side seam_side(int a, int b, bool self) {
  if (a == 0 && b == 1) return kLeft;
  if (a == 0 && b == 2) return kRight;
  if (a == 1 && b == 0) return kBottom;
  if (a == 2 && b == 0) return kTop;
  if (a == 2 && self) return kBottom;
  return kNone;
}

// Signed distance (px, > 0 inside) of a square, a triangle or a disc on an R×R grid.
torch::Tensor shape_sdf(int shape, int64_t r, double cx, double cy, double size, double angle) {
  torch::Tensor coords = torch::arange(r, torch::kDouble) + 0.5;
  torch::Tensor y = coords.view({r, 1}).expand({r, r}) - cy;
  torch::Tensor x = coords.view({1, r}).expand({r, r}) - cx;
  if (shape == 2) return size - (x * x + y * y).sqrt();
  const double c = std::cos(angle), s = std::sin(angle);
  torch::Tensor u = c * x + s * y, v = -s * x + c * y;
  if (shape == 0) return size - torch::max(u.abs(), v.abs());
  torch::Tensor sdf;
  for (int k = 0; k < 3; ++k) {
    const double t = 2 * M_PI * k / 3;
    torch::Tensor d = 0.5 * size - (std::cos(t) * u + std::sin(t) * v);
    sdf = k == 0 ? d : torch::min(sdf, d);
  }
  return sdf;
}

struct SyntheticPanel {
  torch::Tensor image;     // [5, R, R]
  torch::Tensor boundary;  // [R, R]
  double cx, cy;
};

SyntheticPanel synthetic_panel(int shape, int64_t r, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.08, 0.08), scale(0.28, 0.4), rot(0, 2 * M_PI);
  SyntheticPanel p;
  p.cx = r * (0.5 + jitter(rng));
  p.cy = r * (0.5 + jitter(rng));
  const double size = scale(rng) * r * (shape == 0 ? 0.8 : 1.0);
  torch::Tensor sdf = shape_sdf(shape, r, p.cx, p.cy, size, rot(rng));
  torch::Tensor mask = (sdf > 0).to(torch::kDouble);
  p.boundary = ((sdf > 0) & (sdf < 1.5)).to(torch::kDouble);
  torch::Tensor gx = (sdf.roll(-1, 1) - sdf.roll(1, 1)) * 0.5;
  torch::Tensor gy = (sdf.roll(-1, 0) - sdf.roll(1, 0)) * 0.5;
  torch::Tensor norm = (gx * gx + gy * gy).sqrt().clamp_min(1e-9);
  // Channel 4 would be the mask at the garment's common scale; here all panels share one scale.
  p.image = torch::stack({mask, p.boundary, -gy / norm * p.boundary, gx / norm * p.boundary, mask})
                .to(torch::kFloat);
  p.boundary = p.boundary.to(torch::kFloat);
  return p;
}

struct SyntheticGarment {
  SeamGarmentTensors inputs;
  torch::Tensor targets;   // [P, R, R]
  std::vector<bool> sewn;  // per pair
};

// All ordered pairs of distinct panels plus the self pairs of the panels in `self_pairs`.
SyntheticGarment synthetic_garment(const std::vector<int>& shapes,
                                   const std::vector<int>& self_pairs, int64_t r,
                                   std::mt19937& rng) {
  const int64_t n = static_cast<int64_t>(shapes.size());
  std::vector<SyntheticPanel> panels;
  for (int s : shapes) panels.push_back(synthetic_panel(s, r, rng));
  std::vector<std::pair<int64_t, int64_t>> list;
  for (int64_t a = 0; a < n; ++a)
    for (int64_t b = 0; b < n; ++b)
      if (a != b) list.emplace_back(a, b);
  for (int a : self_pairs) list.emplace_back(a, a);

  SyntheticGarment g;
  torch::Tensor coords = torch::arange(r, torch::kFloat) + 0.5;
  torch::Tensor xs = coords.view({1, r}).expand({r, r}), ys = coords.view({r, 1}).expand({r, r});
  std::vector<torch::Tensor> images, boundaries, targets;
  for (const auto& p : panels) {
    images.push_back(p.image);
    boundaries.push_back(p.boundary);
  }
  for (const auto& [a, b] : list) {
    const SyntheticPanel& p = panels[a];
    const Side side = seam_side(shapes[a], shapes[b], a == b);
    torch::Tensor half;
    switch (side) {
      case kLeft: half = xs < p.cx; break;
      case kRight: half = xs > p.cx; break;
      case kTop: half = ys < p.cy; break;
      case kBottom: half = ys > p.cy; break;
      case kNone: half = torch::zeros({r, r}, torch::kBool); break;
    }
    targets.push_back(half.to(torch::kFloat) * p.boundary);
    g.sewn.push_back(side != kNone);
  }
  g.inputs.images = torch::stack(images);
  g.inputs.boundary = torch::stack(boundaries);
  torch::Tensor area = g.inputs.images.select(1, 0).mean({1, 2});
  torch::Tensor perimeter = g.inputs.boundary.mean({1, 2});
  g.inputs.descriptors =
      torch::stack({area * 4, perimeter * 10, area.sqrt(), area.sqrt(), torch::ones({n})}, 1);
  // Ground-truth one-hot semantics, as in training (square 4, triangle 6, disc 2).
  const int64_t kLabelOf[3] = {4, 6, 2};
  g.inputs.semantics = torch::zeros({n, 12});
  for (int64_t i = 0; i < n; ++i) g.inputs.semantics[i][kLabelOf[shapes[i]]] = 1.0;
  g.inputs.pairs = pair_tensor(list);
  g.targets = torch::stack(targets);
  return g;
}

struct OverfitResult {
  double initial_loss = 0, final_loss = 0, seconds = 0;
  int steps = 0;
  double worst_false_max = 1, worst_true_dice = 0;
};

// Hard Dice (threshold 0.5) of every sewn pair and the largest probability of every false pair, on
// the boundary pixels of the pair's panel a.
void evaluate_maps(SeamNet& net, const std::vector<SyntheticGarment>& garments,
                   OverfitResult& res) {
  torch::NoGradGuard no_grad;
  res.worst_false_max = 0;
  res.worst_true_dice = 1;
  for (const auto& g : garments) {
    const auto& x = g.inputs;
    torch::Tensor probs = net->predict(x.images, x.descriptors, x.semantics, x.boundary, x.pairs);
    torch::Tensor on = x.boundary.index_select(0, x.pairs.select(1, 0)) > 0.5;
    for (int64_t k = 0; k < probs.size(0); ++k) {
      torch::Tensor pk = probs[k].masked_select(on[k]), tk = g.targets[k].masked_select(on[k]);
      if (g.sewn[k]) {
        torch::Tensor hard = (pk > 0.5).to(torch::kFloat);
        const double dice = 2 * (hard * tk).sum().item<double>() /
                            (hard.sum().item<double>() + tk.sum().item<double>());
        res.worst_true_dice = std::min(res.worst_true_dice, dice);
      } else {
        res.worst_false_max = std::max(res.worst_false_max, pk.max().item<double>());
      }
    }
  }
}

// Trains a tiny net on two garments (both per step, as the paper's batch of 2) until the loss fell
// 15× and the maps pass the checks below, or for at most kMaxSteps (a step budget, not a time budget:
// the result must not depend on how busy the machine is; it converges in 70 steps, ~15 s on 2 cores).
// Shared by the two tests.
const OverfitResult& overfit_once() {
  static const OverfitResult result = [] {
    test::set_up(/*seed=*/97);
    constexpr int kMaxSteps = 150;
    std::mt19937 rng(5);
    const int64_t r = 32;
    // Garment 1: square, triangle, disc with the disc's dart; garment 2: the same shapes in another
    // order and pose with false self pairs on the square and the triangle.
    const std::vector<SyntheticGarment> garments{synthetic_garment({0, 1, 2}, {2}, r, rng),
                                                 synthetic_garment({2, 1, 0}, {0, 1, 2}, r, rng)};
    SeamNet net(tiny_options());
    torch::optim::AdamW opt(net->parameters(), torch::optim::AdamWOptions(3e-3).weight_decay(0.01));
    std::vector<SeamGarmentTensors> batch;
    for (const auto& g : garments) batch.push_back(g.inputs);

    OverfitResult res;
    const auto t0 = std::chrono::steady_clock::now();
    for (res.steps = 0;; ++res.steps) {
      // GroupNorm and no dropout: train mode computes the same function as eval mode, so the step's
      // loss is the loss of the current weights.
      const auto outs = net->forward_batch(batch);
      torch::Tensor loss = torch::zeros({});
      for (size_t k = 0; k < garments.size(); ++k)
        loss = loss + seam_loss(outs[k], garments[k].targets, garments[k].inputs.boundary,
                                garments[k].inputs.pairs)
                              .total /
                          static_cast<double>(garments.size());
      const double value = loss.item<double>();
      if (res.steps == 0) res.initial_loss = value;
      res.final_loss = value;
      res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (res.steps % 10 == 0 && std::getenv("SEAMNET_NN_VERBOSE"))
        std::printf("[seam overfit] step %d loss %.4f %.1f s\n", res.steps, value, res.seconds);
      if (value < res.initial_loss / 15 && res.steps % 10 == 0) {
        evaluate_maps(net, garments, res);
        if (res.worst_false_max < 0.05 && res.worst_true_dice > 0.9) break;
      }
      if (res.steps >= kMaxSteps) break;
      opt.zero_grad();
      loss.backward();
      opt.step();
    }
    evaluate_maps(net, garments, res);
    std::printf(
        "[seam overfit] loss %.4f -> %.4f after %d steps, %.1f s; false max %.3f, "
        "true Dice min %.3f\n",
        res.initial_loss, res.final_loss, res.steps, res.seconds, res.worst_false_max,
        res.worst_true_dice);
    return res;
  }();
  return result;
}

TEST(SeamNetOverfitTest, LossFallsTenfoldOnTwoSyntheticGarments) {
  const OverfitResult& res = overfit_once();
  EXPECT_LT(res.final_loss, res.initial_loss / 10);
  EXPECT_LT(res.steps, 150) << "did not converge within the step budget";
}

TEST(SeamNetOverfitTest, FalsePairsDecodeEmptyAndTruePairsMatch) {
  const OverfitResult& res = overfit_once();
  EXPECT_LT(res.worst_false_max, 0.1) << "largest boundary probability of a false pair";
  EXPECT_GT(res.worst_true_dice, 0.8) << "smallest Dice of a sewn pair";
}

}  // namespace
}  // namespace seamnet::nn
