// Tests of the stage-1 topology network (seamnet/nn/topology_net.h): shapes, symmetry,
// permutation equivariance, ablation switches, batching, save/load, and an overfit run on
// synthetic garments (which also exercises losses.h and graph_sampling.h end to end).

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "seamnet/core/error.h"
#include "seamnet/nn/graph_sampling.h"
#include "seamnet/nn/losses.h"
#include "nn_test_util.h"
#include "seamnet/nn/runtime.h"
#include "seamnet/nn/topology_net.h"

namespace seamnet::nn {
namespace {

class TopologyNetTest : public ::testing::Test {
 protected:
  void SetUp() override { test::set_up(/*seed=*/4321); }
};

TopologyNetOptions tiny_options() {
  return TopologyNetOptions()
      .cnn(EfficientNetOptions().width_mult(0.25).depth_mult(0.25).num_stages(4).embed_dim(24)
               .mlp_hidden(48))
      .hidden_dim(32)
      .heads(2)
      .head_dim(8)
      .head_hidden(32)
      .pair_dim(16)
      .dropout(0.0);
}

struct RandomGarment {
  torch::Tensor images, descriptors, pair_features;
};

RandomGarment random_garment(int64_t n, int64_t r, int64_t f = 4) {
  return {torch::rand({n, 5, r, r}), torch::randn({n, 5}), torch::randn({n, n, f})};
}

TEST_F(TopologyNetTest, DefaultNetShapesAndSymmetryAtR64) {
  TopologyNet net;  // paper defaults: 261-d nodes, 3 GAT layers, 12 labels
  EXPECT_EQ(net->node_dim(), 261);
  EXPECT_EQ(net->gnn().size(), 3u);
  net->eval();
  torch::NoGradGuard no_grad;
  auto g = random_garment(6, 64);
  TopologyOutput out = net->forward(g.images, g.descriptors, g.pair_features);
  EXPECT_EQ(out.label_logits.sizes(), (std::vector<int64_t>{6, 12}));
  EXPECT_EQ(out.conn_logits.sizes(), (std::vector<int64_t>{6, 6}));
  EXPECT_EQ(out.node_embeddings.sizes(), (std::vector<int64_t>{6, 256}));
  EXPECT_TRUE(torch::equal(out.conn_logits, out.conn_logits.transpose(0, 1)));
  EXPECT_TRUE(torch::isfinite(out.label_logits).all().item<bool>());
}

TEST_F(TopologyNetTest, ConnectivityIsSymmetricEvenForAntisymmetricPairFeatures) {
  TopologyNet net(tiny_options());
  auto g = random_garment(5, 32);
  // sin θ flips sign with the pair order: make the pair features antisymmetric.
  torch::Tensor pf = g.pair_features - g.pair_features.transpose(0, 1);
  torch::Tensor mask = torch::rand({5, 5}) < 0.5;  // not even a symmetric mask
  TopologyOutput out = net->forward(g.images, g.descriptors, pf, mask);
  EXPECT_TRUE(torch::equal(out.conn_logits, out.conn_logits.transpose(0, 1)));
}

TEST_F(TopologyNetTest, PermutingPanelsPermutesPredictions) {
  for (bool use_gnn : {true, false}) {
    TopologyNet net(tiny_options().use_gnn(use_gnn));
    net->eval();
    torch::NoGradGuard no_grad;
    const int64_t n = 7;
    auto g = random_garment(n, 32);
    torch::Tensor perm = torch::randperm(n);
    TopologyOutput a = net->forward(g.images, g.descriptors, g.pair_features);
    TopologyOutput b = net->forward(g.images.index_select(0, perm),
                                    g.descriptors.index_select(0, perm),
                                    g.pair_features.index_select(0, perm).index_select(1, perm));
    EXPECT_TRUE(torch::allclose(b.label_logits, a.label_logits.index_select(0, perm), 1e-4, 1e-5));
    EXPECT_TRUE(torch::allclose(b.conn_logits,
                                a.conn_logits.index_select(0, perm).index_select(1, perm), 1e-4,
                                1e-5));
  }
}

TEST_F(TopologyNetTest, AblationSwitchesRemoveExactlyTheirWeights) {
  const TopologyNetOptions base = tiny_options();
  TopologyNet full(base);
  const int64_t p_full = parameter_count(*full);
  const int64_t inner = base.heads() * base.head_dim();
  const int64_t f = base.pair_feature_dim();
  // The pair features enter every attention layer raw (F input columns of each edge projection).
  for (const auto& layer : full->gnn()) {
    EXPECT_EQ(layer->named_parameters()["edge_score.weight"].sizes(),
              (std::vector<int64_t>{inner, f}));
  }

  // No edge features: per GAT layer the score and message projections of f (F × inner each), and
  // the F input columns of the connectivity head's first layer.
  TopologyNet no_edges(TopologyNetOptions(base).use_edge_features(false));
  EXPECT_EQ(no_edges->edge_dim(), 0);
  EXPECT_EQ(p_full - parameter_count(*no_edges),
            base.gnn_layers() * 2 * f * inner + f * base.head_hidden());
  // ... and the pair features are really ignored.
  no_edges->eval();
  {
    torch::NoGradGuard no_grad;
    auto g = random_garment(4, 32);
    TopologyOutput a = no_edges->forward(g.images, g.descriptors, {});
    TopologyOutput b = no_edges->forward(g.images, g.descriptors, torch::randn({4, 4, 4}));
    EXPECT_TRUE(torch::equal(a.conn_logits, b.conn_logits));
  }

  // No GNN: no attention layers, heads read the 24 + 5 = 29-d encoder features.
  TopologyNet no_gnn(TopologyNetOptions(base).use_gnn(false));
  EXPECT_TRUE(no_gnn->gnn().empty());
  EXPECT_LT(parameter_count(*no_gnn), p_full);
  {
    auto g = random_garment(4, 32);
    TopologyOutput out = no_gnn->forward(g.images, g.descriptors, g.pair_features);
    EXPECT_EQ(out.node_embeddings.size(1), 29);
    EXPECT_EQ(out.label_logits.sizes(), (std::vector<int64_t>{4, 12}));
  }

  // Channel ablations: the stem conv (3×3, no bias) loses 9 · stem_channels weights per channel.
  const int64_t stem = full->encoder()->named_parameters()["cnn.stem.0.weight"].size(0);
  TopologyNet no_boundary(TopologyNetOptions(base).use_boundary_mask(false));
  EXPECT_EQ(p_full - parameter_count(*no_boundary), 1 * 9 * stem);
  TopologyNet no_tangent(TopologyNetOptions(base).use_tangent_distance(false));
  EXPECT_EQ(p_full - parameter_count(*no_tangent), 3 * 9 * stem);
  TopologyNet mask_only(TopologyNetOptions(base).use_boundary_mask(false).use_tangent_distance(false));
  EXPECT_EQ(p_full - parameter_count(*mask_only), 4 * 9 * stem);
  EXPECT_EQ(mask_only->encoder()->channels(), std::vector<int64_t>{0});
}

TEST_F(TopologyNetTest, ForwardBatchEqualsOneGarmentAtATime) {
  TopologyNet net(tiny_options());
  net->eval();
  torch::NoGradGuard no_grad;
  auto g1 = random_garment(4, 32), g2 = random_garment(7, 32);
  torch::Tensor adj2 = torch::rand({7, 7}) < 0.5;
  auto batch = net->forward_batch({{g1.images, g1.descriptors, g1.pair_features, {}},
                                   {g2.images, g2.descriptors, g2.pair_features, adj2}});
  ASSERT_EQ(batch.size(), 2u);
  TopologyOutput a = net->forward(g1.images, g1.descriptors, g1.pair_features);
  TopologyOutput b = net->forward(g2.images, g2.descriptors, g2.pair_features, adj2);
  EXPECT_TRUE(torch::allclose(batch[0].label_logits, a.label_logits, 1e-5, 1e-5));
  EXPECT_TRUE(torch::allclose(batch[0].conn_logits, a.conn_logits, 1e-5, 1e-5));
  EXPECT_TRUE(torch::allclose(batch[1].label_logits, b.label_logits, 1e-5, 1e-5));
  EXPECT_TRUE(torch::allclose(batch[1].conn_logits, b.conn_logits, 1e-5, 1e-5));
}

TEST_F(TopologyNetTest, BadInputsThrow) {
  TopologyNet net(tiny_options());
  auto g = random_garment(4, 32);
  EXPECT_THROW(net->forward(g.images, g.descriptors, torch::randn({4, 4, 3})), c10::Error);
  EXPECT_THROW(net->forward(g.images, g.descriptors, {}), c10::Error);
  EXPECT_THROW(net->forward(g.images, g.descriptors, g.pair_features, torch::ones({3, 3})),
               c10::Error);
  EXPECT_THROW(net->forward(g.images, torch::randn({4, 6}), g.pair_features), c10::Error);
}

TEST_F(TopologyNetTest, OptionsJsonRoundTripAndErrors) {
  TopologyNetOptions o = tiny_options().use_gnn(false).use_boundary_mask(false).pair_feature_dim(3);
  o.cnn().norm(NormKind::kBatchNorm);
  const std::string json = topology_net_options_to_json(o);
  TopologyNetOptions back = topology_net_options_from_json(json);
  EXPECT_EQ(topology_net_options_to_json(back), json);
  EXPECT_FALSE(back.use_gnn());
  EXPECT_EQ(back.cnn().norm(), NormKind::kBatchNorm);
  EXPECT_EQ(back.pair_feature_dim(), 3);
  // Missing keys take the defaults.
  EXPECT_EQ(topology_net_options_from_json("{}").hidden_dim(), TopologyNetOptions().hidden_dim());
  EXPECT_THROW(topology_net_options_from_json("{\"hiden_dim\": 3}"), seamnet::Error);
  EXPECT_THROW(topology_net_options_from_json("{\"use_gnn\": 1}"), seamnet::Error);
  EXPECT_THROW(topology_net_options_from_json("{\"cnn\": {\"norm\": \"layer\"}}"), seamnet::Error);
  EXPECT_THROW(topology_net_options_from_json("{nope"), seamnet::Error);
}

TEST_F(TopologyNetTest, SaveLoadRebuildsTheNetFromTheFileAlone) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("seamnet_nn_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "topology.pt").string();

  TopologyNetOptions o = tiny_options().use_tangent_distance(false).gnn_layers(2);
  o.cnn().norm(NormKind::kBatchNorm);  // has buffers (running stats) that must round-trip too
  TopologyNet net(o);
  net->train();
  auto g = random_garment(5, 32);
  net->forward(g.images, g.descriptors, g.pair_features);  // moves the BatchNorm running stats
  net->eval();
  torch::NoGradGuard no_grad;
  TopologyOutput a = net->forward(g.images, g.descriptors, g.pair_features);
  save_topology_net(net, path);

  TopologyNet loaded = load_topology_net(path);
  loaded->eval();
  EXPECT_EQ(topology_net_options_to_json(loaded->options), topology_net_options_to_json(o));
  EXPECT_EQ(parameter_count(*loaded), parameter_count(*net));
  TopologyOutput b = loaded->forward(g.images, g.descriptors, g.pair_features);
  EXPECT_TRUE(torch::equal(a.label_logits, b.label_logits));
  EXPECT_TRUE(torch::equal(a.conn_logits, b.conn_logits));

  EXPECT_THROW(load_topology_net((dir / "missing.pt").string()), seamnet::Error);
  {
    std::ofstream bad(dir / "bad.pt", std::ios::binary);
    bad << "not a torch archive";
  }
  EXPECT_THROW(load_topology_net((dir / "bad.pt").string()), seamnet::Error);
  // A plain torch::save of the module (no options inside) is rejected with a clear error.
  torch::save(net, (dir / "plain.pt").string());
  EXPECT_THROW(load_topology_net((dir / "plain.pt").string()), seamnet::Error);
  fs::remove_all(dir);
}

// --- overfit on synthetic garments ---------------------------------------------------------------

// Signed distance (px, > 0 inside) of a square, an equilateral triangle or a disc on an R×R grid.
torch::Tensor shape_sdf(int shape, int64_t r, double cx, double cy, double size, double angle) {
  torch::Tensor coords = torch::arange(r, torch::kDouble) + 0.5;
  torch::Tensor y = coords.view({r, 1}).expand({r, r}) - cy;
  torch::Tensor x = coords.view({1, r}).expand({r, r}) - cx;
  if (shape == 2) return size - (x * x + y * y).sqrt();  // disc, radius = size
  const double c = std::cos(angle), s = std::sin(angle);
  torch::Tensor u = c * x + s * y, v = -s * x + c * y;
  if (shape == 0) return size - torch::max(u.abs(), v.abs());  // square, half side = size
  torch::Tensor sdf;  // triangle: circumradius = size, inradius = size / 2
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * M_PI * k / 3;
    torch::Tensor d = 0.5 * size - (std::cos(a) * u + std::sin(a) * v);
    sdf = k == 0 ? d : torch::min(sdf, d);
  }
  return sdf;
}

// The 5-channel stack the data side will produce: mask, boundary, tangent (x, y), distance.
torch::Tensor panel_image(int shape, int64_t r, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.1, 0.1), scale(0.25, 0.4), rot(0, 2 * M_PI);
  const double size = scale(rng) * r;
  torch::Tensor sdf = shape_sdf(shape, r, r * (0.5 + jitter(rng)), r * (0.5 + jitter(rng)),
                                shape == 0 ? size * 0.8 : size, rot(rng));
  torch::Tensor mask = (sdf > 0).to(torch::kDouble);
  torch::Tensor boundary = ((sdf > 0) & (sdf < 1.5)).to(torch::kDouble);
  torch::Tensor gx = (sdf.roll(-1, 1) - sdf.roll(1, 1)) * 0.5;
  torch::Tensor gy = (sdf.roll(-1, 0) - sdf.roll(1, 0)) * 0.5;
  torch::Tensor norm = (gx * gx + gy * gy).sqrt().clamp_min(1e-9);
  torch::Tensor tx = -gy / norm * boundary, ty = gx / norm * boundary;
  torch::Tensor dist = sdf.clamp_min(0) / (0.25 * r);
  return torch::stack({mask, boundary, tx, ty, dist}).to(torch::kFloat);
}

struct SyntheticGarment {
  torch::Tensor images, descriptors, pair_features, labels, conn;
};

// Labels by shape (square → front bodice 4, triangle → front skirt 6, disc → left sleeve 2);
// seams by rule: square–triangle and square–disc pairs are sewn, nothing else.
SyntheticGarment synthetic_garment(const std::vector<int>& shapes, int64_t r, std::mt19937& rng) {
  const int64_t n = static_cast<int64_t>(shapes.size());
  const int64_t kLabelOf[3] = {4, 6, 2};
  std::vector<torch::Tensor> images;
  SyntheticGarment g;
  g.labels = torch::empty({n}, torch::kLong);
  g.conn = torch::zeros({n, n}, torch::kBool);
  for (int64_t i = 0; i < n; ++i) {
    images.push_back(panel_image(shapes[i], r, rng));
    g.labels[i] = kLabelOf[shapes[i]];
    for (int64_t j = 0; j < n; ++j) {
      const bool sewn = i != j && ((shapes[i] == 0) != (shapes[j] == 0));
      g.conn[i][j] = sewn;
    }
  }
  g.images = torch::stack(images);
  // Descriptors: area and perimeter proxies from the mask, bbox proxies, scale 1; normalised.
  torch::Tensor area = g.images.select(1, 0).mean({1, 2});
  torch::Tensor perim = g.images.select(1, 1).mean({1, 2});
  g.descriptors = torch::stack({area * 4, perim * 10, area.sqrt(), area.sqrt(), torch::ones({n})}, 1);
  // Pair features: (cos θ, sin θ, consistency, similarity) from a random relative angle.
  torch::Tensor theta = torch::rand({n, n}) * 2 * M_PI;
  theta = theta - theta.transpose(0, 1);
  torch::Tensor sim = torch::rand({n, n});
  sim = 0.5 * (sim + sim.transpose(0, 1));
  g.pair_features = torch::stack({theta.cos(), theta.sin(), 0.5 * (1 - theta.cos()), sim}, -1);
  return g;
}

TEST_F(TopologyNetTest, OverfitsSyntheticGarments) {
  std::mt19937 rng(7);
  const int64_t r = 32;
  std::vector<SyntheticGarment> garments{
      synthetic_garment({0, 1, 2, 0}, r, rng), synthetic_garment({1, 2, 1, 0, 2}, r, rng),
      synthetic_garment({0, 0, 1, 2}, r, rng), synthetic_garment({2, 1, 0}, r, rng)};
  std::vector<torch::Tensor> labels, conns;
  for (const auto& g : garments) {
    labels.push_back(g.labels);
    conns.push_back(g.conn);
  }
  const torch::Tensor prior = estimate_label_prior(labels, conns, 12, /*smoothing=*/0.0);
  EXPECT_FLOAT_EQ(prior[4][6].item<float>(), 1.0f);
  EXPECT_FLOAT_EQ(prior[6][2].item<float>(), 0.0f);

  TopologyNet net(tiny_options());
  const auto loss_options = TopologyLossOptions().consistency_weight(0.1).pos_weight(1.0);
  auto evaluate = [&] {
    torch::NoGradGuard no_grad;
    net->eval();
    std::vector<GarmentTensors> batch;
    for (const auto& g : garments) batch.push_back({g.images, g.descriptors, g.pair_features, {}});
    auto outs = net->forward_batch(batch);
    double total = 0;
    for (size_t k = 0; k < garments.size(); ++k)
      total += topology_loss(outs[k], garments[k].labels, garments[k].conn, prior, loss_options)
                   .total.item<double>();
    net->train();
    return total / garments.size();
  };

  const double initial = evaluate();
  torch::optim::AdamW opt(net->parameters(),
                          torch::optim::AdamWOptions(3e-3).weight_decay(0.01));
  std::mt19937 graph_rng(11);
  const auto t0 = std::chrono::steady_clock::now();
  double final_loss = initial;
  int step = 0;
  for (; step < 400; ++step) {
    std::vector<GarmentTensors> batch;
    std::vector<torch::Tensor> nodes_per_garment;
    // Two garments per step, as in the paper's batch size; the graph is sampled per garment from
    // the current CNN embedding (top-k), the ground truth (noisy) or fully connected.
    for (int k = 0; k < 2; ++k) {
      const auto& g = garments[(2 * step + k) % garments.size()];
      batch.push_back({g.images, g.descriptors, g.pair_features, {}});
    }
    std::vector<torch::Tensor> imgs{batch[0].images, batch[1].images};
    std::vector<torch::Tensor> descs{batch[0].descriptors, batch[1].descriptors};
    torch::Tensor nodes = net->encode(torch::cat(imgs), torch::cat(descs));
    torch::Tensor loss = torch::zeros({});
    int64_t start = 0;
    for (int k = 0; k < 2; ++k) {
      const auto& g = garments[(2 * step + k) % garments.size()];
      const int64_t n = g.images.size(0);
      torch::Tensor node_k = nodes.narrow(0, start, n);
      start += n;
      SampledGraph graph =
          sample_training_graph(g.conn, net->cnn_embedding(node_k).detach(), graph_rng);
      TopologyOutput out = net->forward_graph(node_k, g.pair_features, graph.adjacency);
      loss = loss + topology_loss(out, g.labels, g.conn, prior, loss_options).total / 2;
    }
    opt.zero_grad();
    loss.backward();
    opt.step();
    if (step % 5 == 4) {
      final_loss = evaluate();
      if (std::getenv("SEAMNET_NN_VERBOSE")) std::printf("[overfit] step %d loss %.4f\n", step + 1, final_loss);
      if (final_loss < initial / 15) break;  // a margin over the required 10×
    }
  }
  final_loss = evaluate();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[overfit] loss %.4f -> %.4f after %d steps, %.1f s\n", initial, final_loss, step + 1,
              seconds);
  EXPECT_LT(final_loss, initial / 10);
  EXPECT_LT(step, 400) << "did not converge within the step budget";  // ~40 steps, ~8 s on 2 cores
}

}  // namespace
}  // namespace seamnet::nn
