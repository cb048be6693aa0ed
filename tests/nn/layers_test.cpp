// Tests of the two building blocks of the topology network: the EfficientNet panel encoder
// (seamnet/nn/efficientnet.h) and the graph attention layer (seamnet/nn/graph_attention.h).
// One file for both to keep the number of Torch translation units (compile time) low.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <functional>
#include <iostream>

#include "seamnet/nn/efficientnet.h"
#include "seamnet/nn/graph_attention.h"
#include "nn_test_util.h"
#include "seamnet/nn/runtime.h"
#include "seamnet/nn/topology_net.h"

namespace seamnet::nn {
namespace {

class LayersTest : public ::testing::Test {
 protected:
  void SetUp() override { test::set_up(/*seed=*/1234); }
};

EfficientNetOptions tiny_cnn() {
  return EfficientNetOptions().width_mult(0.25).depth_mult(0.25).num_stages(4).embed_dim(16)
      .mlp_hidden(32);
}

// --- EfficientNet --------------------------------------------------------------------------------

TEST_F(LayersTest, NormGroupCountKeepsFourChannelsPerGroup) {
  EXPECT_EQ(norm_group_count(32, 8), 8);
  EXPECT_EQ(norm_group_count(16, 8), 4);
  EXPECT_EQ(norm_group_count(8, 8), 2);
  EXPECT_EQ(norm_group_count(24, 8), 6);
  EXPECT_EQ(norm_group_count(6, 8), 1);
  EXPECT_EQ(norm_group_count(480, 8), 8);
}

TEST_F(LayersTest, MBConvShapesAndResidual) {
  MBConv same(MBConvOptions(16, 16).expand_ratio(6).kernel_size(5));
  EXPECT_TRUE(same->has_residual());
  EXPECT_EQ(same->forward(torch::randn({3, 16, 9, 9})).sizes(), (std::vector<int64_t>{3, 16, 9, 9}));
  MBConv down(MBConvOptions(16, 24).stride(2));
  EXPECT_FALSE(down->has_residual());
  EXPECT_EQ(down->forward(torch::randn({2, 16, 9, 9})).sizes(), (std::vector<int64_t>{2, 24, 5, 5}));
  MBConv no_expand(MBConvOptions(8, 8).expand_ratio(1).se_ratio(0).norm(NormKind::kBatchNorm));
  EXPECT_EQ(no_expand->forward(torch::randn({2, 8, 4, 4})).sizes(), (std::vector<int64_t>{2, 8, 4, 4}));
}

TEST_F(LayersTest, EfficientNetDefaultShapesAt64And128) {
  EfficientNet net(EfficientNetOptions{});
  net->eval();
  EXPECT_EQ(net->stage_channels().size(), 8u);  // stem + 7 stages
  int64_t sum = 0;
  for (int64_t c : net->stage_channels()) sum += c;
  EXPECT_EQ(net->pooled_dim(), sum);
  torch::NoGradGuard no_grad;
  for (int64_t r : {64, 128}) {
    EXPECT_EQ(net->forward(torch::randn({3, 5, r, r})).sizes(), (std::vector<int64_t>{3, 256}));
  }
}

TEST_F(LayersTest, GroupNormMakesPanelsIndependentOfTheirBatch) {
  // The reason for GroupNorm: a panel's embedding does not depend on which panels share its batch,
  // in train mode as in eval mode.
  EfficientNet net(tiny_cnn());
  net->train();
  torch::Tensor x = torch::randn({4, 5, 32, 32});
  torch::Tensor all = net->forward(x);
  torch::Tensor one = net->forward(x.slice(0, 2, 3));
  EXPECT_TRUE(torch::allclose(all.slice(0, 2, 3), one, 1e-5, 1e-5));
}

TEST_F(LayersTest, ChannelAblationsReallyRemoveChannels) {
  struct Case {
    bool boundary, tangent;
    std::vector<int64_t> channels;
  };
  for (const Case& c : {Case{true, true, {0, 1, 2, 3, 4}}, Case{false, true, {0, 2, 3, 4}},
                        Case{true, false, {0, 1}}, Case{false, false, {0}}}) {
    PanelEncoder enc(PanelEncoderOptions().use_boundary_mask(c.boundary).use_tangent_distance(
        c.tangent).cnn(tiny_cnn()));
    EXPECT_EQ(enc->channels(), c.channels);
    // The stem's first conv has exactly the kept channels as input.
    torch::Tensor stem_w = enc->named_parameters()["cnn.stem.0.weight"];
    EXPECT_EQ(stem_w.size(1), static_cast<int64_t>(c.channels.size()));
    EXPECT_EQ(enc->out_dim(), 16 + 5);

    // Changing a removed channel does not change the output.
    enc->eval();
    torch::NoGradGuard no_grad;
    torch::Tensor x = torch::randn({2, 5, 32, 32}), d = torch::randn({2, 5});
    torch::Tensor y = enc->forward(x, d);
    torch::Tensor x2 = x.clone();
    if (!c.boundary) x2.select(1, 1).normal_();
    if (!c.tangent) x2.slice(1, 2, 5).normal_();
    torch::Tensor y2 = enc->forward(x2, d);
    if (!c.boundary || !c.tangent) {
      EXPECT_TRUE(torch::equal(y, y2));
    }
    // Descriptors are passed through unchanged as the last 5 columns.
    EXPECT_TRUE(torch::equal(y.slice(1, 16, 21), d));
  }
  EXPECT_THROW(PanelEncoder(PanelEncoderOptions().image_channels(4).use_boundary_mask(false)),
               c10::Error);
}

TEST_F(LayersTest, PanelEncoderRejectsBadShapes) {
  PanelEncoder enc(PanelEncoderOptions().cnn(tiny_cnn()));
  EXPECT_THROW(enc->forward(torch::randn({2, 4, 32, 32}), torch::randn({2, 5})), c10::Error);
  EXPECT_THROW(enc->forward(torch::randn({2, 5, 32, 32}), torch::randn({3, 5})), c10::Error);
  EXPECT_THROW(enc->forward(torch::randn({2, 5, 32, 32}), torch::Tensor()), c10::Error);
}

// --- Graph attention -----------------------------------------------------------------------------

// All flat indices of x, or `limit` random distinct ones when x is larger.
std::vector<int64_t> entries(const torch::Tensor& x, int64_t limit) {
  torch::Tensor idx = x.numel() <= limit ? torch::arange(x.numel()) : torch::randperm(x.numel()).slice(0, 0, limit);
  return std::vector<int64_t>(idx.data_ptr<int64_t>(), idx.data_ptr<int64_t>() + idx.numel());
}

// Relative error ‖autograd − numeric‖ / ‖numeric‖ < 1e-5, plus an entrywise check whose absolute
// floor (1e-8) sits above the finite-difference round-off (≈ 1e-16 · |f| / eps ≈ 1e-9).
void expect_gradients_match(const torch::Tensor& autograd, const torch::Tensor& numeric,
                            const std::string& what) {
  const double rel = (autograd - numeric).norm().item<double>() /
                     std::max(numeric.norm().item<double>(), 1e-12);
  EXPECT_LT(rel, 1e-5) << what << ": relative gradient error " << rel;
  EXPECT_GT(numeric.abs().max().item<double>(), 1e-6) << what << ": degenerate (zero) gradient";
  const torch::Tensor bound = 1e-5 * numeric.abs().max(autograd.abs()) + 1e-8;
  EXPECT_TRUE(((autograd - numeric).abs() <= bound).all().item<bool>())
      << what << ": worst entrywise error " << (autograd - numeric).abs().max().item<double>();
}

TEST_F(LayersTest, GraphAttentionGradientsMatchFiniteDifferences) {
  const int64_t n = 5, din = 6, dout = 7, f = 3;
  for (bool sparse : {false, true}) {
    GraphAttention layer(GraphAttentionOptions(din, dout, f).heads(2).head_dim(4).ffn_mult(2));
    layer->to(torch::kDouble);
    auto dopt = torch::TensorOptions().dtype(torch::kDouble);
    torch::Tensor h = torch::randn({n, din}, dopt).requires_grad_(true);
    torch::Tensor e = torch::randn({n, n, f}, dopt).requires_grad_(true);
    torch::Tensor mask = sparse ? torch::rand({n, n}) < 0.5 : torch::Tensor();
    // A fixed random read-out: the plain sum of a LayerNorm output is ~constant.
    torch::Tensor w = torch::randn({n, dout}, dopt);
    auto objective = [&] { return (layer->forward(h, e, mask) * w).sum(); };

    auto params = layer->named_parameters();
    std::vector<std::string> names{"attn", "query.weight", "key.weight", "edge_score.weight",
                                   "value.weight", "edge_value.weight", "residual.weight",
                                   "out.bias", "norm1.weight", "ffn.0.weight"};
    std::vector<torch::Tensor> inputs{h, e};
    for (const auto& name : names) {
      ASSERT_TRUE(params.contains(name)) << name;
      inputs.push_back(params[name]);
    }
    auto grads = torch::autograd::grad({objective()}, inputs);
    auto value = [&] { return objective().item<double>(); };
    // Every entry of the inputs, 8 random entries of each checked parameter.
    for (size_t k = 0; k < inputs.size(); ++k) {
      const auto which = entries(inputs[k], k < 2 ? inputs[k].numel() : 8);
      const torch::Tensor autograd = grads[k].reshape({-1}).index_select(
          0, torch::tensor(which, torch::kLong));
      expect_gradients_match(autograd, test::finite_difference(value, inputs[k].detach(), which, 1e-6),
                             k == 0 ? "h" : k == 1 ? "edges" : names[k - 2]);
    }
  }
}

TEST_F(LayersTest, GraphAttentionIsPermutationEquivariant) {
  const int64_t n = 7;
  GraphAttention layer(GraphAttentionOptions(10, 12, 4).heads(3).head_dim(5));
  layer->eval();
  torch::Tensor h = torch::randn({n, 10}), e = torch::randn({n, n, 4});
  torch::Tensor mask = torch::rand({n, n}) < 0.6;
  torch::Tensor perm = torch::randperm(n);
  for (bool use_mask : {false, true}) {
    torch::Tensor m = use_mask ? mask : torch::Tensor();
    torch::Tensor y = layer->forward(h, e, m);
    torch::Tensor pm = use_mask ? mask.index_select(0, perm).index_select(1, perm) : torch::Tensor();
    torch::Tensor yp =
        layer->forward(h.index_select(0, perm), e.index_select(0, perm).index_select(1, perm), pm);
    EXPECT_TRUE(torch::allclose(yp, y.index_select(0, perm), 1e-5, 1e-5));
  }
}

TEST_F(LayersTest, GraphAttentionRespectsTheMaskAndAddsSelfLoops) {
  const int64_t n = 6;
  GraphAttention layer(GraphAttentionOptions(8, 8, 2).heads(2).head_dim(4));
  torch::Tensor h = torch::randn({n, 8}), e = torch::randn({n, n, 2});
  torch::Tensor mask = torch::rand({n, n}) < 0.4;
  mask[2] = torch::zeros({n}, torch::kBool);  // node 2 has no neighbours: only its self-loop
  layer->forward(h, e, mask);
  torch::Tensor alpha = layer->last_attention();  // [N, N, heads]
  EXPECT_EQ(alpha.sizes(), (std::vector<int64_t>{n, n, 2}));
  EXPECT_TRUE(torch::allclose(alpha.sum(1), torch::ones({n, 2}), 1e-6, 1e-6));
  torch::Tensor allowed = mask.logical_or(torch::eye(n, torch::kBool)).unsqueeze(-1).expand_as(alpha);
  EXPECT_EQ(alpha.masked_select(allowed.logical_not()).abs().max().item<float>(), 0.0f);
  EXPECT_NEAR(alpha[2][2][0].item<float>(), 1.0f, 1e-6);
  EXPECT_FALSE(torch::isnan(layer->forward(h, e, mask)).any().item<bool>());
  // Changing a masked-out neighbour's features does not change node 2.
  torch::Tensor y = layer->forward(h, e, mask);
  torch::Tensor h2 = h.clone();
  h2[(2 + 1) % n].normal_();
  EXPECT_TRUE(torch::allclose(layer->forward(h2, e, mask)[2], y[2]));
}

TEST_F(LayersTest, GraphAttentionWithoutEdgeFeaturesHasNoEdgeWeights) {
  GraphAttention with(GraphAttentionOptions(8, 8, 3).heads(2).head_dim(4));
  GraphAttention without(GraphAttentionOptions(8, 8, 0).heads(2).head_dim(4));
  EXPECT_EQ(parameter_count(*with) - parameter_count(*without), 2 * 3 * 2 * 4);
  EXPECT_FALSE(without->named_parameters().contains("edge_score.weight"));
  EXPECT_EQ(without->forward(torch::randn({4, 8})).sizes(), (std::vector<int64_t>{4, 8}));
  EXPECT_THROW(with->forward(torch::randn({4, 8})), c10::Error);
  EXPECT_THROW(with->forward(torch::randn({4, 8}), torch::randn({4, 3, 3})), c10::Error);
}

}  // namespace
}  // namespace seamnet::nn
