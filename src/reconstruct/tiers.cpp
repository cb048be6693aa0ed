#include "seamnet/reconstruct/tiers.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "seamnet/reconstruct/reconstruct.h"

namespace seamnet {

namespace {

Vec2 mean_point(const Boundary& b, const BoundaryInterval& iv) {
  constexpr int kSamples = 16;
  Vec2 sum(0, 0);
  for (int k = 0; k <= kSamples; ++k) sum = sum + b.point_at(iv.start_cm + iv.length_cm * k / kSamples);
  return (1.0 / (kSamples + 1)) * sum;
}

// A panel read as a piece of a tier: its hem, its two sides and (a band) its top.
struct TierPiece {
  bool ok = false, band = false;
  BoundaryInterval hem, top;
  std::array<BoundaryInterval, 2> sides;
};

bool is_straight(const Boundary& b, const BoundaryInterval& iv) {
  const Vec2 a = b.point_at(iv.start_cm), c = b.point_at(iv.start_cm + iv.length_cm);
  return (c - a).norm() >= 0.999 * iv.length_cm;
}

TierPiece read_piece(const Boundary& b, std::vector<double> corners, double min_stretch_cm) {
  TierPiece out;
  std::sort(corners.begin(), corners.end());
  const size_t m = corners.size();
  if (m < 3) return out;
  std::vector<BoundaryInterval> st;
  for (size_t k = 0; k < m; ++k) {
    const double from = corners[k], to = k + 1 < m ? corners[k + 1] : corners[0] + b.length();
    st.push_back({from, to - from});
  }
  auto mean_y = [&](size_t k) { return mean_point(b, st[k]).y(); };
  if (m == 4) {
    // A band: two opposite stretches are its sides, straight and of one length. When both pairs
    // could be the sides (a rectangle), the sides are the pair whose middles lie level.
    auto sides_pair = [&](size_t k) {
      const BoundaryInterval &x = st[k], &y = st[k + 2];
      return is_straight(b, x) && is_straight(b, y) &&
             std::abs(x.length_cm - y.length_cm) <= 0.02 * std::max(x.length_cm, y.length_cm);
    };
    const bool first = sides_pair(0), second = sides_pair(1);
    if (first || second) {
      size_t across = first && !second ? 1 : 0;  // the pair of top and hem
      if (first && second) across = std::abs(mean_y(1) - mean_y(3)) > std::abs(mean_y(0) - mean_y(2)) ? 1 : 0;
      // The hem is the lower of the two where one lies clearly above the other (a quarter of the
      // box's height), else the longer (a band round most of a circle: its hem the outer arc).
      size_t hem = across, top = across + 2;
      double y_lo = std::numeric_limits<double>::infinity(), y_hi = -y_lo;
      for (const Vec2& p : b.sample_uniform(64)) {
        y_lo = std::min(y_lo, p.y());
        y_hi = std::max(y_hi, p.y());
      }
      const double dy = mean_y(hem) - mean_y(top);
      if (std::abs(dy) > 0.25 * (y_hi - y_lo) ? dy > 0 : st[hem].length_cm < st[top].length_cm) std::swap(hem, top);
      if (st[hem].length_cm >= min_stretch_cm && st[top].length_cm >= min_stretch_cm) {
        out.ok = out.band = true;
        out.hem = st[hem];
        out.top = st[top];
        out.sides = {st[(hem + 3) % 4], st[(hem + 1) % 4]};
        return out;
      }
    }
  }
  // Any other piece: the hem is its lowest stretch in the middle half of its box (it stands
  // upright), the sides the stretches before and after it, one on each side of the box.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec2& p : b.sample_uniform(64)) {
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
  }
  const double centre = 0.5 * (lo + hi), quarter = 0.25 * (hi - lo);
  auto side_of = [&](const BoundaryInterval& iv) {
    const double x = mean_point(b, iv).x();
    return x < centre - quarter ? -1 : x > centre + quarter ? 1 : 0;
  };
  size_t hem = m;
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < m; ++k) {
    if (st[k].length_cm < min_stretch_cm || side_of(st[k]) != 0) continue;
    const double y = mean_y(k);
    if (y < lowest) lowest = y, hem = k;
  }
  if (hem == m) return out;
  const BoundaryInterval before = st[(hem + m - 1) % m], after = st[(hem + 1) % m];
  if (side_of(before) * side_of(after) != -1) return out;
  out.ok = true;
  out.hem = st[hem];
  out.sides = {before, after};
  return out;
}

// The side of seam s on panel p (a first; a self seam counts once).
const BoundaryInterval* side_on(const Seam& s, int p, int* partner, const BoundaryInterval** other) {
  if (s.panel_a == p) {
    *partner = s.panel_b;
    *other = &s.b;
    return &s.a;
  }
  if (s.panel_b == p) {
    *partner = s.panel_a;
    *other = &s.a;
    return &s.b;
  }
  return nullptr;
}

constexpr double kNever = std::numeric_limits<double>::infinity();

struct Tube {
  std::array<int, 2> panels;
  double hem = 0, top = 0;  // summed lengths; top 0 unless both pieces are bands
  bool made = false;        // paired by shape: its sides are to be sewn too
};

}  // namespace

int stack_tiers(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                const std::vector<std::vector<double>>& corners, const std::vector<bool>& eligible,
                const std::vector<bool>& clockwise, const TierStackOptions& o) {
  const int n = static_cast<int>(boundaries.size());
  if (static_cast<int>(corners.size()) != n || static_cast<int>(eligible.size()) != n) return 0;
  std::vector<TierPiece> piece(static_cast<size_t>(n));
  int bands = 0;
  for (int p = 0; p < n; ++p)
    if (eligible[static_cast<size_t>(p)]) {
      piece[static_cast<size_t>(p)] = read_piece(boundaries[static_cast<size_t>(p)], corners[static_cast<size_t>(p)],
                                                  o.min_stretch_cm);
      bands += piece[static_cast<size_t>(p)].band;
    }
  if (bands < 2) return 0;  // no stack without two tiers (almost every garment)
  auto L = [&](int p) { return boundaries[static_cast<size_t>(p)].length(); };
  // Length of stretch J on panel p that seams with a partner satisfying `pred` cover.
  auto covered = [&](int p, const BoundaryInterval& j, auto pred) {
    double sum = 0;
    for (const Seam& s : seams) {
      int partner = -1;
      const BoundaryInterval* other = nullptr;
      const BoundaryInterval* mine = side_on(s, p, &partner, &other);
      if (mine == nullptr || partner == p) continue;
      if (pred(partner, *other)) sum += interval_overlap(*mine, j, L(p));
    }
    return sum;
  };
  // The panel each side of p is sewn to (most of it, by seams covering at least half), or −1.
  auto side_partner = [&](int p, const BoundaryInterval& side) {
    int best = -1;
    double most = 0.5 * side.length_cm;
    for (int q = 0; q < n; ++q) {
      if (q == p || !piece[static_cast<size_t>(q)].ok) continue;
      const double c = covered(p, side, [&](int partner, const BoundaryInterval&) { return partner == q; });
      if (c >= most) most = c, best = q;
    }
    return best;
  };
  std::vector<std::array<int, 2>> nb(static_cast<size_t>(n), {-1, -1});
  for (int p = 0; p < n; ++p)
    if (piece[static_cast<size_t>(p)].ok)
      for (int k = 0; k < 2; ++k)
        nb[static_cast<size_t>(p)][k] = side_partner(p, piece[static_cast<size_t>(p)].sides[k]);
  std::vector<Tube> tubes;
  std::vector<int> tube_of(static_cast<size_t>(n), -1);
  for (int p = 0; p < n; ++p) {
    const auto& a = nb[static_cast<size_t>(p)];
    const int q = a[0];
    if (q <= p || a[1] != q) continue;
    const auto& b = nb[static_cast<size_t>(q)];
    if (b[0] != p || b[1] != p) continue;
    const TierPiece &x = piece[static_cast<size_t>(p)], &y = piece[static_cast<size_t>(q)];
    Tube t{{p, q}, x.hem.length_cm + y.hem.length_cm, x.band && y.band ? x.top.length_cm + y.top.length_cm : 0.0};
    tube_of[static_cast<size_t>(p)] = tube_of[static_cast<size_t>(q)] = static_cast<int>(tubes.size());
    tubes.push_back(t);
  }
  // Bands in no tube (the maps missed their sides, or sewed them to pieces sewn elsewhere):
  // paired by shape, the two with sides of one length and the most alike top and hem lengths
  // (within `max_pair_mismatch`), unless a third piece holds either.
  {
    // How unlike two bands are (summed |log| of their top and hem ratios), infinity unless their
    // sides are of one length and both ratios within max_pair_mismatch.
    const double limit = std::log(o.max_pair_mismatch);
    auto unlike = [&](int p, int q) {
      const TierPiece &x = piece[static_cast<size_t>(p)], &y = piece[static_cast<size_t>(q)];
      const double sx = x.sides[0].length_cm, sy = y.sides[0].length_cm;
      if (!x.band || !y.band || std::abs(sx - sy) > 0.02 * std::max(sx, sy)) return kNever;
      const double dt = std::abs(std::log(x.top.length_cm / y.top.length_cm));
      const double dh = std::abs(std::log(x.hem.length_cm / y.hem.length_cm));
      return dt <= limit && dh <= limit ? dt + dh : kNever;
    };
    std::vector<int> loose;
    for (int p = 0; p < n; ++p)
      if (piece[static_cast<size_t>(p)].band && tube_of[static_cast<size_t>(p)] < 0) loose.push_back(p);
    // Whether every side of p that is held, sewn to a piece whose side is sewn back to p, is held
    // by q (a ring of gores, or a skirt's side panel between its front and back, holds them apart).
    auto held_only_by = [&](int p, int q) {
      for (int r : nb[static_cast<size_t>(p)])
        if (r >= 0 && r != q && (nb[static_cast<size_t>(r)][0] == p || nb[static_cast<size_t>(r)][1] == p))
          return false;
      return true;
    };
    std::vector<std::tuple<double, int, int>> pairs;
    for (size_t i = 0; i < loose.size(); ++i)
      for (size_t j = i + 1; j < loose.size(); ++j) {
        const int p = loose[i], q = loose[j];
        if (!held_only_by(p, q) || !held_only_by(q, p)) continue;
        const double c = unlike(p, q);
        if (c == kNever) continue;
        // A tier goes round the body: its top is longer than its depth (two narrow side panels
        // left unsewn are no tier).
        const TierPiece &x = piece[static_cast<size_t>(p)], &y = piece[static_cast<size_t>(q)];
        if (x.top.length_cm + y.top.length_cm < x.sides[0].length_cm) continue;
        // Only a clear pair: no third band as much like either (gores of one ring are alike).
        bool clear = true;
        for (int r = 0; r < n && clear; ++r)
          if (r != p && r != q && eligible[static_cast<size_t>(r)])
            clear = unlike(p, r) > c + 0.01 && unlike(q, r) > c + 0.01;
        if (clear) pairs.emplace_back(c, p, q);
      }
    std::sort(pairs.begin(), pairs.end());
    for (const auto& [cost, p, q] : pairs) {
      if (tube_of[static_cast<size_t>(p)] >= 0 || tube_of[static_cast<size_t>(q)] >= 0) continue;
      const TierPiece &x = piece[static_cast<size_t>(p)], &y = piece[static_cast<size_t>(q)];
      Tube t{{p, q}, x.hem.length_cm + y.hem.length_cm, x.top.length_cm + y.top.length_cm, true};
      tube_of[static_cast<size_t>(p)] = tube_of[static_cast<size_t>(q)] = static_cast<int>(tubes.size());
      tubes.push_back(t);
    }
  }
  const int T = static_cast<int>(tubes.size());
  if (std::getenv("SEAMNET_DEBUG_TIERS")) {
    for (int p = 0; p < n; ++p)
      std::fprintf(stderr, "tiers: panel_%d eligible %d ok %d band %d corners %zu nb %d %d\n", p,
                   static_cast<int>(eligible[p]), static_cast<int>(piece[p].ok), static_cast<int>(piece[p].band),
                   corners[p].size(), nb[p][0], nb[p][1]);
    for (const Tube& t : tubes)
      std::fprintf(stderr, "tiers: tube %d %d hem %.1f top %.1f\n", t.panels[0], t.panels[1], t.hem, t.top);
  }
  if (T < 2) return 0;
  // Tops sewn mostly to panels that are not eligible stay where they are (and take no hem).
  auto top_share = [&](const Tube& t, auto pred) {
    double c = 0;
    for (int p : t.panels) c += covered(p, piece[static_cast<size_t>(p)].top, pred);
    return c / t.top;
  };
  std::vector<std::tuple<double, int, int>> candidates;  // (ratio, lower, upper)
  for (int l = 0; l < T; ++l) {
    if (tubes[static_cast<size_t>(l)].top <= 0) continue;
    const double anchored = top_share(tubes[static_cast<size_t>(l)], [&](int partner, const BoundaryInterval&) {
      return !eligible[static_cast<size_t>(partner)];
    });
    if (anchored >= o.sewn_share) continue;
    for (int u = 0; u < T; ++u) {
      if (u == l) continue;
      const double r = tubes[static_cast<size_t>(l)].top / tubes[static_cast<size_t>(u)].hem;
      if (r >= o.min_ruffle && r <= o.max_ruffle) candidates.emplace_back(r, l, u);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<int> above(static_cast<size_t>(T), -1);
  std::vector<bool> hem_taken(static_cast<size_t>(T), false);
  for (const auto& [r, l, u] : candidates) {
    if (above[static_cast<size_t>(l)] >= 0 || hem_taken[static_cast<size_t>(u)]) continue;
    above[static_cast<size_t>(l)] = u;
    hem_taken[static_cast<size_t>(u)] = true;
  }
  // Which pairs to re-sew.
  std::vector<std::pair<int, int>> resew;  // (lower, upper)
  for (int l = 0; l < T; ++l) {
    const int u = above[static_cast<size_t>(l)];
    if (u < 0) continue;
    const Tube &lo = tubes[static_cast<size_t>(l)], &up = tubes[static_cast<size_t>(u)];
    auto on_hem_of = [&](const Tube& t) {
      return [&, tube = &t](int partner, const BoundaryInterval& other) {
        for (int p : tube->panels)
          if (partner == p && interval_overlap(other, piece[static_cast<size_t>(p)].hem, L(p)) >= 0.5 * other.length_cm)
            return true;
        return false;
      };
    };
    if (top_share(lo, on_hem_of(up)) >= o.sewn_share) continue;  // already so
    // The lower tube's hem sewn to the upper tube away from its hem: it is above it, not below (a
    // waistband on a skirt that narrows to its hem). Hem to hem is a misreading.
    double c = 0;
    for (int p : lo.panels)
      c += covered(p, piece[static_cast<size_t>(p)].hem, [&](int partner, const BoundaryInterval& other) {
        for (int q : up.panels)
          if (partner == q)
            return interval_overlap(other, piece[static_cast<size_t>(q)].hem, L(q)) < 0.5 * other.length_cm;
        return false;
      });
    if (c >= (1 - o.sewn_share) * lo.hem) continue;
    resew.emplace_back(l, u);
  }
  if (std::getenv("SEAMNET_DEBUG_TIERS")) {
    for (int l = 0; l < T; ++l) std::fprintf(stderr, "tiers: tube %d above %d\n", l, above[l]);
    for (const auto& [l, u] : resew) std::fprintf(stderr, "tiers: resew %d under %d\n", l, u);
  }
  if (resew.empty()) return 0;
  // Free the stretches: hems of the upper tubes, tops of the lower.
  std::vector<std::vector<BoundaryInterval>> freed(static_cast<size_t>(n));
  std::vector<bool> sew_sides(static_cast<size_t>(T), false);
  for (const auto& [l, u] : resew) {
    for (int p : tubes[static_cast<size_t>(u)].panels)
      freed[static_cast<size_t>(p)].push_back(piece[static_cast<size_t>(p)].hem);
    for (int p : tubes[static_cast<size_t>(l)].panels)
      freed[static_cast<size_t>(p)].push_back(piece[static_cast<size_t>(p)].top);
    for (int t : {l, u}) sew_sides[static_cast<size_t>(t)] = tubes[static_cast<size_t>(t)].made;
  }
  for (int t = 0; t < T; ++t)
    if (sew_sides[static_cast<size_t>(t)])
      for (int p : tubes[static_cast<size_t>(t)].panels)
        for (const BoundaryInterval& side : piece[static_cast<size_t>(p)].sides)
          freed[static_cast<size_t>(p)].push_back(side);
  std::vector<Seam> kept;
  for (Seam s : seams) {
    bool keep = true;
    for (int side = 0; side < 2 && keep; ++side) {
      const int p = side == 0 ? s.panel_a : s.panel_b;
      for (const BoundaryInterval& j : freed[static_cast<size_t>(p)]) {
        const BoundaryInterval& mine = side == 0 ? s.a : s.b;
        const double ov = interval_overlap(mine, j, L(p));
        if (ov <= 1e-9) continue;
        if (ov > o.trim_share * mine.length_cm) {
          keep = false;
          break;
        }
        if (side == 0) {
          keep = trim_side_a(s, j, boundaries, o.min_stretch_cm);
        } else {
          Seam f = flip_sides(s);
          keep = trim_side_a(f, j, boundaries, o.min_stretch_cm);
          if (keep) s = flip_sides(f);
        }
        if (!keep) break;
      }
    }
    if (keep) kept.push_back(std::move(s));
  }
  // Sew each lower piece's top to an upper piece's hem.
  // Whether the stretch runs towards +x: its last third lies right of its first (a hem round
  // most of a circle starts and ends near its top).
  auto x_dir = [&](int p, const BoundaryInterval& iv) {
    const Boundary& b = boundaries[static_cast<size_t>(p)];
    double first = 0, last = 0;
    for (int k = 0; k <= 8; ++k) {
      first += b.point_at(iv.start_cm + iv.length_cm * k / 24.0).x();
      last += b.point_at(iv.start_cm + iv.length_cm * (1.0 - k / 24.0)).x();
    }
    return last > first;
  };
  const bool loops = static_cast<int>(clockwise.size()) == n;
  for (const auto& [l, u] : resew) {
    const Tube &lo = tubes[static_cast<size_t>(l)], &up = tubes[static_cast<size_t>(u)];
    auto share_cost = [&](int a, int b) {
      return std::abs(piece[static_cast<size_t>(a)].hem.length_cm / up.hem -
                      piece[static_cast<size_t>(b)].top.length_cm / lo.top);
    };
    bool swap = share_cost(up.panels[0], lo.panels[1]) + share_cost(up.panels[1], lo.panels[0]) <
                share_cost(up.panels[0], lo.panels[0]) + share_cost(up.panels[1], lo.panels[1]);
    if (loops) {
      auto same = [&](int a, int b) { return clockwise[static_cast<size_t>(a)] == clockwise[static_cast<size_t>(b)]; };
      const int straight = same(up.panels[0], lo.panels[0]) + same(up.panels[1], lo.panels[1]);
      const int crossed = same(up.panels[0], lo.panels[1]) + same(up.panels[1], lo.panels[0]);
      if (straight == 2 && crossed == 0) swap = false;
      if (crossed == 2 && straight == 0) swap = true;
    }
    for (int k = 0; k < 2; ++k) {
      const int a = up.panels[static_cast<size_t>(k)], b = lo.panels[static_cast<size_t>(swap ? 1 - k : k)];
      Seam s;
      s.panel_a = a;
      s.a = piece[static_cast<size_t>(a)].hem;
      s.panel_b = b;
      s.b = piece[static_cast<size_t>(b)].top;
      // Left end meets left end: start meets start when both run the same way across, unless
      // one of the two is drawn mirrored (its loop runs the other way).
      const bool mirrored = loops && clockwise[static_cast<size_t>(a)] != clockwise[static_cast<size_t>(b)];
      s.reversed = (x_dir(a, s.a) != x_dir(b, s.b)) != mirrored;
      s.type = SeamType::kOneToOneSingle;
      s.confidence = o.confidence;
      kept.push_back(std::move(s));
    }
  }
  // The sides of tubes paired by shape: the low-x side of one piece meets the high-x side of the
  // other, as in a ring laid out flat (low to low when one of them is drawn mirrored), top to top.
  for (int t = 0; t < T; ++t) {
    if (!sew_sides[static_cast<size_t>(t)]) continue;
    const auto [p, q] = tubes[static_cast<size_t>(t)].panels;
    // Index (0: before the hem, its top at its start; 1: after it, its top at its end) of the
    // side with the lower mean x.
    auto low_side = [&](int x) {
      const Boundary& b = boundaries[static_cast<size_t>(x)];
      const auto& sd = piece[static_cast<size_t>(x)].sides;
      return mean_point(b, sd[0]).x() <= mean_point(b, sd[1]).x() ? 0 : 1;
    };
    const bool mirrored = loops && clockwise[static_cast<size_t>(p)] != clockwise[static_cast<size_t>(q)];
    const int lp = low_side(p), lq = low_side(q);
    for (int k = 0; k < 2; ++k) {
      const int sp = k == 0 ? lp : 1 - lp;                       // p's low side, then its high side
      const int sq = mirrored ? (k == 0 ? lq : 1 - lq) : (k == 0 ? 1 - lq : lq);
      Seam s;
      s.panel_a = p;
      s.a = piece[static_cast<size_t>(p)].sides[static_cast<size_t>(sp)];
      s.panel_b = q;
      s.b = piece[static_cast<size_t>(q)].sides[static_cast<size_t>(sq)];
      s.reversed = sp != sq;  // top meets top
      s.type = SeamType::kOneToOneSingle;
      s.confidence = o.confidence;
      kept.push_back(std::move(s));
    }
  }
  seams = std::move(kept);
  return static_cast<int>(resew.size());
}

}  // namespace seamnet
