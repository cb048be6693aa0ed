#include "seamnet/seams/seam.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "seamnet/core/error.h"

namespace seamnet {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool same_position(const Boundary& b, double x, double y, double tol) {
  double d = b.wrap(x - y);
  return d < tol || b.length() - d < tol;
}

// Swaps the roles of A and B. Knot coordinates swap; for a reversed seam both are measured from
// the other end afterwards (B was read backwards), so (u_a, u_b) becomes (1 − u_b, 1 − u_a).
Seam flipped(const Seam& s) { return flip_sides(s); }

}  // namespace

std::vector<std::pair<double, double>> knots_from_a_end(const std::vector<std::pair<double, double>>& knots) {
  std::vector<std::pair<double, double>> out;
  for (auto it = knots.rbegin(); it != knots.rend(); ++it) out.emplace_back(1.0 - it->first, 1.0 - it->second);
  return out;
}

Seam flip_sides(const Seam& s) {
  Seam f = s;
  std::swap(f.panel_a, f.panel_b);
  std::swap(f.a, f.b);
  f.knots.clear();
  if (s.reversed) {
    for (auto it = s.knots.rbegin(); it != s.knots.rend(); ++it) f.knots.emplace_back(1.0 - it->second, 1.0 - it->first);
  } else {
    for (const auto& k : s.knots) f.knots.emplace_back(k.second, k.first);
  }
  return f;
}

namespace {

// Tries to append `next` after `cur` (cur's A end meets next's A start and B continues the same
// way). Returns true and updates cur on success.
bool try_merge(Seam& cur, const Seam& next, const std::vector<Boundary>& bs, const SeamOptions& opt) {
  if (cur.panel_a != next.panel_a || cur.panel_b != next.panel_b || cur.reversed != next.reversed) return false;
  const Boundary& ba = bs[cur.panel_a];
  const Boundary& bb = bs[cur.panel_b];
  if (!same_position(ba, cur.a.end_cm(ba.length()), next.a.start_cm, opt.touch_tol_cm)) return false;
  bool b_ok = cur.reversed ? same_position(bb, next.b.end_cm(bb.length()), cur.b.start_cm, opt.touch_tol_cm)
                           : same_position(bb, cur.b.end_cm(bb.length()), next.b.start_cm, opt.touch_tol_cm);
  if (!b_ok) return false;
  double la = cur.a.length_cm + next.a.length_cm, lb = cur.b.length_cm + next.b.length_cm;
  if (la > ba.length() + opt.touch_tol_cm || lb > bb.length() + opt.touch_tol_cm) return false;
  if (cur.panel_a == cur.panel_b) {
    // A self-stitch must not grow into itself: the two sides stay disjoint.
    if (la + lb > ba.length() + opt.touch_tol_cm) return false;
  }
  // Knots: rescale both pieces into the merged fractions.
  std::vector<std::pair<double, double>> knots;
  for (const auto& k : cur.knots)
    knots.emplace_back(k.first * cur.a.length_cm / la, k.second * cur.b.length_cm / lb);
  for (size_t i = 1; i < next.knots.size(); ++i)
    knots.emplace_back((cur.a.length_cm + next.knots[i].first * next.a.length_cm) / la,
                       (cur.b.length_cm + next.knots[i].second * next.b.length_cm) / lb);
  cur.knots = knots;
  if (cur.reversed) cur.b.start_cm = next.b.start_cm;
  cur.a.length_cm = la;
  cur.b.length_cm = lb;
  cur.stitches.insert(cur.stitches.end(), next.stitches.begin(), next.stitches.end());
  return true;
}

double turn_angle_deg(const Boundary& b, double s) {
  // Tangent just before and just after position s.
  double eps = std::min(1e-4, 1e-6 * b.length());
  Vec2 t0 = b.tangent_at(s - eps), t1 = b.tangent_at(s + eps);
  double c = std::clamp(t0.dot(t1), -1.0, 1.0);
  return std::acos(c) * 180.0 / kPi;
}

}  // namespace

double BoundaryInterval::end_cm(double loop_length) const {
  double e = std::fmod(start_cm + length_cm, loop_length);
  return e < 0 ? e + loop_length : e;
}

const char* seam_type_name(SeamType type) {
  switch (type) {
    case SeamType::kSelf: return "self-stitch";
    case SeamType::kOneToOneSingle: return "one-to-one single";
    case SeamType::kOneToOneMultiple: return "one-to-one multiple";
    case SeamType::kManyToOne: return "many-to-one";
    case SeamType::kManyToMany: return "many-to-many";
  }
  return "?";
}

double Seam::along_knots(double u, bool inverse) const {
  u = std::clamp(u, 0.0, 1.0);
  auto in = [&](size_t i) { return inverse ? knots[i].second : knots[i].first; };
  auto to = [&](size_t i) { return inverse ? knots[i].first : knots[i].second; };
  for (size_t i = 1; i < knots.size(); ++i)
    if (u <= in(i) || i + 1 == knots.size()) {
      const double d = in(i) - in(i - 1);
      return to(i - 1) + (d > 0 ? (u - in(i - 1)) / d : 0.0) * (to(i) - to(i - 1));
    }
  return to(knots.size() - 1);
}

double Seam::partner_position(double u, const Boundary& boundary_b) const {
  const double ub = along_knots(u);
  double along = reversed ? (1.0 - ub) * b.length_cm : ub * b.length_cm;
  return boundary_b.wrap(b.start_cm + along);
}

double Seam::gathering() const {
  double lo = std::min(a.length_cm, b.length_cm), hi = std::max(a.length_cm, b.length_cm);
  return lo > 0 ? hi / lo : 0.0;
}

bool interval_covers(const BoundaryInterval& x, double s, double L, double tol) {
  double d = std::fmod(s - x.start_cm, L);
  if (d < 0) d += L;
  if (d <= x.length_cm + tol) return true;
  return L - d <= tol;  // just before the start
}

double sewn_length(const std::vector<Seam>& seams, int panel, const BoundaryInterval& x, double loop_length) {
  double sewn = 0;
  for (const Seam& s : seams) {
    if (s.panel_a == panel) sewn += interval_overlap(x, s.a, loop_length);
    if (s.panel_b == panel) sewn += interval_overlap(x, s.b, loop_length);
  }
  return sewn;
}

double interval_overlap(const BoundaryInterval& x, const BoundaryInterval& y, double L) {
  // Unroll each interval into at most two pieces of [0, L) and intersect piecewise.
  auto pieces = [L](const BoundaryInterval& iv) {
    std::vector<std::pair<double, double>> out;
    double a = std::fmod(iv.start_cm, L);
    if (a < 0) a += L;
    double len = std::min(iv.length_cm, L);
    if (a + len <= L) out.emplace_back(a, a + len);
    else {
      out.emplace_back(a, L);
      out.emplace_back(0, a + len - L);
    }
    return out;
  };
  double sum = 0;
  for (auto [a0, a1] : pieces(x))
    for (auto [b0, b1] : pieces(y)) sum += std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
  return sum;
}

bool seam_partner(const Seam& seam, int panel, double s, const std::vector<Boundary>& bs, int* partner_panel,
                  double* partner_position) {
  for (int side = 0; side < 2; ++side) {
    const Seam& v = side == 0 ? seam : flip_sides(seam);
    if (v.panel_a != panel) continue;
    const Boundary& b = bs[v.panel_a];
    if (!interval_covers(v.a, s, b.length(), 1e-9)) continue;
    double d = b.forward_distance(v.a.start_cm, s);
    if (d > v.a.length_cm) d = 0;  // the tolerance band just before the start
    double u = v.a.length_cm > 0 ? d / v.a.length_cm : 0.0;
    *partner_panel = v.panel_b;
    *partner_position = v.partner_position(u, bs[v.panel_b]);
    return true;
  }
  return false;
}

std::vector<Boundary> make_boundaries(const Pattern& pattern) {
  std::vector<Boundary> out;
  out.reserve(pattern.panels.size());
  for (const Panel& p : pattern.panels) out.emplace_back(p);
  return out;
}

std::vector<Seam> seams_from_stitches(const Pattern& pattern, const std::vector<Boundary>& bs,
                                      const SeamOptions& options) {
  SEAMNET_CHECK(bs.size() == pattern.panels.size(), "one boundary per panel expected");
  std::vector<Seam> seams;
  for (size_t i = 0; i < pattern.stitches.size(); ++i) {
    const Stitch& st = pattern.stitches[i];
    Seam s;
    s.panel_a = st.a.panel;
    s.panel_b = st.b.panel;
    const Boundary& ba = bs[s.panel_a];
    const Boundary& bb = bs[s.panel_b];
    s.a = {ba.edge_start(st.a.edge), ba.edge_length(st.a.edge)};
    s.b = {bb.edge_start(st.b.edge), bb.edge_length(st.b.edge)};
    s.reversed = !st.right_wrong;
    s.stitches = {static_cast<int>(i)};
    // A canonical side order (lower panel index first) so that merging sees matching pairs.
    if (s.panel_a > s.panel_b) s = flipped(s);
    seams.push_back(s);
  }
  // Merge until nothing changes: O(n²) per pass over a garment's few dozen seams.
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t i = 0; i < seams.size() && !changed; ++i) {
      for (size_t j = 0; j < seams.size() && !changed; ++j) {
        if (i == j) continue;
        for (int variant = 0; variant < 2 && !changed; ++variant) {
          Seam next = variant == 0 ? seams[j] : flipped(seams[j]);
          if (variant == 1 && seams[j].panel_a != seams[j].panel_b) continue;
          Seam cur = seams[i];
          if (try_merge(cur, next, bs, options)) {
            seams[i] = cur;
            seams.erase(seams.begin() + static_cast<long>(j));
            changed = true;
          }
        }
      }
    }
  }
  classify_seams(seams, pattern, bs, options);
  return seams;
}

void classify_seams(std::vector<Seam>& seams, const Pattern& pattern, const std::vector<Boundary>& bs,
                    const SeamOptions& options) {
  (void)pattern;
  // Sides on each panel: (seam, side 0 = A / 1 = B).
  struct Side {
    int seam, side;
    double start, end;
    int partner;
  };
  std::map<int, std::vector<Side>> by_panel;
  for (size_t i = 0; i < seams.size(); ++i) {
    const Seam& s = seams[i];
    by_panel[s.panel_a].push_back({static_cast<int>(i), 0, s.a.start_cm, s.a.end_cm(bs[s.panel_a].length()), s.panel_b});
    by_panel[s.panel_b].push_back({static_cast<int>(i), 1, s.b.start_cm, s.b.end_cm(bs[s.panel_b].length()), s.panel_a});
  }
  std::vector<std::array<bool, 2>> multi(seams.size(), {false, false});
  for (auto& [panel, sides] : by_panel) {
    const Boundary& b = bs[panel];
    const int n = static_cast<int>(sides.size());
    // Union-find over sides that touch smoothly.
    std::vector<int> parent(n);
    for (int i = 0; i < n; ++i) parent[i] = i;
    auto find = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        if (same_position(b, sides[i].end, sides[j].start, options.touch_tol_cm) &&
            turn_angle_deg(b, sides[i].end) < options.smooth_turn_deg)
          parent[find(i)] = find(j);
      }
    std::map<int, std::set<int>> partners;
    for (int i = 0; i < n; ++i) partners[find(i)].insert(sides[i].partner);
    for (int i = 0; i < n; ++i)
      if (partners[find(i)].size() >= 2) multi[sides[i].seam][sides[i].side] = true;
  }
  std::map<std::pair<int, int>, int> pair_count;
  for (const Seam& s : seams)
    if (s.panel_a != s.panel_b) ++pair_count[{std::min(s.panel_a, s.panel_b), std::max(s.panel_a, s.panel_b)}];
  for (size_t i = 0; i < seams.size(); ++i) {
    Seam& s = seams[i];
    if (s.panel_a == s.panel_b) s.type = SeamType::kSelf;
    else if (multi[i][0] && multi[i][1]) s.type = SeamType::kManyToMany;
    else if (multi[i][0] || multi[i][1]) s.type = SeamType::kManyToOne;
    else if (pair_count[{std::min(s.panel_a, s.panel_b), std::max(s.panel_a, s.panel_b)}] >= 2)
      s.type = SeamType::kOneToOneMultiple;
    else s.type = SeamType::kOneToOneSingle;
  }
}

std::pair<double, double> stitch_end_distances_3d(const Pattern& pattern, const Stitch& st) {
  const Panel& pa = pattern.panels.at(st.a.panel);
  const Panel& pb = pattern.panels.at(st.b.panel);
  const Curve& ca = pa.edges.at(st.a.edge).curve;
  const Curve& cb = pb.edges.at(st.b.edge).curve;
  Vec3 a0 = pa.to_3d(ca.start()), a1 = pa.to_3d(ca.end());
  Vec3 b0 = pb.to_3d(cb.start()), b1 = pb.to_3d(cb.end());
  double cross_pairing = (a0 - b1).norm() + (a1 - b0).norm();
  double straight_pairing = (a0 - b0).norm() + (a1 - b1).norm();
  return st.right_wrong ? std::make_pair(straight_pairing, cross_pairing)
                        : std::make_pair(cross_pairing, straight_pairing);
}

}  // namespace seamnet
