// Stage-2 seam network speed with the default widths: a training step (forward + seam loss +
// backward) of one 10-panel garment with 30 ordered candidate pairs (15 panel pairs, both orders),
// and inference (eval, no grad), at R = 32 and 64. Items are pairs. Threads:
// SEAMNET_BENCH_THREADS (default 2).
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <cstdlib>

#include "seamnet/nn/runtime.h"
#include "seamnet/nn/seam_net.h"

namespace {

using namespace seamnet::nn;

constexpr int64_t kPanels = 10;

struct BenchGarment {
  SeamGarmentTensors inputs;
  torch::Tensor targets;
};

// Random images and targets; 15 unordered panel pairs ({i, i+1 mod 10} for every i, {i, i+5} for
// i < 5), each in both orders: 30 ordered candidate pairs, 3 per panel.
BenchGarment garment(int64_t res) {
  torch::manual_seed(0);
  BenchGarment g;
  g.inputs.images = torch::rand({kPanels, 5, res, res});
  g.inputs.boundary = (torch::rand({kPanels, res, res}) < 0.1).to(torch::kFloat);
  g.inputs.images.select(1, 1).copy_(g.inputs.boundary);
  g.inputs.descriptors = torch::randn({kPanels, 5});
  g.inputs.semantics = torch::softmax(torch::randn({kPanels, 12}), 1);
  std::vector<int64_t> flat;
  for (int64_t i = 0; i < kPanels; ++i) {
    const int64_t j = (i + 1) % kPanels;
    flat.insert(flat.end(), {i, j, j, i});
  }
  for (int64_t i = 0; i < kPanels / 2; ++i) {
    const int64_t j = i + kPanels / 2;
    flat.insert(flat.end(), {i, j, j, i});
  }
  g.inputs.pairs = torch::tensor(flat, torch::kLong).view({-1, 2});
  g.targets = (torch::rand({g.inputs.pairs.size(0), res, res}) < 0.3).to(torch::kFloat);
  return g;
}

void setup_threads() {
  const char* t = std::getenv("SEAMNET_BENCH_THREADS");
  set_num_threads(t ? std::atoi(t) : 2);
}

void BM_SeamTrainStep(benchmark::State& state) {
  setup_threads();
  SeamNet net(SeamNetOptions{});
  net->train();
  const BenchGarment g = garment(state.range(0));
  const auto& x = g.inputs;
  auto step = [&] {
    net->zero_grad();
    const SeamOutput out = net->forward(x.images, x.descriptors, x.semantics, x.boundary, x.pairs);
    seam_loss(out, g.targets, x.boundary, x.pairs).total.backward();
  };
  step();  // untimed: oneDNN creates its kernels and the allocator its buffers on the first call
  for (auto _ : state) step();
  state.SetItemsProcessed(state.iterations() * x.pairs.size(0));
}
BENCHMARK(BM_SeamTrainStep)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SeamInference(benchmark::State& state) {
  setup_threads();
  SeamNet net(SeamNetOptions{});
  net->eval();
  const BenchGarment g = garment(state.range(0));
  const auto& x = g.inputs;
  auto predict = [&] {
    return net->predict(x.images, x.descriptors, x.semantics, x.boundary, x.pairs);
  };
  predict();  // untimed first call, as above
  for (auto _ : state) benchmark::DoNotOptimize(predict());
  state.SetItemsProcessed(state.iterations() * x.pairs.size(0));
}
BENCHMARK(BM_SeamInference)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
