#pragma once
// Shared set-up of the network tests: thread count and seeds.

#include <torch/torch.h>

#include <cstdlib>
#include <functional>
#include <vector>

#include "seamnet/nn/runtime.h"

namespace seamnet::nn::test {

/// LibTorch threads for the tests: 2, or SEAMNET_NN_TEST_THREADS. On an oversubscribed machine
/// libgomp's spinning barriers make 2 threads up to ~50× slower than 1 for the tiny test nets
/// (OMP_WAIT_POLICY=PASSIVE in the environment removes most of that); see docs/ARCHITECTURE-nn.md.
inline int threads() {
  const char* env = std::getenv("SEAMNET_NN_TEST_THREADS");
  return env ? std::atoi(env) : 2;
}

/// Thread count and Torch seed; every nn test fixture calls this in SetUp.
inline void set_up(uint64_t seed) {
  set_num_threads(threads());
  torch::manual_seed(seed);
}

/// Central finite differences of f w.r.t. the entries `which` of `x` (flat indices; modified in
/// place, then restored). Returns the numeric derivatives [which.size()], double.
inline torch::Tensor finite_difference(const std::function<double()>& f, torch::Tensor x,
                                       const std::vector<int64_t>& which, double eps) {
  torch::NoGradGuard no_grad;
  torch::Tensor g = torch::zeros({static_cast<int64_t>(which.size())}, torch::kDouble);
  auto flat = x.view({-1});
  for (size_t k = 0; k < which.size(); ++k) {
    const double orig = flat[which[k]].item<double>();
    flat[which[k]] = orig + eps;
    const double fp = f();
    flat[which[k]] = orig - eps;
    const double fm = f();
    flat[which[k]] = orig;
    g[k] = (fp - fm) / (2 * eps);
  }
  return g;
}

}  // namespace seamnet::nn::test
