#include "seamnet/reconstruct/symmetry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "seamnet/pattern/halves.h"

namespace seamnet {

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

std::vector<MirrorImage> mirror_images(const Pattern& pattern, const std::vector<Boundary>& boundaries,
                                       const std::vector<bool>& lateral, const SymmetryOptions& options) {
  const size_t n = pattern.panels.size();
  const std::vector<double> axes = symmetry_axes(pattern, options);
  std::vector<double> perimeter(n), area(n), width(n);
  std::vector<Vec2> centre(n);
  for (size_t i = 0; i < n; ++i) {
    perimeter[i] = boundaries[i].length();
    area[i] = pattern.panels[i].signed_area();
    const auto [lo, hi] = pattern.panels[i].bbox();
    width[i] = hi.x() - lo.x();
    centre[i] = 0.5 * (lo + hi);
  }
  auto close = [](double x, double y) { return std::abs(x - y) <= 0.01 * std::max(std::abs(x), std::abs(y)); };
  // Copies: perimeter and area equal to 1 %; twins: copies whose outline is the panel's mirror
  // image (reflected about the panel's vertical centre line, moved onto the other's box centre).
  std::vector<std::vector<int>> copies(n), twins(n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      if (i == j || !close(perimeter[i], perimeter[j]) || !close(std::abs(area[i]), std::abs(area[j]))) continue;
      copies[i].push_back(static_cast<int>(j));
      if (mirror_distance_cm(pattern.panels[i], pattern.panels[j], centre[i].x(), centre[j] - centre[i]) <=
          options.max_asymmetry * width[i])
        twins[i].push_back(static_cast<int>(j));
    }
  std::vector<MirrorImage> out(n);
  for (size_t i = 0; i < n; ++i) {
    const bool off_midline = i < lateral.size() && lateral[i];
    int image = -1;
    if (std::isfinite(axes[i]) && !off_midline &&
        (copies[i].empty() ||  // one of a kind, or the two each other's only copy (front and back alike)
         (copies[i].size() == 1 && std::isfinite(axes[static_cast<size_t>(copies[i][0])]) &&
          copies[static_cast<size_t>(copies[i][0])] == std::vector<int>{static_cast<int>(i)})))
      image = static_cast<int>(i);
    else if (options.twins && twins[i].size() == 1)  // a left piece and its right
      image = twins[i][0];
    if (image < 0) continue;
    out[i].panel = image;
    out[i].axis_x = centre[i].x();
    out[i].shift = centre[static_cast<size_t>(image)] - centre[i];
    out[i].flips = (area[i] > 0) == (area[static_cast<size_t>(image)] > 0);
  }
  return out;
}

BoundaryInterval side_image(const BoundaryInterval& x, const Boundary& from, const Boundary& to, double axis_x,
                            const Vec2& shift, bool reflect, bool flips) {
  auto map = [&](double s) {
    const Vec2 p = from.point_at(s);
    return nearest_position(to, (reflect ? Vec2(2 * axis_x - p.x(), p.y()) : p) + shift);
  };
  const double q0 = map(x.start_cm), q1 = map(x.start_cm + x.length_cm);
  return flips ? BoundaryInterval{q1, to.forward_distance(q1, q0)} : BoundaryInterval{q0, to.forward_distance(q0, q1)};
}

int complete_by_symmetry(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                         const std::vector<MirrorImage>& images, const SymmetryOptions& options) {
  auto sewn_share = [&](int panel, const BoundaryInterval& x) {
    return x.length_cm > 0 ? sewn_length(seams, panel, x, boundaries[static_cast<size_t>(panel)].length()) / x.length_cm
                           : 1.0;
  };
  // The image of side x of panel i on its mirror image's loop: a reflection reverses the
  // direction, so where both loops run the same way the image runs from the image of x's end.
  auto image_of = [&](const BoundaryInterval& x, size_t i) {
    const MirrorImage& m = images[i];
    return side_image(x, boundaries[i], boundaries[static_cast<size_t>(m.panel)], m.axis_x, m.shift, true, m.flips);
  };
  auto has_image = [&](int i) { return i >= 0 && static_cast<size_t>(i) < images.size() && images[i].panel >= 0; };
  const size_t original = seams.size();
  int added = 0;
  for (size_t k = 0; k < original; ++k) {
    const Seam s = seams[k];
    if (!has_image(s.panel_a) || !has_image(s.panel_b)) continue;
    if (s.a.length_cm < options.min_side_cm || s.b.length_cm < options.min_side_cm) continue;
    const MirrorImage &ma = images[static_cast<size_t>(s.panel_a)], &mb = images[static_cast<size_t>(s.panel_b)];
    Seam m = s;
    m.panel_a = ma.panel;
    m.panel_b = mb.panel;
    m.a = image_of(s.a, static_cast<size_t>(s.panel_a));
    m.b = image_of(s.b, static_cast<size_t>(s.panel_b));
    bool ok = std::abs(m.a.length_cm - s.a.length_cm) <= 0.1 * s.a.length_cm &&
              std::abs(m.b.length_cm - s.b.length_cm) <= 0.1 * s.b.length_cm;
    // An image that lands on an original side (a waistband along a skirt's top is its own image;
    // a dart's legs swap) has no separate mirror seam.
    for (const auto& [panel, side] : {std::pair(s.panel_a, s.a), std::pair(s.panel_b, s.b)})
      for (const auto& [ip, img] : {std::pair(m.panel_a, m.a), std::pair(m.panel_b, m.b)})
        if (ip == panel)
          ok = ok && interval_overlap(side, img, boundaries[static_cast<size_t>(panel)].length()) <=
                         options.max_self_overlap * side.length_cm;
    if (!ok) continue;
    if (sewn_share(m.panel_a, m.a) >= options.max_sewn_share || sewn_share(m.panel_b, m.b) >= options.max_sewn_share)
      continue;
    // Knots run in A's direction: they reverse when A's image does; B's sense follows from both.
    if (ma.flips) m.knots = knots_from_a_end(s.knots);
    m.reversed = s.reversed != (ma.flips != mb.flips);
    m.stitches.clear();
    seams.push_back(std::move(m));
    ++added;
  }
  return added;
}

}  // namespace seamnet
