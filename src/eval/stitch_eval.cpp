#include "seamnet/eval/stitch_eval.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>
#include <thread>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/io/load.h"
#include "seamnet/pattern/labels.h"
#include "seamnet/raster/canonical.h"
#include "seamnet/reconstruct/reconstruct.h"

namespace seamnet {
namespace {

// Adds one tally of point samples (by_labels, by_names) into another.
template <typename Key>
void add_tally(std::map<Key, std::array<long, 4>>& to, const std::map<Key, std::array<long, 4>>& from) {
  for (const auto& [key, v] : from) {
    std::array<long, 4>& t = to[key];
    for (size_t k = 0; k < 4; ++k) t[k] += v[k];
  }
}

// The loss table of `tally` (keys named by `name`), rows ordered by the samples they lose.
template <typename Key, typename Name>
std::string format_tally(const std::map<Key, std::array<long, 4>>& tally, const char* what, const char* column,
                         Name name, int rows) {
  long gt_total = 0, pred_total = 0;
  for (const auto& [key, v] : tally) gt_total += v[0], pred_total += v[2];
  std::vector<std::pair<long, Key>> order;
  for (const auto& [key, v] : tally) order.push_back({(v[0] - v[1]) + (v[2] - v[3]), key});
  std::sort(order.begin(), order.end(),
            [](const auto& x, const auto& y) { return x.first > y.first || (x.first == y.first && x.second < y.second); });
  std::string out;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "by %s, up to interchangeable panels (%ld GT / %ld predicted samples):\n"
                "  %-32s %9s %7s %8s %9s %7s %8s\n",
                what, gt_total, pred_total, column, "GT", "recall", "missed%", "predicted", "prec.", "wrong%");
  out += buf;
  int shown = 0;
  for (const auto& [lost, key] : order) {
    if (shown++ >= rows) break;
    const std::array<long, 4>& v = tally.at(key);
    const std::string pair = name(key.first) + " - " + name(key.second);
    std::snprintf(buf, sizeof buf, "  %-32s %9ld %7.4f %8.2f %9ld %7.4f %8.2f\n", pair.c_str(), v[0],
                  v[0] ? static_cast<double>(v[1]) / v[0] : 1.0, gt_total ? 100.0 * (v[0] - v[1]) / gt_total : 0.0,
                  v[2], v[2] ? static_cast<double>(v[3]) / v[2] : 1.0,
                  pred_total ? 100.0 * (v[2] - v[3]) / pred_total : 0.0);
    out += buf;
  }
  return out;
}

Json tally_json(const StitchEvalResult::NameTally& tally) {
  Json out = Json::array();
  for (const auto& [key, v] : tally)
    out.push_back({{"names", {key.first, key.second}}, {"gt_samples", v[0]}, {"gt_right", v[1]},
                   {"predicted_samples", v[2]}, {"predicted_right", v[3]}});
  return out;
}

}  // namespace

std::string panel_name_kind(const std::string& name) {
  std::vector<std::string> tokens;
  size_t from = 0;
  while (from <= name.size()) {
    const size_t at = std::min(name.find('_', from), name.size());
    if (at > from) tokens.push_back(name.substr(from, at - from));
    from = at + 1;
  }
  std::vector<std::string> kept;
  for (const std::string& t : tokens)
    if (t != "left" && t != "right" && t != "l" && t != "r") kept.push_back(t == "ftorso" || t == "btorso" ? "torso" : t);
  while (kept.size() > 1 && (kept.back() == "f" || kept.back() == "b" ||
                             kept.back().find_first_not_of("0123456789") == std::string::npos))
    kept.pop_back();
  std::string out;
  for (const std::string& t : kept) out += (out.empty() ? "" : "_") + t;
  return out.empty() ? name : out;
}

std::vector<std::string> list_pattern_files(const std::string& dir, const std::vector<std::string>& ids) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": not a folder");
  std::set<std::string> wanted(ids.begin(), ids.end());
  std::vector<std::string> files;
  for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    if (!it->is_regular_file() || file_extension(it->path().string()) != "json") continue;
    std::string stem = it->path().stem().string();
    const std::string suffix = "_specification";
    if (stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0)
      stem.erase(stem.size() - suffix.size());
    if (!wanted.empty() && !wanted.count(stem)) continue;
    files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

StitchEvalResult evaluate_stitch_predictor(const std::vector<std::string>& all_files, const SeamPredictor& predictor,
                                           const StitchEvalOptions& options) {
  std::vector<std::string> files = all_files;
  if (options.limit > 0 && static_cast<int>(files.size()) > options.limit) files.resize(options.limit);
  const int threads = std::max(1, options.threads);
  std::vector<StitchEvalResult> parts(threads);
  std::atomic<size_t> next{0};
  auto work = [&](int t) {
    for (size_t i = next++; i < files.size(); i = next++) {
      try {
        Pattern truth = load_pattern(files[i]);
        const std::vector<Panel> named = options.by_names ? truth.panels : std::vector<Panel>();
        std::vector<int> labels;
        for (int k = 0; k < static_cast<int>(truth.panels.size()); ++k) labels.push_back(label_from_name(truth, k));
        std::vector<int> order;  // anonymised panel k is the file's panel order[k]
        if (options.anonymise_seed >= 0) {
          const uint64_t h = anonymise_seed_for_file(static_cast<uint64_t>(options.anonymise_seed),
                                                     std::filesystem::path(files[i]).filename().string());
          truth = anonymised(truth, h, &order);
          std::vector<int> shuffled;
          for (int k : order) shuffled.push_back(labels[static_cast<size_t>(k)]);
          labels = std::move(shuffled);
        }
        std::vector<Boundary> bs = make_boundaries(truth);
        std::vector<Seam> gt = seams_from_stitches(truth, bs);
        Pattern input = truth;  // the predictor never sees the stitches
        input.stitches.clear();
        if (options.merge_splits) input = raster::with_split_vertices_merged(input);
        std::vector<Boundary> bin = make_boundaries(input);
        std::vector<Seam> pred;
        if (options.oracle) {
          auto ev = evidence_from_seams(gt, bin, options.oracle_samples_per_cm);
          pred = reconstruct_seams(input, bin, ev, options.oracle_reconstruct).seams;
        } else {
          pred = predictor(input, bin, truth);
        }
        StitchCounts c = evaluate_stitches(bs, gt, pred, options.metrics);
        const std::vector<raster::CanonicalBoundary> canon = raster::canonicalise(truth);
        const std::vector<int> group = raster::congruent_panels(canon);
        std::vector<int> perm;
        if (std::getenv("SEAMNET_DEBUG_POINTS")) {
          std::fprintf(stderr, "points garment %s\n", files[i].c_str());
          for (size_t k = 0; k < named.size() && k < order.size(); ++k)
            std::fprintf(stderr, "points name panel_%zu %s\n", k, named[static_cast<size_t>(order[k])].name.c_str());
        }
        const StitchCounts ci = evaluate_stitches_interchangeable(bs, canon, group, gt, pred, options.metrics, &perm);
        parts[t].counts_interchangeable.add(ci);
        StitchMetricsOptions with_labels = options.metrics;
        with_labels.panel_labels = labels;
        const StitchCounts cl =
            evaluate_stitches(bs, gt, perm.empty() ? pred : permute_seams(pred, perm, canon), with_labels);
        add_tally(parts[t].by_labels, cl.by_labels);
        if (options.by_names) {
          // The same scoring with the panels' name kinds as labels (indices into `kinds`).
          std::vector<std::string> kinds;
          StitchMetricsOptions with_kinds = options.metrics;
          for (const Panel& panel : named) {
            const std::string kind = panel_name_kind(panel.name);
            const auto at = std::find(kinds.begin(), kinds.end(), kind);
            with_kinds.panel_labels.push_back(static_cast<int>(at - kinds.begin()));
            if (at == kinds.end()) kinds.push_back(kind);
          }
          if (!order.empty()) {
            std::vector<int> shuffled;
            for (int k : order) shuffled.push_back(with_kinds.panel_labels[static_cast<size_t>(k)]);
            with_kinds.panel_labels = std::move(shuffled);
          }
          const StitchCounts ck =
              evaluate_stitches(bs, gt, perm.empty() ? pred : permute_seams(pred, perm, canon), with_kinds);
          StitchEvalResult::NameTally mine;
          for (const auto& [key, v] : ck.by_labels)
            mine[{kinds[static_cast<size_t>(key.first)], kinds[static_cast<size_t>(key.second)]}] = v;
          add_tally(parts[t].by_names, mine);
          parts[t].per_garment_by_names.emplace_back(files[i], std::move(mine));
          // Missed and false pairs under the renaming, named by the file's panel names.
          auto name_of = [&](int k) {
            return named[static_cast<size_t>(order.empty() ? k : order[static_cast<size_t>(k)])].name;
          };
          auto pairs_of = [&](const std::vector<Seam>& seams) {
            std::set<std::pair<std::string, std::string>> out;
            for (const Seam& s : seams)
              if (s.panel_a != s.panel_b) {
                std::string a = name_of(s.panel_a), b = name_of(s.panel_b);
                if (b < a) std::swap(a, b);
                out.insert({a, b});
              }
            return out;
          };
          const auto gp = pairs_of(gt), pp = pairs_of(perm.empty() ? pred : permute_seams(pred, perm, canon));
          StitchEvalResult::PairErrors errors;
          for (const auto& k : gp)
            if (!pp.count(k)) errors.missed.push_back(k);
          for (const auto& k : pp)
            if (!gp.count(k)) errors.false_pairs.push_back(k);
          parts[t].per_garment_pairs.emplace_back(files[i], std::move(errors));
        }
        parts[t].per_garment_f1_interchangeable.emplace_back(files[i], score(ci).point_f1);
        if (*std::max_element(group.begin(), group.end()) + 1 < static_cast<int>(group.size()))
          ++parts[t].garments_with_congruent;
        for (size_t k = 0; k < perm.size(); ++k)
          if (perm[k] != static_cast<int>(k)) {
            ++parts[t].garments_renamed;
            break;
          }
        parts[t].counts.add(c);
        parts[t].per_garment_f1.emplace_back(files[i], score(c).point_f1);
        ++parts[t].patterns;
      } catch (const std::exception& e) {
        parts[t].failures.emplace_back(files[i], e.what());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work, t);
  for (auto& th : pool) th.join();
  StitchEvalResult out;
  for (const auto& p : parts) {
    out.counts.add(p.counts);
    out.counts_interchangeable.add(p.counts_interchangeable);
    add_tally(out.by_labels, p.by_labels);
    add_tally(out.by_names, p.by_names);
    out.per_garment_by_names.insert(out.per_garment_by_names.end(), p.per_garment_by_names.begin(),
                                    p.per_garment_by_names.end());
    out.per_garment_pairs.insert(out.per_garment_pairs.end(), p.per_garment_pairs.begin(), p.per_garment_pairs.end());
    out.garments_with_congruent += p.garments_with_congruent;
    out.garments_renamed += p.garments_renamed;
    out.patterns += p.patterns;
    out.failures.insert(out.failures.end(), p.failures.begin(), p.failures.end());
    out.per_garment_f1.insert(out.per_garment_f1.end(), p.per_garment_f1.begin(), p.per_garment_f1.end());
    out.per_garment_f1_interchangeable.insert(out.per_garment_f1_interchangeable.end(),
                                              p.per_garment_f1_interchangeable.begin(),
                                              p.per_garment_f1_interchangeable.end());
  }
  std::sort(out.failures.begin(), out.failures.end());
  std::sort(out.per_garment_f1.begin(), out.per_garment_f1.end());
  std::sort(out.per_garment_f1_interchangeable.begin(), out.per_garment_f1_interchangeable.end());
  return out;
}

std::string format_stitch_scores(const StitchEvalResult& r) {
  StitchScores s = score(r.counts);
  std::string out;
  char buf[256];
  auto line = [&](const char* fmt, auto... args) {
    std::snprintf(buf, sizeof buf, fmt, args...);
    out += buf;
  };
  line("patterns %d (%zu failed)\n", r.patterns, r.failures.size());
  line("point correspondence  P %.4f  R %.4f  F1 %.4f\n", s.point_precision, s.point_recall, s.point_f1);
  line("seams (IoU >= 0.5)    P %.4f  R %.4f  F1 %.4f\n", s.seam_precision, s.seam_recall, s.seam_f1);
  line("connectivity          P %.4f  R %.4f  F1 %.4f\n", s.conn_precision, s.conn_recall, s.conn_f1);
  line("garment success (point F1 >= 0.95)  %.4f\n", s.success_rate);
  line("RLE %.4f   overlap ratio %.4f   boundary Dice %.4f\n", s.rle, s.overlap_ratio, s.boundary_dice);
  line("per type              recall  precision  F1      (GT samples / predicted samples)\n");
  for (int t = 0; t < kNumSeamTypes; ++t)
    line("  %-20s %.4f  %.4f     %.4f  (%ld / %ld)\n", seam_type_name(static_cast<SeamType>(t)), s.type_recall[t],
         s.type_precision[t], s.type_f1[t], r.counts.type_gt[t], r.counts.type_pred[t]);
  const StitchScores u = score(r.counts_interchangeable);
  line("up to interchangeable panels (%d garments with congruent panels, %d renamed):\n",
       r.garments_with_congruent, r.garments_renamed);
  line("  point F1 %.4f (P %.4f R %.4f)  seam F1 %.4f  connectivity F1 %.4f  success %.4f\n", u.point_f1,
       u.point_precision, u.point_recall, u.seam_f1, u.conn_f1, u.success_rate);
  for (const auto& [f, m] : r.failures) line("FAILED %s\n", m.c_str());
  return out;
}

std::string format_by_labels(const StitchEvalResult& r, int rows) {
  return format_tally(
      r.by_labels, "ground-truth panel labels", "labels",
      [](int label) { return std::string(label < 0 ? "unknown" : label_name(label)); }, rows);
}

std::string format_by_names(const StitchEvalResult& r, int rows) {
  return format_tally(r.by_names, "panel-name kinds", "names", [](const std::string& n) { return n; }, rows);
}

Json stitch_scores_json(const StitchEvalResult& r) {
  StitchScores s = score(r.counts);
  Json j;
  j["patterns"] = r.patterns;
  j["failed"] = r.failures.size();
  j["point"] = {{"precision", s.point_precision}, {"recall", s.point_recall}, {"f1", s.point_f1}};
  j["seam"] = {{"precision", s.seam_precision}, {"recall", s.seam_recall}, {"f1", s.seam_f1}};
  j["connectivity"] = {{"precision", s.conn_precision}, {"recall", s.conn_recall}, {"f1", s.conn_f1}};
  j["success_rate"] = s.success_rate;
  j["rle"] = s.rle;
  j["overlap_ratio"] = s.overlap_ratio;
  j["boundary_dice"] = s.boundary_dice;
  for (int t = 0; t < kNumSeamTypes; ++t)
    j["per_type"][seam_type_name(static_cast<SeamType>(t))] = {
        {"recall", s.type_recall[t]}, {"precision", s.type_precision[t]}, {"f1", s.type_f1[t]}};
  const StitchScores u = score(r.counts_interchangeable);
  j["interchangeable"] = {
      {"point", {{"precision", u.point_precision}, {"recall", u.point_recall}, {"f1", u.point_f1}}},
      {"seam", {{"precision", u.seam_precision}, {"recall", u.seam_recall}, {"f1", u.seam_f1}}},
      {"connectivity", {{"precision", u.conn_precision}, {"recall", u.conn_recall}, {"f1", u.conn_f1}}},
      {"success_rate", u.success_rate},
      {"garments_with_congruent", r.garments_with_congruent},
      {"garments_renamed", r.garments_renamed}};
  Json g = Json::object();
  for (const auto& [f, v] : r.per_garment_f1) g[f] = v;
  j["garments"] = g;
  Json gi = Json::object();
  for (const auto& [f, v] : r.per_garment_f1_interchangeable) gi[f] = v;
  j["garments_interchangeable"] = gi;
  Json bl = Json::array();
  for (const auto& [key, v] : r.by_labels)
    bl.push_back({{"labels", {key.first < 0 ? "unknown" : label_name(key.first), key.second < 0 ? "unknown" : label_name(key.second)}},
                  {"gt_samples", v[0]}, {"gt_right", v[1]}, {"predicted_samples", v[2]}, {"predicted_right", v[3]}});
  j["by_labels_interchangeable"] = bl;
  if (!r.by_names.empty() || !r.per_garment_by_names.empty()) {
    j["by_names_interchangeable"] = tally_json(r.by_names);
    Json per = Json::object();
    for (const auto& [f, tally] : r.per_garment_by_names) per[f] = tally_json(tally);
    j["garments_by_names"] = per;
    Json pairs = Json::object();
    for (const auto& [f, e] : r.per_garment_pairs) {
      Json missed = Json::array(), false_pairs = Json::array();
      for (const auto& [a, b] : e.missed) missed.push_back({a, b});
      for (const auto& [a, b] : e.false_pairs) false_pairs.push_back({a, b});
      pairs[f] = {{"missed", missed}, {"false", false_pairs}};
    }
    j["garments_pairs"] = pairs;
  }
  return j;
}

}  // namespace seamnet
