// seamnet convert IN -o OUT.json [--format F] [--size S] [--strict]
// Reads any pattern load_pattern understands (GarmentCode JSON, DXF-AAMA/ASTM, SVG) and writes it
// as GarmentCode JSON. DXF and SVG imports are written in cm (units_in_meter 100), as GarmentCode
// expects; JSON input keeps its own units. The output is written atomically.

#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/io/garmentcode.h"
#include "seamnet/io/load.h"
#include "seamnet/raster/canonical.h"
#include "seamnet/pattern/halves.h"
#include "seamnet/pattern/styles.h"
#include "seamnet/reconstruct/stitch_writer.h"

namespace seamnet::cli {

namespace {

struct ConvertArgs {
  std::string input;
  std::string output;
  std::string format;
  std::string size;
  bool strict = false;
  bool join_halves = false;
  double cut = 0;
  bool godets = false;
  bool godet_skirt = false;
  bool tiers = false;
  bool levels = false;
  uint64_t seed = 1;
  int64_t anonymise = -1;
  bool merge_splits = false;
  bool quiet = false;
};

void run_convert(const ConvertArgs& a) {
  std::error_code ec;
  if (std::filesystem::exists(a.output, ec) && std::filesystem::equivalent(a.input, a.output, ec))
    throw Error(a.output + ": the output would overwrite the input");
  LoadOptions lo;
  lo.format = a.format;
  lo.size = a.size;
  lo.strict = a.strict;
  Pattern pattern = load_pattern(a.input, lo);
  int joined = 0;
  if (a.join_halves) {
    JoinedPattern j = seamnet::join_halves(pattern);
    pattern = std::move(j.pattern);
    joined = j.joined_count;
  }
  int cuts = 0;
  if (a.cut > 0) {
    CutOptions co;
    co.probability = a.cut;
    co.seed = a.seed;
    CutPattern c = cut_panels(pattern, seams_from_stitches(pattern, make_boundaries(pattern)), co);
    cuts = c.cut_count;
    Pattern stitched = apply_seams(c.pattern, c.seams).pattern;
    stitched.warnings = pattern.warnings;
    pattern = std::move(stitched);
  }
  int styled = -1;
  if (a.godets || a.godet_skirt || a.tiers || a.levels) {
    const Style style = a.godets        ? Style::kGodets
                        : a.godet_skirt ? Style::kGodetSkirt
                        : a.tiers       ? Style::kTiers
                                        : Style::kLevels;
    StyledPattern st = add_style(pattern, style, a.seed);
    styled = st.added;
    st.pattern.warnings = pattern.warnings;
    pattern = std::move(st.pattern);
  }
  if (a.anonymise >= 0)
    pattern = anonymised(pattern, anonymise_seed_for_file(static_cast<uint64_t>(a.anonymise),
                                                          std::filesystem::path(a.input).filename().string()));
  if (a.merge_splits) pattern = raster::with_split_vertices_merged(pattern);
  const std::string fmt = a.format.empty() ? file_extension(a.input) : a.format;
  GarmentCodeWriteOptions wo;
  if (fmt != "json") wo.units_in_meter = 100;
  write_garmentcode(pattern, a.output, wo);
  if (!a.quiet) {
    for (const std::string& w : pattern.warnings) std::cerr << "seamnet: warning: " << w << "\n";
    std::cout << "wrote " << a.output << ": " << pattern.panels.size() << " panel"
              << (pattern.panels.size() == 1 ? "" : "s") << ", " << pattern.stitches.size() << " stitch"
              << (pattern.stitches.size() == 1 ? "" : "es");
    if (a.join_halves) std::cout << " (" << joined << " pair" << (joined == 1 ? "" : "s") << " of halves joined)";
    if (a.cut > 0) std::cout << " (" << cuts << " panel" << (cuts == 1 ? "" : "s") << " cut)";
    if (styled >= 0)
      std::cout << " (" << styled << (a.godets || a.godet_skirt ? " godet insert" : " tier piece") << (styled == 1 ? "" : "s") << " added)";
    std::cout << "\n";
  }
}

}  // namespace

void register_convert(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand(
      "convert", "Convert a pattern (GarmentCode JSON, DXF-AAMA/ASTM, SVG) to GarmentCode JSON");
  cmd->add_option("input", args->input, "Pattern file (.json, .dxf, .svg)")->required();
  cmd->add_option("-o,--output", args->output, "GarmentCode JSON file to write")->required();
  cmd->add_option("--format", args->format, "Input format, when the extension does not tell")
      ->check(CLI::IsMember({"json", "dxf", "svg"}, CLI::ignore_case));
  cmd->add_option("--size", args->size, "DXF: graded size to take (default: the sample size)");
  cmd->add_flag("--join-halves", args->join_halves,
                "Join panels sewn along one straight edge each (GarmentCode's halves) into whole pieces, as "
                "`dataset build --joined` does for training; stitches follow");
  cmd->add_option("--cut", args->cut,
                  "Cut torso, skirt and trouser panels apart along a vertical seam, each with this probability, "
                  "as `dataset build --cuts` does for training; seams follow (after --join-halves)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--godets", args->godets,
                "Cut V notches into the skirts' hems and sew a triangular insert into each, as `dataset build "
                "--godets` does for training (after --cut)");
  cmd->add_flag("--godet-skirt", args->godet_skirt,
                "Make the skirt a GodetSkirt as GarmentCode builds one: its hems filled with V cuts, one upright "
                "triangular insert (the same piece for every cut) sewn into each; only skirts with straight, level "
                "hems and no slit")
      ->excludes("--godets");
  cmd->add_flag("--tiers", args->tiers,
                "Sew one or two tiers under the skirts' hems, as `dataset build --tiers` does for training")
      ->excludes("--godets")
      ->excludes("--godet-skirt");
  cmd->add_flag("--levels", args->levels,
                "Sew 1-5 levels under the skirts' hems as GarmentCode's SkirtLevels does: each gathered onto the one "
                "above by one ruffle in [1, 1.7], all of one depth, as `dataset build --levels` does for training")
      ->excludes("--godets")
      ->excludes("--godet-skirt")
      ->excludes("--tiers");
  cmd->add_option("--seed", args->seed, "With --cut, --godets, --godet-skirt, --tiers, --levels: which panels, and where")->capture_default_str();
  cmd->add_option("--anonymise", args->anonymise,
                  "Write the pattern as `eval stitches --anonymise SEED` scores this file: panels shuffled, named "
                  "panel_0, panel_1, …, labels and placement removed (stitches kept)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--merge-splits", args->merge_splits,
                "Merge the edges GarmentCode split where a seam ends (as `eval stitches --merge-splits` predicts on "
                "it); the stitches, which name the split edges, are dropped");
  cmd->add_flag("--strict", args->strict, "Reject self-intersecting boundaries instead of warning");
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success (warnings included)");
  cmd->callback([args]() { run_convert(*args); });
}

}  // namespace seamnet::cli
