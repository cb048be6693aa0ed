#include "seamnet/reconstruct/insert.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace seamnet {

namespace {

// Mean x and the y of both ends of a stretch of the loop.
struct StretchShape {
  double mean_x = 0, start_y = 0, end_y = 0;
};

StretchShape shape_of(const Boundary& b, const BoundaryInterval& iv) {
  StretchShape s;
  constexpr int kSamples = 16;
  for (int k = 0; k <= kSamples; ++k) s.mean_x += b.point_at(iv.start_cm + iv.length_cm * k / kSamples).x();
  s.mean_x /= kSamples + 1;
  s.start_y = b.point_at(iv.start_cm).y();
  s.end_y = b.point_at(iv.start_cm + iv.length_cm).y();
  return s;
}

// −1: on the low-x side of the panel's box, +1: the high-x side, 0: neither (within the middle half).
int side_of(const Boundary& b, double mean_x) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec2& p : b.sample_uniform(64)) {
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
  }
  const double centre = 0.5 * (lo + hi), quarter = 0.25 * (hi - lo);
  if (mean_x < centre - quarter) return -1;
  if (mean_x > centre + quarter) return 1;
  return 0;
}

bool near(double x, double y, double tolerance) { return std::abs(x - y) <= tolerance * std::max(x, y); }

double area_of(const Boundary& b) {
  const std::vector<Vec2> p = b.sample_uniform(256);
  double twice = 0;
  for (size_t i = 0; i < p.size(); ++i) twice += cross(p[i], p[(i + 1) % p.size()]);
  return std::abs(0.5 * twice);
}

}  // namespace

int insert_unsewn_panels(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                         const std::vector<std::vector<double>>& corners, const std::vector<bool>& eligible,
                         const InsertOptions& o) {
  const size_t n = boundaries.size();
  if (corners.size() != n || eligible.size() != n) return 0;
  std::vector<bool> sewn(n, false);
  for (const Seam& s : seams) {
    if (s.panel_a >= 0 && static_cast<size_t>(s.panel_a) < n) sewn[static_cast<size_t>(s.panel_a)] = true;
    if (s.panel_b >= 0 && static_cast<size_t>(s.panel_b) < n) sewn[static_cast<size_t>(s.panel_b)] = true;
  }
  size_t loose = 0;  // unsewn eligible panels: nothing to do for fewer than two (almost every garment)
  for (size_t i = 0; i < n; ++i) loose += !sewn[i] && eligible[i];
  if (loose < 2) return 0;
  std::vector<double> area(n);
  for (size_t i = 0; i < n; ++i) area[i] = area_of(boundaries[i]);
  auto copies = [&](size_t i, size_t j) {
    return near(boundaries[i].length(), boundaries[j].length(), o.tolerance) && near(area[i], area[j], o.tolerance);
  };
  // X's stretches between consecutive corners, with the side of its box they lie on.
  struct Stretch {
    BoundaryInterval iv;
    int side;
  };
  auto stretches_of = [&](size_t x) {
    std::vector<Stretch> out;
    const Boundary& bx = boundaries[x];
    std::vector<double> c = corners[x];
    std::sort(c.begin(), c.end());
    for (size_t k = 0; k < c.size(); ++k) {
      const double from = c[k], to = k + 1 < c.size() ? c[k + 1] : c[0] + bx.length();
      if (to - from < o.min_side_cm) continue;
      const BoundaryInterval iv{from, to - from};
      out.push_back({iv, side_of(bx, shape_of(bx, iv).mean_x)});
    }
    return out;
  };
  // How well X's low-x and high-x stretches fit seam S: the worst relative mismatch of the four
  // lengths, or infinity; `lo`, `hi` the stretches.
  constexpr double kNone = std::numeric_limits<double>::infinity();
  auto fit = [&](const std::vector<Stretch>& st, const Seam& s, size_t& lo, size_t& hi) {
    double best = kNone;
    const double la = s.a.length_cm, lb = s.b.length_cm;
    if (s.knots.size() != 2 || la < o.min_side_cm || lb < o.min_side_cm || !near(la, lb, o.tolerance)) return best;
    const double length = 0.5 * (la + lb);
    for (size_t i = 0; i < st.size(); ++i) {
      if (st[i].side != -1 || !near(st[i].iv.length_cm, length, o.tolerance)) continue;
      for (size_t j = 0; j < st.size(); ++j) {
        if (st[j].side != 1 || !near(st[j].iv.length_cm, length, o.tolerance)) continue;
        const double m = std::max({std::abs(la - lb), std::abs(st[i].iv.length_cm - length),
                                   std::abs(st[j].iv.length_cm - length)}) / length;
        if (m < best) best = m, lo = i, hi = j;
      }
    }
    return best;
  };
  // The seams between each two panels: only a two-panel tube (sewn to each other exactly twice)
  // makes room for side panels, one in each of its seams; a ring of gores, or a tier of two
  // pieces beside a piece of the next tier, does not.
  std::map<std::pair<int, int>, std::vector<size_t>> between;
  for (size_t k = 0; k < seams.size(); ++k) {
    const Seam& s = seams[k];
    if (s.panel_a == s.panel_b || s.panel_a < 0 || s.panel_b < 0 || static_cast<size_t>(s.panel_a) >= n ||
        static_cast<size_t>(s.panel_b) >= n)
      continue;
    between[std::minmax(s.panel_a, s.panel_b)].push_back(k);
  }
  std::vector<bool> taken(seams.size(), false);
  std::vector<Seam> added;
  int count = 0;
  auto sew = [&](int panel, const BoundaryInterval& side, size_t x, const BoundaryInterval& into, double confidence) {
    Seam t;
    t.panel_a = panel;
    t.a = side;
    t.panel_b = static_cast<int>(x);
    t.b = into;
    const StretchShape u = shape_of(boundaries[static_cast<size_t>(panel)], side), v = shape_of(boundaries[x], into);
    // Top meets top: start meets end when one side runs down and the other up.
    t.reversed = (u.start_y > u.end_y) != (v.start_y > v.end_y);
    t.type = SeamType::kOneToOneSingle;
    t.confidence = confidence;
    return t;
  };
  for (size_t x1 = 0; x1 < n; ++x1) {
    if (sewn[x1] || !eligible[x1] || corners[x1].size() < 3) continue;
    // Its partner: another unsewn eligible panel, a copy of it (the other side panel).
    size_t x2 = x1 + 1;
    while (x2 < n && (sewn[x2] || !eligible[x2] || corners[x2].size() < 3 || !copies(x1, x2))) ++x2;
    if (x2 >= n) continue;
    const std::vector<Stretch> st1 = stretches_of(x1), st2 = stretches_of(x2);
    // The tube both fit best.
    const std::vector<size_t>* best_tube = nullptr;
    double best = kNone;
    for (const auto& [key, ks] : between) {
      if (ks.size() != 2 || taken[ks[0]] || taken[ks[1]]) continue;
      const size_t p = static_cast<size_t>(key.first), q = static_cast<size_t>(key.second);
      if (!eligible[p] || !eligible[q] || copies(x1, p) || copies(x1, q)) continue;
      size_t lo, hi;
      const double m = std::max(fit(st1, seams[ks[0]], lo, hi), fit(st2, seams[ks[1]], lo, hi));
      if (m < best) best = m, best_tube = &ks;
    }
    if (best_tube == nullptr) continue;
    std::vector<Seam> made;
    for (int side = 0; side < 2; ++side) {
      const size_t k = (*best_tube)[static_cast<size_t>(side)], x = side == 0 ? x1 : x2;
      const std::vector<Stretch>& st = side == 0 ? st1 : st2;
      const Seam& s = seams[k];
      size_t lo = 0, hi = 0;
      fit(st, s, lo, hi);
      const Boundary& bp = boundaries[static_cast<size_t>(s.panel_a)];
      const int p_side = side_of(bp, shape_of(bp, s.a).mean_x);
      if (p_side == 0) break;
      // The low-x side of one panel meets the high-x side of its neighbour.
      made.push_back(sew(s.panel_a, s.a, x, p_side < 0 ? st[hi].iv : st[lo].iv, s.confidence));
      made.push_back(sew(s.panel_b, s.b, x, p_side < 0 ? st[lo].iv : st[hi].iv, s.confidence));
    }
    if (made.size() != 4) continue;
    for (size_t k : *best_tube) taken[k] = true;
    for (Seam& t : made) added.push_back(std::move(t));
    sewn[x1] = sewn[x2] = true;
    count += 2;
  }
  if (count == 0) return 0;
  std::vector<Seam> out;
  for (size_t k = 0; k < seams.size(); ++k)
    if (!taken[k]) out.push_back(std::move(seams[k]));
  for (Seam& t : added) out.push_back(std::move(t));
  seams = std::move(out);
  return count;
}

}  // namespace seamnet
