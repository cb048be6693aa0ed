// seamnet train …: trains the networks on a dataset cache (seamnet dataset build).
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "seamnet/core/error.h"
#include "seamnet/nn/archive.h"
#include "seamnet/nn/seam_net.h"
#include "seamnet/nn/topology_net.h"
#include "seamnet/train/progress.h"
#include "seamnet/train/seam_train.h"
#include "seamnet/train/topology_train.h"

namespace seamnet::cli {

namespace {

void register_train_topology(CLI::App& train) {
  auto* t = train.add_subcommand("topology", "Train the stage-1 topology network (labels + connectivity)");
  auto o = std::make_shared<seamnet::train::TopologyTrainOptions>();
  auto cache = std::make_shared<std::string>();
  auto no_gnn = std::make_shared<bool>(false), no_ef = std::make_shared<bool>(false);
  auto no_bk = std::make_shared<bool>(false), no_td = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  auto width = std::make_shared<double>(o->net.cnn().width_mult());
  auto depth = std::make_shared<double>(o->net.cnn().depth_mult());
  auto hidden = std::make_shared<int64_t>(o->net.hidden_dim());
  auto head_dim = std::make_shared<int64_t>(o->net.head_dim());
  t->add_option("--cache", *cache, "dataset cache folder (train.snc + val.snc)")->required();
  t->add_option("--out", o->out, "model file to write (best validation score); also <out>.ckpt, <out>.csv")->required();
  t->add_option("--epochs", o->epochs, "epochs (the cosine schedule spans them)")->capture_default_str();
  t->add_option("--batch", o->batch, "garments per step")->capture_default_str();
  t->add_option("--lr", o->lr, "peak learning rate (AdamW)")->capture_default_str();
  t->add_option("--weight-decay", o->weight_decay, "AdamW weight decay")->capture_default_str();
  t->add_option("--clip", o->clip, "gradient clipping, global L2 norm")->capture_default_str();
  t->add_option("--warmup", o->warmup_steps, "linear warm-up steps")->capture_default_str();
  t->add_option("--seed", o->seed, "seed (initialisation, shuffling, graphs, dropout)")->capture_default_str();
  t->add_option("-j,--threads", o->threads, "LibTorch threads")->capture_default_str();
  t->add_option("--max-minutes", o->max_minutes, "stop after the epoch that passes this wall time");
  t->add_option("--train-limit", o->train_limit, "use only the first N training garments");
  t->add_option("--val-limit", o->val_limit, "use only the first N validation garments");
  t->add_option("--epoch-size", o->epoch_size, "garments drawn per epoch (0: every training garment once)")
      ->check(CLI::NonNegativeNumber);
  t->add_option("--init", o->init_model, "start from this topology model's weights (fresh optimiser and schedule)")
      ->check(CLI::ExistingFile);
  t->add_flag("--keep-epochs", o->keep_epochs, "also write each epoch's weights to <out stem>.epoch<N>.pt");
  t->add_option("--width-mult", *width, "CNN width multiplier")->capture_default_str();
  t->add_option("--depth-mult", *depth, "CNN depth multiplier")->capture_default_str();
  t->add_option("--hidden-dim", *hidden, "graph attention width")->capture_default_str();
  t->add_option("--head-dim", *head_dim, "graph attention width per head (4 heads)")->capture_default_str();
  t->add_flag("--resume", o->resume, "continue from <out>.ckpt");
  t->add_flag("--no-gnn", *no_gnn, "ablation: no graph attention layers");
  t->add_flag("--no-edge-features", *no_ef, "ablation: no explicit pair features");
  t->add_flag("--no-boundary-mask", *no_bk, "ablation: no boundary-mask image channel");
  t->add_flag("--no-tangent-distance", *no_td, "ablation: no tangent and distance channels");
  t->add_flag("-q,--quiet", *quiet, "no progress output");
  t->callback([=]() {
    o->train_cache = seamnet::train::cache_file(*cache, "train");
    o->val_cache = seamnet::train::cache_file(*cache, "val");
    o->net.use_gnn(!*no_gnn).use_edge_features(!*no_ef).use_boundary_mask(!*no_bk)
        .use_tangent_distance(!*no_td);
    o->net.cnn().width_mult(*width).depth_mult(*depth);
    o->net.hidden_dim(*hidden).head_dim(*head_dim);
    o->progress = !*quiet;
    const auto r = seamnet::train::train_topology(*o);
    std::cout << "trained " << r.epochs_done << " epochs in " << seamnet::train::format_duration(r.seconds)
              << "; best epoch " << r.best_epoch << " → " << o->out << "\n"
              << seamnet::format_topology_scores(r.best);
  });
}

void register_train_seam(CLI::App& train) {
  auto* t = train.add_subcommand("seam", "Train the stage-2 seam network (pre-training + fine-tuning)");
  auto o = std::make_shared<seamnet::train::SeamTrainOptions>();
  auto cache = std::make_shared<std::string>();
  auto no_gnn = std::make_shared<bool>(false), no_pretrain = std::make_shared<bool>(false);
  auto plain = std::make_shared<bool>(false), image_only = std::make_shared<bool>(false);
  auto no_bk = std::make_shared<bool>(false), no_tu = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  auto widths = std::make_shared<std::vector<int64_t>>(o->net.widths());
  t->add_option("--cache", *cache, "dataset cache folder (train.snc + val.snc)")->required();
  t->add_option("--out", o->out, "model file to write (best validation score); also <out>.ckpt, <out>.csv")->required();
  t->add_option("--pretrain-epochs", o->pretrain_epochs, "pairwise pre-training epochs (no GNN)")->capture_default_str();
  t->add_option("--epochs", o->epochs, "end-to-end fine-tuning epochs")->capture_default_str();
  t->add_option("--batch", o->batch, "garments per step")->capture_default_str();
  t->add_option("--lr", o->lr, "peak learning rate (AdamW)")->capture_default_str();
  t->add_option("--weight-decay", o->weight_decay, "AdamW weight decay")->capture_default_str();
  t->add_option("--clip", o->clip, "gradient clipping, global L2 norm")->capture_default_str();
  t->add_option("--warmup", o->warmup_steps, "linear warm-up steps per phase")->capture_default_str();
  t->add_option("--seed", o->seed, "seed (initialisation, shuffling, false pairs)")->capture_default_str();
  t->add_option("-j,--threads", o->threads, "LibTorch threads")->capture_default_str();
  t->add_option("--max-minutes", o->max_minutes, "stop after the epoch that passes this wall time");
  t->add_option("--train-limit", o->train_limit, "use only the first N training garments");
  t->add_option("--val-limit", o->val_limit, "use only the first N validation garments");
  t->add_option("--epoch-size", o->epoch_size, "garments per epoch, drawn per epoch (0: all)");
  t->add_option("--widths", *widths, "U-Net level widths, e.g. 16 32 64 128")->capture_default_str();
  t->add_option("--false-pair-ratio", o->sampling.false_pair_ratio, "false pairs per GT pair")->capture_default_str();
  t->add_option("--false-self-pairs", o->sampling.false_self_pairs, "false self pairs (a, a) per garment")->capture_default_str();
  auto pos_weight = std::make_shared<double>(o->loss.pos_weight());
  auto exclusive_weight = std::make_shared<double>(o->loss.exclusive_weight());
  t->add_option("--pos-weight", *pos_weight, "w+: weight of the seam pixels in the BCE term")->capture_default_str()
      ->check(CLI::Range(1e-3, 1000.0));
  t->add_option("--exclusive-weight", *exclusive_weight,
                "w_excl: penalty on maps of one panel that claim the same boundary pixel")->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  t->add_flag("--resume", o->resume, "continue from <out>.ckpt");
  t->add_option("--oversample-rare", o->oversample_rare,
                 "draw garments with rare seams more often: weight (f_max / f)^this over the label pairs of their seams (0: uniformly)")
      ->capture_default_str();
  t->add_option("--oversample-cap", o->oversample_cap, "--oversample-rare: no garment weighs more than this")
      ->capture_default_str();
  t->add_option("--copy-weight", o->copy_weight,
                "weight of drawing a made copy (dataset build --joined / --cuts) relative to a garment as drawn")
      ->capture_default_str()->check(CLI::PositiveNumber);
  t->add_flag("--keep-epochs", o->keep_epochs, "also write each fine-tuning epoch's weights to <out stem>.epoch<N>.pt");
  t->add_option("--init", o->init_model, "start from this seam model's weights (fresh optimiser and schedule)")
      ->check(CLI::ExistingFile);
  t->add_option("--stage1-model", o->stage1_model,
                "train as at inference: this topology model's labels as semantics and its candidate pairs as false pairs")
      ->check(CLI::ExistingFile);
  t->add_option("--stage1-threshold", o->stage1_threshold, "--stage1-model: candidate pairs from this probability")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  t->add_flag("--no-gnn", *no_gnn, "ablation: no edge refinement");
  t->add_flag("--no-pretrain", *no_pretrain, "ablation: no pairwise pre-training");
  t->add_flag("--plain-cnn", *plain, "ablation: decoders without U-Net skips");
  t->add_flag("--image-only", *image_only, "ablation: no descriptors and semantics in the node features");
  t->add_flag("--no-boundary-mask", *no_bk, "ablation: no boundary-mask image channel");
  t->add_flag("--no-tangent-uniform", *no_tu, "ablation: no tangent and uniform-mask channels");
  t->add_flag("-q,--quiet", *quiet, "no progress output");
  t->callback([=]() {
    o->train_cache = seamnet::train::cache_file(*cache, "train");
    o->val_cache = seamnet::train::cache_file(*cache, "val");
    o->net.use_gnn(!*no_gnn).use_skips(!*plain).image_only(*image_only).use_boundary_mask(!*no_bk)
        .use_tangent_uniform(!*no_tu).widths(*widths);
    if (*no_pretrain) o->pretrain_epochs = 0;
    o->loss.pos_weight(*pos_weight).exclusive_weight(*exclusive_weight);
    o->progress = !*quiet;
    const auto r = seamnet::train::train_seam(*o);
    std::cout << "trained " << r.epochs_done << " epochs in " << seamnet::train::format_duration(r.seconds)
              << "; best epoch " << r.best_epoch << " → " << o->out << "\n"
              << seamnet::format_seam_scores(r.best);
  });
}

// seamnet train average: the mean of the weights of models of one kind and one set of options
// (checkpoints of one run, or runs from one initialisation). The first file's metadata (raster
// options, connectivity threshold) is kept, with the sources added.
void register_train_average(CLI::App& train) {
  auto* t = train.add_subcommand("average", "Average the weights of seam (or topology) models built alike");
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  t->add_option("models", *inputs, "model files (seam.pt or topology.pt files of one kind and shape)")->required()->expected(2, -1);
  t->add_option("-o,--out", *out, "model file to write")->required();
  t->callback([inputs, out] {
    std::string meta;
    auto with_sources = [&](const std::string& m) {
      nlohmann::json j = nlohmann::json::parse(m);
      j["averaged_from"] = *inputs;
      return j.dump();
    };
    // The kind is the one the first file loads as; that net is the one averaged into.
    seamnet::nn::SeamNet seam(nullptr);
    seamnet::nn::TopologyNet topology(nullptr);
    try {
      seam = seamnet::nn::load_seam_net(inputs->front(), &meta);
    } catch (const seamnet::Error& as_seam) {
      try {
        topology = seamnet::nn::load_topology_net(inputs->front(), &meta);
      } catch (const seamnet::Error& as_topology) {
        throw seamnet::Error(inputs->front() + ": neither a seam model (" + as_seam.what() + ") nor a topology model (" +
                             as_topology.what() + ")");
      }
    }
    const bool is_seam = !seam.is_empty();
    auto average = [&](auto first, auto load, auto save) {
      std::vector<decltype(first)> rest;
      std::vector<const torch::nn::Module*> others;
      for (size_t i = 1; i < inputs->size(); ++i) rest.push_back(load((*inputs)[i], nullptr));
      for (const auto& m : rest) others.push_back(m.get());
      seamnet::nn::average_into(*first, others);
      save(first, *out, with_sources(meta));
    };
    if (is_seam)
      average(seam, seamnet::nn::load_seam_net, seamnet::nn::save_seam_net);
    else
      average(topology, seamnet::nn::load_topology_net, seamnet::nn::save_topology_net);
    std::cout << "averaged " << inputs->size() << (is_seam ? " seam" : " topology") << " models → " << *out << "\n";
  });
}

}  // namespace

void register_train(CLI::App& app) {
  auto* train = app.add_subcommand("train", "Train the networks on a dataset cache");
  train->require_subcommand(1);
  register_train_topology(*train);
  register_train_seam(*train);
  register_train_matcher(*train);
  register_train_average(*train);
}

}  // namespace seamnet::cli
