#include "seamnet/reconstruct/ring_tails.h"

#include <algorithm>
#include <cmath>

namespace seamnet {

namespace {

int side_of(const Seam& s, int panel) { return s.panel_a == panel ? 0 : 1; }
int panel_of(const Seam& s, int side) { return side == 0 ? s.panel_a : s.panel_b; }
BoundaryInterval& interval_of(Seam& s, int side) { return side == 0 ? s.a : s.b; }
const BoundaryInterval& interval_of(const Seam& s, int side) { return side == 0 ? s.a : s.b; }

/// Whether fraction u ∈ {0, 1} of the seam's direction lies at the start of that side's interval.
bool end_is_interval_start(const Seam& s, int side, int u) {
  if (side == 0) return u == 0;
  return s.reversed ? u == 1 : u == 0;
}

double end_position(const Seam& s, int side, int u, const std::vector<Boundary>& bs) {
  const BoundaryInterval& iv = interval_of(s, side);
  return end_is_interval_start(s, side, u) ? iv.start_cm : iv.end_cm(bs[panel_of(s, side)].length());
}

/// Cuts `d` off the end of a side at fraction u; returns the cut-off interval and whether the cut
/// was at the interval's end (so the piece starts at the side's new end).
BoundaryInterval trim(Seam& s, int side, int u, double d, const Boundary& b, bool* at_interval_end) {
  BoundaryInterval& iv = interval_of(s, side);
  BoundaryInterval piece;
  piece.length_cm = d;
  *at_interval_end = !end_is_interval_start(s, side, u);
  if (*at_interval_end) {
    iv.length_cm -= d;
    piece.start_cm = iv.end_cm(b.length());
  } else {
    piece.start_cm = iv.start_cm;
    iv.start_cm = b.wrap(iv.start_cm + d);
    iv.length_cm -= d;
  }
  s.knots = {{0.0, 0.0}, {1.0, 1.0}};
  return piece;
}

struct Junction {
  int u1 = -1, u2 = -1;
  double insert_seam_cm = -1;  ///< length of the H1–H2 seam that ends there
};

/// The longest seam between p and q whose u-end touches position x on p and y on q (−1: none).
double touching_seam(const std::vector<Seam>& seams, int p, int q, double x, double y,
                     const std::vector<Boundary>& bs, double tol) {
  double best = -1;
  for (const Seam& s : seams) {
    if (!joins(s, p, q)) continue;
    for (int u = 0; u < 2; ++u)
      if (bs[p].loop_distance(end_position(s, side_of(s, p), u, bs), x) <= tol &&
          bs[q].loop_distance(end_position(s, side_of(s, q), u, bs), y) <= tol)
        best = std::max(best, interval_of(s, side_of(s, p)).length_cm);
  }
  return best;
}

}  // namespace

int split_ring_tails(std::vector<Seam>& seams, const std::vector<bool>& opening, const std::vector<bool>& insert,
                     const std::vector<Boundary>& boundaries, const RingTailOptions& options) {
  const size_t original = seams.size();
  std::vector<bool> used(original, false);
  std::vector<Seam> tails;
  const auto is = [](const std::vector<bool>& v, int p) { return p >= 0 && p < static_cast<int>(v.size()) && v[p]; };
  for (size_t i = 0; i < original; ++i)
    for (size_t j = 0; j < original; ++j) {
      if (i == j || used[i] || used[j]) continue;
      Seam& s1 = seams[i];
      Seam& s2 = seams[j];
      if (s1.panel_a == s1.panel_b || s2.panel_a == s2.panel_b) continue;
      // Roles: S1 = T1–H1, S2 = T2–H2 with T the opening's panels and H the insert's.
      const int t1s = is(opening, s1.panel_a) && is(insert, s1.panel_b) ? 0
                      : is(opening, s1.panel_b) && is(insert, s1.panel_a) ? 1 : -1;
      const int t2s = is(opening, s2.panel_a) && is(insert, s2.panel_b) ? 0
                      : is(opening, s2.panel_b) && is(insert, s2.panel_a) ? 1 : -1;
      if (t1s < 0 || t2s < 0) continue;
      const int t1 = panel_of(s1, t1s), h1 = panel_of(s1, 1 - t1s), t2 = panel_of(s2, t2s), h2 = panel_of(s2, 1 - t2s);
      if (t1 == t2 || h1 == h2) continue;
      Junction best;
      for (int u1 = 0; u1 < 2; ++u1)
        for (int u2 = 0; u2 < 2; ++u2) {
          const double tt = touching_seam(seams, t1, t2, end_position(s1, t1s, u1, boundaries),
                                          end_position(s2, t2s, u2, boundaries), boundaries, options.junction_tol_cm);
          const double hh = touching_seam(seams, h1, h2, end_position(s1, 1 - t1s, u1, boundaries),
                                          end_position(s2, 1 - t2s, u2, boundaries), boundaries,
                                          options.junction_tol_cm);
          if (tt < 0 || hh < 0) continue;
          if (hh > best.insert_seam_cm) best = {u1, u2, hh};
        }
      if (best.u1 < 0) continue;
      const double lt1 = interval_of(s1, t1s).length_cm, lh1 = interval_of(s1, 1 - t1s).length_cm;
      const double lt2 = interval_of(s2, t2s).length_cm, lh2 = interval_of(s2, 1 - t2s).length_cm;
      const double g = (lh1 + lh2) / std::max(lt1 + lt2, 1e-9);
      const double delta = g * lt1 - lh1;  // > 0: T1 runs past H1 onto H2; < 0: H1 runs past T1 onto T2
      // Tail pieces: P on S1's side that overshoots, Q on S2's side that takes it.
      const int p_side = delta > 0 ? t1s : 1 - t1s, q_side = delta > 0 ? 1 - t2s : t2s;
      const double dp = delta > 0 ? delta / g : -delta, dq = delta > 0 ? delta : -delta / g;
      if (std::min(dp, dq) < options.min_tail_cm || std::max(dp, dq) > options.max_tail_cm) continue;
      if (interval_of(s1, p_side).length_cm - dp < options.min_tail_cm * 4 ||
          interval_of(s2, q_side).length_cm - dq < options.min_tail_cm * 4)
        continue;
      Seam tail;
      tail.panel_a = panel_of(s1, p_side);
      tail.panel_b = panel_of(s2, q_side);
      bool p_at_end = false, q_at_end = false;
      tail.a = trim(s1, p_side, best.u1, dp, boundaries[tail.panel_a], &p_at_end);
      tail.b = trim(s2, q_side, best.u2, dq, boundaries[tail.panel_b], &q_at_end);
      // The tail's inner end on P (S1's new end) meets the junction on Q and the junction on P
      // meets Q's inner end; a piece cut from an interval's end starts at its inner end.
      tail.reversed = p_at_end == q_at_end;
      tail.confidence = std::min(s1.confidence, s2.confidence);
      tails.push_back(tail);
      used[i] = used[j] = true;
    }
  for (Seam& t : tails) seams.push_back(std::move(t));
  return static_cast<int>(tails.size());
}


namespace {

/// The vertex of b within tol of position s (−1: none).
int vertex_near(const Boundary& b, double s, double tol) {
  int best = -1;
  double best_d = tol;
  for (int k = 0; k < b.edge_count(); ++k) {
    const double d = b.loop_distance(b.edge_start(k), s);
    if (d <= best_d) best = k, best_d = d;
  }
  return best;
}

/// The edge of side `side` of seam s that leaves its u-end away from the seam: its interval, and
/// whether it runs forward from the junction (the junction is the interval's start).
bool edge_leaving(const Seam& s, int side, int u, const std::vector<Boundary>& bs, double tol, BoundaryInterval* edge,
                  bool* forward) {
  const Boundary& b = bs[panel_of(s, side)];
  const int v = vertex_near(b, end_position(s, side, u, bs), tol);
  if (v < 0) return false;
  *forward = !end_is_interval_start(s, side, u);  // the seam lies before the junction: leave forward
  const int k = *forward ? v : (v + b.edge_count() - 1) % b.edge_count();
  *edge = {b.edge_start(k), b.edge_length(k)};
  return true;
}

}  // namespace

int close_junctions(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                    const JunctionClosureOptions& options) {
  const size_t original = seams.size();
  const double tol = options.junction_tol_cm;
  std::vector<bool> gone(original, false);  // seams displaced by a closure (removed at the end)
  auto live = [&]() {
    std::vector<Seam> out;
    for (size_t k = 0; k < seams.size(); ++k)
      if (k >= gone.size() || !gone[k]) out.push_back(seams[k]);
    return out;
  };
  auto copies = [&](int p, int q) {
    const Boundary &x = boundaries[static_cast<size_t>(p)], &y = boundaries[static_cast<size_t>(q)];
    return x.edge_count() == y.edge_count() && x.is_clockwise() == y.is_clockwise() &&
           std::abs(x.length() - y.length()) <= options.copy_tolerance * std::max(x.length(), y.length());
  };
  // The seams that sew edge e of panel h to a copy of h (not to `other`) sewn to h more than
  // once, each lying on the edge; false when anything else sews the edge.
  auto displaceable = [&](int h, int other, const BoundaryInterval& e, std::vector<size_t>* which) {
    const double L = boundaries[static_cast<size_t>(h)].length();
    const BoundaryInterval grown{boundaries[static_cast<size_t>(h)].wrap(e.start_cm - tol), e.length_cm + 2 * tol};
    for (size_t k = 0; k < seams.size(); ++k) {
      if (k < original && gone[k]) continue;
      const Seam& d = seams[k];
      for (int side = 0; side < 2; ++side) {
        if (panel_of(d, side) != h) continue;
        const BoundaryInterval& iv = interval_of(d, side);
        if (interval_overlap(e, iv, L) <= options.max_sewn_share * e.length_cm) continue;
        const int x = panel_of(d, 1 - side);
        // Closures made here are never displaced; nor is a seam off the edge or to a non-copy.
        if (k >= original || x == h || x == other || !copies(h, x) ||
            interval_overlap(grown, iv, L) < iv.length_cm - 1e-6)
          return false;
        int between = 0;  // a tube: h and x sewn to each other more than once
        for (size_t m = 0; m < original; ++m) {
          const Seam& t = seams[m];
          if (!gone[m] && joins(t, h, x)) ++between;
        }
        if (between < 2) return false;
        which->push_back(k);
      }
    }
    return true;
  };
  int added = 0;
  for (size_t k3 = 0; k3 < original; ++k3) {
    if (gone[k3]) continue;
    const Seam s3 = seams[k3];
    if (s3.panel_a == s3.panel_b) continue;  // (seams grows below: s3 is a copy)
    const int t1 = s3.panel_a, t2 = s3.panel_b;
    for (int u3 = 0; u3 < 2; ++u3) {
      const double j1 = end_position(s3, 0, u3, boundaries), j2 = end_position(s3, 1, u3, boundaries);
      // S1 on T1 and S2 on T2 that end at the junction, to other panels.
      for (size_t k1 = 0; k1 < original; ++k1)
        for (size_t k2 = 0; k2 < original; ++k2) {
          if (k1 == k3 || k2 == k3 || k1 == k2 || gone[k1] || gone[k2] || gone[k3]) continue;
          const Seam s1 = seams[k1];  // copies: seams grows below
          const Seam s2 = seams[k2];
          if ((s1.panel_a != t1 && s1.panel_b != t1) || (s2.panel_a != t2 && s2.panel_b != t2)) continue;
          if (s1.panel_a == s1.panel_b || s2.panel_a == s2.panel_b) continue;
          const int t1s = side_of(s1, t1), t2s = side_of(s2, t2);
          const int h1 = panel_of(s1, 1 - t1s), h2 = panel_of(s2, 1 - t2s);
          if (h1 == h2 || h1 == t1 || h1 == t2 || h2 == t1 || h2 == t2) continue;
          for (int u1 = 0; u1 < 2; ++u1)
            for (int u2 = 0; u2 < 2; ++u2) {
              if (boundaries[t1].loop_distance(end_position(s1, t1s, u1, boundaries), j1) > tol ||
                  boundaries[t2].loop_distance(end_position(s2, t2s, u2, boundaries), j2) > tol)
                continue;
              const double p1 = end_position(s1, 1 - t1s, u1, boundaries), p2 = end_position(s2, 1 - t2s, u2, boundaries);
              const std::vector<Seam> now = live();
              if (touching_seam(now, h1, h2, p1, p2, boundaries, tol) >= 0) continue;  // closed already
              BoundaryInterval e1, e2;
              bool f1 = false, f2 = false;
              if (!edge_leaving(s1, 1 - t1s, u1, boundaries, tol, &e1, &f1) ||
                  !edge_leaving(s2, 1 - t2s, u2, boundaries, tol, &e2, &f2))
                continue;
              const double lo = std::min(e1.length_cm, e2.length_cm), hi = std::max(e1.length_cm, e2.length_cm);
              if (lo <= 0 || (hi / lo > options.max_length_ratio && hi - lo > options.length_tol_cm)) continue;
              const double band = std::min(interval_of(s1, 1 - t1s).length_cm, interval_of(s2, 1 - t2s).length_cm);
              if (hi > options.max_edge_share * band) continue;
              // Free edges, or (displace_copies) edges sewn only to copies of their own panels.
              std::vector<size_t> displaced;
              const bool free1 =
                  sewn_length(now, h1, e1, boundaries[h1].length()) <= options.max_sewn_share * e1.length_cm;
              const bool free2 =
                  sewn_length(now, h2, e2, boundaries[h2].length()) <= options.max_sewn_share * e2.length_cm;
              if (!free1 && !(options.displace_copies && displaceable(h1, h2, e1, &displaced))) continue;
              if (!free2 && !(options.displace_copies && displaceable(h2, h1, e2, &displaced))) continue;
              for (size_t k : displaced) gone[k] = true;
              Seam c;
              c.panel_a = h1;
              c.panel_b = h2;
              c.a = e1;
              c.b = e2;
              // Junction meets junction: A's start is the junction when it runs forward, and so is B's.
              c.reversed = f1 != f2;
              c.confidence = std::min(s1.confidence, s2.confidence);
              seams.push_back(c);
              ++added;
            }
        }
    }
  }
  if (std::find(gone.begin(), gone.end(), true) != gone.end()) {
    std::vector<Seam> kept = live();
    added += static_cast<int>(seams.size() - kept.size());  // changed: the caller reclassifies
    seams = std::move(kept);
  }
  return added;
}

}  // namespace seamnet
