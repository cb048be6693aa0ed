#pragma once
// Tiny patterns built in code for tests: squares, rectangles, a panel with every curve kind.

#include <string>
#include <vector>

#include "seamnet/pattern/pattern.h"
#include "seamnet/seams/seam.h"

namespace seamnet::testing_patterns {

/// A panel whose edge k is curves[k]; curves must chain (end of k == start of k+1, last → first).
inline Panel make_panel(const std::string& name, const std::vector<Curve>& curves) {
  Panel p;
  p.name = name;
  const int n = static_cast<int>(curves.size());
  for (int k = 0; k < n; ++k) {
    p.vertices.push_back(curves[k].start());
    Edge e;
    e.v0 = k;
    e.v1 = (k + 1) % n;
    e.curve = curves[k];
    p.edges.push_back(e);
  }
  return p;
}

/// Polygon panel through the points (closed).
inline Panel polygon(const std::string& name, const std::vector<Vec2>& pts) {
  std::vector<Curve> c;
  for (size_t i = 0; i < pts.size(); ++i) c.push_back(Curve::line(pts[i], pts[(i + 1) % pts.size()]));
  return make_panel(name, c);
}

/// Axis-aligned rectangle, counter-clockwise from (x, y): edges bottom, right, top, left.
inline Panel rect(const std::string& name, double x, double y, double w, double h, bool clockwise = false) {
  std::vector<Vec2> pts = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
  if (clockwise) pts = {{x, y}, {x, y + h}, {x + w, y + h}, {x + w, y}};
  return polygon(name, pts);
}

inline Panel square(const std::string& name, double size, bool clockwise = false) {
  return rect(name, 0, 0, size, size, clockwise);
}

/// A ccw panel with one edge of each kind: line, quadratic, cubic, arc.
inline Panel curved_panel(const std::string& name) {
  Vec2 a(0, 0), b(10, 0), c(10, 10), d(0, 10);
  return make_panel(name, {Curve::line(a, b), Curve::quadratic(b, {12, 5}, c),
                           Curve::cubic(c, {7, 12}, {3, 8}, d), Curve::arc_through(d, a, 6.0, false, true)});
}

/// A seam of panel pa's [a0, a0 + la] with panel pb's [b0, b0 + lb].
inline Seam make_seam(int pa, double a0, double la, int pb, double b0, double lb, bool reversed = true,
                      double confidence = 1.0) {
  Seam s;
  s.panel_a = pa;
  s.panel_b = pb;
  s.a = {a0, la};
  s.b = {b0, lb};
  s.reversed = reversed;
  s.confidence = confidence;
  return s;
}

}  // namespace seamnet::testing_patterns
