#include "seamnet/train/seam_train.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/nn/runtime.h"
#include "seamnet/train/checkpoint.h"
#include "seamnet/train/epoch.h"
#include "seamnet/train/progress.h"
#include "seamnet/train/topology_train.h"

namespace seamnet::train {

namespace fs = std::filesystem;
using nlohmann::json;

// --- data ----------------------------------------------------------------------------------------

std::vector<double> rare_seam_weights(const std::vector<raster::CachedGarment>& garments, double power, double cap) {
  std::vector<double> w(garments.size(), 1.0);
  if (power <= 0 || garments.empty()) return w;
  auto pairs_of = [](const raster::CachedGarment& g) {
    std::set<std::pair<int, int>> out;
    for (const raster::CachedSeam& s : g.seams) {
      const int a = g.panels.at(s.panel).label, b = g.panels.at(s.partner).label;
      out.insert(std::minmax(a, b));
    }
    return out;
  };
  std::map<std::pair<int, int>, int64_t> count;
  for (const auto& g : garments)
    for (const auto& p : pairs_of(g)) ++count[p];
  int64_t most = 1;
  for (const auto& [p, c] : count) most = std::max(most, c);
  for (size_t k = 0; k < garments.size(); ++k)
    for (const auto& p : pairs_of(garments[k]))
      w[k] = std::max(w[k], std::min(cap, std::pow(static_cast<double>(most) / static_cast<double>(count[p]), power)));
  return w;
}

std::vector<double> copy_weights(const std::vector<raster::CachedGarment>& garments, double copy_weight) {
  SEAMNET_CHECK(copy_weight > 0, "copy weight " << copy_weight << ": must be positive");
  std::vector<double> w(garments.size(), 1.0);
  for (size_t k = 0; k < garments.size(); ++k)
    if (garments[k].id.find('#') != std::string::npos) w[k] = copy_weight;
  return w;
}

namespace {

bool bit(const std::vector<uint8_t>& bits, size_t i) { return (bits[i >> 3] >> (i & 7)) & 1; }

}  // namespace

std::vector<int> sample_pixels(const raster::CachedGarment& g, int panel) {
  const raster::CachedPanel& p = g.panels.at(panel);
  const int r = g.res_px;
  std::vector<int> out(p.sample_xy.size() / 2);
  for (size_t k = 0; k < out.size(); ++k) {
    const int col = std::clamp(static_cast<int>(std::floor(p.sample_xy[2 * k])), 0, r - 1);
    const int row = std::clamp(static_cast<int>(std::floor(p.sample_xy[2 * k + 1])), 0, r - 1);
    int best = row * r + col;
    if (!bit(p.boundary_bits, static_cast<size_t>(best))) {
      double best_d = 1e9;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = row + dr, cc = col + dc;
          if (rr < 0 || cc < 0 || rr >= r || cc >= r || !bit(p.boundary_bits, static_cast<size_t>(rr * r + cc))) continue;
          const double dx = cc + 0.5 - p.sample_xy[2 * k], dy = rr + 0.5 - p.sample_xy[2 * k + 1];
          if (dx * dx + dy * dy < best_d) {
            best_d = dx * dx + dy * dy;
            best = rr * r + cc;
          }
        }
    }
    out[k] = best;
  }
  return out;
}

SeamSample seam_sample(const raster::CachedGarment& g, std::mt19937* rng, const SeamSampleOptions& o,
                       const torch::Tensor& semantics, const std::vector<std::pair<int, int>>& hard_pairs) {
  const int64_t n = g.panel_count(), r = g.res_px, plane = r * r;
  const int64_t nc = static_cast<int64_t>(raster::kStage2Channels.size());
  SeamSample s;
  torch::Tensor images = torch::empty({n, nc, r, r});
  torch::Tensor desc = torch::empty({n, raster::kNumDescriptors});
  std::vector<float> all(static_cast<size_t>(raster::kNumChannels * plane));
  for (int64_t i = 0; i < n; ++i) {
    g.decode_channels(static_cast<int>(i), all.data());
    for (int64_t c = 0; c < nc; ++c)
      std::copy_n(all.data() + raster::kStage2Channels[c] * plane, plane, images.data_ptr<float>() + (i * nc + c) * plane);
    const auto d = g.network_descriptors(static_cast<int>(i));
    std::copy(d.begin(), d.end(), desc.data_ptr<float>() + i * raster::kNumDescriptors);
  }
  torch::Tensor sem = semantics;
  if (!sem.defined()) {
    sem = torch::full({n, 12}, 1.0f / 12);
    for (int64_t i = 0; i < n; ++i)
      if (g.panels[i].label >= 0) {
        sem[i].zero_();
        sem[i][g.panels[i].label] = 1.0f;
      }
  }
  // Candidate pairs: GT pairs, closed under reversal, then false ones.
  std::vector<std::pair<int, int>> pairs;
  std::set<std::pair<int, int>> listed;
  std::vector<int> index;
  for (size_t k = 0; k < g.seams.size(); ++k) {
    const auto p = std::make_pair(static_cast<int>(g.seams[k].panel), static_cast<int>(g.seams[k].partner));
    if (listed.insert(p).second) {
      pairs.push_back(p);
      index.push_back(static_cast<int>(k));
    }
  }
  // The cache lists every GT seam from both sides; should one side be missing, the reverse pair
  // is added as a candidate without a seam (the forward pass needs the list closed).
  for (size_t k = 0, m = pairs.size(); k < m; ++k) {
    const auto rev = std::make_pair(pairs[k].second, pairs[k].first);
    if (listed.insert(rev).second) {
      pairs.push_back(rev);
      index.push_back(-1);
    }
  }
  if (rng) {
    int64_t gt_unordered = 0;  // before the hard pairs: the random ones are a ratio of the GT pairs
    for (const auto& p : pairs) gt_unordered += p.first <= p.second;
    for (const auto& [a, b] : hard_pairs) {
      SEAMNET_CHECK(a >= 0 && a < b && b < n, "seam_sample: hard pair (" << a << ", " << b << ") for " << n << " panels");
      if (listed.count({a, b}) || listed.count({b, a})) continue;
      listed.insert({a, b});
      listed.insert({b, a});
      pairs.emplace_back(a, b);
      pairs.emplace_back(b, a);
      index.push_back(-1);
      index.push_back(-1);
    }
    std::vector<std::pair<int, int>> free_pairs;
    std::vector<int> free_self;
    for (int a = 0; a < n; ++a) {
      if (!listed.count({a, a})) free_self.push_back(a);
      for (int b = a + 1; b < n; ++b)
        if (!listed.count({a, b})) free_pairs.emplace_back(a, b);
    }
    const size_t want = static_cast<size_t>(std::llround(o.false_pair_ratio * gt_unordered));
    std::shuffle(free_pairs.begin(), free_pairs.end(), *rng);
    for (size_t k = 0; k < std::min(want, free_pairs.size()); ++k) {
      pairs.push_back(free_pairs[k]);
      pairs.emplace_back(free_pairs[k].second, free_pairs[k].first);
      index.push_back(-1);
      index.push_back(-1);
    }
    std::shuffle(free_self.begin(), free_self.end(), *rng);
    for (size_t k = 0; k < std::min<size_t>(static_cast<size_t>(std::max(0, o.false_self_pairs)), free_self.size()); ++k) {
      pairs.emplace_back(free_self[k], free_self[k]);
      index.push_back(-1);
    }
  }
  const int64_t p = static_cast<int64_t>(pairs.size());
  torch::Tensor pt = torch::empty({p, 2}, torch::kInt64);
  torch::Tensor targets = torch::zeros({p, r, r});
  for (int64_t k = 0; k < p; ++k) {
    pt[k][0] = pairs[k].first;
    pt[k][1] = pairs[k].second;
    if (index[k] >= 0) {
      const std::vector<float> img = g.decode_seam_image(index[k]);
      std::copy(img.begin(), img.end(), targets.data_ptr<float>() + k * plane);
    }
  }
  s.inputs = {images, desc, sem, images.select(1, 1).contiguous(), pt};
  s.targets = targets;
  s.seam_index = index;
  s.has_truth.resize(static_cast<size_t>(p));
  for (int64_t k = 0; k < p; ++k) s.has_truth[k] = index[k] >= 0 ? 1 : 0;
  return s;
}

std::vector<SeamMapObservation> observe_maps(const raster::CachedGarment& g, const SeamSample& s,
                                             const torch::Tensor& probs) {
  const int64_t p = probs.size(0), r = g.res_px;
  const torch::Tensor pr = probs.contiguous();
  const float* pp = pr.data_ptr<float>();
  const torch::Tensor tg = s.targets.contiguous();
  const float* tp = tg.data_ptr<float>();
  std::vector<std::vector<int>> pixels(static_cast<size_t>(g.panel_count()));
  std::vector<SeamMapObservation> out;
  for (int64_t k = 0; k < p; ++k) {
    const int a = static_cast<int>(s.inputs.pairs[k][0].item<int64_t>());
    const raster::CachedPanel& panel = g.panels[a];
    if (pixels[a].empty()) pixels[a] = sample_pixels(g, a);
    SeamMapObservation o;
    o.panel = a;
    o.partner = static_cast<int>(s.inputs.pairs[k][1].item<int64_t>());
    o.has_truth = s.has_truth[k] != 0;
    const float* map = pp + k * r * r;
    const float* truth = tp + k * r * r;
    for (int64_t x = 0; x < r * r; ++x)
      if (bit(panel.boundary_bits, static_cast<size_t>(x))) {
        o.pixel_prob.push_back(map[x]);
        o.pixel_truth.push_back(truth[x] > 0.5f);
      }
    const std::vector<float> st = s.seam_index[k] >= 0 ? g.decode_seam_samples(s.seam_index[k])
                                                       : std::vector<float>(pixels[a].size(), 0.0f);
    for (size_t j = 0; j < pixels[a].size(); ++j) {
      o.sample_prob.push_back(map[pixels[a][j]]);
      o.sample_truth.push_back(st[j] > 0.5f);
    }
    o.loop_length_cm = panel.descriptors[0];  // raw descriptor 0: perimeter (cm)
    out.push_back(std::move(o));
  }
  return out;
}

std::vector<Stage1View> stage1_views(const std::string& topology_model, const std::vector<raster::CachedGarment>& garments,
                                     double threshold, const std::string& raster_options_json, bool progress) {
  torch::NoGradGuard no_grad;
  std::string meta;
  nn::TopologyNet net = nn::load_topology_net(topology_model, &meta);
  net->eval();
  const json m = json::parse(meta, nullptr, false);
  // Augmentation is how the training copies were drawn, not how inference rasterises: a model
  // trained on a plain cache reads an augmented cache's garments the same way.
  auto without_augment = [](json j) {
    if (j.is_object()) j.erase("augment");
    return j;
  };
  const json want = without_augment(json::parse(raster_options_json, nullptr, false));
  SEAMNET_CHECK(m.is_object() && m.contains("raster") && without_augment(m["raster"]) == want,
                topology_model << ": trained on other raster options ("
                               << (m.is_object() && m.contains("raster") ? m["raster"].dump() : std::string("none recorded"))
                               << ") than the cache (" << raster_options_json << ")");
  std::vector<Stage1View> out;
  out.reserve(garments.size());
  ProgressBar bar("stage 1", static_cast<int64_t>(garments.size()), "garments", progress);
  for (size_t k = 0; k < garments.size(); ++k) {
    const TopologySample t = topology_sample(garments[k]);
    const nn::TopologyOutput o = net->forward(t.inputs.images, t.inputs.descriptors, t.inputs.pair_features);
    Stage1View v;
    v.semantics = torch::softmax(o.label_logits, 1).contiguous();
    const torch::Tensor conn = torch::sigmoid(o.conn_logits).contiguous();
    const auto p = conn.accessor<float, 2>();
    for (int64_t a = 0; a < p.size(0); ++a)
      for (int64_t b = a + 1; b < p.size(1); ++b)
        if (p[a][b] >= threshold) v.candidates.emplace_back(static_cast<int>(a), static_cast<int>(b));
    out.push_back(std::move(v));
    bar.update(static_cast<int64_t>(k + 1));
  }
  bar.finish();
  return out;
}

// --- evaluation ----------------------------------------------------------------------------------

SeamMetrics::Scores evaluate_seam(nn::SeamNet& net, const std::vector<raster::CachedGarment>& garments,
                                  bool pairwise, bool false_pairs, const SeamSampleOptions& sampling,
                                  bool progress, const std::vector<Stage1View>* stage1) {
  SEAMNET_CHECK(!stage1 || stage1->size() == garments.size(),
                "evaluate_seam: " << stage1->size() << " stage-1 views for " << garments.size() << " garments");
  torch::NoGradGuard no_grad;
  const bool was_training = net->is_training();
  net->eval();
  SeamMetrics metrics;
  std::mt19937 rng(12345);  // fixed: every evaluation sees the same false pairs
  ProgressBar bar("eval", static_cast<int64_t>(garments.size()), "garments", progress);
  for (size_t k = 0; k < garments.size(); ++k) {
    const SeamSample s = seam_sample(garments[k], false_pairs ? &rng : nullptr, sampling,
                                     stage1 ? (*stage1)[k].semantics : torch::Tensor());
    const auto& in = s.inputs;
    torch::Tensor probs =
        pairwise ? torch::sigmoid(net->forward_pairwise(in.images, in.descriptors, in.semantics, in.boundary, in.pairs))
                 : net->predict(in.images, in.descriptors, in.semantics, in.boundary, in.pairs);
    metrics.add_garment(observe_maps(garments[k], s, probs));
    bar.update(static_cast<int64_t>(k + 1));
  }
  bar.finish();
  if (was_training) net->train();
  return metrics.compute();
}

// --- training ------------------------------------------------------------------------------------

namespace {

constexpr const char* kCheckpointFormat = "seamnet.seam_train.checkpoint";

double val_score(const SeamMetrics::Scores& s) { return s.arc_dice - s.overlap_ratio; }

}  // namespace

SeamTrainResult train_seam(const SeamTrainOptions& o) {
  SEAMNET_CHECK(o.batch >= 1 && o.epochs >= 1 && o.pretrain_epochs >= 0,
                "train seam: batch and epochs must be ≥ 1, pretrain epochs ≥ 0");
  SEAMNET_CHECK(!o.out.empty(), "train seam: no output path");
  nn::set_num_threads(o.threads);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string ckpt_path = o.out + ".ckpt", log_path = o.out + ".csv";
  if (!fs::path(o.out).parent_path().empty()) fs::create_directories(fs::path(o.out).parent_path());
  if (o.progress) std::cerr << "loading " << o.train_cache << " and " << o.val_cache << "\n";
  const auto train = load_cache(o.train_cache, o.train_limit);
  const auto val = load_cache(o.val_cache, o.val_limit);
  SEAMNET_CHECK(!train.empty(), o.train_cache << ": no garments");
  SEAMNET_CHECK(!val.empty(), o.val_cache << ": no garments");
  const std::string raster_options = raster::CacheReader(o.train_cache).header().options_json;

  torch::manual_seed(o.seed);
  nn::SeamNet net(o.net);
  json init_meta;
  const bool resuming = o.resume && fs::exists(ckpt_path);
  if (!o.init_model.empty() && !resuming) {
    std::string meta;
    nn::SeamNet init = nn::load_seam_net(o.init_model, &meta);
    const std::string have = nn::seam_net_options_to_json(init->options), want = nn::seam_net_options_to_json(o.net);
    SEAMNET_CHECK(have == want, o.init_model << ": its network options " << have
                                             << " differ from the requested " << want
                                             << " (pass the same --widths and ablation flags)");
    net = init;
    init_meta = {{"model", o.init_model}, {"trained", json::parse(meta, nullptr, false).value("trained", json())}};
    if (o.progress) std::cerr << "starting from the weights of " << o.init_model << "\n";
  }
  torch::optim::AdamW opt(net->parameters(), torch::optim::AdamWOptions(o.lr).weight_decay(o.weight_decay));
  TrainState st;
  if (resuming) {
    st = load_checkpoint(ckpt_path, kCheckpointFormat, nn::seam_net_options_to_json(net->options), *net, opt);
    if (o.progress) std::cerr << "resuming after epoch " << st.epoch << " (step " << st.step << ")\n";
  }
  std::vector<Stage1View> stage1;
  if (!o.stage1_model.empty()) {
    stage1 = stage1_views(o.stage1_model, train, o.stage1_threshold, raster_options, o.progress);
    int64_t candidates = 0, unsewn = 0;
    for (size_t k = 0; k < train.size(); ++k) {
      std::set<std::pair<int, int>> sewn;
      for (const auto& e : train[k].seams) sewn.insert(std::minmax<int>(e.panel, e.partner));
      candidates += static_cast<int64_t>(stage1[k].candidates.size());
      for (const auto& c : stage1[k].candidates) unsewn += !sewn.count(c);
    }
    if (o.progress)
      std::cerr << "stage 1: " << candidates << " candidate pairs at p >= " << o.stage1_threshold << ", " << unsewn
                << " of them not sewn (hard false pairs; " << std::fixed << std::setprecision(2)
                << static_cast<double>(unsewn) / static_cast<double>(train.size()) << " per garment)\n";
  }
  CsvLog log(log_path,
             {"epoch", "phase", "step", "lr", "train_loss", "val_pixel_dice", "val_arc_dice", "val_rle",
              "val_overlap", "val_empty_rate", "seconds"},
             o.resume && st.epoch > 0);

  std::vector<double> draw_weights = rare_seam_weights(train, o.oversample_rare, o.oversample_cap);
  const bool weighted = o.oversample_rare > 0 || o.copy_weight != 1;
  if (o.copy_weight != 1) {
    const std::vector<double> cw = copy_weights(train, o.copy_weight);
    double copies = 0, all = 0;
    for (size_t k = 0; k < cw.size(); ++k) {
      draw_weights[k] *= cw[k];
      all += draw_weights[k];
      if (cw[k] != 1) copies += draw_weights[k];
    }
    if (o.progress)
      std::cerr << "made copies weighted " << o.copy_weight << ": " << std::fixed << std::setprecision(1)
                << 100 * copies / all << " % of the draw\n";
  }
  if (o.oversample_rare > 0 && o.progress) {
    const double top = *std::max_element(draw_weights.begin(), draw_weights.end());
    const double mean = std::accumulate(draw_weights.begin(), draw_weights.end(), 0.0) / static_cast<double>(draw_weights.size());
    std::cerr << "oversampling rare seams (power " << o.oversample_rare << "): weights mean " << std::setprecision(3)
              << mean << ", max " << top << "\n";
  }
  const int64_t epoch_garments = o.epoch_size > 0 ? std::min<int64_t>(o.epoch_size, train.size())
                                                  : static_cast<int64_t>(train.size());
  const int64_t steps_per_epoch = (epoch_garments + o.batch - 1) / o.batch;
  const int total_epochs = o.pretrain_epochs + o.epochs;
  SeamTrainResult result;
  double run_seconds = 0;
  for (int64_t epoch = st.epoch + 1; epoch <= total_epochs; ++epoch) {
    const bool pretrain = epoch <= o.pretrain_epochs;
    const int64_t phase_epoch = pretrain ? epoch - 1 : epoch - 1 - o.pretrain_epochs;
    const int64_t phase_total = (pretrain ? o.pretrain_epochs : o.epochs) * steps_per_epoch;
    const auto e0 = std::chrono::steady_clock::now();
    EpochDraw draw = weighted ? draw_epoch_weighted(o.seed, epoch, draw_weights, epoch_garments)
                                           : draw_epoch(o.seed, epoch, train.size(), epoch_garments);
    net->train();
    auto loss_of = [&](int64_t begin, int64_t end) {
      std::vector<SeamSample> batch;
      std::vector<nn::SeamGarmentTensors> inputs;
      for (int64_t k = begin; k < end; ++k) {
        const size_t gi = draw.order[static_cast<size_t>(k)];
        batch.push_back(stage1.empty()
                            ? seam_sample(train[gi], &draw.rng, o.sampling)
                            : seam_sample(train[gi], &draw.rng, o.sampling, stage1[gi].semantics, stage1[gi].candidates));
        inputs.push_back(batch.back().inputs);
      }
      torch::Tensor loss = torch::zeros({});
      if (pretrain) {
        const nn::SeamLossOptions pairwise_loss = nn::initial_map_loss_options(o.loss);
        for (const auto& s : batch) {
          const auto& in = s.inputs;
          const torch::Tensor z = net->forward_pairwise(in.images, in.descriptors, in.semantics, in.boundary, in.pairs);
          loss = loss + nn::seam_map_loss(z, s.targets, in.boundary, in.pairs, pairwise_loss).total;
        }
      } else {
        const std::vector<nn::SeamOutput> outs = net->forward_batch(inputs);
        for (size_t k = 0; k < batch.size(); ++k)
          loss = loss + nn::seam_loss(outs[k], batch[k].targets, batch[k].inputs.boundary, batch[k].inputs.pairs, o.loss).total;
      }
      return loss / static_cast<double>(batch.size());
    };
    std::ostringstream prefix;
    prefix << (pretrain ? "pretrain " : "finetune ") << epoch << "/" << total_epochs;
    const EpochStats e = train_epoch(
        opt, net->parameters(), draw.order, o.batch,
        [&](int64_t b) {
          return cosine_lr(o.lr, o.lr * o.lr_min_ratio, phase_epoch * steps_per_epoch + b, phase_total, o.warmup_steps);
        },
        loss_of, o.clip, prefix.str(), o.progress, st.step);
    const SeamMetrics::Scores v = evaluate_seam(net, val, pretrain, true, o.sampling, false);
    st.epoch = epoch;
    const double score = val_score(v);
    const bool improved = !pretrain && score > st.best_score;
    if (improved) {
      st.best_score = score;
      st.best_epoch = epoch;
      result.best = v;
    }
    if (improved || (o.keep_epochs && !pretrain)) {
      json meta{{"raster", json::parse(raster_options)},
                {"trained", {{"epoch", epoch},
                             {"pretrain_epochs", o.pretrain_epochs},
                             {"seed", o.seed},
                             {"loss", {{"pos_weight", o.loss.pos_weight()},
                                       {"exclusive_weight", o.loss.exclusive_weight()},
                                       {"initial_weight", o.loss.initial_weight()}}},
                             {"false_pair_ratio", o.sampling.false_pair_ratio},
                             {"oversample_rare", o.oversample_rare},
                             {"oversample_cap", o.oversample_cap},
                             {"copy_weight", o.copy_weight},
                             {"false_self_pairs", o.sampling.false_self_pairs},
                             {"init", init_meta},
                             {"stage1_model", o.stage1_model},
                             {"stage1_threshold", o.stage1_threshold},
                             {"train_garments", train.size()},
                             {"val_garments", val.size()},
                             {"val", seam_scores_json(v)}}}};
      if (improved) nn::save_seam_net(net, o.out, meta.dump());
      if (o.keep_epochs && !pretrain) nn::save_seam_net(net, epoch_model_path(o.out, epoch), meta.dump());
    }
    save_checkpoint(ckpt_path, kCheckpointFormat, nn::seam_net_options_to_json(net->options), *net, opt, st);
    const double epoch_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - e0).count();
    run_seconds += epoch_s;
    log.row({static_cast<double>(epoch), pretrain ? 0.0 : 1.0, static_cast<double>(st.step), e.last_lr, e.mean_loss,
             v.pixel_dice, v.arc_dice, v.rle, v.overlap_ratio, v.empty_rate, epoch_s});
    if (o.progress)
      std::cerr << std::fixed << std::setprecision(4) << "  val PixelDice " << v.pixel_dice << "  ArcDice "
                << v.arc_dice << "  RLE " << v.rle << "  overlap " << v.overlap_ratio << "  empty "
                << v.empty_rate << (improved ? "  (best, saved)" : "") << "  " << format_duration(epoch_s) << "\n";
    result.epochs_done = static_cast<int>(epoch);
    if (over_budget(run_seconds, o.max_minutes, o.progress)) break;
  }
  result.best_score = st.best_score;
  result.best_epoch = static_cast<int>(st.best_epoch);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace seamnet::train
