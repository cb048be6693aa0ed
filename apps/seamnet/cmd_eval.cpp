// seamnet eval …: evaluation commands. `eval stitches` scores predicted stitches against the
// ground truth of a folder of GarmentCode patterns.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "predictor_flags.h"
#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/eval/stitch_eval.h"
#include "seamnet/nn/runtime.h"
#include "seamnet/pattern/labels.h"
#include "seamnet/predict/predictor.h"
#include "seamnet/reconstruct/matcher.h"
#include "seamnet/train/seam_train.h"
#include "seamnet/train/topology_train.h"

namespace seamnet::cli {

namespace {

void register_eval_topology(CLI::App& eval) {
  auto* t = eval.add_subcommand("topology", "Table-1 metrics of a topology model on a cache split");
  auto cache = std::make_shared<std::string>();
  auto model = std::make_shared<std::string>();
  auto part = std::make_shared<std::string>("val");
  auto json_out = std::make_shared<std::string>();
  auto limit = std::make_shared<int64_t>(0);
  auto threads = std::make_shared<int>(2);
  auto panels_csv = std::make_shared<std::string>();
  t->add_option("--cache", *cache, "dataset cache folder or .snc file")->required();
  t->add_option("--model", *model, "topology model (seamnet train topology)")->required();
  t->add_option("--panels-csv", *panels_csv, "also write every panel's true and predicted label with the probabilities (CSV)");
  t->add_option("--part", *part, "split part when --cache is a folder: val or train")->capture_default_str();
  t->add_option("--json", *json_out, "also write the scores as JSON");
  t->add_option("--limit", *limit, "evaluate only the first N garments");
  t->add_option("-j,--threads", *threads, "LibTorch threads")->capture_default_str();
  t->callback([=]() {
    nn::set_num_threads(*threads);
    std::string meta;
    nn::TopologyNet net = nn::load_topology_net(*model, &meta);
    const std::string file = seamnet::train::cache_file(*cache, *part);
    const auto garments = seamnet::train::load_cache(file, *limit);
    if (garments.empty()) throw Error(file + ": no garments");
    std::ostringstream rows;
    const auto s = seamnet::train::evaluate_topology(net, garments, true, panels_csv->empty() ? nullptr : &rows);
    if (!panels_csv->empty()) write_file_atomic(*panels_csv, rows.str());
    std::cout << *model << " on " << file << " (" << garments.size() << " garments)\n"
              << format_topology_scores(s);
    if (!json_out->empty()) {
      Json j = topology_scores_json(s);
      j["model"] = *model;
      j["cache"] = file;
      j["options"] = Json::parse(nn::topology_net_options_to_json(net->options));
      write_file_atomic(*json_out, j.dump(2) + "\n");
    }
  });
}

void register_eval_seam(CLI::App& eval) {
  auto* t = eval.add_subcommand("seam", "Table-2 metrics of a seam model on a cache split (ground-truth graph)");
  auto cache = std::make_shared<std::string>();
  auto model = std::make_shared<std::string>();
  auto part = std::make_shared<std::string>("val");
  auto json_out = std::make_shared<std::string>();
  auto limit = std::make_shared<int64_t>(0);
  auto threads = std::make_shared<int>(2);
  auto no_false = std::make_shared<bool>(false), pairwise = std::make_shared<bool>(false);
  t->add_option("--cache", *cache, "dataset cache folder or .snc file")->required();
  t->add_option("--model", *model, "seam model (seamnet train seam)")->required();
  t->add_option("--part", *part, "split part when --cache is a folder: val or train")->capture_default_str();
  t->add_option("--json", *json_out, "also write the scores as JSON");
  t->add_option("--limit", *limit, "evaluate only the first N garments");
  t->add_option("-j,--threads", *threads, "LibTorch threads")->capture_default_str();
  t->add_flag("--no-false-pairs", *no_false, "only the ground-truth pairs (no empty-rate measurement)");
  t->add_flag("--initial", *pairwise, "score the initial maps I0 (pairwise decoder d0) instead");
  auto stage1_model = std::make_shared<std::string>();
  t->add_option("--stage1-model", *stage1_model,
                "semantics from this topology model's label probabilities (as at inference) instead of the GT labels")
      ->check(CLI::ExistingFile);
  t->callback([=]() {
    nn::set_num_threads(*threads);
    nn::SeamNet net = nn::load_seam_net(*model);
    const std::string file = seamnet::train::cache_file(*cache, *part);
    const auto garments = seamnet::train::load_cache(file, *limit);
    if (garments.empty()) throw Error(file + ": no garments");
    std::vector<seamnet::train::Stage1View> stage1;  // only its semantics are used here
    if (!stage1_model->empty())
      stage1 = seamnet::train::stage1_views(*stage1_model, garments, seamnet::train::SeamTrainOptions().stage1_threshold,
                                            raster::CacheReader(file).header().options_json, true);
    const auto s = seamnet::train::evaluate_seam(net, garments, *pairwise, !*no_false, {}, true,
                                                 stage1_model->empty() ? nullptr : &stage1);
    std::cout << *model << " on " << file << " (" << garments.size() << " garments)\n" << format_seam_scores(s);
    if (!json_out->empty()) {
      Json j = seam_scores_json(s);
      j["model"] = *model;
      j["cache"] = file;
      j["options"] = Json::parse(nn::seam_net_options_to_json(net->options));
      j["semantics"] = stage1_model->empty() ? std::string("ground truth") : *stage1_model;
      write_file_atomic(*json_out, j.dump(2) + "\n");
    }
  });
}

}  // namespace

// What `eval stitches` is told: the predictor's tuning knobs are bound to `po` directly, its
// switches shared with `seamnet predict` to `flags`.
struct StitchArgs {
  std::string data, json_out, split, split_part = "val", models, matcher;
  StitchEvalOptions eval;
  PredictorOptions po;
  PredictorFlags flags;
  bool inclusive = false, geometric = false;
  bool oracle_graph = false, oracle_labels = false, by_labels = false;
};

void register_eval(CLI::App& app) {
  auto* eval = app.add_subcommand("eval", "Evaluate predictions against ground truth");
  eval->require_subcommand(1);
  auto* st = eval->add_subcommand("stitches", "Stitch-level metrics over a folder of ground-truth patterns");
  auto a = std::make_shared<StitchArgs>();
  PredictorOptions& po = a->po;
  st->add_option("--data", a->data, "folder of GarmentCode patterns with stitches")->required();
  st->add_flag("--oracle", a->eval.oracle, "reconstruct from ground-truth seam maps (the ceiling of reconstruction)");
  st->add_option("--json", a->json_out, "write the scores (and per-garment point F1) as JSON");
  st->add_option("--limit", a->eval.limit, "evaluate at most N patterns");
  st->add_option("--split", a->split, "split file (JSON with train/val id lists); evaluates its --part");
  st->add_option("--part", a->split_part, "which part of the split: train or val");
  st->add_option("-j,--threads", a->eval.threads, "worker threads")->check(CLI::Range(1, 64));
  st->add_option("--pair-weight", po.exclusive_pair_exponent, "exclusive samples: maps compete by value * p_pair^this")->capture_default_str();
  st->add_option("--drop-over-gathering", po.reconstruct.drop_over_gathering,
                 "reconstruction: drop matched clusters whose lengths differ > 3x (true/false; --oracle: only when given)")
      ->capture_default_str();
  st->add_option("--ring-partner-ratio", po.ring_partner_max_ratio,
                 "a ring's waistband or torsos are shared out when their length is within this factor of the members'")
      ->capture_default_str();
  st->add_option("--max-reverse-agreement", po.directions.max_reverse_agreement, "junction directions: turn a seam only when start to end agrees at most this much");
  st->add_option("--drop-max-other", po.directions.drop_max_other, "drop-disagreeing: the most agreement the other way may have");
  st->add_option("--max-reverse-agreement-bands", po.directions.max_reverse_agreement_bands, "junction directions: the same for seams between two collars");
  st->add_option("--max-reverse-agreement-band-side", po.directions.max_reverse_agreement_band_side,
                 "junction directions: the same for seams between a collar and another piece");
  st->add_option("--uncross-margin", po.directions.uncross_margin, "uncross: how much more the exchanged sides must agree");
  st->add_option("--uncross-tolerance", po.directions.uncross_length_tolerance, "uncross: how much the B sides may differ in length (share)");
  st->add_flag("--mirror-average", po.mirror_average, "average both networks' readings with those of the mirror image");
  st->add_option("--consistent-rounds", po.consistent_rounds, "exclusive samples keep a pair's two sides consistent, in up to N rounds (0: per panel)")->capture_default_str();
  st->add_option("--consistent-keep", po.consistent_keep_fraction, "consistent exclusive samples: share of a side's claim a pair must keep")->capture_default_str();
  st->add_option("--twin-loop-tolerance", po.twins.loop_tolerance,
                 "twins drawn opposite ways (decided by loop direction) may differ this much in perimeter and area")
      ->capture_default_str();
  st->add_option("--ring-min", po.ring_min_members, "rings of identical panels: at least this many")->capture_default_str();
  st->add_flag("--oracle-graph", a->oracle_graph, "diagnostic: the ground-truth panel graph as stage 2's candidate pairs");
  st->add_option("--anonymise", a->eval.anonymise_seed,
                 "score each pattern anonymised as held-out runs are: panels shuffled (this seed), names, labels, placement gone")
      ->check(CLI::Range(0, 2000000000));
  st->add_flag("--merge-splits", a->eval.merge_splits,
               "predict on each pattern without the vertices that only split an edge where a seam ends (as held-out "
               "runs and CAD exports give it), scored against the file's seams");
  st->add_option("--point-tolerance", a->eval.metrics.tol_cm,
                 "point correspondence: a sample is right when its partner is within this many cm of the true one "
                 "(diagnostic; the issue's metric is 2)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  st->add_flag("--by-labels", a->by_labels,
               "also print the point samples per pair of ground-truth panel labels (from the files' names), up to interchangeable panels");
  st->add_flag("--by-names", a->eval.by_names,
               "also print the point samples per pair of panel-name kinds (GarmentCode names without side and "
               "front/back: sl_cuff_skirt, collar_back, torso), up to interchangeable panels; with --json, per garment too, "
               "with the panel pairs each garment misses or sews falsely (garments_pairs)");
  st->add_flag("--oracle-labels", a->oracle_labels, "diagnostic: the ground-truth labels as stage 2's semantics");
  add_predictor_flags(*st, a->flags);
  st->add_option("--models", a->models, "folder with topology.pt and seam.pt (without --oracle; default: the shipped models, as for predict)");
  st->add_option("--self-min", po.self_pair_min_confidence, "minimum confidence of a self-pair map (darts)")->capture_default_str();
  st->add_option("--matcher", a->matcher, "learned cluster matcher (default: <models>/matcher.json when it exists)");
  st->add_flag("--geometric-matcher", a->geometric, "match clusters by the geometric cost instead");
  st->add_option("--min-segment-cm", po.reconstruct.min_segment_cm, "reconstruction: drop sewn runs shorter than this")->capture_default_str();
  st->add_flag("--no-exclusive", a->inclusive, "let several maps of a panel claim one boundary sample (ablation)");
  st->callback([a, st]() {
    std::unique_ptr<Predictor> predictor;
    SeamPredictor fn;
    StitchEvalOptions& opts = a->eval;
    PredictorOptions po = a->po;
    po.use_models(a->models.empty() ? default_models_dir() : a->models);
    if (!a->matcher.empty()) po.matcher_model = a->matcher;
    if (a->geometric) po.matcher_model.clear();
    if (opts.oracle && !po.matcher_model.empty())
      opts.oracle_reconstruct.matcher = std::make_shared<ClusterMatcher>(load_cluster_matcher(po.matcher_model));
    if (st->count("--drop-over-gathering")) opts.oracle_reconstruct.drop_over_gathering = po.reconstruct.drop_over_gathering;
    if (st->count("--min-seam-confidence")) opts.oracle_reconstruct.min_seam_confidence = a->flags.min_seam_confidence;
    if (a->oracle_labels && opts.anonymise_seed >= 0)
      throw Error("--oracle-labels reads the labels from the panel names, which --anonymise removes: use one of them");
    if (!opts.oracle) {
      po.exclusive_samples = !a->inclusive;
      apply_predictor_flags(a->flags, po);
      nn::set_num_threads(1);  // one LibTorch thread per evaluation worker
      predictor = std::make_unique<Predictor>(po);
      const bool og = a->oracle_graph, ol = a->oracle_labels;
      fn = [&predictor, og, ol](const Pattern& p, const std::vector<Boundary>&, const Pattern& truth) {
        if (!og && !ol) return predictor->predict(p).seams;
        OracleHints hints;
        if (og) {
          hints.use_pairs = true;
          for (const Stitch& s : truth.stitches)
            if (s.a.panel != s.b.panel)
              hints.pairs.emplace_back(std::min(s.a.panel, s.b.panel), std::max(s.a.panel, s.b.panel));
        }
        if (ol)
          for (int i = 0; i < static_cast<int>(truth.panels.size()); ++i) hints.labels.push_back(label_from_name(truth, i));
        return predictor->predict(p, &hints).seams;
      };
    }
    if (!a->split.empty()) {
      Json j = Json::parse(read_text_file(a->split));
      if (!j.contains(a->split_part) || !j[a->split_part].is_array())
        throw Error(a->split + ": no list named '" + a->split_part + "'");
      for (const auto& id : j[a->split_part]) opts.ids.push_back(id.get<std::string>());
    }
    auto files = list_pattern_files(a->data, opts.ids);
    if (files.empty()) throw Error(a->data + ": no pattern files found");
    StitchEvalResult r = evaluate_stitch_predictor(files, fn, opts);
    std::cout << "cluster matcher: " << (po.matcher_model.empty() ? std::string("geometric") : po.matcher_model) << "\n"
              << format_stitch_scores(r);
    if (a->by_labels) std::cout << format_by_labels(r);
    if (a->eval.by_names) std::cout << format_by_names(r);
    if (!a->json_out.empty()) write_file_atomic(a->json_out, stitch_scores_json(r).dump(2) + "\n");
  });
  register_eval_topology(*eval);
  register_eval_seam(*eval);
}

}  // namespace seamnet::cli
