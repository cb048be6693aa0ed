#include "seamnet/train/topology_train.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/nn/runtime.h"
#include "seamnet/pattern/labels.h"
#include "seamnet/train/checkpoint.h"
#include "seamnet/train/epoch.h"
#include "seamnet/train/progress.h"

namespace seamnet::train {

namespace fs = std::filesystem;
using nlohmann::json;

// --- data ----------------------------------------------------------------------------------------

TopologySample topology_sample(const raster::CachedGarment& g) {
  const int64_t n = g.panel_count(), r = g.res_px;
  const int64_t plane = r * r;
  TopologySample s;
  torch::Tensor images = torch::empty({n, static_cast<int64_t>(raster::kStage1Channels.size()), r, r});
  torch::Tensor desc = torch::empty({n, raster::kNumDescriptors});
  torch::Tensor pairs = torch::empty({n, n, features::kNumPairFeatures});
  torch::Tensor labels = torch::empty({n}, torch::kInt64);
  torch::Tensor conn = torch::empty({n, n});
  std::vector<float> all(static_cast<size_t>(raster::kNumChannels * plane));
  float* img = images.data_ptr<float>();
  for (int64_t i = 0; i < n; ++i) {
    g.decode_channels(static_cast<int>(i), all.data());
    for (size_t c = 0; c < raster::kStage1Channels.size(); ++c)
      std::copy_n(all.data() + raster::kStage1Channels[c] * plane, plane,
                  img + (i * static_cast<int64_t>(raster::kStage1Channels.size()) + c) * plane);
    const auto d = g.network_descriptors(static_cast<int>(i));
    std::copy(d.begin(), d.end(), desc.data_ptr<float>() + i * raster::kNumDescriptors);
    labels[i] = static_cast<int64_t>(g.panels[i].label);
    for (int64_t j = 0; j < n; ++j) {
      const auto e = g.edge_features(static_cast<int>(i), static_cast<int>(j));
      std::copy(e.begin(), e.end(), pairs.data_ptr<float>() + (i * n + j) * features::kNumPairFeatures);
      conn.data_ptr<float>()[i * n + j] = g.connectivity[static_cast<size_t>(i * n + j)] ? 1.0f : 0.0f;
    }
  }
  s.inputs = {images, desc, pairs, {}};
  s.labels = labels;
  s.connectivity = conn;
  return s;
}

std::vector<raster::CachedGarment> load_cache(const std::string& path, int64_t limit) {
  raster::CacheReader reader(path);
  std::vector<raster::CachedGarment> out;
  const size_t n = limit > 0 ? std::min<size_t>(reader.size(), static_cast<size_t>(limit)) : reader.size();
  out.reserve(n);
  raster::CachedGarment g;
  while (out.size() < n && reader.next(&g)) out.push_back(std::move(g));
  return out;
}

std::string cache_file(const std::string& path, const std::string& part) {
  if (fs::is_directory(path)) {
    const std::string f = (fs::path(path) / (part + ".snc")).string();
    SEAMNET_CHECK(fs::exists(f), path << ": cache folder has no " << part << ".snc");
    return f;
  }
  SEAMNET_CHECK(fs::exists(path), path << ": no such cache file");
  return path;
}

// --- evaluation ----------------------------------------------------------------------------------

TopologyMetrics::Scores evaluate_topology(nn::TopologyNet& net,
                                          const std::vector<raster::CachedGarment>& garments,
                                          bool progress, std::ostream* panels_csv) {
  torch::NoGradGuard no_grad;
  const bool was_training = net->is_training();
  net->eval();
  TopologyMetrics metrics(static_cast<int>(net->options.num_labels()));
  ProgressBar bar("eval", static_cast<int64_t>(garments.size()), "garments", progress);
  const int64_t num_labels = net->options.num_labels();
  if (panels_csv) {
    *panels_csv << "garment,panel,label,predicted,p_predicted";
    for (int64_t c = 0; c < num_labels; ++c) *panels_csv << ",p_" << label_key(static_cast<int>(c));
    *panels_csv << "\n";
  }
  for (size_t k = 0; k < garments.size(); ++k) {
    const TopologySample s = topology_sample(garments[k]);
    const nn::TopologyOutput out = net->forward(s.inputs.images, s.inputs.descriptors, s.inputs.pair_features);
    const torch::Tensor pred = out.label_logits.argmax(1);
    const torch::Tensor prob = torch::sigmoid(out.conn_logits);
    const int64_t n = s.labels.size(0);
    const torch::Tensor label_prob = torch::softmax(out.label_logits, 1).contiguous();
    // Interchangeable panels decided together (what seamnet predict outputs): LA~, LA*, ceilings.
    const std::vector<int> group = raster::interchangeable_panels(garments[k]);
    std::vector<std::vector<float>> rows(static_cast<size_t>(n));
    std::vector<int> truth(static_cast<size_t>(n));
    for (int64_t i = 0; i < n; ++i) {
      const float* p = label_prob.data_ptr<float>() + i * num_labels;
      rows[i].assign(p, p + num_labels);
      truth[i] = static_cast<int>(s.labels[i].item<int64_t>());
    }
    metrics.add_garment_symmetry(group, truth, decode_labels(rows, group), garments[k].connectivity);
    for (int64_t i = 0; i < n; ++i) {
      const int64_t p = pred[i].item<int64_t>();
      if (panels_csv) {
        *panels_csv << garments[k].id << ',' << i << ',' << s.labels[i].item<int64_t>() << ',' << p << ','
                    << label_prob[i][p].item<float>();
        for (int64_t c = 0; c < num_labels; ++c) *panels_csv << ',' << label_prob[i][c].item<float>();
        *panels_csv << '\n';
      }
      metrics.add_label(static_cast<int>(s.labels[i].item<int64_t>()), static_cast<int>(p));
      for (int64_t j = i + 1; j < n; ++j)
        metrics.add_pair(prob[i][j].item<float>(), s.connectivity[i][j].item<float>() > 0.5f);
    }
    bar.update(static_cast<int64_t>(k + 1));
  }
  bar.finish();
  if (was_training) net->train();
  return metrics.compute();
}

// --- training ------------------------------------------------------------------------------------

namespace {

constexpr const char* kCheckpointFormat = "seamnet.topology_train.checkpoint";

double val_score(const TopologyMetrics::Scores& s) { return 0.5 * (s.label_accuracy + s.f1); }

json scores_summary(const TopologyMetrics::Scores& s) {
  return {{"label_accuracy", s.label_accuracy}, {"edge_f1", s.f1},     {"threshold", s.threshold},
          {"edge_precision", s.precision},      {"edge_recall", s.recall}, {"map", s.average_precision}};
}

}  // namespace

TopologyTrainResult train_topology(const TopologyTrainOptions& o) {
  SEAMNET_CHECK(o.batch >= 1 && o.epochs >= 1, "train topology: batch and epochs must be ≥ 1");
  SEAMNET_CHECK(!o.out.empty(), "train topology: no output path");
  nn::set_num_threads(o.threads);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string ckpt_path = o.out + ".ckpt", log_path = o.out + ".csv";
  if (!fs::path(o.out).parent_path().empty()) fs::create_directories(fs::path(o.out).parent_path());

  if (o.progress) std::cerr << "loading " << o.train_cache << " and " << o.val_cache << "\n";
  const std::vector<raster::CachedGarment> train = load_cache(o.train_cache, o.train_limit);
  const std::vector<raster::CachedGarment> val = load_cache(o.val_cache, o.val_limit);
  SEAMNET_CHECK(!train.empty(), o.train_cache << ": no garments");
  SEAMNET_CHECK(!val.empty(), o.val_cache << ": no garments");
  const std::string raster_options = raster::CacheReader(o.train_cache).header().options_json;

  // Label-pair prior from the training garments (ground truth only).
  torch::Tensor prior;
  {
    std::vector<torch::Tensor> labels, conn;
    for (const auto& g : train) {
      const int64_t n = g.panel_count();
      torch::Tensor y = torch::empty({n}, torch::kInt64);
      for (int64_t i = 0; i < n; ++i) y[i] = static_cast<int64_t>(g.panels[i].label);
      torch::Tensor c = torch::from_blob(const_cast<uint8_t*>(g.connectivity.data()), {n, n}, torch::kUInt8).clone();
      labels.push_back(y);
      conn.push_back(c);
    }
    prior = nn::estimate_label_prior(labels, conn, o.net.num_labels());
  }

  torch::manual_seed(o.seed);
  nn::TopologyNet net(o.net);
  json init_meta;
  const bool resuming = o.resume && fs::exists(ckpt_path);
  if (!o.init_model.empty() && !resuming) {
    std::string meta;
    nn::TopologyNet init = nn::load_topology_net(o.init_model, &meta);
    const std::string have = nn::topology_net_options_to_json(init->options), want = nn::topology_net_options_to_json(o.net);
    SEAMNET_CHECK(have == want, o.init_model << ": its network options " << have << " differ from the requested " << want
                                             << " (pass the same widths and ablation flags)");
    net = init;
    init_meta = {{"model", o.init_model}, {"trained", json::parse(meta, nullptr, false).value("trained", json())}};
    if (o.progress) std::cerr << "starting from the weights of " << o.init_model << "\n";
  }
  torch::optim::AdamW opt(net->parameters(), torch::optim::AdamWOptions(o.lr).weight_decay(o.weight_decay));
  TrainState st;
  if (o.resume && fs::exists(ckpt_path)) {
    st = load_checkpoint(ckpt_path, kCheckpointFormat, nn::topology_net_options_to_json(net->options), *net, opt);
    if (o.progress) std::cerr << "resuming after epoch " << st.epoch << " (step " << st.step << ")\n";
  } else if (o.resume && o.progress) {
    std::cerr << "no checkpoint at " << ckpt_path << ": starting fresh\n";
  }
  CsvLog log(log_path,
             {"epoch", "step", "lr", "train_loss", "train_label", "train_conn", "train_cons", "val_la",
              "val_f1", "val_thr", "val_precision", "val_recall", "val_map", "seconds"},
             o.resume && st.epoch > 0);

  const int64_t epoch_garments = o.epoch_size > 0 ? std::min<int64_t>(o.epoch_size, train.size())
                                                  : static_cast<int64_t>(train.size());
  const int64_t total_steps = (epoch_garments + o.batch - 1) / o.batch * o.epochs;
  TopologyTrainResult result;
  result.best_score = st.best_score;
  result.best_epoch = static_cast<int>(st.best_epoch);
  double run_seconds = 0;

  for (int64_t epoch = st.epoch + 1; epoch <= o.epochs; ++epoch) {
    const auto e0 = std::chrono::steady_clock::now();
    EpochDraw draw = draw_epoch(o.seed, epoch, train.size(), epoch_garments);
    net->train();
    double sum_label = 0, sum_conn = 0, sum_cons = 0;
    auto loss_of = [&](int64_t begin, int64_t end) {
      std::vector<TopologySample> batch;
      for (int64_t k = begin; k < end; ++k) batch.push_back(topology_sample(train[draw.order[static_cast<size_t>(k)]]));
      std::vector<torch::Tensor> images, desc;
      for (const auto& s : batch) {
        images.push_back(s.inputs.images);
        desc.push_back(s.inputs.descriptors);
      }
      const torch::Tensor nodes = net->encode(torch::cat(images), torch::cat(desc));
      const torch::Tensor embed = net->cnn_embedding(nodes).detach();
      torch::Tensor loss = torch::zeros({});
      int64_t offset = 0;
      for (const auto& s : batch) {
        const int64_t n = s.labels.size(0);
        const nn::SampledGraph graph = nn::sample_training_graph(
            s.connectivity, embed.narrow(0, offset, n), draw.rng, o.graphs);
        const nn::TopologyOutput out =
            net->forward_graph(nodes.narrow(0, offset, n), s.inputs.pair_features, graph.adjacency);
        const nn::TopologyLossTerms t = nn::topology_loss(out, s.labels, s.connectivity, prior, o.loss);
        loss = loss + t.total;
        sum_label += t.label.item<double>();
        sum_conn += t.conn.item<double>();
        sum_cons += t.consistency.item<double>();
        offset += n;
      }
      return loss / static_cast<double>(batch.size());
    };
    std::ostringstream prefix;
    prefix << "epoch " << epoch << "/" << o.epochs;
    const EpochStats e = train_epoch(
        opt, net->parameters(), draw.order, o.batch,
        [&](int64_t) { return cosine_lr(o.lr, o.lr * o.lr_min_ratio, st.step, total_steps, o.warmup_steps); }, loss_of,
        o.clip, prefix.str(), o.progress, st.step);
    const double seen = static_cast<double>(e.garments);

    const TopologyMetrics::Scores v = evaluate_topology(net, val, false);
    const double score = val_score(v);
    st.epoch = epoch;
    const bool improved = score > st.best_score;
    if (improved || o.keep_epochs) {
      json meta{{"raster", json::parse(raster_options)},
                {"connectivity_threshold", v.threshold},
                {"trained", {{"epoch", epoch},
                             {"seed", o.seed},
                             {"train_garments", train.size()},
                             {"epoch_garments", epoch_garments},
                             {"val_garments", val.size()},
                             {"val", scores_summary(v)},
                             {"init", init_meta}}}};
      if (improved) {
        st.best_score = score;
        st.best_epoch = epoch;
        result.best = v;
        nn::save_topology_net(net, o.out, meta.dump());
      }
      if (o.keep_epochs) nn::save_topology_net(net, epoch_model_path(o.out, epoch), meta.dump());
    }
    save_checkpoint(ckpt_path, kCheckpointFormat, nn::topology_net_options_to_json(net->options), *net, opt, st);
    const double epoch_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - e0).count();
    run_seconds += epoch_s;
    log.row({static_cast<double>(epoch), static_cast<double>(st.step), e.last_lr, e.mean_loss,
             sum_label / seen, sum_conn / seen, sum_cons / seen, v.label_accuracy, v.f1, v.threshold,
             v.precision, v.recall, v.average_precision, epoch_s});
    if (o.progress)
      std::cerr << std::fixed << std::setprecision(4) << "  val LA " << 100 * v.label_accuracy
                << " %  E-F1 " << v.f1 << " @ " << v.threshold << "  MAP " << v.average_precision
                << (improved ? "  (best, saved)" : "") << "  " << format_duration(epoch_s) << "\n";
    result.epochs_done = static_cast<int>(epoch);
    if (over_budget(run_seconds, o.max_minutes, o.progress)) break;
  }
  result.best_score = st.best_score;
  result.best_epoch = static_cast<int>(st.best_epoch);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace seamnet::train
