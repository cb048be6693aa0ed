// seamnet dataset build --in DIR... --out CACHE [--res R] [--split FILE] [-j N]
// seamnet dataset split --in DIR... --out splits/split.json [--val 0.1] [--seed 1]
// seamnet dataset info CACHE...
// Builds the binary training cache (raster/dataset.h), writes the stratified train/val split, and
// summarises a cache.

#include <chrono>
#include <iomanip>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <iostream>
#include <map>
#include <memory>

#include "commands.h"
#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/raster/dataset.h"

namespace seamnet::cli {

void add_raster_options(CLI::App* cmd, raster::GarmentInputOptions& o);  // cmd_raster.cpp

namespace {

struct BuildArgs {
  std::vector<std::string> inputs;
  std::string output;
  std::string split;
  int threads = 1;
  int augment_copies = 0;
  bool joined = false;
  double join_probability = 1.0;
  double cut_probability = 0;
  double godet_probability = 0;
  double tier_probability = 0;
  double godet_skirt_probability = 0;
  double levels_probability = 0;
  raster::GarmentInputOptions options;
  bool quiet = false;
};

struct SplitArgs {
  std::vector<std::string> inputs;
  std::string output;
  double val = 0.1;
  uint64_t seed = 1;
};

struct InfoArgs {
  std::vector<std::string> files;
};

std::vector<raster::CorpusEntry> read_all(const std::vector<std::string>& dirs) {
  std::vector<raster::CorpusEntry> all;
  for (const std::string& d : dirs) {
    std::vector<raster::CorpusEntry> e = raster::read_corpus(d);
    all.insert(all.end(), e.begin(), e.end());
  }
  return all;
}

void run_build(const BuildArgs& a) {
#if defined(__GLIBC__)
  // Every garment allocates and frees a few MB of images; without this glibc hands them back to
  // the kernel each time and the page faults cost 3× the rasterisation (measured).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
  std::vector<raster::CorpusEntry> entries = read_all(a.inputs);
  if (entries.empty()) throw Error("no patterns found in the given folders");
  raster::Split split;
  if (!a.split.empty()) split = raster::read_split(a.split);
  raster::DatasetBuildOptions o;
  o.input = a.options;
  o.threads = a.threads;
  o.augment_copies = a.augment_copies;
  o.joined_copies = a.joined;
  o.join_probability = a.join_probability;
  o.cut_probability = a.cut_probability;
  o.godet_probability = a.godet_probability;
  o.tier_probability = a.tier_probability;
  o.godet_skirt_probability = a.godet_skirt_probability;
  o.levels_probability = a.levels_probability;
  const auto t0 = std::chrono::steady_clock::now();
  if (!a.quiet) {
    o.progress = [t0](size_t done, size_t total) {
      const int width = 40;
      int fill = total ? static_cast<int>(width * done / total) : width;
      double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cerr << "\r[" << std::string(fill, '#') << std::string(width - fill, '.') << "] " << done << "/" << total
                << "  " << std::fixed << std::setprecision(1) << s << " s" << std::flush;
      if (done == total) std::cerr << "\n";
    };
  }
  raster::DatasetBuildSummary sum = raster::build_dataset(entries, a.split.empty() ? nullptr : &split, a.output, o);
  for (const std::string& f : sum.failures) std::cerr << "seamnet: warning: skipped " << f << "\n";
  if (a.quiet) return;
  std::cout << "patterns " << sum.patterns;
  if (sum.joined) std::cout << " (" << sum.joined << " joined copies)";
  if (sum.cut) std::cout << " (" << sum.cut << " cut copies)";
  if (sum.godets) std::cout << " (" << sum.godets << " copies with godets)";
  if (sum.tiers) std::cout << " (" << sum.tiers << " copies with tiers)";
  if (sum.godet_skirts) std::cout << " (" << sum.godet_skirts << " GodetSkirt copies)";
  if (sum.levels) std::cout << " (" << sum.levels << " SkirtLevels copies)";
  std::cout << ", panels " << sum.panels << ", pairs " << sum.pairs
            << ", GT seam pairs " << sum.seam_pairs << ", failed " << sum.failures.size();
  if (sum.skipped) std::cout << ", not in split " << sum.skipped;
  std::cout << ", " << std::fixed << std::setprecision(1) << sum.seconds << " s (" << a.threads << " thread"
            << (a.threads == 1 ? "" : "s") << ", R = " << a.options.raster.res_px << ")\n";
  for (const auto& [path, n] : sum.files) std::cout << "  " << path << ": " << n << " garments\n";
}

void run_split(const SplitArgs& a) {
  std::vector<raster::CorpusEntry> entries = read_all(a.inputs);
  if (entries.empty()) throw Error("no patterns found in the given folders");
  raster::Split s = raster::make_split(entries, a.val, a.seed);
  write_file_atomic(a.output, raster::split_to_json(s));
  std::map<std::string, size_t> types;
  for (const auto& e : entries) ++types[e.type];
  std::cout << "wrote " << a.output << ": " << s.train.size() << " train, " << s.val.size() << " val, "
            << types.size() << " garment types (seed " << a.seed << ")\n";
}

void run_info(const InfoArgs& a) {
  for (const std::string& f : a.files) {
    raster::CacheReader r(f);
    size_t panels = 0, seams = 0;
    std::map<std::string, size_t> types;
    raster::CachedGarment g;
    while (r.next(&g)) {
      panels += g.panels.size();
      seams += g.seams.size();
      ++types[g.type];
    }
    std::cout << f << ": version " << r.header().version << ", R = " << r.header().res_px << ", S = "
              << r.header().samples << ", " << r.size() << " garments, " << panels << " panels, " << seams
              << " GT seam pairs, " << types.size() << " garment types\n  options " << r.header().options_json
              << "\n";
  }
}

}  // namespace

void register_dataset(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("dataset", "Build and inspect the training cache; write the train/val split");
  cmd->require_subcommand(1);

  auto b = std::make_shared<BuildArgs>();
  CLI::App* build = cmd->add_subcommand("build", "Rasterise a corpus into a binary cache (one file per split)");
  build->add_option("--in", b->inputs, "Corpus folder with index.csv (repeatable)")->required()->check(CLI::ExistingDirectory);
  build->add_option("--out", b->output, "Cache folder (created)")->required();
  build->add_option("--split", b->split, "Split file (train/val ids); without it: one all.snc")->check(CLI::ExistingFile);
  build->add_option("-j,--threads", b->threads, "Worker threads")->check(CLI::Range(1, 256))->capture_default_str();
  build->add_option("--augment-copies", b->augment_copies, "Augmented copies per training garment")->check(CLI::Range(0, 100));
  build->add_flag("--joined", b->joined,
                  "Also a copy of every training garment with halves sewn along a straight seam joined into "
                  "whole pieces (the 2021 templates' and CAD's cut-on-fold pieces)");
  build->add_option("--join-probability", b->join_probability, "With --joined: chance that each eligible seam is joined")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  build->add_option("--cuts", b->cut_probability,
                    "Also a copy of every training garment with torso, skirt and trouser panels cut apart along a "
                    "vertical seam, each with this probability (side panels, princess lines)")
      ->check(CLI::Range(0.0, 1.0));
  build->add_option("--godets", b->godet_probability,
                    "Also, with this probability, a copy of every training garment with skirts with godet inserts "
                    "sewn into V cuts in the hems (a construction the corpus lacks)")
      ->check(CLI::Range(0.0, 1.0));
  build->add_option("--tiers", b->tier_probability,
                    "Also, with this probability, a copy of every training garment with skirts with tiers sewn "
                    "under the hems, gathered or not (a construction the corpus lacks)")
      ->check(CLI::Range(0.0, 1.0));
  build->add_option("--godet-skirt", b->godet_skirt_probability,
                    "Also, with this probability, a copy of every training garment whose skirts have straight level "
                    "hems and no slit, with godets as GarmentCode's GodetSkirt builds them")
      ->check(CLI::Range(0.0, 1.0));
  build->add_option("--levels", b->levels_probability,
                    "Also, with this probability, a copy of every training garment with skirts with 1-5 gathered "
                    "levels as GarmentCode's SkirtLevels builds them")
      ->check(CLI::Range(0.0, 1.0));
  add_raster_options(build, b->options);
  build->add_flag("-q,--quiet", b->quiet, "No progress bar or summary");
  build->callback([b]() { run_build(*b); });

  auto s = std::make_shared<SplitArgs>();
  CLI::App* split = cmd->add_subcommand("split", "Write a train/val split stratified by garment type");
  split->add_option("--in", s->inputs, "Corpus folder with index.csv (repeatable)")->required()->check(CLI::ExistingDirectory);
  split->add_option("--out", s->output, "Split file to write")->required();
  split->add_option("--val", s->val, "Validation fraction")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  split->add_option("--seed", s->seed, "Shuffle seed")->capture_default_str();
  split->callback([s]() { run_split(*s); });

  auto i = std::make_shared<InfoArgs>();
  CLI::App* info = cmd->add_subcommand("info", "Summarise cache files");
  info->add_option("files", i->files, "Cache files (.snc)")->required()->check(CLI::ExistingFile);
  info->callback([i]() { run_info(*i); });
}

}  // namespace seamnet::cli
