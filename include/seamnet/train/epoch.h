#pragma once
/// The epoch loop both trainers share: the epoch's random order of garments, one optimiser step
/// per batch (learning rate, mean loss, clipped gradients, AdamW), the progress bar, and the time
/// budget. What a step computes stays with each trainer (`loss_of`).
#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace seamnet::train {

/// The epoch's generator, seeded from the run's seed and the epoch (torch's generator is seeded
/// too, for dropout and sampling inside the networks), and the order of `count` garments it
/// shuffles, cut to the first `take` (≤ 0: all).
struct EpochDraw {
  std::mt19937 rng;
  std::vector<size_t> order;
};
EpochDraw draw_epoch(uint64_t seed, int64_t epoch, size_t count, int64_t take = 0);

/// The same with garment k drawn in proportion to weights[k] > 0 (without replacement: each
/// garment's key u^(1/w), u uniform from the epoch's generator, the `take` largest keys, in
/// random order). Equal weights draw as many garments of each kind as draw_epoch would on average.
EpochDraw draw_epoch_weighted(uint64_t seed, int64_t epoch, const std::vector<double>& weights, int64_t take);

struct EpochStats {
  double mean_loss = 0;  ///< per garment
  double last_lr = 0;
  int64_t garments = 0;
};

/// One pass over `order` in batches of `batch` garments: batch b gets the learning rate lr_at(b),
/// `loss_of(begin, end)` returns the mean loss of garments order[begin, end) (as a graph to
/// differentiate), and the optimiser steps on gradients clipped to norm `clip`; `step` counts the
/// steps. The progress bar (enabled by `progress`) shows the running loss and rate.
EpochStats train_epoch(torch::optim::AdamW& opt, const std::vector<torch::Tensor>& parameters,
                       const std::vector<size_t>& order, int64_t batch, const std::function<double(int64_t)>& lr_at,
                       const std::function<torch::Tensor(int64_t, int64_t)>& loss_of, double clip,
                       const std::string& prefix, bool progress, int64_t& step);

/// true (and a message with `progress`) when `run_seconds` of epochs exceed `max_minutes` (> 0).
bool over_budget(double run_seconds, double max_minutes, bool progress);

}  // namespace seamnet::train
