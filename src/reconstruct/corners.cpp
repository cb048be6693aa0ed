#include "seamnet/reconstruct/corners.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "seamnet/core/error.h"

namespace seamnet {

namespace {

bool near_corner(const Boundary& b, const std::vector<double>& corners, double x, double tolerance_cm) {
  return std::any_of(corners.begin(), corners.end(), [&](double c) { return b.loop_distance(x, c) <= tolerance_cm; });
}

// Where a side starts (`at_start`) or ends on its loop.
double side_end(const Boundary& b, const BoundaryInterval& iv, bool at_start) {
  return at_start ? iv.start_cm : b.wrap(iv.start_cm + iv.length_cm);
}

// How far `c` lies from a side's end `end` into the side (`inward`) or out of it, along the loop.
double distance_from_end(const Boundary& b, double end, double c, bool at_start, bool inward) {
  return at_start == inward ? b.forward_distance(end, c) : b.forward_distance(c, end);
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
        const double reach = std::min(o.max_cm, o.max_fraction * std::min(x.length_cm, y.length_cm));
        for (const bool at_start : {true, false}) {
          const double end = side_end(bx, x, at_start);
          // Not reversed: start meets start; reversed (GarmentCode's default): start meets end.
          const double meets = side_end(by, y, at_start != s.reversed);
          if (!near_corner(by, corners[static_cast<size_t>(py)], meets, o.at_corner_cm)) continue;
          if (near_corner(bx, corners[static_cast<size_t>(px)], end, o.at_corner_cm)) continue;
          // The nearest corner outward (grow) or inward (shrink) of this end.
          double gap = std::numeric_limits<double>::infinity();
          for (double c : corners[static_cast<size_t>(px)]) {
            const double d = distance_from_end(bx, end, c, at_start, !grow);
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

int snap_to_sharp_corners(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                          const std::vector<std::vector<double>>& corners, const std::vector<std::vector<double>>& sharp,
                          const SharpCornerOptions& o) {
  SEAMNET_CHECK(corners.size() == boundaries.size() && sharp.size() == boundaries.size(),
                "snap_to_sharp_corners: " << corners.size() << " and " << sharp.size() << " corner lists for "
                                          << boundaries.size() << " boundaries");
  int moved = 0;
  for (size_t i = 0; i < seams.size(); ++i) {
    Seam& s = seams[i];
    if ((s.panel_a == s.panel_b && !o.self_seams) || s.knots.size() != 2) continue;
    for (const bool on_a : {true, false})
      for (const bool at_start : {true, false}) {
        BoundaryInterval& x = on_a ? s.a : s.b;
        const BoundaryInterval& y = on_a ? s.b : s.a;
        const size_t px = static_cast<size_t>(on_a ? s.panel_a : s.panel_b);
        const size_t py = static_cast<size_t>(on_a ? s.panel_b : s.panel_a);
        const Boundary& bx = boundaries[px];
        const Boundary& by = boundaries[py];
        const double end = side_end(bx, x, at_start);
        // Not reversed: start meets start; reversed (GarmentCode's default): start meets end.
        const double meets = side_end(by, y, at_start != s.reversed);
        if (!near_corner(by, corners[py], meets, o.at_corner_cm)) continue;
        if (near_corner(bx, corners[px], end, o.at_corner_cm)) continue;
        const double reach = std::min(o.max_cm, o.max_fraction * x.length_cm);
        // The nearest corner inside the side from this end (> 0) and outside it (< 0).
        double inside = std::numeric_limits<double>::infinity(), outside = inside;
        double inside_at = 0, outside_at = 0;
        for (double c : corners[px]) {
          const double in = distance_from_end(bx, end, c, at_start, /*inward=*/true);
          const double out = bx.length() - in;
          if (in > 1e-9 && in < x.length_cm && in < inside) {
            inside = in;
            inside_at = c;
          }
          if (out > 1e-9 && out < outside) {
            outside = out;
            outside_at = c;
          }
        }
        auto is_sharp = [&](double c) { return near_corner(bx, sharp[px], c, 1e-6); };
        auto gathering_ok = [&](double length) {
          return std::max(length, y.length_cm) <= o.max_gathering * std::min(length, y.length_cm);
        };
        const bool trim = inside <= reach && is_sharp(inside_at) && gathering_ok(x.length_cm - inside);
        bool carry = outside <= reach && is_sharp(outside_at) && gathering_ok(x.length_cm + outside);
        if (carry) {
          const BoundaryInterval added =
              at_start ? BoundaryInterval{bx.wrap(end - outside), outside} : BoundaryInterval{end, outside};
          carry = stretch_free(seams, i, static_cast<int>(px), added, bx.length());
          // A self-stitch's side must not run on onto its own other side.
          if (s.panel_a == s.panel_b) carry = carry && interval_overlap(added, y, bx.length()) <= 1e-6;
        }
        if (!trim && !carry) continue;
        const double change = trim && (!carry || inside <= outside) ? -inside : outside;
        if (at_start) x.start_cm = bx.wrap(x.start_cm - change);
        x.length_cm += change;
        ++moved;
      }
  }
  return moved;
}

int trim_to_agreeing_corners(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                             const std::vector<std::vector<double>>& corners,
                             const std::vector<std::vector<double>>& sharp, const CornerTrimOptions& o) {
  SEAMNET_CHECK(corners.size() == boundaries.size() && sharp.size() == boundaries.size(),
                "trim_to_agreeing_corners: " << corners.size() << " and " << sharp.size() << " corner lists for "
                                             << boundaries.size() << " boundaries");
  int trimmed = 0;
  for (Seam& s : seams) {
    if ((s.panel_a == s.panel_b && !o.self_seams) || s.knots.size() != 2) continue;
    // Lengths that already agree: only short bleeds round their corners are trimmed.
    const bool agree = length_ratio(s.a.length_cm, s.b.length_cm) <= o.min_ratio;
    if (agree && !o.trim_agreeing_bleeds) continue;
    // Per side: the trims (from its start, from its end) it may take, each leaving both ends at
    // corners.
    std::vector<std::pair<double, double>> choices[2];
    for (int side = 0; side < 2; ++side) {
      const BoundaryInterval& x = side == 0 ? s.a : s.b;
      const size_t p = static_cast<size_t>(side == 0 ? s.panel_a : s.panel_b);
      const Boundary& b = boundaries[p];
      const double reach = agree ? std::min(o.bleed_max_cm, o.bleed_max_fraction * x.length_cm)
                                 : o.max_fraction * x.length_cm;
      double cut[2][2];  // per end: {0, distance inward to the nearest sharp corner in reach}
      int count[2] = {0, 0};
      for (const bool at_start : {true, false}) {
        const int e = at_start ? 0 : 1;
        const double end = side_end(b, x, at_start);
        if (near_corner(b, corners[p], end, o.at_corner_cm)) cut[e][count[e]++] = 0;
        double nearest = std::numeric_limits<double>::infinity();
        for (double c : sharp[p]) {
          const double in = distance_from_end(b, end, c, at_start, /*inward=*/true);
          if (in > o.at_corner_cm && in <= reach) nearest = std::min(nearest, in);
        }
        if (std::isfinite(nearest)) cut[e][count[e]++] = nearest;
      }
      for (int i = 0; i < count[0]; ++i)
        for (int j = 0; j < count[1]; ++j)
          if (cut[0][i] + cut[1][j] < x.length_cm) choices[side].emplace_back(cut[0][i], cut[1][j]);
    }
    double best = o.max_ratio;
    std::optional<std::pair<std::pair<double, double>, std::pair<double, double>>> take;
    for (const auto& ca : choices[0])
      for (const auto& cb : choices[1]) {
        if (ca.first + ca.second + cb.first + cb.second <= 0) continue;
        const double r = length_ratio(s.a.length_cm - ca.first - ca.second, s.b.length_cm - cb.first - cb.second);
        if (r <= best) {
          best = r;
          take = std::make_pair(ca, cb);
        }
      }
    if (!take) continue;
    auto apply = [&](BoundaryInterval& x, const Boundary& b, std::pair<double, double> c) {
      x.start_cm = b.wrap(x.start_cm + c.first);
      x.length_cm -= c.first + c.second;
    };
    apply(s.a, boundaries[static_cast<size_t>(s.panel_a)], take->first);
    apply(s.b, boundaries[static_cast<size_t>(s.panel_b)], take->second);
    ++trimmed;
  }
  return trimmed;
}

int share_junctions_by_length(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                              const std::vector<std::vector<double>>& corners, const std::vector<int>& labels,
                              const JunctionShareOptions& o) {
  SEAMNET_CHECK(corners.size() == boundaries.size() && labels.size() == boundaries.size(),
                "share_junctions_by_length: " << corners.size() << " corner lists and " << labels.size()
                                              << " labels for " << boundaries.size() << " boundaries");
  auto sewn = [&](int p, int q) {
    return std::any_of(seams.begin(), seams.end(), [&](const Seam& s) {
      return (s.panel_a == p && s.panel_b == q) || (s.panel_a == q && s.panel_b == p);
    });
  };
  struct Side {
    size_t seam;
    bool on_a;
  };
  auto side_of = [&](const Side& x) -> BoundaryInterval& { return x.on_a ? seams[x.seam].a : seams[x.seam].b; };
  auto partner_of = [&](const Side& x) { return x.on_a ? seams[x.seam].panel_b : seams[x.seam].panel_a; };
  auto partner_length = [&](const Side& x) { return x.on_a ? seams[x.seam].b.length_cm : seams[x.seam].a.length_cm; };
  int moved = 0;
  for (size_t w = 0; w < boundaries.size(); ++w) {
    const Boundary& bw = boundaries[w];
    std::vector<Side> sides;
    for (size_t i = 0; i < seams.size(); ++i) {
      const Seam& s = seams[i];
      if (s.panel_a == s.panel_b || s.knots.size() != 2) continue;
      if (static_cast<size_t>(s.panel_a) == w) sides.push_back({i, true});
      if (static_cast<size_t>(s.panel_b) == w) sides.push_back({i, false});
    }
    for (const Side& x : sides)
      for (const Side& y : sides) {
        const int px = partner_of(x), py = partner_of(y);
        if (px == py || labels[static_cast<size_t>(px)] != labels[static_cast<size_t>(py)] || !sewn(px, py)) continue;
        BoundaryInterval& ix = side_of(x);
        BoundaryInterval& iy = side_of(y);
        const double junction = bw.wrap(ix.start_cm + ix.length_cm);
        if (bw.loop_distance(junction, iy.start_cm) > o.touch_cm) continue;
        const BoundaryInterval both{ix.start_cm, bw.forward_distance(ix.start_cm, bw.wrap(iy.start_cm + iy.length_cm))};
        if (both.length_cm > bw.length() - o.touch_cm) continue;
        bool corner_inside = false;
        for (double c : corners[w]) {
          const double d = bw.forward_distance(both.start_cm, c);
          corner_inside |= d > o.touch_cm && d < both.length_cm - o.touch_cm;
        }
        if (corner_inside) continue;
        const double lx = partner_length(x), ly = partner_length(y);
        if (lx <= 0 || ly <= 0) continue;
        const double target = both.length_cm * lx / (lx + ly);
        const double move = target - ix.length_cm;
        if (std::abs(move) < o.min_move_cm || std::abs(move) > o.max_share * both.length_cm) continue;
        ix.length_cm = target;
        iy = {bw.wrap(ix.start_cm + target), both.length_cm - target};
        ++moved;
      }
  }
  return moved;
}

namespace {

// Seam x with the stretch `cut` (at one end of its side on `panel`) taken off that side, and off
// the partner side at the end that meets it as much, down to the length of the side that is left
// (one linear piece). False when `cut` covers neither end or both.
bool cut_seam_end(Seam& x, int panel, const BoundaryInterval& cut, const std::vector<Boundary>& boundaries) {
  const bool on_a = x.panel_a == panel;
  Seam t = on_a ? x : flip_sides(x);
  const Boundary& ba = boundaries[static_cast<size_t>(t.panel_a)];
  const Boundary& bb = boundaries[static_cast<size_t>(t.panel_b)];
  const double la = t.a.length_cm, lb = t.b.length_cm;
  const double overlap = interval_overlap(t.a, cut, ba.length());
  const double u = std::min(1.0, overlap / std::max(la, 1e-9));
  // The partner gives up as much, but no more than keeps it as long as the side that is left: a
  // neighbour that ran past the corner on one side only (gathered) is ungathered by the cut.
  const double kept_b = std::min(lb, std::max((1 - u) * la, lb - overlap));
  const double v = 1 - kept_b / std::max(lb, 1e-9);
  const bool at_start = interval_covers(cut, t.a.start_cm, ba.length(), 1e-6);
  const bool at_end = interval_covers(cut, ba.wrap(t.a.start_cm + la), ba.length(), 1e-6);
  if (at_start == at_end) return false;
  if (at_start) {
    t.a = {ba.wrap(t.a.start_cm + u * la), (1 - u) * la};
    t.b = t.reversed ? BoundaryInterval{t.b.start_cm, kept_b} : BoundaryInterval{bb.wrap(t.b.start_cm + v * lb), kept_b};
  } else {
    t.a = {t.a.start_cm, (1 - u) * la};
    t.b = t.reversed ? BoundaryInterval{bb.wrap(t.b.start_cm + v * lb), kept_b} : BoundaryInterval{t.b.start_cm, kept_b};
  }
  x = on_a ? t : flip_sides(t);
  return true;
}

// The stretch `freed` on `panel`, given up by the collar seam `skip` at its start (`at_start`) or
// end, goes to the seam whose side on `panel` ends (starts) there, on both its sides, where its
// partner's stretch is free: the centre-front seam the neckline took it from.
void give_back(std::vector<Seam>& seams, size_t skip, int panel, const BoundaryInterval& freed, bool at_start,
               const std::vector<bool>& collar, const std::vector<Boundary>& boundaries,
               const CollarUngatherOptions& o) {
  const Boundary& bp = boundaries[static_cast<size_t>(panel)];
  for (size_t j = 0; j < seams.size(); ++j) {
    if (j == skip) continue;
    Seam& t = seams[j];
    if (t.panel_a == t.panel_b || t.knots.size() != 2 || collar[static_cast<size_t>(t.panel_a)] ||
        collar[static_cast<size_t>(t.panel_b)])
      continue;
    if (t.panel_a != panel && t.panel_b != panel) continue;
    Seam u = t.panel_a == panel ? t : flip_sides(t);
    const Boundary& bq = boundaries[static_cast<size_t>(u.panel_b)];
    // The neighbour's end meets the freed stretch's start, or its start the stretch's end.
    const double u_end = bp.wrap(u.a.start_cm + u.a.length_cm);
    const double far = at_start ? bp.wrap(freed.start_cm + freed.length_cm) : freed.start_cm;
    const bool ends_here = at_start ? bp.loop_distance(u_end, freed.start_cm) < o.junction_tol_cm
                                    : bp.loop_distance(u.a.start_cm, bp.wrap(freed.start_cm + freed.length_cm)) <
                                          o.junction_tol_cm;
    if (!ends_here) continue;
    const double grow = at_start ? bp.forward_distance(u_end, far) : bp.forward_distance(far, u.a.start_cm);
    if (grow <= 1e-6 || grow > freed.length_cm + o.junction_tol_cm) continue;
    // The partner grows at the end that meets the growing end: reversed, A's end meets B's start.
    const bool b_at_start = at_start == u.reversed;
    const BoundaryInterval added_b = b_at_start ? BoundaryInterval{bq.wrap(u.b.start_cm - grow), grow}
                                                : BoundaryInterval{bq.wrap(u.b.start_cm + u.b.length_cm), grow};
    if (!stretch_free(seams, j, u.panel_b, added_b, bq.length())) continue;
    const BoundaryInterval added_a = at_start ? BoundaryInterval{u_end, grow} : BoundaryInterval{far, grow};
    if (!stretch_free(seams, j, panel, added_a, bp.length())) continue;
    if (!at_start) u.a.start_cm = far;
    u.a.length_cm += grow;
    if (b_at_start) u.b.start_cm = added_b.start_cm;
    u.b.length_cm += grow;
    t = t.panel_a == panel ? u : flip_sides(u);
    return;
  }
}

}  // namespace

int ungather_collar_seams(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                          const std::vector<std::vector<double>>& corners,
                          const std::vector<std::vector<double>>& vertices, const std::vector<bool>& collar,
                          const CollarUngatherOptions& o) {
  SEAMNET_CHECK(corners.size() == boundaries.size() && vertices.size() == boundaries.size() &&
                    collar.size() == boundaries.size(),
                "ungather_collar_seams: " << corners.size() << " corner lists, " << vertices.size()
                                          << " vertex lists and " << collar.size() << " collar flags for "
                                          << boundaries.size() << " boundaries");
  int moved = 0;
  for (size_t i = 0; i < seams.size(); ++i) {
    const Seam& s = seams[i];
    if (s.panel_a == s.panel_b || s.knots.size() != 2) continue;
    if (collar[static_cast<size_t>(s.panel_a)] == collar[static_cast<size_t>(s.panel_b)]) continue;
    const bool a_shorter = s.a.length_cm < s.b.length_cm;
    const BoundaryInterval& x = a_shorter ? s.a : s.b;
    const BoundaryInterval& y = a_shorter ? s.b : s.a;
    if (y.length_cm < (1.0 + o.min_gathering) * x.length_cm) continue;
    const int px = a_shorter ? s.panel_a : s.panel_b, py = a_shorter ? s.panel_b : s.panel_a;
    const Boundary& bx = boundaries[static_cast<size_t>(px)];
    const Boundary& by = boundaries[static_cast<size_t>(py)];
    const auto& cx = corners[static_cast<size_t>(px)];
    const auto& cy = corners[static_cast<size_t>(py)];
    const auto& vx = vertices[static_cast<size_t>(px)];
    const auto& vy = vertices[static_cast<size_t>(py)];
    const double missing = y.length_cm - x.length_cm;
    if (missing > o.max_cm || missing > o.max_fraction * y.length_cm) continue;
    const bool x_whole = near_corner(bx, cx, x.start_cm, o.at_corner_cm) &&
                         near_corner(bx, cx, bx.wrap(x.start_cm + x.length_cm), o.at_corner_cm);
    const bool y_whole = near_corner(by, cy, y.start_cm, o.at_corner_cm) &&
                         near_corner(by, cy, by.wrap(y.start_cm + y.length_cm), o.at_corner_cm);
    if (x_whole && !y_whole && o.pull_back) {
      // The shorter side is the whole edge, the longer ran past a vertex: pulled back onto it at
      // the end (at no corner) where the excess then lands on a vertex.
      std::optional<std::pair<bool, double>> back;  // (at its start, by how much)
      double back_miss = o.at_corner_cm;
      for (const bool at_start : {true, false}) {
        const double end = side_end(by, y, at_start);
        if (near_corner(by, cy, end, o.at_corner_cm)) continue;
        for (double c : vy) {
          const double gap = distance_from_end(by, end, c, at_start, /*inward=*/true);
          if (std::abs(gap - missing) > back_miss || gap < 1e-6 || gap >= y.length_cm) continue;
          back_miss = std::abs(gap - missing);
          back = std::make_pair(at_start, gap);
        }
      }
      // No vertex there (anonymised patterns lose the vertices that only split an edge where a
      // seam ends): the collar's length decides, at the one end that is at no corner.
      const bool start_free = !near_corner(by, cy, y.start_cm, o.at_corner_cm);
      const bool end_free = !near_corner(by, cy, by.wrap(y.start_cm + y.length_cm), o.at_corner_cm);
      if (!back && o.pull_back_by_length && start_free != end_free) back = std::make_pair(start_free, missing);
      if (!back) continue;
      const BoundaryInterval freed = back->first ? BoundaryInterval{y.start_cm, back->second}
                                                 : BoundaryInterval{by.wrap(y.start_cm + y.length_cm - back->second),
                                                                    back->second};
      {
        Seam& m = seams[i];
        BoundaryInterval& shrink = a_shorter ? m.b : m.a;
        if (back->first) shrink.start_cm = by.wrap(shrink.start_cm + back->second);
        shrink.length_cm -= back->second;
      }
      ++moved;
      if (o.give_back) give_back(seams, i, py, freed, back->first, collar, boundaries, o);
      continue;
    }
    // The longer side runs corner to corner: it is the whole edge, the shorter side stopped short.
    if (!y_whole) continue;
    // Carried on at the end (or start) that then lands on a vertex of its panel.
    std::optional<BoundaryInterval> best;
    double best_miss = o.at_corner_cm;
    for (const bool at_start : {true, false}) {
      const double end = side_end(bx, x, at_start);
      if (near_corner(bx, cx, end, o.at_corner_cm)) continue;
      for (double c : vx) {
        const double gap = distance_from_end(bx, end, c, at_start, /*inward=*/false);
        if (std::abs(gap - missing) > best_miss || gap < 1e-6) continue;
        const BoundaryInterval added = at_start ? BoundaryInterval{c, gap} : BoundaryInterval{end, gap};
        // What other seams sew there is taken from them; never from a collar's own seams, a dart,
        // or more of a seam than leaves it min_left_cm.
        bool ok = true;
        for (size_t j = 0; j < seams.size() && ok; ++j) {
          if (j == i) continue;
          const Seam& t = seams[j];
          for (int side = 0; side < 2 && ok; ++side) {
            if ((side == 0 ? t.panel_a : t.panel_b) != px) continue;
            const BoundaryInterval& iv = side == 0 ? t.a : t.b;
            const double ov = interval_overlap(iv, added, bx.length());
            if (ov < 1e-6) continue;
            ok = t.panel_a != t.panel_b && t.knots.size() == 2 && !collar[static_cast<size_t>(t.panel_a)] &&
                 !collar[static_cast<size_t>(t.panel_b)] && iv.length_cm - ov >= o.min_left_cm;
          }
        }
        if (!ok) continue;
        best_miss = std::abs(gap - missing);
        best = added;
      }
    }
    if (!best) continue;
    for (size_t j = 0; j < seams.size(); ++j) {
      if (j == i) continue;
      Seam& t = seams[j];
      if ((t.panel_a == px && interval_overlap(t.a, *best, bx.length()) > 1e-6) ||
          (t.panel_b == px && interval_overlap(t.b, *best, bx.length()) > 1e-6))
        cut_seam_end(t, px, *best, boundaries);
    }
    Seam& m = seams[i];
    BoundaryInterval& grow = a_shorter ? m.a : m.b;
    if (bx.loop_distance(best->start_cm, grow.start_cm) > 1e-6 &&
        bx.loop_distance(bx.wrap(best->start_cm + best->length_cm), grow.start_cm) < 1e-6)
      grow.start_cm = best->start_cm;
    grow.length_cm += best->length_cm;
    ++moved;
  }
  return moved;
}

namespace {

// One corner-to-corner edge of a panel that no seam sews and its pair's map lights.
struct LitEdge {
  BoundaryInterval edge;
  double lit_share = 0, mean = 0;
};

// Whether `reading` (a pair's map at panel b's samples) lights stretch iv: at least
// min_lit_share of its samples at or above the threshold; `out` gets the share and their mean.
bool lit_stretch(const BoundaryEvidence& reading, const Boundary& b, const BoundaryInterval& iv,
                 const AlikeCentreOptions& o, LitEdge* out) {
  int count = 0, lit = 0;
  double sum = 0;
  for (size_t i = 0; i < reading.position_cm.size(); ++i) {
    if (b.forward_distance(iv.start_cm, reading.position_cm[i]) >= iv.length_cm) continue;
    ++count;
    if (reading.prob[i] >= o.threshold) ++lit, sum += reading.prob[i];
  }
  if (lit == 0 || lit < o.min_lit_share * count) return false;
  *out = {iv, static_cast<double>(lit) / count, sum / lit};
  return true;
}

// A panel's corner-to-corner edges (sorted corners; none with fewer than two).
std::vector<BoundaryInterval> edges_of(const Boundary& b, std::vector<double> corners, double min_cm) {
  std::vector<BoundaryInterval> out;
  if (corners.size() < 2) return out;
  std::sort(corners.begin(), corners.end());
  for (size_t j = 0; j < corners.size(); ++j) {
    const BoundaryInterval edge{corners[j], b.forward_distance(corners[j], corners[(j + 1) % corners.size()])};
    if (edge.length_cm >= min_cm) out.push_back(edge);
  }
  return out;
}

// The one seam that sews any of `edge` on panel p, when it sews the edge alone (≥ 90 % of it, its
// side at most tol_cm longer), joins p to another panel and is one linear piece; none otherwise.
// Seam `skip` does not count.
std::optional<size_t> only_seam_on(const std::vector<Seam>& seams, int p, const BoundaryInterval& edge, double loop,
                                   double tol_cm, size_t skip = static_cast<size_t>(-1)) {
  std::optional<size_t> only;
  int count = 0;
  for (size_t k = 0; k < seams.size(); ++k) {
    if (k == skip) continue;
    const Seam& s = seams[k];
    for (const bool side_a : {true, false}) {
      if ((side_a ? s.panel_a : s.panel_b) != p) continue;
      const BoundaryInterval& iv = side_a ? s.a : s.b;
      const double overlap = interval_overlap(iv, edge, loop);
      if (overlap <= 1e-6) continue;
      ++count;
      if (s.panel_a != s.panel_b && s.knots.size() == 2 && overlap >= 0.9 * edge.length_cm &&
          iv.length_cm <= edge.length_cm + tol_cm)
        only = k;
    }
  }
  return count == 1 ? only : std::nullopt;
}

// The free edges of panel `p` that `reading` (the pair's map at p's samples) lights.
std::vector<LitEdge> lit_free_edges(const std::vector<Seam>& seams, int p, const Boundary& b,
                                    const std::vector<double>& corners, const BoundaryEvidence& reading,
                                    const AlikeCentreOptions& o) {
  std::vector<LitEdge> out;
  const double loop = b.length();
  for (const BoundaryInterval& edge : edges_of(b, corners, o.min_edge_cm)) {
    double sewn = 0;
    for (const Seam& s : seams) {
      if (s.panel_a == p) sewn += interval_overlap(s.a, edge, loop);
      if (s.panel_b == p) sewn += interval_overlap(s.b, edge, loop);
    }
    if (sewn > o.max_sewn_share * edge.length_cm) continue;
    LitEdge lit;
    if (lit_stretch(reading, b, edge, o, &lit)) out.push_back(lit);
  }
  return out;
}

// A seam that sews an edge of panel p, lit by p's pair map, to a third panel f that p is sewn to
// by another seam too: a collar front sewn to both tips of its collar back.
struct DoubledEdge {
  LitEdge lit;
  size_t seam = 0;
  int partner = -1;
};

std::vector<DoubledEdge> lit_doubled_edges(const std::vector<Seam>& seams, int p, int twin, const Boundary& b,
                                           const std::vector<double>& corners, const BoundaryEvidence& reading,
                                           const AlikeCentreOptions& o) {
  std::vector<DoubledEdge> out;
  const double loop = b.length();
  for (const BoundaryInterval& edge : edges_of(b, corners, o.min_edge_cm)) {
    const std::optional<size_t> only = only_seam_on(seams, p, edge, loop, o.tip_tol_cm);
    if (!only) continue;
    const Seam& s = seams[*only];
    const int f = s.panel_a == p ? s.panel_b : s.panel_a;
    if (f == twin) continue;
    int with_f = 0;
    for (const Seam& t : seams) with_f += joins(t, p, f);
    if (with_f < 2) continue;
    LitEdge lit;
    if (lit_stretch(reading, b, edge, o, &lit)) out.push_back({lit, *only, f});
  }
  return out;
}

// The seam k's side on `panel` ends within tol_cm of x: its position there (u 0 or 1 along the
// side) and its partner's; false when no end of a side on `panel` is there.
bool end_at(const Seam& s, int panel, double x, const Boundary& b, double tol_cm, double* u) {
  if (s.panel_a != panel) return false;
  if (b.loop_distance(s.a.start_cm, x) <= tol_cm) return *u = 0, true;
  if (b.loop_distance(s.a.start_cm + s.a.length_cm, x) <= tol_cm) return *u = 1, true;
  return false;
}

// How well edge `edge` of panel x suits a seam to panel f, read two junctions away: at each end
// of the edge, the seam n of x's that ends there leads to panel y at a point; a seam of y's that
// ends at that point leads to panel z, which must be f or sewn to f (+1; −1 when not). A collar
// back's front tip meets its neckline at the shoulder, where the back torso's neckline meets the
// front torso that the collar front is sewn to; its centre tip meets it at the centre back.
int two_junction_support(const std::vector<Seam>& seams, const std::vector<Boundary>& boundaries, int x,
                         const BoundaryInterval& edge, int f, const std::vector<size_t>& skip, double tol_cm) {
  const Boundary& bx = boundaries[static_cast<size_t>(x)];
  auto skipped = [&](size_t k) { return std::find(skip.begin(), skip.end(), k) != skip.end(); };
  auto sewn_to_f = [&](int z) {
    if (z == f) return true;
    return std::any_of(seams.begin(), seams.end(), [&](const Seam& s) { return joins(s, z, f); });
  };
  int support = 0;
  for (const double end : {edge.start_cm, edge.start_cm + edge.length_cm}) {
    for (size_t k = 0; k < seams.size(); ++k) {
      if (skipped(k) || seams[k].panel_a == seams[k].panel_b) continue;
      for (const Seam& n : {seams[k], flip_sides(seams[k])}) {
        double u = 0;
        if (!end_at(n, x, end, bx, tol_cm, &u)) continue;
        const int y = n.panel_b;
        if (y == f) continue;
        const Boundary& by = boundaries[static_cast<size_t>(y)];
        const double p = n.partner_position(u, by);
        for (size_t j = 0; j < seams.size(); ++j) {
          if (j == k || seams[j].panel_a == seams[j].panel_b) continue;
          for (const Seam& m : {seams[j], flip_sides(seams[j])}) {
            double w = 0;
            if (m.panel_b == x || !end_at(m, y, p, by, tol_cm, &w)) continue;
            support += sewn_to_f(m.panel_b) ? 1 : -1;
          }
        }
      }
    }
  }
  return support;
}

// Seam `centre` (appended, between two alike panels, its ends disagreeing with the junctions):
// the two panels were read alike where they are each other's mirror images — a symmetric collar
// back's front tip sewn at its centre end. On the panel whose tip seam suits the other end better
// (two_junction_support), that seam moves to the centre's edge there (its direction turned: the
// piece's own mirror runs the other way) and the centre takes the edge it leaves. False (nothing
// changed) when neither panel has such a seam or neither move helps.
bool move_tip_for_centre(std::vector<Seam>& seams, size_t centre, const std::vector<Boundary>& boundaries,
                         const std::vector<std::vector<double>>& corners, const AlikeCentreOptions& o,
                         const DirectionOptions& directions) {
  struct Option {
    size_t tip = 0;
    bool on_a = true;
    BoundaryInterval edge;
    int gain = 0;
  };
  std::optional<Option> best;
  const Seam c = seams[centre];
  for (const bool on_a : {true, false}) {
    const int x = on_a ? c.panel_a : c.panel_b;
    const BoundaryInterval& free_edge = on_a ? c.a : c.b;
    const Boundary& bx = boundaries[static_cast<size_t>(x)];
    for (const BoundaryInterval& edge : edges_of(bx, corners[static_cast<size_t>(x)], 0)) {
      if (std::abs(edge.length_cm - free_edge.length_cm) > o.max_length_mismatch * free_edge.length_cm) continue;
      if (bx.loop_distance(edge.start_cm, free_edge.start_cm) < 1e-6) continue;
      // The one seam that sews this edge, to a third panel, on the edge alone.
      const std::optional<size_t> tip = only_seam_on(seams, x, edge, bx.length(), o.tip_tol_cm, centre);
      if (!tip) continue;
      const Seam& t = seams[*tip];
      const int f = t.panel_a == x ? t.panel_b : t.panel_a;
      if (f == c.panel_a || f == c.panel_b) continue;
      const std::vector<size_t> skip{centre, *tip};
      const int here = two_junction_support(seams, boundaries, x, edge, f, skip, directions.junction_tol_cm);
      const int there = two_junction_support(seams, boundaries, x, free_edge, f, skip, directions.junction_tol_cm);
      if (there - here > 0 && (!best || there - here > best->gain)) best = Option{*tip, on_a, edge, there - here};
    }
  }
  if (!best) return false;
  Seam& t = seams[best->tip];
  const int x = best->on_a ? c.panel_a : c.panel_b;
  BoundaryInterval& moved = t.panel_a == x ? t.a : t.b;
  moved = best->on_a ? c.a : c.b;
  t.reversed = !t.reversed;
  Seam& s = seams[centre];
  (best->on_a ? s.a : s.b) = best->edge;
  return true;
}

// Centre seam between alike panels a and b on the given stretches, point to mirror point.
Seam centre_seam(int a, const BoundaryInterval& ia, int b, const BoundaryInterval& ib, const std::vector<double>& areas,
                 double confidence) {
  static const Seam linear;  // one linear piece (a copy: GCC 12 misreads the knots' list built inline)
  Seam s = linear;
  s.panel_a = a;
  s.panel_b = b;
  s.a = ia;
  s.b = ib;
  s.confidence = confidence;
  s.reversed = (areas[static_cast<size_t>(a)] > 0) == (areas[static_cast<size_t>(b)] > 0);
  return s;
}

bool agrees_with_junctions(const std::vector<Seam>& seams, size_t k, const std::vector<Boundary>& boundaries,
                           const DirectionOptions& directions) {
  return junction_agreement(seams, k, seams[k].reversed, boundaries, directions) >=
         junction_agreement(seams, k, !seams[k].reversed, boundaries, directions);
}

// Alike panels a and b (pair evidence e) each sewn twice to a third panel, on two lit edges (f
// to a, g to b): a collar's ring front–back–back–front read as two tubes, each front sewn to both
// tips of its back. Where f and g are alike too, their pair is sure and their map lights a side of
// those seams on each, the four seams are sewn again as a ring: one edge of a's to one of b's and
// one of f's to one of g's (centres, point to mirror point, agreeing with the junctions), and the
// other edges of a and f (b and g) to each other, each the way its junctions agree better — the
// choice whose junctions, and the torsos two junctions away (two_junction_support), agree most.
// Returns whether it did.
bool exchange_doubled(std::vector<Seam>& seams, const PairEvidence& e, const std::vector<PairEvidence>& evidence,
                      const std::vector<Boundary>& boundaries, const std::vector<double>& areas,
                      const std::vector<std::vector<double>>& corners, const std::vector<bool>& eligible,
                      const std::function<bool(int, int)>& alike_panels, const AlikeCentreOptions& o,
                      const DirectionOptions& directions) {
  const int a = e.panel_a, b = e.panel_b;
  const std::vector<DoubledEdge> da =
      lit_doubled_edges(seams, a, b, boundaries[static_cast<size_t>(a)], corners[static_cast<size_t>(a)], e.a, o);
  const std::vector<DoubledEdge> db =
      lit_doubled_edges(seams, b, a, boundaries[static_cast<size_t>(b)], corners[static_cast<size_t>(b)], e.b, o);
  if (da.size() != 2 || db.size() != 2 || da[0].partner != da[1].partner || db[0].partner != db[1].partner ||
      da[0].seam == da[1].seam || db[0].seam == db[1].seam)
    return false;
  const int f = da[0].partner, g = db[0].partner;
  if (f == g || !eligible[static_cast<size_t>(f)] || !eligible[static_cast<size_t>(g)] || !alike_panels(f, g))
    return false;
  const auto fg = std::find_if(evidence.begin(), evidence.end(), [&](const PairEvidence& v) {
    return (v.panel_a == f && v.panel_b == g) || (v.panel_a == g && v.panel_b == f);
  });
  if (fg == evidence.end() || fg->pair_probability < o.min_pair_probability) return false;
  if (std::any_of(seams.begin(), seams.end(), [&](const Seam& s) { return joins(s, f, g); })) return false;
  auto same_length = [&](double x, double y) { return std::abs(x - y) <= o.max_length_mismatch * std::max(x, y); };
  auto side_on = [&](const Seam& s, int p) { return s.panel_a == p ? s.a : s.b; };
  const BoundaryInterval ua[2] = {da[0].lit.edge, da[1].lit.edge}, ub[2] = {db[0].lit.edge, db[1].lit.edge};
  const BoundaryInterval tf[2] = {side_on(seams[da[0].seam], f), side_on(seams[da[1].seam], f)};
  const BoundaryInterval tg[2] = {side_on(seams[db[0].seam], g), side_on(seams[db[1].seam], g)};
  const BoundaryEvidence& rf = fg->panel_a == f ? fg->a : fg->b;
  const BoundaryEvidence& rg = fg->panel_a == f ? fg->b : fg->a;
  const size_t drop[4] = {da[0].seam, da[1].seam, db[0].seam, db[1].seam};
  std::vector<Seam> kept;
  for (size_t k = 0; k < seams.size(); ++k)
    if (std::find(std::begin(drop), std::end(drop), k) == std::end(drop)) kept.push_back(seams[k]);
  std::optional<std::pair<int, std::vector<Seam>>> best;
  int best_count = 0;
  for (int j = 0; j < 2; ++j)
    for (int l = 0; l < 2; ++l)
      for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 2; ++k) {
          LitEdge lf, lg;
          if (!same_length(ua[j].length_cm, ub[l].length_cm) || !same_length(tf[i].length_cm, tg[k].length_cm) ||
              !same_length(tf[1 - i].length_cm, ua[1 - j].length_cm) ||
              !same_length(tg[1 - k].length_cm, ub[1 - l].length_cm) ||
              !lit_stretch(rf, boundaries[static_cast<size_t>(f)], tf[i], o, &lf) ||
              !lit_stretch(rg, boundaries[static_cast<size_t>(g)], tg[k], o, &lg))
            continue;
          std::vector<Seam> next = kept;
          next.push_back(centre_seam(a, ua[j], b, ub[l], areas, e.pair_probability * 0.5 * (da[j].lit.mean + db[l].lit.mean)));
          next.push_back(centre_seam(f, tf[i], g, tg[k], areas, fg->pair_probability * 0.5 * (lf.mean + lg.mean)));
          Seam rest_a = seams[da[1 - j].seam], rest_b = seams[db[1 - l].seam];
          rest_a.panel_a = f, rest_a.a = tf[1 - i], rest_a.panel_b = a, rest_a.b = ua[1 - j];
          rest_b.panel_a = g, rest_b.a = tg[1 - k], rest_b.panel_b = b, rest_b.b = ub[1 - l];
          rest_a.knots = rest_b.knots = {{0.0, 0.0}, {1.0, 1.0}};
          next.push_back(rest_a);
          next.push_back(rest_b);
          const size_t n = next.size();
          if (!agrees_with_junctions(next, n - 4, boundaries, directions) ||
              !agrees_with_junctions(next, n - 3, boundaries, directions))
            continue;
          int total = 0;
          for (size_t r = n - 2; r < n; ++r) {
            const int one_way = junction_agreement(next, r, true, boundaries, directions);
            const int other = junction_agreement(next, r, false, boundaries, directions);
            next[r].reversed = one_way >= other;
            total += std::max(one_way, other);
          }
          for (size_t r = n - 4; r < n; ++r) total += junction_agreement(next, r, next[r].reversed, boundaries, directions);
          total += two_junction_support(next, boundaries, a, ua[1 - j], f, {n - 2}, directions.junction_tol_cm) +
                   two_junction_support(next, boundaries, f, tf[1 - i], a, {n - 2}, directions.junction_tol_cm) +
                   two_junction_support(next, boundaries, b, ub[1 - l], g, {n - 1}, directions.junction_tol_cm) +
                   two_junction_support(next, boundaries, g, tg[1 - k], b, {n - 1}, directions.junction_tol_cm);
          if (!best || total > best->first) {
            best = std::make_pair(total, std::move(next));
            best_count = 1;
          } else if (total == best->first) {
            ++best_count;
          }
        }
  if (!best || best_count > 1 || best->first <= 0) return false;
  seams = std::move(best->second);
  return true;
}

}  // namespace

int sew_alike_centres(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                      const std::vector<double>& areas, const std::vector<std::vector<double>>& corners,
                      const std::vector<PairEvidence>& evidence, const std::vector<bool>& eligible,
                      const AlikeCentreOptions& o, const DirectionOptions& directions) {
  const size_t n = boundaries.size();
  SEAMNET_CHECK(areas.size() == n && corners.size() == n && eligible.size() == n,
                "sew_alike_centres: " << areas.size() << " areas, " << corners.size() << " corner lists and "
                                      << eligible.size() << " flags for " << n << " boundaries");
  auto alike = [&](double x, double y) {
    return std::abs(std::abs(x) - std::abs(y)) <= o.max_size_mismatch * std::max(std::abs(x), std::abs(y));
  };
  const std::function<bool(int, int)> alike_panels = [&](int x, int y) {
    return alike(boundaries[static_cast<size_t>(x)].length(), boundaries[static_cast<size_t>(y)].length()) &&
           alike(areas[static_cast<size_t>(x)], areas[static_cast<size_t>(y)]);
  };
  int added = 0;
  for (const PairEvidence& e : evidence) {
    const int a = e.panel_a, b = e.panel_b;
    if (a == b || a < 0 || b < 0 || static_cast<size_t>(a) >= n || static_cast<size_t>(b) >= n) continue;
    if (!eligible[static_cast<size_t>(a)] || !eligible[static_cast<size_t>(b)]) continue;
    if (e.pair_probability < o.min_pair_probability) continue;
    const Boundary& ba = boundaries[static_cast<size_t>(a)];
    const Boundary& bb = boundaries[static_cast<size_t>(b)];
    if (!alike_panels(a, b)) continue;
    if (std::any_of(seams.begin(), seams.end(), [&](const Seam& s) { return joins(s, a, b); })) continue;
    const std::vector<LitEdge> ea = lit_free_edges(seams, a, ba, corners[static_cast<size_t>(a)], e.a, o);
    const std::vector<LitEdge> eb = lit_free_edges(seams, b, bb, corners[static_cast<size_t>(b)], e.b, o);
    const LitEdge* best_a = nullptr;
    const LitEdge* best_b = nullptr;
    double best = -1;
    for (const LitEdge& x : ea)
      for (const LitEdge& y : eb) {
        const double la = x.edge.length_cm, lb = y.edge.length_cm;
        if (std::abs(la - lb) > o.max_length_mismatch * std::max(la, lb)) continue;
        const double score = std::min(x.lit_share, y.lit_share) + 1e-3 * (x.mean + y.mean);
        if (score > best) best = score, best_a = &x, best_b = &y;
      }
    if (!best_a) {
      if (o.exchange_doubled &&
          exchange_doubled(seams, e, evidence, boundaries, areas, corners, eligible, alike_panels, o, directions))
        added += 2;
      continue;
    }
    // Point to mirror point: two loops drawn the same way round (a mirror image's vertices in
    // reverse order) run opposite ways along the centre line, start to end; a start-to-start
    // reading of the junctions says the pieces around it were read the other way round (a
    // symmetric collar back's two tips, which no outline tells apart).
    seams.push_back(centre_seam(a, best_a->edge, b, best_b->edge, areas,
                                e.pair_probability * 0.5 * (best_a->mean + best_b->mean)));
    const size_t k = seams.size() - 1;
    auto agrees = [&] { return agrees_with_junctions(seams, k, boundaries, directions); };
    if (agrees()) {
      ++added;
      continue;
    }
    if (!o.move_tips || !move_tip_for_centre(seams, k, boundaries, corners, o, directions) || !agrees()) {
      seams.pop_back();
      continue;
    }
    ++added;
  }
  return added;
}

namespace {

// Interior vertices of a side as fractions of it, in its seam direction (`backwards`: from its
// end), sorted.
std::vector<double> interior_fractions(const Boundary& b, const std::vector<double>& vertices,
                                       const BoundaryInterval& iv, bool backwards, double end_cm) {
  std::vector<double> u;
  if (iv.length_cm <= 2 * end_cm) return u;
  const double loop = b.length();
  for (double v : vertices) {
    double d = std::fmod(v - iv.start_cm, loop);
    if (d < 0) d += loop;
    if (d < end_cm || d > iv.length_cm - end_cm) continue;
    u.push_back(backwards ? 1.0 - d / iv.length_cm : d / iv.length_cm);
  }
  std::sort(u.begin(), u.end());
  return u;
}

}  // namespace

int align_at_vertices(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                      const std::vector<std::vector<double>>& vertices, const VertexAlignOptions& o) {
  SEAMNET_CHECK(vertices.size() == boundaries.size(),
                "align_at_vertices: " << vertices.size() << " vertex lists for " << boundaries.size() << " boundaries");
  int aligned = 0;
  for (Seam& s : seams) {
    if (s.panel_a == s.panel_b || s.knots.size() != 2) continue;
    const double la = s.a.length_cm, lb = s.b.length_cm, shorter = std::min(la, lb);
    if (shorter <= 0) continue;
    const std::vector<double> ua = interior_fractions(boundaries[static_cast<size_t>(s.panel_a)],
                                                      vertices[static_cast<size_t>(s.panel_a)], s.a, false, o.end_cm);
    const std::vector<double> ub = interior_fractions(boundaries[static_cast<size_t>(s.panel_b)],
                                                      vertices[static_cast<size_t>(s.panel_b)], s.b, s.reversed, o.end_cm);
    if (ua.empty() || ub.empty()) continue;
    if (static_cast<double>(ua.size()) * o.min_spacing_cm > la || static_cast<double>(ub.size()) * o.min_spacing_cm > lb)
      continue;
    const double tol = std::min(o.max_cm, o.max_fraction * shorter) / shorter;
    // Pairs that are each other's only vertex in reach (dense vertices, a curve read as many
    // short pieces, match nothing), in order on both sides.
    auto within = [&](const std::vector<double>& v, double x) {
      return std::count_if(v.begin(), v.end(), [&](double y) { return std::abs(x - y) <= tol; });
    };
    std::vector<std::pair<double, double>> knots;
    for (double x : ua) {
      if (within(ub, x) != 1) continue;
      const double y = *std::find_if(ub.begin(), ub.end(), [&](double t) { return std::abs(x - t) <= tol; });
      if (within(ua, y) != 1) continue;
      if (!knots.empty() && y <= knots.back().second) continue;
      knots.emplace_back(x, y);
    }
    if (knots.empty()) continue;
    knots.insert(knots.begin(), {0.0, 0.0});
    knots.emplace_back(1.0, 1.0);
    // Each piece gathered about as the whole seam is.
    const double whole = la / lb;
    bool ok = true;
    for (size_t k = 1; k < knots.size() && ok; ++k) {
      const double pa = (knots[k].first - knots[k - 1].first) * la, pb = (knots[k].second - knots[k - 1].second) * lb;
      if (pa <= 0 || pb <= 0) {
        ok = false;
        break;
      }
      const double r = (pa / pb) / whole;
      ok = r <= o.max_piece_ratio && r >= 1.0 / o.max_piece_ratio;
    }
    if (!ok) continue;
    s.knots = std::move(knots);
    ++aligned;
  }
  return aligned;
}

}  // namespace seamnet
