// End-to-end `seamnet predict` speed with the shipped models: rasterise, stage 1, stage 2,
// reconstruction, for one pattern (default: a 20-panel garment of the test fixture's 3 shapes repeated,
// a dense worst case: near-identical panels make most pairs candidates; SEAMNET_BENCH_PATTERN picks a
// real pattern). Items are panels. Threads: SEAMNET_BENCH_THREADS (default 2).
// Models: SEAMNET_MODELS (default <source>/models); the benchmark is skipped when they are absent.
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
  nn::set_num_threads(t ? std::atoi(t) : 2);
  const char* env = std::getenv("SEAMNET_MODELS");
  const std::string dir = env ? env : std::string(SEAMNET_SOURCE_DIR) + "/models";
  PredictorOptions o;
  o.topology_model = dir + "/topology.pt";
  o.seam_model = dir + "/seam.pt";
  if (!std::filesystem::exists(o.topology_model) || !std::filesystem::exists(o.seam_model)) {
    state.SkipWithError(("no models in " + dir).c_str());
    return;
  }
  Predictor predictor(o);
  const Pattern p = bench_pattern();
  for (auto _ : state) benchmark::DoNotOptimize(predictor.predict(p));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(p.panels.size()));
  state.counters["panels"] = static_cast<double>(p.panels.size());
}
BENCHMARK(BM_Predict)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
