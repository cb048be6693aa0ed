// seamnet predict IN… -o OUT: reconstructs the seams of patterns with the shipped models and writes
// GarmentCode JSON with stitches, plus optional pictures.
//
// One input file: -o is the output JSON, --svg/--png take the picture paths.
// Several inputs or a folder: -o is a folder; each input gives <stem>_stitched.json there, and
// --svg/--png (without a value) add <stem>_stitched.svg/.png beside it. A file that fails is
// reported with its name and skipped; the exit code is then 1. Outputs are written atomically,
// so a failure leaves nothing half-written.
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include "commands.h"
#include "predictor_flags.h"
#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/io/load.h"
#include "seamnet/nn/runtime.h"
#include "seamnet/predict/predictor.h"
#include "seamnet/reconstruct/stitch_writer.h"
#include "seamnet/render/render.h"

namespace seamnet::cli {

namespace fs = std::filesystem;

namespace {

struct Args {
  std::vector<std::string> inputs;
  std::string out, models, svg, png;
  bool want_svg = false, want_png = false, quiet = false;
  int threads = 2;
  PredictorFlags flags;
  LoadOptions load;
};

void predict_one(const Predictor& predictor, const Args& a, const std::string& in, const std::string& json_out,
                 const std::string& svg_out, const std::string& png_out) {
  Pattern pattern = load_pattern(in, a.load);
  const Prediction p = predictor.predict(pattern);
  const StitchedPattern stitched = apply_seams(pattern, p.seams);
  PredictionInfo info;
  info.labels = p.labels;
  info.label_confidence = p.label_confidence;
  info.connectivity = p.connectivity;
  info.model = predictor.description();
  info.turn_deg = p.turn_deg;
  const std::string json = to_stitched_json(stitched, info).dump(2) + "\n";
  RenderInput r;
  r.pattern = &stitched.pattern;
  r.seams = stitched.seams;
  r.labels = p.labels;
  r.label_confidence = p.label_confidence;
  r.title = fs::path(in).filename().string() + " (predicted by seamnet)";
  // Pictures first: a failing render must not leave a JSON behind that looks like success.
  std::vector<std::string> written;
  try {
    for (const std::string& img : {svg_out, png_out})
      if (!img.empty()) {
        write_render(r, img);
        written.push_back(img);
      }
    write_file_atomic(json_out, json);
  } catch (...) {
    for (const std::string& w : written) fs::remove(w);
    throw;
  }
  if (!a.quiet) {
    std::cerr << in << ": " << pattern.panels.size() << " panels, " << p.candidate_pairs.size()
              << " candidate pairs, " << p.seams.size() << " seams";
    if (p.turn_deg != 0 || p.halved_pieces > 0) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    " (seen turned by %.1f° to stand on its grain lines, %d symmetric piece%s as halves, %d as sleeves)",
                    p.turn_deg, p.halved_pieces, p.halved_pieces == 1 ? "" : "s", p.halved_sleeves);
      std::cerr << buf;
    }
    if (!p.mirrored_panels.empty())
      std::cerr << " (" << p.mirrored_panels.size() << " piece" << (p.mirrored_panels.size() == 1 ? "" : "s")
                << " seen mirrored, as GarmentCode draws backs)";
    if (p.scale != 1.0) {
      char buf[120];
      std::snprintf(buf, sizeof buf, " (read at %.2f× its size: at its own, panels were left unsewn)", p.scale);
      std::cerr << buf;
    }
    if (p.rejoined) std::cerr << " (read again with more candidate pairs: the first reading left panel groups apart)";
    std::cerr << " → " << json_out << "\n";
    for (const std::string& w : p.warnings) std::cerr << "  warning: " << w << "\n";
  }
}

}  // namespace

void register_predict(CLI::App& app) {
  auto* cmd = app.add_subcommand("predict", "Reconstruct the seams of patterns (GarmentCode JSON, DXF, SVG)");
  auto a = std::make_shared<Args>();
  cmd->add_option("inputs", a->inputs, "pattern files or folders")->required();
  cmd->add_option("-o,--output", a->out, "output JSON (one input) or folder (several inputs / a folder)")->required();
  cmd->add_option("--svg", a->svg, "SVG preview (one input: its path; batch: flag)")->expected(0, 1);
  cmd->add_option("--png", a->png, "PNG preview (one input: its path; batch: flag)")->expected(0, 1);
  cmd->add_option("--models", a->models, "folder with topology.pt and seam.pt (default: the shipped models)");
  add_predictor_flags(*cmd, a->flags);
  cmd->add_option("-j,--threads", a->threads, "worker threads")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--format", a->load.format, "input format (json, dxf, svg); default: from the extension");
  cmd->add_option("--size", a->load.size, "DXF: graded size to read (default: the sample size)");
  cmd->add_flag("-q,--quiet", a->quiet, "no per-file report (the batch summary stays)");
  cmd->callback([a, cmd]() {
    a->want_svg = cmd->count("--svg") > 0;
    a->want_png = cmd->count("--png") > 0;
    // Expand folders.
    std::vector<std::string> files;
    bool batch = a->inputs.size() > 1;
    for (const std::string& in : a->inputs) {
      if (fs::is_directory(in)) {
        batch = true;
        std::vector<std::string> found;
        for (const auto& e : fs::recursive_directory_iterator(in))
          if (e.is_regular_file() && is_pattern_file(e.path().string())) found.push_back(e.path().string());
        std::sort(found.begin(), found.end());
        if (found.empty()) throw Error(in + ": no pattern files (.json, .dxf, .svg) in this folder");
        files.insert(files.end(), found.begin(), found.end());
      } else {
        if (!fs::exists(in)) throw Error(in + ": no such file");
        files.push_back(in);
      }
    }
    if (batch && (!a->svg.empty() || !a->png.empty()))
      throw Error("--svg/--png take no path with several inputs: pictures go beside each output JSON");
    if (!batch) {
      for (const std::string& img : {a->svg, a->png})
        if (!img.empty() && file_extension(img) != "svg" && file_extension(img) != "png")
          throw Error(img + ": preview must end in .svg or .png");
      if (a->want_svg && a->svg.empty()) a->svg = fs::path(a->out).replace_extension(".svg").string();
      if (a->want_png && a->png.empty()) a->png = fs::path(a->out).replace_extension(".png").string();
    }
    PredictorOptions po;
    const std::string dir = a->models.empty() ? default_models_dir() : a->models;
    po.use_models(dir);
    apply_predictor_flags(a->flags, po);
    const int workers = batch ? std::min<int>(a->threads, static_cast<int>(files.size())) : 1;
    // One LibTorch thread per worker: two intra-op threads were slower even for one file
    // (bench/predict_bench, 20 panels: 425 ms at 1 thread, 622-681 ms at 2; docs/RESULTS.md).
    nn::set_num_threads(1);
    const Predictor predictor(po);
    if (!batch) {
      predict_one(predictor, *a, files[0], a->out, a->svg, a->png);
      return;
    }
    fs::create_directories(a->out);
    std::atomic<size_t> next{0};
    std::atomic<int> failed{0};
    std::mutex io;
    auto work = [&]() {
      for (size_t k; (k = next++) < files.size();) {
        const std::string stem = fs::path(files[k]).stem().string();
        const fs::path base = fs::path(a->out) / (stem + "_stitched");
        try {
          predict_one(predictor, *a, files[k], base.string() + ".json", a->want_svg ? base.string() + ".svg" : "",
                      a->want_png ? base.string() + ".png" : "");
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> lock(io);
          std::cerr << "seamnet: error: " << files[k] << ": " << e.what() << "\n";
          ++failed;
        }
      }
    };
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w) pool.emplace_back(work);
    for (auto& t : pool) t.join();
    std::cerr << files.size() - failed << " of " << files.size() << " patterns predicted\n";
    if (failed) throw Error(std::to_string(failed.load()) + " of " + std::to_string(files.size()) + " patterns failed");
  });
}

}  // namespace seamnet::cli
