#include "seamnet/raster/garment_input.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "seamnet/core/error.h"
#include "seamnet/pattern/labels.h"

namespace seamnet::raster {

namespace {
GarmentInput build(const Pattern& pattern, const std::vector<Seam>* given, const GarmentInputOptions& options) {
  SEAMNET_CHECK(!pattern.panels.empty(), "pattern '" << pattern.source << "' has no panels");
  GarmentInput g;
  // --- Inputs: geometry only. ---
  std::vector<CanonicalBoundary> bs;
  bs.reserve(pattern.panels.size());
  for (const Panel& p : pattern.panels) {
    validate_panel(p);
    bs.emplace_back(p, options.canon);
  }
  g.augmentation = augment_garment(bs, options.augment);
  g.uniform_scale_px_per_cm = uniform_scale(bs, options.raster);
  const int n = static_cast<int>(bs.size());
  g.panels.resize(n);
  std::vector<std::vector<features::Segment>> segs(n);
  for (int i = 0; i < n; ++i) {
    PanelInput& pi = g.panels[i];
    pi.boundary = std::move(bs[i]);
    pi.raster = rasterise_panel(pi.boundary, g.uniform_scale_px_per_cm, options.raster);
    pi.segments = features::decompose_segments(pi.boundary);
    segs[i] = pi.segments;
  }
  g.pairs = features::all_pair_features(segs, options.similarity);

  // --- Targets: stitches and names, kept apart from everything above. ---
  if (!options.targets) return g;
  GarmentTargets& t = g.targets;
  t.labels.resize(n);
  for (int i = 0; i < n; ++i) t.labels[i] = label_from_name(pattern, i);
  t.connectivity.assign(static_cast<size_t>(n) * n, 0);
  std::vector<Seam> from_stitches;
  if (given == nullptr) {
    if (pattern.stitches.empty()) return g;
    std::vector<Boundary> stored = make_boundaries(pattern);
    from_stitches = seams_from_stitches(pattern, stored, options.seams);
  }
  const std::vector<Seam>& seams = given ? *given : from_stitches;
  std::map<std::pair<int, int>, std::vector<BoundaryInterval>> by_pair;
  for (const Seam& s : seams) {
    SEAMNET_CHECK(s.panel_a >= 0 && s.panel_a < n && s.panel_b >= 0 && s.panel_b < n, "seam with a bad panel index");
    by_pair[{s.panel_a, s.panel_b}].push_back(g.panels[s.panel_a].boundary.interval_from_stored(s.a));
    by_pair[{s.panel_b, s.panel_a}].push_back(g.panels[s.panel_b].boundary.interval_from_stored(s.b));
    if (s.panel_a != s.panel_b) {
      t.connectivity[static_cast<size_t>(s.panel_a) * n + s.panel_b] = 1;
      t.connectivity[static_cast<size_t>(s.panel_b) * n + s.panel_a] = 1;
    }
  }
  for (auto& [key, intervals] : by_pair) {
    std::sort(intervals.begin(), intervals.end(),
              [](const BoundaryInterval& a, const BoundaryInterval& b) { return a.start_cm < b.start_cm; });
    t.seams.push_back({key.first, key.second, intervals});
  }
  return g;
}
}  // namespace

GarmentInput build_garment_input(const Pattern& pattern, const GarmentInputOptions& options) {
  return build(pattern, nullptr, options);
}

GarmentInput build_garment_input(const Pattern& pattern, const std::vector<Seam>& seams,
                                 const GarmentInputOptions& options) {
  return build(pattern, &seams, options);
}

std::vector<uint8_t> seam_image(const GarmentInput& input, const SeamTarget& target) {
  const PanelInput& p = input.panels.at(target.panel);
  return draw_intervals(p.raster, target.intervals, p.boundary.length());
}

bool same_descriptors(const float* a, const float* b, int n) {
  for (int k = 0; k < n; ++k)
    if (std::abs(a[k] - b[k]) > 1e-6f * std::max(std::abs(a[k]), std::abs(b[k]))) return false;
  return true;
}

std::vector<int> interchangeable_panels(const GarmentInput& input) {
  return group_panels(input.panel_count(), [&](int i, int j) {
    const PanelRaster& a = input.panels[i].raster;
    const PanelRaster& b = input.panels[j].raster;
    const PanelDescriptors& da = a.descriptors;
    const PanelDescriptors& db = b.descriptors;
    const float va[] = {static_cast<float>(da.perimeter_cm), static_cast<float>(da.area_cm2),
                        static_cast<float>(da.width_cm), static_cast<float>(da.height_cm),
                        static_cast<float>(da.scale_px_per_cm)};
    const float vb[] = {static_cast<float>(db.perimeter_cm), static_cast<float>(db.area_cm2),
                        static_cast<float>(db.width_cm), static_cast<float>(db.height_cm),
                        static_cast<float>(db.scale_px_per_cm)};
    return a.res_px == b.res_px && same_descriptors(va, vb, kNumDescriptors) && a.channels == b.channels;
  });
}

}  // namespace seamnet::raster
