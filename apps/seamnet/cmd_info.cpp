// seamnet info FILE: what a pattern contains — panels, edges, lengths, labels, seams by type.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "commands.h"
#include "seamnet/io/load.h"
#include "seamnet/pattern/labels.h"
#include "seamnet/seams/seam.h"

namespace seamnet::cli {

void register_info(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print panels, edges, lengths, labels and seams of a pattern");
  auto path = std::make_shared<std::string>();
  auto opts = std::make_shared<LoadOptions>();
  cmd->add_option("file", *path, "pattern file (.json GarmentCode, .dxf, .svg)")->required();
  cmd->add_option("--format", opts->format, "input format (json, dxf, svg); default: from the extension");
  cmd->add_option("--size", opts->size, "DXF: graded size to read (default: the sample size)");
  cmd->add_flag("--strict", opts->strict, "reject self-intersecting boundaries");
  cmd->callback([path, opts]() {
    Pattern pattern = load_pattern(*path, *opts);
    std::vector<Boundary> boundaries = make_boundaries(pattern);
    std::vector<Seam> seams = seams_from_stitches(pattern, boundaries);
    std::printf("%s\n", path->c_str());
    std::string format = pattern.dialect == Dialect::kPattern2021 ? "GarmentCode 2021" : "GarmentCode";
    if (pattern.extra.contains("properties") && pattern.extra["properties"].contains("source_format"))
      format = pattern.extra["properties"]["source_format"].get<std::string>();
    std::printf("  format: %s, units_in_meter %g, %zu panels, %zu stitches, %zu seams\n", format.c_str(),
                pattern.units_in_meter, pattern.panels.size(), pattern.stitches.size(), seams.size());
    bool any_grain = false;
    for (const Panel& p : pattern.panels) any_grain = any_grain || p.marks.grain_line.size() >= 2;
    std::printf("  %-24s %5s %11s %11s %5s %s %s\n", "panel", "edges", "perimeter", "area", "loop",
                any_grain ? " grain" : "", " label");
    for (size_t i = 0; i < pattern.panels.size(); ++i) {
      const Panel& p = pattern.panels[i];
      std::string grain;
      if (any_grain) {
        char buf[16] = "     -";
        if (p.marks.grain_line.size() >= 2) {
          const Vec2 d = p.marks.grain_line.back() - p.marks.grain_line.front();
          double deg = std::atan2(d.y(), d.x()) * 180.0 / M_PI;  // the line's angle, folded into [0, 180)
          if (deg < 0) deg += 180.0;
          if (deg >= 180.0) deg -= 180.0;
          std::snprintf(buf, sizeof buf, " %4.0f°", deg);
        }
        grain = buf;
      }
      std::printf("  %-24s %5zu %8.2f cm %8.1f cm² %4s %s  %s\n", p.name.c_str(), p.edges.size(), p.perimeter(),
                  std::abs(p.signed_area()), boundaries[i].is_clockwise() ? "cw" : "ccw", grain.c_str(),
                  label_name(label_from_name(pattern, static_cast<int>(i))));
    }
    std::map<SeamType, int> by_type;
    for (const Seam& s : seams) ++by_type[s.type];
    std::printf("  seams by type:");
    for (int t = 0; t < kNumSeamTypes; ++t)
      std::printf(" %s %d%s", seam_type_name(static_cast<SeamType>(t)), by_type[static_cast<SeamType>(t)],
                  t + 1 < kNumSeamTypes ? "," : "\n");
    for (size_t i = 0; i < seams.size(); ++i) {
      const Seam& s = seams[i];
      std::printf("  seam %-3zu %-20s %s [%.2f +%.2f cm] %s %s [%.2f +%.2f cm] gathering %.2f\n", i,
                  seam_type_name(s.type), pattern.panels[s.panel_a].name.c_str(), s.a.start_cm, s.a.length_cm,
                  s.reversed ? "<->" : "==>", pattern.panels[s.panel_b].name.c_str(), s.b.start_cm, s.b.length_cm,
                  s.gathering());
    }
    for (const std::string& w : pattern.warnings) std::printf("  warning: %s\n", w.c_str());
  });
}

}  // namespace seamnet::cli
