// seamnet train matcher: fits the learned cluster matcher of reconstruction (matcher.h) on the
// clusters of ground-truth seam maps of a split's training patterns; reports assignment accuracy
// of the geometric and the learned matcher on both parts.
#include <algorithm>
#include <atomic>
#include <map>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>
#include <tuple>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/eval/stitch_eval.h"
#include "seamnet/io/load.h"
#include "seamnet/reconstruct/matcher.h"

namespace seamnet::cli {

namespace {

struct MatcherArgs {
  std::vector<std::string> data;
  std::string split, out;
  int threads = 2;
  int limit = 0;
  double l2 = 1e-3;
  bool quiet = false;
};

std::vector<MatchProblem> collect(const std::vector<std::string>& files, int threads, bool quiet, const char* what,
                                  size_t* skipped) {
  std::vector<MatchProblem> all;
  std::vector<std::string> failures;
  std::mutex mu;
  std::atomic<size_t> next{0}, done{0};
  auto work = [&] {
    for (size_t i = next++; i < files.size(); i = next++) {
      std::vector<MatchProblem> mp;
      try {
        Pattern p = load_pattern(files[i]);
        std::vector<Boundary> bs = make_boundaries(p);
        mp = match_problems(p, bs, seams_from_stitches(p, bs));
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mu);
        failures.emplace_back(e.what());
        ++done;
        continue;
      }
      std::lock_guard<std::mutex> lock(mu);
      for (auto& m : mp) all.push_back(std::move(m));
      ++done;
      if (!quiet && (done % 200 == 0 || done == files.size()))
        std::cerr << "\r" << what << ": " << done << "/" << files.size() << " patterns" << std::flush;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  if (!quiet && !files.empty()) std::cerr << "\n";
  // A pattern that cannot be read is skipped, loudly; the count goes into the file's provenance.
  std::sort(failures.begin(), failures.end());
  for (size_t k = 0; k < failures.size() && k < 10; ++k) std::cerr << "warning: skipped " << failures[k] << "\n";
  if (failures.size() > 10) std::cerr << "warning: … and " << failures.size() - 10 << " more\n";
  if (skipped) *skipped = failures.size();
  if (!files.empty() && failures.size() == files.size()) throw Error(std::string("no ") + what + " pattern could be read");
  // Threads finish in any order: sort so training sees the same examples in the same order.
  std::sort(all.begin(), all.end(), [](const MatchProblem& x, const MatchProblem& y) {
    return std::tie(x.features, x.truth) < std::tie(y.features, y.truth);
  });
  return all;
}

std::vector<std::pair<MatchFeatures, bool>> flatten(const std::vector<MatchProblem>& problems) {
  std::vector<std::pair<MatchFeatures, bool>> ex;
  for (const auto& mp : problems)
    for (size_t i = 0; i < mp.features.size(); ++i)
      for (size_t j = 0; j < mp.features[i].size(); ++j) ex.emplace_back(mp.features[i][j], mp.truth[i][j]);
  return ex;
}

void run_train_matcher(const MatcherArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const Json split = Json::parse(read_text_file(a.split));
  std::map<std::string, std::vector<std::string>> files;
  for (const char* part : {"train", "val"}) {
    if (!split.contains(part) || !split[part].is_array()) throw Error(a.split + ": no list named '" + part + "'");
    std::vector<std::string> ids;
    for (const auto& id : split[part]) ids.push_back(id.get<std::string>());
    for (const std::string& d : a.data)
      for (const std::string& f : list_pattern_files(d, ids)) files[part].push_back(f);
    if (a.limit > 0 && static_cast<int>(files[part].size()) > a.limit) files[part].resize(a.limit);
  }
  if (files["train"].empty()) throw Error("no training patterns found in the given folders for " + a.split);
  size_t skipped_train = 0, skipped_val = 0;
  const auto train = collect(files["train"], a.threads, a.quiet, "train", &skipped_train);
  const auto val = collect(files["val"], a.threads, a.quiet, "val", &skipped_val);
  const auto train_ex = flatten(train), val_ex = flatten(val);
  if (train_ex.empty()) throw Error("the training patterns have no pair with more than one cluster: nothing to learn");
  MatcherTrainOptions o;
  o.l2 = a.l2;
  const ClusterMatcher m = train_cluster_matcher(train_ex, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Json prov;
  prov["command"] = "seamnet train matcher";
  prov["data"] = a.data;
  prov["split"] = a.split;
  prov["l2"] = a.l2;
  prov["train"] = {{"patterns", files["train"].size() - skipped_train}, {"skipped", skipped_train}, {"problems", train.size()}, {"examples", train_ex.size()},
                   {"loss", matcher_loss(m, train_ex, 0.0)},
                   {"assignment_accuracy", assignment_accuracy(train, &m)},
                   {"assignment_accuracy_geometric", assignment_accuracy(train, nullptr)},
                   {"assignment_accuracy_ceiling", assignment_accuracy_ceiling(train)}};
  prov["val"] = {{"patterns", files["val"].size() - skipped_val}, {"skipped", skipped_val}, {"problems", val.size()}, {"examples", val_ex.size()},
                 {"loss", val_ex.empty() ? 0.0 : matcher_loss(m, val_ex, 0.0)},
                 {"assignment_accuracy", assignment_accuracy(val, &m)},
                 {"assignment_accuracy_geometric", assignment_accuracy(val, nullptr)},
                 {"assignment_accuracy_ceiling", assignment_accuracy_ceiling(val)}};
  prov["seconds"] = seconds;
  save_cluster_matcher(m, a.out, prov.dump());

  std::cout << std::fixed << std::setprecision(4);
  for (const char* part : {"train", "val"}) {
    const Json& p = prov[part];
    std::cout << part << ": " << p["patterns"] << " patterns, " << p["problems"] << " ambiguous pairs, "
              << p["examples"] << " cluster pairs; assignment accuracy learned "
              << p["assignment_accuracy"].get<double>() << ", geometric "
              << p["assignment_accuracy_geometric"].get<double>() << ", perfect scores "
              << p["assignment_accuracy_ceiling"].get<double>() << "; loss " << p["loss"].get<double>() << "\n";
  }
  std::cout << "weights (standardised features):";
  for (int k = 0; k < kNumMatchFeatures; ++k) std::cout << " " << match_feature_name(k) << " " << m.weight[k];
  std::cout << "; bias " << m.bias << "\nwrote " << a.out << " in " << std::setprecision(1) << seconds << " s\n";
}

}  // namespace

void register_train_matcher(CLI::App& train) {
  auto a = std::make_shared<MatcherArgs>();
  auto* t = train.add_subcommand("matcher", "Fit the learned cluster matcher of reconstruction on ground-truth seams");
  t->add_option("--data", a->data, "folder(s) of GarmentCode patterns with stitches")->required();
  t->add_option("--split", a->split, "split file (train/val id lists); trains on train, reports both")->required();
  t->add_option("--out", a->out, "matcher file to write (JSON)")->required();
  t->add_option("-j,--threads", a->threads, "worker threads")->check(CLI::Range(1, 64))->capture_default_str();
  t->add_option("--limit", a->limit, "use at most N patterns per part");
  t->add_option("--l2", a->l2, "L2 penalty on the weights")->capture_default_str();
  t->add_flag("-q,--quiet", a->quiet, "no progress output");
  t->callback([a]() { run_train_matcher(*a); });
}

}  // namespace seamnet::cli
