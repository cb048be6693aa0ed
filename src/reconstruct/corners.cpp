#include "seamnet/reconstruct/corners.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "seamnet/core/error.h"

namespace seamnet {

namespace {

bool near_corner(const Boundary& b, const std::vector<double>& corners, double x, double tolerance_cm) {
  return std::any_of(corners.begin(), corners.end(), [&](double c) { return b.loop_distance(x, c) <= tolerance_cm; });
}

// Whether no seam but seams[skip] sews any of `iv` on `panel`.
bool stretch_free(const std::vector<Seam>& seams, size_t skip, int panel, const BoundaryInterval& iv, double loop_cm) {
  for (size_t j = 0; j < seams.size(); ++j) {
    if (j == skip) continue;
    const Seam& s = seams[j];
    if (s.panel_a == panel && interval_overlap(s.a, iv, loop_cm) > 1e-6) return false;
    if (s.panel_b == panel && interval_overlap(s.b, iv, loop_cm) > 1e-6) return false;
  }
  return true;
}

struct Move {
  bool on_a = false;      // which side
  bool at_start = false;  // which end of it
  double change_cm = 0;   // > 0: carried on, < 0: pulled back
};

}  // namespace

int extend_to_corners(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                      const std::vector<std::vector<double>>& corners, const CornerExtensionOptions& o) {
  SEAMNET_CHECK(corners.size() == boundaries.size(),
                "extend_to_corners: " << corners.size() << " corner lists for " << boundaries.size() << " boundaries");
  int moved = 0;
  for (size_t i = 0; i < seams.size(); ++i) {
    Seam& s = seams[i];
    if (s.panel_a == s.panel_b || s.knots.size() != 2) continue;
    for (int round = 0; round < 2; ++round) {
      const double la = s.a.length_cm, lb = s.b.length_cm;
      if (std::min(la, lb) > (1.0 - o.min_difference) * std::max(la, lb)) break;
      std::optional<Move> best;
      double best_error = std::numeric_limits<double>::infinity();
      // The shorter side carried on past its ends, or the longer one pulled back inside them.
      for (const bool on_a : {true, false}) {
        const BoundaryInterval& x = on_a ? s.a : s.b;
        const BoundaryInterval& y = on_a ? s.b : s.a;
        const bool grow = x.length_cm < y.length_cm;
        const int px = on_a ? s.panel_a : s.panel_b, py = on_a ? s.panel_b : s.panel_a;
        const Boundary& bx = boundaries[static_cast<size_t>(px)];
        const Boundary& by = boundaries[static_cast<size_t>(py)];
        const double y_end = by.wrap(y.start_cm + y.length_cm);
        const double reach = std::min(o.max_cm, o.max_fraction * std::min(x.length_cm, y.length_cm));
        for (const bool at_start : {true, false}) {
          const double end = at_start ? x.start_cm : bx.wrap(x.start_cm + x.length_cm);
          // Not reversed: start meets start; reversed (GarmentCode's default): start meets end.
          const double meets = (at_start != s.reversed) ? y.start_cm : y_end;
          if (!near_corner(by, corners[static_cast<size_t>(py)], meets, o.at_corner_cm)) continue;
          if (near_corner(bx, corners[static_cast<size_t>(px)], end, o.at_corner_cm)) continue;
          // The nearest corner outward (grow) or inward (shrink) of this end.
          double gap = std::numeric_limits<double>::infinity();
          for (double c : corners[static_cast<size_t>(px)]) {
            const bool backward = at_start == grow;
            const double d = backward ? bx.forward_distance(c, end) : bx.forward_distance(end, c);
            if (d > 1e-9) gap = std::min(gap, d);
          }
          if (gap > reach) continue;
          const double length = x.length_cm + (grow ? gap : -gap);
          if (grow ? length > (1.0 + o.max_excess) * y.length_cm + o.at_corner_cm
                   : length < (1.0 - o.max_excess) * y.length_cm - o.at_corner_cm)
            continue;
          if (grow) {
            const BoundaryInterval added =
                at_start ? BoundaryInterval{bx.wrap(end - gap), gap} : BoundaryInterval{end, gap};
            if (!stretch_free(seams, i, px, added, bx.length())) continue;
          }
          const double error = std::abs(length - y.length_cm);
          if (error < best_error) {
            best_error = error;
            best = Move{on_a, at_start, grow ? gap : -gap};
          }
        }
      }
      if (!best) break;
      BoundaryInterval& x = best->on_a ? s.a : s.b;
      const Boundary& bx = boundaries[static_cast<size_t>(best->on_a ? s.panel_a : s.panel_b)];
      if (best->at_start) x.start_cm = bx.wrap(x.start_cm - best->change_cm);
      x.length_cm += best->change_cm;
      ++moved;
    }
  }
  return moved;
}

}  // namespace seamnet
