#include "seamnet/train/epoch.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <sstream>

#include "seamnet/core/error.h"
#include "seamnet/train/checkpoint.h"
#include "seamnet/train/progress.h"

namespace seamnet::train {

EpochDraw draw_epoch(uint64_t seed, int64_t epoch, size_t count, int64_t take) {
  EpochDraw d{std::mt19937(static_cast<uint32_t>(seed * 1000003ULL + static_cast<uint64_t>(epoch))), {}};
  torch::manual_seed(seed * 7919ULL + static_cast<uint64_t>(epoch));
  d.order.resize(count);
  std::iota(d.order.begin(), d.order.end(), 0);
  std::shuffle(d.order.begin(), d.order.end(), d.rng);
  if (take > 0 && static_cast<size_t>(take) < count) d.order.resize(static_cast<size_t>(take));
  return d;
}

EpochDraw draw_epoch_weighted(uint64_t seed, int64_t epoch, const std::vector<double>& weights, int64_t take) {
  EpochDraw d{std::mt19937(static_cast<uint32_t>(seed * 1000003ULL + static_cast<uint64_t>(epoch))), {}};
  torch::manual_seed(seed * 7919ULL + static_cast<uint64_t>(epoch));
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<std::pair<double, size_t>> keys;
  for (size_t k = 0; k < weights.size(); ++k) {
    SEAMNET_CHECK(weights[k] > 0, "draw_epoch_weighted: weight " << weights[k] << " of garment " << k);
    // log(u) / w orders as u^(1/w) and does not underflow.
    keys.emplace_back(std::log(std::max(uniform(d.rng), 1e-300)) / weights[k], k);
  }
  const size_t n = take > 0 ? std::min(static_cast<size_t>(take), keys.size()) : keys.size();
  std::partial_sort(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(n), keys.end(),
                    [](const auto& x, const auto& y) { return x.first > y.first; });
  for (size_t k = 0; k < n; ++k) d.order.push_back(keys[k].second);
  std::shuffle(d.order.begin(), d.order.end(), d.rng);
  return d;
}

EpochStats train_epoch(torch::optim::AdamW& opt, const std::vector<torch::Tensor>& parameters,
                       const std::vector<size_t>& order, int64_t batch, const std::function<double(int64_t)>& lr_at,
                       const std::function<torch::Tensor(int64_t, int64_t)>& loss_of, double clip,
                       const std::string& prefix, bool progress, int64_t& step) {
  const int64_t count = static_cast<int64_t>(order.size());
  const int64_t steps = (count + batch - 1) / batch;
  ProgressBar bar(prefix, count, "garments", progress);
  EpochStats stats;
  double sum_loss = 0;
  for (int64_t b = 0; b < steps; ++b) {
    stats.last_lr = lr_at(b);
    set_learning_rate(opt, stats.last_lr);
    const int64_t begin = b * batch, end = std::min(begin + batch, count);
    torch::Tensor loss = loss_of(begin, end);
    opt.zero_grad();
    loss.backward();
    torch::nn::utils::clip_grad_norm_(parameters, clip);
    opt.step();
    ++step;
    sum_loss += loss.item<double>() * static_cast<double>(end - begin);
    stats.garments += end - begin;
    std::ostringstream post;
    post << std::fixed << std::setprecision(4) << "loss " << sum_loss / static_cast<double>(stats.garments) << "  lr "
         << std::scientific << std::setprecision(1) << stats.last_lr;
    bar.update(stats.garments, post.str());
  }
  bar.finish();
  stats.mean_loss = stats.garments > 0 ? sum_loss / static_cast<double>(stats.garments) : 0.0;
  return stats;
}

bool over_budget(double run_seconds, double max_minutes, bool progress) {
  if (max_minutes <= 0 || run_seconds <= 60 * max_minutes) return false;
  if (progress) std::cerr << "time budget of " << max_minutes << " min reached: stopping\n";
  return true;
}

}  // namespace seamnet::train
