// End-to-end `seamnet predict` speed with the shipped models: rasterise, stage 1, stage 2,
// reconstruction, for one pattern (default: a 20-panel garment of the test fixture's 3 shapes repeated,
// a dense worst case: near-identical panels make most pairs candidates; SEAMNET_BENCH_PATTERN picks a
// real pattern). Items are panels. LibTorch threads: SEAMNET_BENCH_THREADS (default 1, as seamnet predict).
// Models: SEAMNET_MODELS (default <source>/models); the benchmark is skipped when they are absent.
// SEAMNET_BENCH_MAX_PARTNERS sets PredictorOptions::max_partners (default: the predictor's default);
// SEAMNET_BENCH_TWIN_CANDIDATES=0 turns PredictorOptions::twin_candidates off, SEAMNET_BENCH_SIDES_APART=0
// PredictorOptions::sides_apart, SEAMNET_BENCH_STACK_TIERS=0 PredictorOptions::stack_tiers,
// SEAMNET_BENCH_SHARP_CORNERS=0 PredictorOptions::sharp_corners, SEAMNET_BENCH_ALIGN_VERTICES=0
// PredictorOptions::align_vertices, SEAMNET_BENCH_TRIM_CORNERS=0 PredictorOptions::trim_corners,
// SEAMNET_BENCH_BALANCE_CLUSTERS=0 ReconstructOptions::balance_clusters, SEAMNET_BENCH_REJOIN=0
// PredictorOptions::rejoin_groups.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "seamnet/io/load.h"
#include "seamnet/nn/runtime.h"
#include "seamnet/predict/predictor.h"

namespace {

using namespace seamnet;

// Twenty panels: the fixture's panels repeated with offsets (geometry only matters here).
Pattern bench_pattern() {
  if (const char* p = std::getenv("SEAMNET_BENCH_PATTERN")) return load_pattern(p);
  Pattern base = load_pattern(std::string(SEAMNET_SOURCE_DIR) + "/tests/data/raster/skirt_dart.json");
  Pattern out = base;
  out.panels.clear();
  out.stitches.clear();
  for (int k = 0; out.panels.size() < 20; ++k)
    for (const Panel& panel : base.panels) {
      if (out.panels.size() >= 20) break;
      Panel q = panel;
      q.name += "_" + std::to_string(k);
      out.panels.push_back(q);
    }
  return out;
}

void BM_Predict(benchmark::State& state) {
  const char* t = std::getenv("SEAMNET_BENCH_THREADS");
  nn::set_num_threads(t ? std::atoi(t) : 1);
  const char* env = std::getenv("SEAMNET_MODELS");
  const std::string dir = env ? env : std::string(SEAMNET_SOURCE_DIR) + "/models";
  PredictorOptions o;
  o.topology_model = dir + "/topology.pt";
  o.seam_model = dir + "/seam.pt";
  if (const char* k = std::getenv("SEAMNET_BENCH_MAX_PARTNERS")) o.max_partners = std::atoi(k);
  if (const char* k = std::getenv("SEAMNET_BENCH_TWIN_CANDIDATES")) o.twin_candidates = std::atoi(k) != 0;
  if (const char* k = std::getenv("SEAMNET_BENCH_SIDES_APART")) o.sides_apart = std::atoi(k) != 0;
  if (const char* k = std::getenv("SEAMNET_BENCH_STACK_TIERS")) o.stack_tiers = std::atoi(k) != 0;
  if (const char* k = std::getenv("SEAMNET_BENCH_SHARP_CORNERS")) o.sharp_corners = std::atoi(k) != 0;
  if (const char* k = std::getenv("SEAMNET_BENCH_ALIGN_VERTICES")) o.align_vertices = std::atoi(k) != 0;
  if (const char* k = std::getenv("SEAMNET_BENCH_TRIM_CORNERS")) o.trim_corners = std::atoi(k) != 0;
  if (const char* k = std::getenv("SEAMNET_BENCH_BALANCE_CLUSTERS")) o.reconstruct.balance_clusters = std::atoi(k) != 0;
  if (const char* k = std::getenv("SEAMNET_BENCH_REJOIN")) o.rejoin_groups = std::atoi(k) != 0;
  if (!std::filesystem::exists(o.topology_model) || !std::filesystem::exists(o.seam_model)) {
    state.SkipWithError(("no models in " + dir).c_str());
    return;
  }
  Predictor predictor(o);
  const Pattern p = bench_pattern();
  double s1 = 0, s2 = 0, rec = 0, pairs = 0;
  for (auto _ : state) {
    Prediction r = predictor.predict(p);
    s1 += r.seconds_stage1;
    s2 += r.seconds_stage2;
    rec += r.seconds_reconstruct;
    pairs = static_cast<double>(r.candidate_pairs.size());
    benchmark::DoNotOptimize(r);
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["stage1_ms"] = 1e3 * s1 / it;
  state.counters["stage2_ms"] = 1e3 * s2 / it;
  state.counters["reconstruct_ms"] = 1e3 * rec / it;
  state.counters["candidate_pairs"] = pairs;
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(p.panels.size()));
  state.counters["panels"] = static_cast<double>(p.panels.size());
}
BENCHMARK(BM_Predict)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
