// seamnet raster FILE -o DIR [--res R] [--samples S] [augmentation flags]
// Writes what the networks see of one pattern, as PNGs: every channel of every panel, the uniformly
// scaled masks, the ground-truth seam indicator images and a contact sheet (raster/inspect.h).

#include <iostream>
#include <memory>

#include "commands.h"
#include "seamnet/io/load.h"
#include "seamnet/raster/garment_input.h"
#include "seamnet/raster/inspect.h"

namespace seamnet::cli {

namespace {

struct RasterArgs {
  std::string input;
  std::string output;
  raster::GarmentInputOptions options;
  bool quiet = false;
};

void run_raster(const RasterArgs& a) {
  Pattern pattern = load_pattern(a.input);
  raster::GarmentInput g = raster::build_garment_input(pattern, a.options);
  std::vector<std::string> names;
  for (const Panel& p : pattern.panels) names.push_back(p.name);  // captions only
  std::vector<std::string> files = raster::write_inspection(g, a.output, names);
  if (a.quiet) return;
  size_t segments = 0;
  for (const auto& p : g.panels) segments += p.segments.size();
  std::cout << "wrote " << files.size() << " images to " << a.output << ": " << g.panel_count() << " panels, "
            << segments << " segments, " << g.targets.seams.size() << " GT seam images at "
            << a.options.raster.res_px << " px\n";
  if (g.augmentation.angle_rad != 0 || g.augmentation.mirrored || g.augmentation.scale != 1)
    std::cout << "augmentation: rotation " << g.augmentation.angle_rad * 57.29577951308232 << " deg, mirrored "
              << (g.augmentation.mirrored ? "yes" : "no") << ", scale " << g.augmentation.scale << "\n";
  if (g.augmentation.panels_mirrored > 0)
    std::cout << "augmentation: " << g.augmentation.panels_mirrored << " panels mirrored on their own\n";
}

}  // namespace

void add_raster_options(CLI::App* cmd, raster::GarmentInputOptions& o) {
  cmd->add_option("--res", o.raster.res_px, "Image resolution R (px)")->check(CLI::Range(8, 2048))->capture_default_str();
  cmd->add_option("--samples", o.raster.samples, "Boundary samples S per panel")->check(CLI::Range(1, 65536))->capture_default_str();
  cmd->add_option("--corner-deg", o.canon.corner_deg, "Turn that makes a corner (degrees)")->capture_default_str();
  cmd->add_option("--resample-cm", o.canon.resample_spacing_cm, "Re-sample boundaries with straight pieces of this length (0: off)");
  cmd->add_flag("--rotate", o.augment.rotate, "Augment: random in-plane rotation of the whole garment");
  cmd->add_option("--max-rotation-deg", o.augment.max_rotation_deg, "Rotation range ± (degrees)")->capture_default_str();
  cmd->add_flag("--mirror", o.augment.mirror, "Augment: mirror the whole garment with probability 1/2");
  cmd->add_option("--mirror-each", o.augment.mirror_each,
                  "Augment: mirror each panel on its own with this probability (mirror twins together)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--scale", o.augment.scale, "Augment: random scale change");
  cmd->add_option("--max-scale-change", o.augment.max_scale_change, "Scale factor range 1 ± c")->capture_default_str();
  cmd->add_flag("--jitter", o.augment.jitter, "Augment: Gaussian jitter of the boundary junctions");
  cmd->add_option("--jitter-cm", o.augment.jitter_cm, "Jitter standard deviation (cm)")->capture_default_str();
  cmd->add_option("--seed", o.augment.seed, "Augmentation seed")->capture_default_str();
}

void register_raster(CLI::App& app) {
  auto args = std::make_shared<RasterArgs>();
  CLI::App* cmd = app.add_subcommand("raster", "Write the network inputs and GT seam images of a pattern as PNGs");
  cmd->add_option("input", args->input, "Pattern file (.json, .dxf, .svg)")->required();
  cmd->add_option("-o,--output", args->output, "Folder for the PNGs (created)")->required();
  add_raster_options(cmd, args->options);
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  cmd->callback([args]() { run_raster(*args); });
}

}  // namespace seamnet::cli
