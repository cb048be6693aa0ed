#include "seamnet/pattern/pattern.h"

#include <cmath>
#include <numeric>
#include <random>

#include "seamnet/core/error.h"

namespace seamnet {

double Panel::perimeter() const {
  double sum = 0;
  for (const Edge& e : edges) sum += e.curve.length();
  return sum;
}

double Panel::signed_area() const {
  double sum = 0;
  for (const Edge& e : edges) sum += e.curve.area_contribution();
  return sum;
}

std::pair<Vec2, Vec2> Panel::bbox() const {
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const Edge& e : edges) {
    for (const Vec2& p : e.curve.flatten(1e-3)) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  return {lo, hi};
}

Vec3 Panel::to_3d(const Vec2& p) const {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  double ax = rotation_deg.x() * kDeg, ay = rotation_deg.y() * kDeg, az = rotation_deg.z() * kDeg;
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, std::cos(ax), -std::sin(ax), 0, std::sin(ax), std::cos(ax);
  ry << std::cos(ay), 0, std::sin(ay), 0, 1, 0, -std::sin(ay), 0, std::cos(ay);
  rz << std::cos(az), -std::sin(az), 0, std::sin(az), std::cos(az), 0, 0, 0, 1;
  return rx * ry * rz * Vec3(p.x(), p.y(), 0) + translation;
}

void Panel::transform(double angle_rad, const Vec2& offset, bool mirror_x) {
  auto tf = [&](Vec2& v) { v = transform_point(v, 1.0, angle_rad, offset, mirror_x); };
  for (Vec2& v : vertices) tf(v);
  for (Edge& e : edges) e.curve = e.curve.transformed(1.0, angle_rad, offset, mirror_x);
  for (Vec2& v : marks.notches) tf(v);
  for (Vec2& v : marks.drill_holes) tf(v);
  for (auto& line : marks.internal_lines)
    for (Vec2& v : line) tf(v);
  for (Vec2& v : marks.grain_line) tf(v);
}

Pattern rotated(const Pattern& pattern, double angle_deg) {
  Pattern out = pattern;
  for (Panel& p : out.panels) p.transform(angle_deg * M_PI / 180.0);
  return out;
}

Pattern mirrored(const Pattern& pattern) {
  Pattern out = pattern;
  for (Panel& p : out.panels) p.transform(0.0, Vec2::Zero(), /*mirror_x=*/true);
  return out;
}

Pattern scaled(const Pattern& pattern, double factor) {
  Pattern out = pattern;
  for (Panel& p : out.panels) {
    auto tf = [&](Vec2& v) { v *= factor; };
    for (Vec2& v : p.vertices) tf(v);
    for (Edge& e : p.edges) e.curve = e.curve.transformed(factor, 0.0, Vec2::Zero());
    for (Vec2& v : p.marks.notches) tf(v);
    for (Vec2& v : p.marks.drill_holes) tf(v);
    for (auto& line : p.marks.internal_lines)
      for (Vec2& v : line) tf(v);
    for (Vec2& v : p.marks.grain_line) tf(v);
  }
  return out;
}

Pattern with_panels_mirrored(const Pattern& pattern, const std::vector<int>& which) {
  Pattern out = pattern;
  for (int i : which) out.panels.at(static_cast<size_t>(i)).transform(0.0, Vec2::Zero(), /*mirror_x=*/true);
  return out;
}

bool from_cad_or_svg(const Pattern& pattern) {
  if (!pattern.extra.contains("properties")) return false;
  const Json& props = pattern.extra["properties"];
  if (!props.is_object() || !props.contains("source_format") || !props["source_format"].is_string()) return false;
  const std::string f = props["source_format"].get<std::string>();
  return f == "SVG" || f.rfind("DXF", 0) == 0;
}

Pattern anonymised(const Pattern& pattern, uint64_t seed, std::vector<int>* original) {
  const int n = static_cast<int>(pattern.panels.size());
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  for (int i = n - 1; i > 0; --i) std::swap(order[static_cast<size_t>(i)], order[rng() % static_cast<uint64_t>(i + 1)]);
  std::vector<int> where(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) where[static_cast<size_t>(order[static_cast<size_t>(k)])] = k;
  Pattern out = pattern;
  out.panels.clear();
  for (int k = 0; k < n; ++k) {
    Panel p = pattern.panels[static_cast<size_t>(order[static_cast<size_t>(k)])];
    p.name = "panel_" + std::to_string(k);
    p.extra.erase("label");
    for (Edge& e : p.edges) e.extra.erase("label");
    p.translation = Vec3::Zero();
    p.rotation_deg = Vec3::Zero();
    out.panels.push_back(std::move(p));
  }
  for (Stitch& s : out.stitches) {
    s.a.panel = where.at(static_cast<size_t>(s.a.panel));
    s.b.panel = where.at(static_cast<size_t>(s.b.panel));
  }
  if (out.extra.contains("pattern") && out.extra["pattern"].is_object() && out.extra["pattern"].contains("panel_order")) {
    Json names = Json::array();
    for (const Panel& p : out.panels) names.push_back(p.name);
    out.extra["pattern"]["panel_order"] = names;
  }
  if (original) *original = order;
  return out;
}

uint64_t anonymise_seed_for_file(uint64_t run_seed, const std::string& filename) {
  uint64_t h = run_seed * 0x9E3779B97F4A7C15ull;
  for (unsigned char ch : filename) h = (h ^ ch) * 0x100000001B3ull;
  return h;
}

int Panel::split_edge(int k, double t) {
  SEAMNET_CHECK(k >= 0 && k < static_cast<int>(edges.size()), "split_edge: edge " << k << " out of range");
  SEAMNET_CHECK(t > 0 && t < 1, "split_edge: parameter " << t << " not inside (0, 1)");
  Edge old = edges[k];
  auto [first, second] = old.curve.split(t);
  int v = static_cast<int>(vertices.size());
  vertices.push_back(first.end());
  Edge e1 = old, e2 = old;
  e1.curve = first;
  e1.v1 = v;
  e2.curve = second;
  e2.v0 = v;
  edges[k] = e1;
  edges.insert(edges.begin() + k + 1, e2);
  return v;
}

int Pattern::panel_index(const std::string& name) const {
  for (size_t i = 0; i < panels.size(); ++i)
    if (panels[i].name == name) return static_cast<int>(i);
  return -1;
}

void validate_panel(const Panel& panel) {
  const int n = static_cast<int>(panel.edges.size());
  SEAMNET_CHECK(n >= 2, "panel '" << panel.name << "' has " << n << " edges; a closed loop needs at least 2");
  for (int k = 0; k < n; ++k) {
    const Edge& e = panel.edges[k];
    const Edge& next = panel.edges[(k + 1) % n];
    SEAMNET_CHECK(e.v1 == next.v0, "panel '" << panel.name << "': edges do not form one closed loop: edge "
                                         << k << " ends at vertex " << e.v1 << " but edge " << (k + 1) % n
                                         << " starts at vertex " << next.v0);
  }
}

}  // namespace seamnet
