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
        const double end = at_start ? y.start_cm : by.wrap(y.start_cm + y.length_cm);
        if (near_corner(by, cy, end, o.at_corner_cm)) continue;
        for (double c : vy) {
          const double gap = at_start ? by.forward_distance(end, c) : by.forward_distance(c, end);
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
      const double end = at_start ? x.start_cm : bx.wrap(x.start_cm + x.length_cm);
      if (near_corner(bx, cx, end, o.at_corner_cm)) continue;
      for (double c : vx) {
        const double gap = at_start ? bx.forward_distance(c, end) : bx.forward_distance(end, c);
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

// The free edges of panel `p` that `reading` (the pair's map at p's samples) lights.
std::vector<LitEdge> lit_free_edges(const std::vector<Seam>& seams, int p, const Boundary& b,
                                    const std::vector<double>& corners, const BoundaryEvidence& reading,
                                    const AlikeCentreOptions& o) {
  std::vector<LitEdge> out;
  if (corners.size() < 2) return out;
  std::vector<double> c = corners;
  std::sort(c.begin(), c.end());
  const double loop = b.length();
  for (size_t j = 0; j < c.size(); ++j) {
    const BoundaryInterval edge{c[j], b.forward_distance(c[j], c[(j + 1) % c.size()])};
    if (edge.length_cm < o.min_edge_cm) continue;
    double sewn = 0;
    for (const Seam& s : seams) {
      if (s.panel_a == p) sewn += interval_overlap(s.a, edge, loop);
      if (s.panel_b == p) sewn += interval_overlap(s.b, edge, loop);
    }
    if (sewn > o.max_sewn_share * edge.length_cm) continue;
    int count = 0, lit = 0;
    double sum = 0;
    for (size_t i = 0; i < reading.position_cm.size(); ++i) {
      if (b.forward_distance(edge.start_cm, reading.position_cm[i]) >= edge.length_cm) continue;
      ++count;
      if (reading.prob[i] >= o.threshold) ++lit, sum += reading.prob[i];
    }
    if (lit == 0 || lit < o.min_lit_share * count) continue;
    out.push_back({edge, static_cast<double>(lit) / count, sum / lit});
  }
  return out;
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
  int added = 0;
  for (const PairEvidence& e : evidence) {
    const int a = e.panel_a, b = e.panel_b;
    if (a == b || a < 0 || b < 0 || static_cast<size_t>(a) >= n || static_cast<size_t>(b) >= n) continue;
    if (!eligible[static_cast<size_t>(a)] || !eligible[static_cast<size_t>(b)]) continue;
    if (e.pair_probability < o.min_pair_probability) continue;
    const Boundary& ba = boundaries[static_cast<size_t>(a)];
    const Boundary& bb = boundaries[static_cast<size_t>(b)];
    if (!alike(ba.length(), bb.length()) || !alike(areas[static_cast<size_t>(a)], areas[static_cast<size_t>(b)]))
      continue;
    const bool sewn = std::any_of(seams.begin(), seams.end(), [&](const Seam& s) {
      return (s.panel_a == a && s.panel_b == b) || (s.panel_a == b && s.panel_b == a);
    });
    if (sewn) continue;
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
    if (!best_a) continue;
    Seam s;
    s.panel_a = a;
    s.panel_b = b;
    s.a = best_a->edge;
    s.b = best_b->edge;
    s.confidence = e.pair_probability * 0.5 * (best_a->mean + best_b->mean);
    // Point to mirror point: two loops drawn the same way round (a mirror image's vertices in
    // reverse order) run opposite ways along the centre line, start to end; a start-to-start
    // reading of the junctions says the pieces around it were read the other way round (a
    // symmetric collar back's two tips, which no outline tells apart).
    s.reversed = (areas[static_cast<size_t>(a)] > 0) == (areas[static_cast<size_t>(b)] > 0);
    seams.push_back(s);
    const size_t k = seams.size() - 1;
    if (junction_agreement(seams, k, s.reversed, boundaries, directions) <
        junction_agreement(seams, k, !s.reversed, boundaries, directions)) {
      seams.pop_back();
      continue;
    }
    ++added;
  }
  return added;
}

}  // namespace seamnet
