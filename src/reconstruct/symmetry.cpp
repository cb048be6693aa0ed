#include "seamnet/reconstruct/symmetry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "seamnet/pattern/halves.h"

namespace seamnet {
namespace {

Vec2 mirrored(const Vec2& p, double axis_x) { return Vec2(2 * axis_x - p.x(), p.y()); }

/// The mirror image of side x of a panel with axis axis_x: reflection reverses the direction, so
/// the image runs forward from the image of x's end to the image of its start.
BoundaryInterval mirror_side(const BoundaryInterval& x, const Boundary& b, double axis_x) {
  const double q0 = nearest_position(b, mirrored(b.point_at(x.start_cm + x.length_cm), axis_x));
  const double q1 = nearest_position(b, mirrored(b.point_at(x.start_cm), axis_x));
  return {q0, b.forward_distance(q0, q1)};
}

}  // namespace

std::vector<double> symmetry_axes(const Pattern& pattern, const SymmetryOptions& options) {
  std::vector<double> axes;
  for (const Panel& panel : pattern.panels) {
    const auto [lo, hi] = panel.bbox();
    const double width = hi.x() - lo.x(), height = hi.y() - lo.y();
    const double axis = 0.5 * (lo.x() + hi.x());
    const bool symmetric = width >= options.min_width_cm && height > 0 &&
                           std::abs(panel.signed_area()) <= options.max_box_fill * width * height &&
                           mirror_asymmetry_cm(panel, axis) <= options.max_asymmetry * width;
    axes.push_back(symmetric ? axis : std::numeric_limits<double>::quiet_NaN());
  }
  return axes;
}

double nearest_position(const Boundary& boundary, const Vec2& p) {
  const double len = boundary.length();
  const int n = std::clamp(static_cast<int>(len / 0.5), 64, 4000);
  double best_s = 0, best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const double s = len * i / n;
    const double d = (boundary.point_at(s) - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best_s = s;
    }
  }
  // Refine around the best sample by golden-section-free bisection on the squared distance.
  double step = len / n;
  for (int it = 0; it < 12; ++it) {
    step *= 0.5;
    for (double s : {best_s - step, best_s + step}) {
      const double d = (boundary.point_at(s) - p).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best_s = s;
      }
    }
  }
  return boundary.wrap(best_s);
}

int complete_by_symmetry(std::vector<Seam>& seams, const Pattern& pattern, const std::vector<Boundary>& boundaries,
                         const std::vector<double>& axes, const SymmetryOptions& options) {
  auto symmetric = [&](int i) { return i >= 0 && static_cast<size_t>(i) < axes.size() && std::isfinite(axes[i]); };
  auto sewn_share = [&](int panel, const BoundaryInterval& x) {
    const double L = boundaries[static_cast<size_t>(panel)].length();
    double covered = 0;
    for (const Seam& s : seams) {
      if (s.panel_a == panel) covered += interval_overlap(s.a, x, L);
      if (s.panel_b == panel) covered += interval_overlap(s.b, x, L);
    }
    return x.length_cm > 0 ? covered / x.length_cm : 1.0;
  };
  // A symmetric piece on the body's midline (a front, a back) is one of a kind; one cut twice (a
  // sleeve and its mirror) or one of a ring (equal gores) lies off it, and the mirror image of its
  // seam to a midline piece belongs to its copy, not to itself. Copies: perimeter and area equal
  // to 1 %.
  const size_t n = pattern.panels.size();
  std::vector<double> perimeter(n), area(n);
  for (size_t i = 0; i < n; ++i) {
    perimeter[i] = boundaries[i].length();
    area[i] = std::abs(pattern.panels[i].signed_area());
  }
  auto close = [](double x, double y) { return std::abs(x - y) <= 0.01 * std::max(std::abs(x), std::abs(y)); };
  std::vector<std::vector<int>> copies(n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      if (i != j && close(perimeter[i], perimeter[j]) && close(area[i], area[j])) copies[i].push_back(static_cast<int>(j));
  auto mirrors_onto_itself = [&](int a, int b) {
    if (a == b) return true;
    const auto &ca = copies[static_cast<size_t>(a)], &cb = copies[static_cast<size_t>(b)];
    return (ca.empty() && cb.empty()) || (ca == std::vector<int>{b} && cb == std::vector<int>{a});
  };
  const size_t original = seams.size();
  int added = 0;
  for (size_t k = 0; k < original; ++k) {
    const Seam s = seams[k];
    if (!symmetric(s.panel_a) || !symmetric(s.panel_b) || !mirrors_onto_itself(s.panel_a, s.panel_b)) continue;
    if (s.a.length_cm < options.min_side_cm || s.b.length_cm < options.min_side_cm) continue;
    const Boundary& ba = boundaries[static_cast<size_t>(s.panel_a)];
    const Boundary& bb = boundaries[static_cast<size_t>(s.panel_b)];
    Seam m = s;
    m.a = mirror_side(s.a, ba, axes[static_cast<size_t>(s.panel_a)]);
    m.b = mirror_side(s.b, bb, axes[static_cast<size_t>(s.panel_b)]);
    bool ok = true;
    for (const auto& [orig, img, b] : {std::tuple(s.a, m.a, &ba), std::tuple(s.b, m.b, &bb)})
      ok = ok && std::abs(img.length_cm - orig.length_cm) <= 0.1 * orig.length_cm &&
           interval_overlap(orig, img, b->length()) <= options.max_self_overlap * orig.length_cm;
    if (s.panel_a == s.panel_b)  // a dart: neither image may lie on the other original side
      ok = ok && interval_overlap(s.a, m.b, ba.length()) <= options.max_self_overlap * s.a.length_cm &&
           interval_overlap(s.b, m.a, ba.length()) <= options.max_self_overlap * s.b.length_cm;
    if (!ok) continue;
    if (sewn_share(m.panel_a, m.a) >= options.max_sewn_share || sewn_share(m.panel_b, m.b) >= options.max_sewn_share)
      continue;
    m.knots.clear();
    for (auto it = s.knots.rbegin(); it != s.knots.rend(); ++it) m.knots.emplace_back(1 - it->first, 1 - it->second);
    m.stitches.clear();
    seams.push_back(std::move(m));
    ++added;
  }
  return added;
}

}  // namespace seamnet
