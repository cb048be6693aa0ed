#include "seamnet/reconstruct/reconstruct.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <tuple>

#include "seamnet/core/error.h"
#include "seamnet/reconstruct/matcher.h"

namespace seamnet {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Segment {
  BoundaryInterval iv;
  double confidence = 0;
};

double end_of(const BoundaryInterval& iv, const Boundary& b) { return b.wrap(iv.start_cm + iv.length_cm); }

// Step 1: runs above threshold on a loop.
std::vector<Segment> extract_segments(const BoundaryEvidence& ev, const Boundary& b, const std::vector<double>& corners,
                                      const ReconstructOptions& opt) {
  const int n = static_cast<int>(ev.prob.size());
  SEAMNET_CHECK(static_cast<int>(ev.position_cm.size()) == n, "evidence positions and probabilities differ in size");
  std::vector<Segment> segs;
  if (n == 0) return segs;
  const double L = b.length();
  std::vector<bool> on(n);
  int count = 0;
  for (int i = 0; i < n; ++i) count += on[i] = ev.prob[i] >= opt.threshold;
  if (count == 0) return segs;
  auto mid = [&](int i, int j) {  // midpoint between sample i and the next sample j (circular)
    return b.wrap(ev.position_cm[i] + 0.5 * b.forward_distance(ev.position_cm[i], ev.position_cm[j]));
  };
  if (count == n) {
    double start = corners.empty() ? ev.position_cm[0] : corners[0];
    double sum = 0;
    for (float p : ev.prob) sum += p;
    segs.push_back({{start, L}, sum / n});
    return segs;
  }
  int first = 0;
  while (!(on[first] && !on[(first + n - 1) % n])) ++first;
  for (int k = 0; k < n; ++k) {
    int i = (first + k) % n;
    if (!on[i] || on[(i + n - 1) % n]) continue;
    int j = i;
    double sum = 0;
    int len = 0;
    while (on[j]) {
      sum += ev.prob[j];
      ++len;
      j = (j + 1) % n;
    }
    int last = (j + n - 1) % n;
    double s0 = mid((i + n - 1) % n, i), s1 = mid(last, j);
    segs.push_back({{s0, b.forward_distance(s0, s1)}, sum / len});
  }
  // Close short gaps (circularly).
  std::sort(segs.begin(), segs.end(), [](const Segment& x, const Segment& y) { return x.iv.start_cm < y.iv.start_cm; });
  bool merged = true;
  while (merged && segs.size() > 1) {
    merged = false;
    for (size_t k = 0; k < segs.size(); ++k) {
      size_t next = (k + 1) % segs.size();
      double gap = b.forward_distance(end_of(segs[k].iv, b), segs[next].iv.start_cm);
      if (gap <= opt.close_gap_cm) {
        double l0 = segs[k].iv.length_cm, l1 = segs[next].iv.length_cm;
        segs[k].iv.length_cm = std::min(L, l0 + gap + l1);
        segs[k].confidence = (segs[k].confidence * l0 + segs[next].confidence * l1) / std::max(l0 + l1, 1e-12);
        segs.erase(segs.begin() + static_cast<long>(next));
        merged = true;
        break;
      }
    }
  }
  std::vector<double> raw_length;
  for (const Segment& sg : segs) raw_length.push_back(sg.iv.length_cm);
  // Snap ends to corners.
  std::vector<bool> whole_edge(segs.size(), false);
  for (size_t k = 0; k < segs.size(); ++k) {
    Segment& s = segs[k];
    if (s.iv.length_cm >= L - 1e-9) continue;
    double s0 = s.iv.start_cm, s1 = end_of(s.iv, b);
    auto snap = [&](double x) {
      double best = x, dist = opt.snap_corner_cm;
      for (double c : corners) {
        double d = std::min(b.forward_distance(x, c), b.forward_distance(c, x));
        if (d < dist) {
          dist = d;
          best = c;
        }
      }
      return best;
    };
    double n0 = snap(s0), n1 = snap(s1);
    double len = b.forward_distance(n0, n1);
    if (len > 0.5 * s.iv.length_cm && len < 2 * s.iv.length_cm + 2 * opt.snap_corner_cm) {
      whole_edge[k] = opt.short_whole_edges && n0 != s0 && n1 != s1;
      s.iv = {n0, len};
    }
  }
  // Short runs are dropped, by their length before snapping unless they snapped to corners at both
  // ends (a collar's 2 cm tip lit for 1.8 cm is that whole edge).
  std::vector<Segment> kept;
  for (size_t k = 0; k < segs.size(); ++k)
    if (segs[k].iv.length_cm >= opt.min_segment_cm && (whole_edge[k] || raw_length[k] >= opt.min_segment_cm))
      kept.push_back(segs[k]);
  return kept;
}

struct Cluster {
  std::vector<BoundaryInterval> segs;  // forward order
  double sewn = 0;
  double confidence = 0;
};

double covered_fraction(const BoundaryInterval& gap, const std::vector<BoundaryInterval>& cover, double L) {
  if (gap.length_cm <= 0) return 1.0;
  double c = 0;
  for (const auto& iv : cover) c += interval_overlap(gap, iv, L);
  return std::min(1.0, c / gap.length_cm);
}

// Step 2: consecutive segments with short or self-stitched gaps form one cluster.
std::vector<Cluster> cluster_segments(std::vector<Segment> segs, const Boundary& b,
                                      const std::vector<BoundaryInterval>& self_cover, const ReconstructOptions& opt) {
  std::vector<Cluster> out;
  if (segs.empty()) return out;
  const double L = b.length();
  std::sort(segs.begin(), segs.end(), [](const Segment& x, const Segment& y) { return x.iv.start_cm < y.iv.start_cm; });
  const size_t n = segs.size();
  auto joins = [&](size_t k) {  // does segment k join the next one?
    size_t next = (k + 1) % n;
    double e = end_of(segs[k].iv, b);
    BoundaryInterval gap{e, b.forward_distance(e, segs[next].iv.start_cm)};
    // Joined when what is left of the gap outside self-stitches (darts) is short.
    return gap.length_cm * (1.0 - covered_fraction(gap, self_cover, L)) <= opt.cluster_gap_cm;
  };
  size_t start = 0;
  if (n > 1) {
    // Start after a break so clusters do not straddle the list's wrap-around.
    size_t k = 0;
    while (k < n && joins(k)) ++k;
    start = k < n ? (k + 1) % n : 0;
  }
  Cluster cur;
  for (size_t m = 0; m < n; ++m) {
    size_t k = (start + m) % n;
    cur.segs.push_back(segs[k].iv);
    cur.sewn += segs[k].iv.length_cm;
    cur.confidence += segs[k].confidence * segs[k].iv.length_cm;
    bool last = m + 1 == n;
    if (last || (n > 1 && !joins(k))) {
      cur.confidence /= std::max(cur.sewn, 1e-12);
      out.push_back(cur);
      cur = Cluster{};
    }
  }
  return out;
}

// Position at fraction f of a cluster's sewn length, read forward or backward.
double cluster_position(const Cluster& c, double f, bool backward, const Boundary& b) {
  double d = std::clamp(f, 0.0, 1.0) * c.sewn;
  if (!backward) {
    for (const auto& s : c.segs) {
      if (d <= s.length_cm) return b.wrap(s.start_cm + d);
      d -= s.length_cm;
    }
    return end_of(c.segs.back(), b);
  }
  for (auto it = c.segs.rbegin(); it != c.segs.rend(); ++it) {
    if (d <= it->length_cm) return b.wrap(it->start_cm + it->length_cm - d);
    d -= it->length_cm;
  }
  return c.segs.front().start_cm;
}

// Shape profile of a cluster: unsigned turning (radians) between consecutive samples in the
// direction of travel (mirror-invariant, so a mirrored partner compares equal). The profile runs a
// little past both ends: what lies beyond a seam's ends (a tight waist curve, a wide hem) tells
// the two side seams of a symmetric panel apart.
std::vector<double> turning_profile(const Cluster& c, bool backward, const Boundary& b, int n = 24,
                                    double margin_cm = 6.0, int margin_samples = 4) {
  std::vector<double> pos;
  const double dir = backward ? -1.0 : 1.0;
  const double first = cluster_position(c, 0, backward, b), last = cluster_position(c, 1, backward, b);
  for (int k = margin_samples; k >= 1; --k) pos.push_back(b.wrap(first - dir * margin_cm * k / margin_samples));
  for (int i = 0; i < n; ++i) pos.push_back(cluster_position(c, (i + 0.5) / n, backward, b));
  for (int k = 1; k <= margin_samples; ++k) pos.push_back(b.wrap(last + dir * margin_cm * k / margin_samples));
  std::vector<double> out;
  Vec2 prev = b.tangent_at(pos[0]);
  for (size_t i = 1; i < pos.size(); ++i) {
    Vec2 t = b.tangent_at(pos[i]);
    out.push_back(std::acos(std::clamp(prev.dot(t), -1.0, 1.0)));
    prev = t;
  }
  return out;
}

// Features of sewing cluster ca (forward) to cb (backward), matcher.h: length ratio, shape profile
// inside and just beyond the ends, the boundary's turn at the ends that meet (start of A with end
// of B, end of A with start of B), boundary share, segment counts.
// Share of the points a little beyond a cluster's reading start (before = true) or end that lie in
// `sewn` (what any pair's evidence claims on that panel).
double sewn_beyond(const Cluster& c, bool backward, bool before, const Boundary& b,
                   const std::vector<BoundaryInterval>& sewn, double margin_cm = 6.0, int samples = 4) {
  const double dir = (backward ? -1.0 : 1.0) * (before ? -1.0 : 1.0);
  const double from = cluster_position(c, before ? 0 : 1, backward, b);
  int hit = 0;
  for (int k = 1; k <= samples; ++k) {
    const double s = b.wrap(from + dir * margin_cm * k / samples);
    for (const auto& iv : sewn)
      if (interval_covers(iv, s, b.length(), 0)) {
        ++hit;
        break;
      }
  }
  return static_cast<double>(hit) / samples;
}

MatchFeatures match_features(const Cluster& ca, const Boundary& ba, const std::vector<BoundaryInterval>& sewn_a,
                             const Cluster& cb, const Boundary& bb, const std::vector<BoundaryInterval>& sewn_b) {
  constexpr int kMargin = 4;
  MatchFeatures f{};
  f[0] = std::abs(std::log(ca.sewn / cb.sewn));
  std::vector<double> pa = turning_profile(ca, false, ba, 24, 6.0, kMargin), pb = turning_profile(cb, true, bb, 24, 6.0, kMargin);
  for (size_t i = 0; i < pa.size(); ++i) {
    const bool beyond = i < kMargin || i + kMargin >= pa.size();
    f[beyond ? 2 : 1] += std::abs(pa[i] - pb[i]);
  }
  auto end_turn = [](const Boundary& b, double s) {
    Vec2 t0 = b.tangent_at(s - 0.3), t1 = b.tangent_at(s + 0.3);
    return std::acos(std::clamp(t0.dot(t1), -1.0, 1.0));
  };
  f[3] = std::abs(end_turn(ba, cluster_position(ca, 0, false, ba)) - end_turn(bb, cluster_position(cb, 0, true, bb)));
  f[4] = std::abs(end_turn(ba, cluster_position(ca, 1, false, ba)) - end_turn(bb, cluster_position(cb, 1, true, bb)));
  f[5] = std::abs(ca.sewn / ba.length() - cb.sewn / bb.length());
  f[6] = std::abs(static_cast<double>(ca.segs.size()) - static_cast<double>(cb.segs.size()));
  f[7] = std::abs(sewn_beyond(ca, false, true, ba, sewn_a) - sewn_beyond(cb, true, true, bb, sewn_b)) +
         std::abs(sewn_beyond(ca, false, false, ba, sewn_a) - sewn_beyond(cb, true, false, bb, sewn_b));
  return f;
}

std::vector<std::vector<double>> match_costs(const std::vector<Cluster>& ca, const Boundary& ba,
                                             const std::vector<BoundaryInterval>& sewn_a,
                                             const std::vector<Cluster>& cb, const Boundary& bb,
                                             const std::vector<BoundaryInterval>& sewn_b,
                                             const ReconstructOptions& opt) {
  std::vector<std::vector<double>> cost(ca.size(), std::vector<double>(cb.size()));
  if (ca.size() * cb.size() <= 1) return cost;  // nothing to decide
  for (size_t i = 0; i < ca.size(); ++i)
    for (size_t j = 0; j < cb.size(); ++j) {
      const MatchFeatures f = match_features(ca[i], ba, sewn_a, cb[j], bb, sewn_b);
      cost[i][j] = opt.matcher ? opt.matcher->cost(f) : geometric_match_cost(f);
    }
  return cost;
}

// What reconstruction knows of a garment before matching: corners and vertex turns per panel, the
// self seams (darts) and the stretches they cover, what any pair's evidence claims per panel.
struct Prepared {
  std::vector<std::vector<double>> corners;
  std::vector<std::vector<std::pair<double, double>>> turns;
  std::vector<std::vector<Segment>> segs_a, segs_b;  ///< per evidence item: its runs on A and on B
  std::vector<Seam> self;
  /// Per panel: the stretches darts cover; every run any pair's evidence claims (self pairs
  /// included) — the context the matcher reads beyond a cluster's ends.
  std::vector<std::vector<BoundaryInterval>> self_cover, sewn;
};

}  // namespace

// The assignment of clusters with the least total cost: exhaustive for small counts, greedy beyond.
std::vector<std::pair<size_t, size_t>> assign_clusters(const std::vector<std::vector<double>>& cost) {
  const size_t m = cost.size(), n = m ? cost[0].size() : 0;
  std::vector<std::pair<size_t, size_t>> best;
  if (m == 0 || n == 0) return best;
  if (std::min(m, n) <= 5 && std::max(m, n) <= 7) {
    double best_cost = 1e300;
    std::vector<std::pair<size_t, size_t>> cur;
    std::vector<bool> used(n);
    std::function<void(size_t, double)> rec = [&](size_t i, double acc) {
      if (acc >= best_cost) return;
      if (i == m || cur.size() == std::min(m, n)) {
        if (cur.size() == std::min(m, n) && acc < best_cost) {
          best_cost = acc;
          best = cur;
        }
        if (i == m) return;
      }
      if (m - i > std::min(m, n) - cur.size()) rec(i + 1, acc);  // leave row i unmatched
      for (size_t j = 0; j < n; ++j) {
        if (used[j]) continue;
        used[j] = true;
        cur.emplace_back(i, j);
        rec(i + 1, acc + cost[i][j]);
        cur.pop_back();
        used[j] = false;
      }
    };
    rec(0, 0.0);
    return best;
  }
  std::vector<std::tuple<double, size_t, size_t>> cand;
  for (size_t i = 0; i < m; ++i)
    for (size_t j = 0; j < n; ++j) cand.emplace_back(cost[i][j], i, j);
  std::sort(cand.begin(), cand.end());
  std::vector<bool> ua(m), ub(n);
  for (auto [c, i, j] : cand) {
    if (ua[i] || ub[j]) continue;
    ua[i] = ub[j] = true;
    best.emplace_back(i, j);
  }
  return best;
}

namespace {

// Step 4: proportional correspondence of two clusters, A forward against B backward.
std::vector<Seam> correspond(int pa, const Cluster& ca, int pb, const Cluster& cb, const Boundary& ba,
                             const Boundary& bb, double confidence) {
  const double LA = ca.sewn, LB = cb.sewn;
  std::vector<double> ka{0}, kb{0};
  for (const auto& s : ca.segs) ka.push_back(ka.back() + s.length_cm / LA);
  for (auto it = cb.segs.rbegin(); it != cb.segs.rend(); ++it) kb.push_back(kb.back() + it->length_cm / LB);
  ka.back() = kb.back() = 1.0;
  // Union of breakpoints; one side's breakpoints within 0.5 cm of the other's are merged into them.
  std::vector<double> cuts = ka;
  const double tol = 0.5 / std::max(LA, LB);
  for (double u : kb) {
    bool near = false;
    for (double v : ka) near |= std::abs(u - v) < tol;
    if (!near) cuts.push_back(u);
  }
  std::sort(cuts.begin(), cuts.end());
  auto seg_index = [](const std::vector<double>& k, double u) {
    size_t i = std::upper_bound(k.begin(), k.end(), u) - k.begin();
    return std::min(i, k.size() - 1) - 1;
  };
  std::vector<Seam> out;
  for (size_t c = 0; c + 1 < cuts.size(); ++c) {
    double u0 = cuts[c], u1 = cuts[c + 1];
    if (u1 - u0 <= 1e-12) continue;
    double um = 0.5 * (u0 + u1);
    size_t i = seg_index(ka, um), j = seg_index(kb, um);
    const BoundaryInterval& sa = ca.segs[i];
    const BoundaryInterval& sbk = cb.segs[cb.segs.size() - 1 - j];
    // Clamp each side's piece to its segment (the merged breakpoints may overshoot a little).
    double a0 = std::clamp((u0 - ka[i]) * LA, 0.0, sa.length_cm), a1 = std::clamp((u1 - ka[i]) * LA, 0.0, sa.length_cm);
    double b0 = std::clamp((u0 - kb[j]) * LB, 0.0, sbk.length_cm), b1 = std::clamp((u1 - kb[j]) * LB, 0.0, sbk.length_cm);
    if (a1 - a0 <= 1e-9 || b1 - b0 <= 1e-9) continue;
    Seam s;
    s.panel_a = pa;
    s.panel_b = pb;
    s.a = {ba.wrap(sa.start_cm + a0), a1 - a0};
    // B is read backwards from the segment's end.
    s.b = {bb.wrap(sbk.start_cm + sbk.length_cm - b1), b1 - b0};
    s.reversed = true;
    s.confidence = confidence;
    out.push_back(s);
  }
  return out;
}

Seam make_self(int p, const BoundaryInterval& first, const BoundaryInterval& second, double conf) {
  Seam s;
  s.panel_a = s.panel_b = p;
  s.a = first;
  s.b = second;
  s.reversed = true;
  s.confidence = conf;
  return s;
}

// Self pairs: darts (one run folding at a sharp tip) and pairs of separate runs. `vertices` holds
// (position, turn angle in degrees) of every vertex of the panel.
std::vector<Seam> self_seams(int p, std::vector<Segment> segs, const Boundary& b,
                             const std::vector<std::pair<double, double>>& vertices, const ReconstructOptions& opt) {
  std::vector<Seam> out;
  std::vector<Segment> rest;
  for (const Segment& s : segs) {
    // The sharpest vertex in the middle half of the run: a dart tip.
    double best_turn = 0, best_pos = 0;
    for (auto [pos, turn] : vertices) {
      double d = b.forward_distance(s.iv.start_cm, pos);
      if (d < 0.25 * s.iv.length_cm || d > 0.75 * s.iv.length_cm) continue;
      if (turn > best_turn) {
        best_turn = turn;
        best_pos = d;
      }
    }
    if (best_turn >= 45.0) {
      out.push_back(make_self(p, {b.wrap(s.iv.start_cm + best_pos), s.iv.length_cm - best_pos},
                              {s.iv.start_cm, best_pos}, s.confidence));
    } else {
      rest.push_back(s);
    }
  }
  // Pair the remaining runs by length similarity.
  std::vector<bool> used(rest.size());
  std::vector<std::tuple<double, size_t, size_t>> cand;
  for (size_t i = 0; i < rest.size(); ++i)
    for (size_t j = i + 1; j < rest.size(); ++j)
      cand.emplace_back(std::abs(std::log(rest[i].iv.length_cm / rest[j].iv.length_cm)), i, j);
  std::sort(cand.begin(), cand.end());
  for (auto [c, i, j] : cand) {
    if (used[i] || used[j] || c > std::log(opt.max_gathering)) continue;
    used[i] = used[j] = true;
    out.push_back(make_self(p, rest[i].iv, rest[j].iv, 0.5 * (rest[i].confidence + rest[j].confidence)));
  }
  return out;
}

}  // namespace

// Part of a seam with linear correspondence between fractions u0 and u1 of A.
Seam sub_seam(const Seam& s, double u0, double u1, const Boundary& ba, const Boundary& bb) {
  Seam t = s;
  t.a = {ba.wrap(s.a.start_cm + u0 * s.a.length_cm), (u1 - u0) * s.a.length_cm};
  if (s.reversed) t.b = {bb.wrap(s.b.start_cm + (1 - u1) * s.b.length_cm), (u1 - u0) * s.b.length_cm};
  else t.b = {bb.wrap(s.b.start_cm + u0 * s.b.length_cm), (u1 - u0) * s.b.length_cm};
  t.knots = {{0.0, 0.0}, {1.0, 1.0}};
  return t;
}

bool trim_side_a(Seam& s, const BoundaryInterval& taken, const std::vector<Boundary>& bs, double min_cm) {
  const Boundary& ba = bs[s.panel_a];
  double L = ba.length();
  // Any overlap at an end is trimmed, however small: the stitch writer needs every boundary
  // stretch in at most one seam. Only an overlap inside the side makes the seam give way.
  double ov = interval_overlap(s.a, taken, L);
  if (ov <= 1e-9) return true;
  if (ov >= s.a.length_cm - min_cm) return false;
  double u0 = 0, u1 = 1;
  if (interval_covers(taken, s.a.start_cm, L)) u0 = ov / s.a.length_cm;
  else if (interval_covers(taken, ba.wrap(s.a.start_cm + s.a.length_cm), L)) u1 = 1 - ov / s.a.length_cm;
  else return false;  // overlap in the middle: give way entirely
  s = sub_seam(s, u0, u1, ba, bs[s.panel_b]);
  return true;
}

std::vector<double> uniform_positions(double L, int samples) {
  std::vector<double> out(samples);
  for (int i = 0; i < samples; ++i) out[i] = L * i / samples;
  return out;
}

std::vector<std::pair<double, double>> vertex_turns(const Panel& panel, const Boundary& b) {
  std::vector<std::pair<double, double>> out;
  const int n = static_cast<int>(panel.edges.size());
  for (int k = 0; k < n; ++k) {
    const Curve& prev = panel.edges[(k + n - 1) % n].curve;
    const Curve& cur = panel.edges[k].curve;
    double c = std::clamp(prev.tangent(1.0).dot(cur.tangent(0.0)), -1.0, 1.0);
    out.emplace_back(b.edge_start(k), std::acos(c) * 180.0 / kPi);
  }
  return out;
}

std::vector<double> corner_positions(const Panel& panel, const Boundary& b, double turn_deg) {
  std::vector<double> out;
  for (auto [pos, turn] : vertex_turns(panel, b))
    if (turn > turn_deg) out.push_back(pos);
  return out;
}

std::vector<PairEvidence> evidence_from_seams(const std::vector<Seam>& seams, const std::vector<Boundary>& bs,
                                              int samples_per_cm) {
  std::map<std::pair<int, int>, PairEvidence> by_pair;
  auto fill = [&](BoundaryEvidence& ev, int panel) {
    if (!ev.position_cm.empty()) return;
    int n = std::max(16, static_cast<int>(std::ceil(bs[panel].length() * samples_per_cm)));
    ev.position_cm = uniform_positions(bs[panel].length(), n);
    ev.prob.assign(n, 0.0f);
  };
  auto mark = [&](BoundaryEvidence& ev, int panel, const BoundaryInterval& iv) {
    for (size_t i = 0; i < ev.position_cm.size(); ++i)
      if (interval_covers(iv, ev.position_cm[i], bs[panel].length(), 0)) ev.prob[i] = 1.0f;
  };
  for (const Seam& s : seams) {
    int lo = std::min(s.panel_a, s.panel_b), hi = std::max(s.panel_a, s.panel_b);
    PairEvidence& pe = by_pair[{lo, hi}];
    pe.panel_a = lo;
    pe.panel_b = hi;
    fill(pe.a, lo);
    if (lo == hi) {
      mark(pe.a, lo, s.a);
      mark(pe.a, lo, s.b);
      continue;
    }
    fill(pe.b, hi);
    const Seam v = s.panel_a == lo ? s : flip_sides(s);
    mark(pe.a, lo, v.a);
    mark(pe.b, hi, v.b);
  }
  std::vector<PairEvidence> out;
  for (auto& [k, v] : by_pair) out.push_back(std::move(v));
  return out;
}

namespace {

Prepared prepare(const Pattern& pattern, const std::vector<Boundary>& bs, const std::vector<PairEvidence>& evidence,
                 const ReconstructOptions& opt) {
  const int np = static_cast<int>(pattern.panels.size());
  SEAMNET_CHECK(static_cast<int>(bs.size()) == np, "one boundary per panel expected");
  Prepared g;
  g.corners.resize(np);
  g.turns.resize(np);
  g.self_cover.resize(np);
  g.sewn.resize(np);
  for (int p = 0; p < np; ++p) {
    g.turns[p] = vertex_turns(pattern.panels[p], bs[p]);
    for (auto [pos, turn] : g.turns[p])
      if (turn > opt.corner_turn_deg) g.corners[p].push_back(pos);
  }
  // Step 1 once per evidence item; every later step reads these runs.
  for (const PairEvidence& pe : evidence) {
    SEAMNET_CHECK(pe.panel_a >= 0 && pe.panel_a < np && pe.panel_b >= 0 && pe.panel_b < np,
                  "evidence names panel " << pe.panel_a << "/" << pe.panel_b << " of " << np);
    g.segs_a.push_back(extract_segments(pe.a, bs[pe.panel_a], g.corners[pe.panel_a], opt));
    g.segs_b.push_back(pe.panel_a == pe.panel_b ? std::vector<Segment>{}
                                                : extract_segments(pe.b, bs[pe.panel_b], g.corners[pe.panel_b], opt));
    for (const Segment& sg : g.segs_a.back()) g.sewn[pe.panel_a].push_back(sg.iv);
    for (const Segment& sg : g.segs_b.back()) g.sewn[pe.panel_b].push_back(sg.iv);
  }
  // Self pairs first: their sides tell the clustering where darts are.
  for (size_t k = 0; k < evidence.size(); ++k) {
    const int p = evidence[k].panel_a;
    if (p != evidence[k].panel_b) continue;
    for (Seam& s : self_seams(p, g.segs_a[k], bs[p], g.turns[p], opt)) {
      g.self_cover[p].push_back(s.a);
      g.self_cover[p].push_back(s.b);
      g.self.push_back(s);
    }
  }
  return g;
}

// Clusters of evidence item k on panel A (side_b false) or B.
std::vector<Cluster> side_clusters(const Prepared& g, const std::vector<PairEvidence>& evidence, size_t k, bool side_b,
                                   const std::vector<Boundary>& bs, const ReconstructOptions& opt) {
  const int panel = side_b ? evidence[k].panel_b : evidence[k].panel_a;
  return cluster_segments(side_b ? g.segs_b[k] : g.segs_a[k], bs[panel], g.self_cover[panel], opt);
}

// Step 3b: matched cluster c (of clusters `cs` on panel `panel`, evidence item k) is shorter than its
// partner's `target` length: it takes in the unmatched clusters of its side next to it, the gaps
// between them filled, one at a time while that brings the lengths closer (a map that dipped under
// the threshold in the middle of a sleeve cap split one seam into two clusters), when it is at least
// balance_min_share of that length already (not a seam built from scraps). Kept only when the
// lengths then differ at most balance_max_ratio; a gap that another pair's run at least
// balance_block_confidence sure claims by more than a quarter stops it, and so does a vertex in it
// turning more than balance_max_turn_deg. True when c changed.
bool balance_cluster(std::vector<Cluster>& cs, size_t c, std::vector<bool>& used, double target, int panel, size_t k,
                     const Prepared& g, const std::vector<PairEvidence>& evidence, const Boundary& b,
                     const ReconstructOptions& opt) {
  auto ratio = [&](double sewn) { return length_ratio(sewn, target); };
  if (ratio(cs[c].sewn) <= opt.balance_min_ratio || cs[c].sewn < opt.balance_min_share * target) return false;
  std::vector<BoundaryInterval> claimed;  // other pairs' sure runs on this panel
  for (size_t m = 0; m < evidence.size(); ++m) {
    if (m == k) continue;
    for (int side = 0; side < 2; ++side) {
      if ((side == 0 ? evidence[m].panel_a : evidence[m].panel_b) != panel) continue;
      for (const Segment& sg : side == 0 ? g.segs_a[m] : g.segs_b[m])
        if (sg.confidence >= opt.balance_block_confidence) claimed.push_back(sg.iv);
    }
  }
  const double L = b.length();
  Cluster cur = cs[c];
  std::vector<size_t> taken;
  for (;;) {
    size_t best = cs.size();
    Cluster best_merged;
    for (size_t u = 0; u < cs.size(); ++u) {
      if (u == c || used[u] || std::find(taken.begin(), taken.end(), u) != taken.end()) continue;
      for (int after = 0; after < 2; ++after) {
        const Cluster& first = after ? cur : cs[u];
        const Cluster& second = after ? cs[u] : cur;
        const double e = end_of(first.segs.back(), b);
        const BoundaryInterval gap{e, b.forward_distance(e, second.segs.front().start_cm)};
        if (gap.length_cm > opt.balance_gap_cm || covered_fraction(gap, claimed, L) > 0.25) continue;
        bool sharp = false;  // a corner in the gap: a godet's V, not a map's dip
        for (auto [pos, turn] : g.turns[static_cast<size_t>(panel)])
          sharp |= turn > opt.balance_max_turn_deg && interval_covers(gap, pos, L, 0);
        if (sharp) continue;
        Cluster m;
        m.segs = first.segs;
        const BoundaryInterval& join = second.segs.front();
        m.segs.back().length_cm = b.forward_distance(m.segs.back().start_cm, end_of(join, b));
        m.segs.insert(m.segs.end(), second.segs.begin() + 1, second.segs.end());
        m.sewn = 0;
        for (const auto& iv : m.segs) m.sewn += iv.length_cm;
        if (m.sewn >= L - 1e-9) continue;
        m.confidence = (cur.confidence * cur.sewn + cs[u].confidence * cs[u].sewn) / (cur.sewn + cs[u].sewn);
        if (ratio(m.sewn) < ratio(best < cs.size() ? best_merged.sewn : cur.sewn)) {
          best = u;
          best_merged = m;
        }
      }
    }
    if (best == cs.size()) break;
    cur = best_merged;
    taken.push_back(best);
  }
  if (taken.empty() || ratio(cur.sewn) > opt.balance_max_ratio) return false;
  if (std::getenv("SEAMNET_DEBUG_BALANCE")) {
    const double from = cur.segs.front().start_cm;
    std::fprintf(stderr, "balance panel %d item %zu: %.1f -> %.1f (target %.1f) [%.1f +%.1f]\n", panel, k, cs[c].sewn,
                 cur.sewn, target, from, b.forward_distance(from, end_of(cur.segs.back(), b)));
  }
  cs[c] = cur;
  for (size_t u : taken) used[u] = true;
  return true;
}

}  // namespace

double length_ratio(double x, double y) { return std::max(x, y) / std::max(1e-9, std::min(x, y)); }

ReconstructResult reconstruct_seams(const Pattern& pattern, const std::vector<Boundary>& bs,
                                    const std::vector<PairEvidence>& evidence, const ReconstructOptions& opt) {
  ReconstructResult res;
  const int np = static_cast<int>(pattern.panels.size());
  const Prepared g = prepare(pattern, bs, evidence, opt);
  std::vector<Seam> seams = g.self;
  for (size_t k = 0; k < evidence.size(); ++k) {
    const PairEvidence& pe = evidence[k];
    if (pe.panel_a == pe.panel_b) continue;
    const Boundary& ba = bs[pe.panel_a];
    const Boundary& bb = bs[pe.panel_b];
    auto ca = side_clusters(g, evidence, k, false, bs, opt), cb = side_clusters(g, evidence, k, true, bs, opt);
    // Step 3: cluster matching (learned, or by length, shape and end geometry).
    const auto assigned = assign_clusters(match_costs(ca, ba, g.sewn[pe.panel_a], cb, bb, g.sewn[pe.panel_b], opt));
    if (opt.balance_clusters) {
      std::vector<bool> used_a(ca.size()), used_b(cb.size());
      for (auto [i, j] : assigned) used_a[i] = used_b[j] = true;
      for (auto [i, j] : assigned) {
        if (ca[i].sewn < cb[j].sewn) balance_cluster(ca, i, used_a, cb[j].sewn, pe.panel_a, k, g, evidence, ba, opt);
        else balance_cluster(cb, j, used_b, ca[i].sewn, pe.panel_b, k, g, evidence, bb, opt);
      }
    }
    for (auto [i, j] : assigned) {
      const double ratio = length_ratio(ca[i].sewn, cb[j].sewn);
      if (ratio > opt.max_gathering) {
        res.warnings.push_back("panels '" + pattern.panels[pe.panel_a].name + "' and '" + pattern.panels[pe.panel_b].name +
                               "': sewn lengths differ " + std::to_string(ratio).substr(0, 4) + "×" +
                               (opt.drop_over_gathering ? " (dropped)" : ""));
        if (opt.drop_over_gathering) continue;
      }
      const double map_conf = 0.5 * (ca[i].confidence + cb[j].confidence);
      const double conf = map_conf * pe.pair_probability;
      const double floor_conf = map_conf * std::max(pe.pair_probability, pe.rival_probability);
      if (floor_conf < opt.min_seam_confidence && map_conf < opt.sure_map_confidence) continue;
      for (Seam& s : correspond(pe.panel_a, ca[i], pe.panel_b, cb[j], ba, bb, conf)) seams.push_back(s);
    }
  }

  // Consistency: no boundary stretch in two seams; the more confident seam keeps it.
  std::stable_sort(seams.begin(), seams.end(), [](const Seam& x, const Seam& y) { return x.confidence > y.confidence; });
  std::vector<std::vector<BoundaryInterval>> taken(np);
  for (Seam s : seams) {
    bool ok = true;
    for (int side = 0; side < 2 && ok; ++side) {
      for (const BoundaryInterval& t : taken[side == 0 ? s.panel_a : s.panel_b]) {
        if (side == 0) ok = trim_side_a(s, t, bs, opt.min_segment_cm);
        else {
          Seam f = flip_sides(s);
          ok = trim_side_a(f, t, bs, opt.min_segment_cm);
          if (ok) s = flip_sides(f);
        }
        if (!ok) break;
      }
    }
    if (ok && s.panel_a == s.panel_b && interval_overlap(s.a, s.b, bs[s.panel_a].length()) > 1e-9) {
      Seam f = flip_sides(s);  // a self seam's two sides must not share a stretch either
      ok = trim_side_a(f, s.a, bs, opt.min_segment_cm);
      if (ok) s = flip_sides(f);
    }
    if (!ok || s.a.length_cm < opt.min_segment_cm || s.b.length_cm < opt.min_segment_cm) continue;
    taken[s.panel_a].push_back(s.a);
    taken[s.panel_b].push_back(s.b);
    res.seams.push_back(s);
  }
  classify_seams(res.seams, pattern, bs);
  return res;
}

std::vector<MatchProblem> match_problems(const Pattern& pattern, const std::vector<Boundary>& bs,
                                         const std::vector<Seam>& gt, const ReconstructOptions& opt,
                                         int samples_per_cm) {
  const std::vector<PairEvidence> evidence = evidence_from_seams(gt, bs, samples_per_cm);
  const Prepared g = prepare(pattern, bs, evidence, opt);
  auto covered = [](const Cluster& c, const BoundaryInterval& side, double L) {
    double o = 0;
    for (const auto& iv : c.segs) o += interval_overlap(iv, side, L);
    return o > 0.5 * side.length_cm;
  };
  std::vector<MatchProblem> out;
  for (size_t k = 0; k < evidence.size(); ++k) {
    const PairEvidence& pe = evidence[k];
    if (pe.panel_a == pe.panel_b) continue;
    const Boundary& ba = bs[pe.panel_a];
    const Boundary& bb = bs[pe.panel_b];
    const auto ca = side_clusters(g, evidence, k, false, bs, opt), cb = side_clusters(g, evidence, k, true, bs, opt);
    if (ca.size() * cb.size() <= 1) continue;
    MatchProblem mp;
    mp.features.assign(ca.size(), std::vector<MatchFeatures>(cb.size()));
    mp.truth.assign(ca.size(), std::vector<bool>(cb.size(), false));
    for (size_t i = 0; i < ca.size(); ++i)
      for (size_t j = 0; j < cb.size(); ++j) mp.features[i][j] = match_features(ca[i], ba, g.sewn[pe.panel_a], cb[j], bb, g.sewn[pe.panel_b]);
    for (const Seam& g : gt) {
      if (std::minmax(g.panel_a, g.panel_b) != std::minmax(pe.panel_a, pe.panel_b)) continue;
      const Seam v = g.panel_a == pe.panel_a ? g : flip_sides(g);
      for (size_t i = 0; i < ca.size(); ++i)
        for (size_t j = 0; j < cb.size(); ++j)
          if (covered(ca[i], v.a, ba.length()) && covered(cb[j], v.b, bb.length())) mp.truth[i][j] = true;
    }
    out.push_back(std::move(mp));
  }
  return out;
}

}  // namespace seamnet
