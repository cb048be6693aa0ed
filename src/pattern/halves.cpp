#include "seamnet/pattern/halves.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "seamnet/core/error.h"
#include "seamnet/geometry/boundary.h"
#include "seamnet/pattern/labels.h"

namespace seamnet {
namespace {

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

struct Crossing {
  int edge = 0;
  double t = 0;
};

// Where the loop crosses x = c, in loop order. A point on the axis counts as right of it, so a
// vertex on the axis is one crossing, not two.
std::vector<Crossing> axis_crossings(const Panel& panel, double c) {
  constexpr int kSamples = 32;
  std::vector<Crossing> out;
  for (size_t k = 0; k < panel.edges.size(); ++k) {
    const Curve& curve = panel.edges[k].curve;
    auto right = [&](double t) { return curve.point(t).x() >= c; };
    for (int i = 0; i < kSamples; ++i) {
      double lo = static_cast<double>(i) / kSamples, hi = static_cast<double>(i + 1) / kSamples;
      const bool side = right(lo);
      if (right(hi) == side) continue;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (right(mid) == side ? lo : hi) = mid;
      }
      out.push_back({static_cast<int>(k), hi});
    }
  }
  return out;
}

// Curve restricted to [t0, t1] ⊆ [0, 1].
Curve sub_curve(const Curve& c, double t0, double t1) {
  Curve right = t0 > 0 ? c.split(t0).second : c;
  if (t1 >= 1) return right;
  const double u = (t1 - t0) / (1 - t0);
  return right.split(u).first;
}

// The loop from crossing `from` to crossing `to` (forward), then the cut back to `from`.
Panel half_panel(const Panel& whole, const Crossing& from, const Crossing& to, const std::string& name) {
  constexpr double kTiny = 1e-9;
  const int e = static_cast<int>(whole.edges.size());
  std::vector<Curve> pieces;
  auto add = [&](const Curve& c) {
    if (c.length() > kTiny) pieces.push_back(c);
  };
  if (from.edge == to.edge && from.t < to.t) {
    add(sub_curve(whole.edges[from.edge].curve, from.t, to.t));
  } else {
    add(sub_curve(whole.edges[from.edge].curve, from.t, 1.0));
    for (int k = (from.edge + 1) % e; k != to.edge; k = (k + 1) % e) add(whole.edges[k].curve);
    add(sub_curve(whole.edges[to.edge].curve, 0.0, to.t));
  }
  SEAMNET_CHECK(!pieces.empty(), name << ": empty half");
  pieces.push_back(Curve::line(pieces.back().end(), pieces.front().start()));
  Panel half;
  half.name = name;
  half.translation = whole.translation;
  half.rotation_deg = whole.rotation_deg;
  half.extra = whole.extra;
  const int n = static_cast<int>(pieces.size());
  for (int i = 0; i < n; ++i) {
    half.vertices.push_back(pieces[i].start());
    half.edges.push_back(Edge{i, (i + 1) % n, pieces[i], Json::object()});
  }
  return half;
}

// Width of the outline at height y (extent of its crossings with the horizontal line).
double width_at(const std::vector<Vec2>& outline, double y) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i = 0; i < outline.size(); ++i) {
    const Vec2& a = outline[i];
    const Vec2& b = outline[(i + 1) % outline.size()];
    if ((a.y() - y) * (b.y() - y) > 0 || a.y() == b.y()) continue;
    const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return hi >= lo ? hi - lo : 0.0;
}

// Lays a half as GarmentCode draws a sleeve half (HalvesOptions::sleeves): (x, y) ↦ (y, −x) for
// the right half, (x, y) ↦ (y, x) for the left one.
void lay_as_sleeve(Panel& half, bool right) { half.transform(-0.5 * M_PI, Vec2::Zero(), /*mirror_x=*/!right); }

}  // namespace

double mirror_distance_cm(const Panel& from, const Panel& to, double axis_x, const Vec2& shift) {
  const Boundary b(from), t(to);
  std::vector<Vec2> outline = t.polyline(0.02);
  // Dense exports (tens of thousands of points) are thinned: the measure is a mean, and the
  // cost is samples × outline points.
  constexpr size_t kMaxOutline = 4000;
  if (outline.size() > kMaxOutline) {
    std::vector<Vec2> thin;
    const size_t step = (outline.size() + kMaxOutline - 1) / kMaxOutline;
    for (size_t i = 0; i < outline.size(); i += step) thin.push_back(outline[i]);
    outline = std::move(thin);
  }
  const int n = std::clamp(static_cast<int>(b.length() / 0.5), 64, 1000);
  double sum = 0;
  for (const Vec2& p : b.sample_uniform(n)) {
    const Vec2 m = Vec2(2 * axis_x - p.x(), p.y()) + shift;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i + 1 < outline.size(); ++i) best = std::min(best, segment_distance(m, outline[i], outline[i + 1]));
    best = std::min(best, segment_distance(m, outline.back(), outline.front()));
    sum += best;
  }
  return sum / n;
}

double mirror_asymmetry_cm(const Panel& panel, double axis_x) {
  return mirror_distance_cm(panel, panel, axis_x, Vec2::Zero());
}

HalvedPattern split_halves(const Pattern& pattern, const HalvesOptions& options) {
  HalvedPattern out;
  out.pattern = pattern;
  out.pattern.panels.clear();
  for (size_t w = 0; w < pattern.panels.size(); ++w) {
    const Panel& panel = pattern.panels[w];
    auto keep_whole = [&]() {
      out.pattern.panels.push_back(panel);
      out.origin.push_back({static_cast<int>(w), false, 0, 0, false});
    };
    const auto [lo, hi] = panel.bbox();
    const double width = hi.x() - lo.x(), height = hi.y() - lo.y();
    const double axis = 0.5 * (lo.x() + hi.x());
    const bool forced = w < options.keep_whole.size() && options.keep_whole[w];
    if (forced || width < options.min_width_cm || std::abs(panel.signed_area()) > options.max_box_fill * width * height ||
        mirror_asymmetry_cm(panel, axis) > options.max_asymmetry * width) {
      keep_whole();
      continue;
    }
    const std::vector<Crossing> x = axis_crossings(panel, axis);
    if (x.size() != 2) {
      keep_whole();
      continue;
    }
    const Boundary b(panel);
    const double s0 = b.position(x[0].edge, x[0].t), s1 = b.position(x[1].edge, x[1].t);
    const double top_crossing = std::max(panel.edges[x[0].edge].curve.point(x[0].t).y(),
                                         panel.edges[x[1].edge].curve.point(x[1].t).y());
    const bool sleeve = options.sleeves && top_crossing >= hi.y() - options.cap_top_cm &&
                        width_at(b.polyline(0.02), hi.y() - 0.1 * height) < options.cap_width * width;
    try {
      Panel h1 = half_panel(panel, x[0], x[1], panel.name + "#1");
      Panel h2 = half_panel(panel, x[1], x[0], panel.name + "#2");
      if (sleeve) {
        const bool h1_right = h1.bbox().first.x() >= axis - 1e-9;
        lay_as_sleeve(h1, h1_right);
        lay_as_sleeve(h2, !h1_right);
      }
      validate_panel(h1);
      validate_panel(h2);
      out.pattern.panels.push_back(std::move(h1));
      out.origin.push_back({static_cast<int>(w), true, s0, s1 - s0, sleeve});
      out.pattern.panels.push_back(std::move(h2));
      out.origin.push_back({static_cast<int>(w), true, s1, b.length() - (s1 - s0), sleeve});
      ++out.split_count;
      if (sleeve) ++out.sleeve_count;
    } catch (const Error&) {
      keep_whole();
    }
  }
  return out;
}

std::vector<Seam> seams_on_wholes(const HalvedPattern& halved, const Pattern& input, const std::vector<Seam>& seams) {
  std::vector<double> half_length(halved.pattern.panels.size()), whole_length(input.panels.size());
  for (size_t i = 0; i < halved.pattern.panels.size(); ++i) half_length[i] = Boundary(halved.pattern.panels[i]).length();
  for (size_t i = 0; i < input.panels.size(); ++i) whole_length[i] = Boundary(input.panels[i]).length();
  // One side on its whole; false when the side lies mostly on the cut.
  auto map_side = [&](int panel, BoundaryInterval& iv) {
    const HalfOrigin& o = halved.origin[static_cast<size_t>(panel)];
    if (!o.is_half) return true;
    const double lh = half_length[static_cast<size_t>(panel)];
    const double s = std::fmod(std::fmod(iv.start_cm, lh) + lh, lh), e = s + iv.length_cm;
    // The outline's own part repeats at [0, L) and [lh, lh + L).
    double best_lo = 0, best_len = 0;
    for (double base : {0.0, lh}) {
      const double a = std::max(s, base), z = std::min(e, base + o.length_cm);
      if (z - a > best_len) {
        best_len = z - a;
        best_lo = a - base;
      }
    }
    if (best_len < 0.9 * iv.length_cm) return false;
    const double lw = whole_length[static_cast<size_t>(o.whole)];
    iv.start_cm = std::fmod(o.from_cm + best_lo, lw);
    iv.length_cm = best_len;
    return true;
  };
  std::vector<Seam> out;
  for (Seam s : seams) {
    if (!map_side(s.panel_a, s.a) || !map_side(s.panel_b, s.b)) continue;
    s.panel_a = halved.origin[static_cast<size_t>(s.panel_a)].whole;
    s.panel_b = halved.origin[static_cast<size_t>(s.panel_b)].whole;
    if (s.panel_a == s.panel_b) s.type = SeamType::kSelf;
    out.push_back(std::move(s));
  }
  return out;
}

std::string on_wholes(const std::string& message, const HalvedPattern& halved, const Pattern& input) {
  std::string out = message;
  for (size_t i = 0; i < halved.origin.size(); ++i) {
    if (!halved.origin[i].is_half) continue;
    const std::string from = "'" + halved.pattern.panels[i].name + "'";
    const std::string to = "'" + input.panels[static_cast<size_t>(halved.origin[i].whole)].name + "' (half)";
    for (size_t at = out.find(from); at != std::string::npos; at = out.find(from, at + to.size()))
      out.replace(at, from.size(), to);
  }
  return out;
}

// --- join_halves -----------------------------------------------------------------------------------

namespace {

// Whether every point of the panel's outline lies left (side > 0) or right (side < 0) of the line
// through p0 along the unit vector d, up to `tol` across it.
bool on_one_side(const Panel& panel, const Vec2& p0, const Vec2& d, double side, double tol) {
  for (const Edge& e : panel.edges)
    for (const Vec2& q : e.curve.flatten(0.01))
      if (side * cross(d, q - p0) < -tol) return false;
  return true;
}

// The panel `a` joined with `b` along a's edge ea and b's edge eb; new edge index of each old one
// (−1 for the joined edges) in map_a / map_b. Empty optional-like: false when the geometry forbids.
bool join_two(const Panel& a, int ea, const Panel& b, int eb, const JoinOptions& o, Panel* out,
              std::vector<int>* map_a, std::vector<int>* map_b) {
  const Edge& ca = a.edges[static_cast<size_t>(ea)];
  const Edge& cb = b.edges[static_cast<size_t>(eb)];
  if (ca.curve.kind() != CurveKind::kLine || cb.curve.kind() != CurveKind::kLine) return false;
  const double la = ca.curve.length(), lb = cb.curve.length();
  if (la < o.min_length_cm || std::abs(la - lb) > o.length_tolerance_cm) return false;
  const bool ccw = a.signed_area() > 0;
  Panel bt = b;
  if ((bt.signed_area() > 0) != ccw) bt.transform(0.0, Vec2::Zero(), /*mirror_x=*/true);
  const Vec2 a0 = ca.curve.start(), a1 = ca.curve.end();
  const Vec2 b0 = bt.edges[static_cast<size_t>(eb)].curve.start(), b1 = bt.edges[static_cast<size_t>(eb)].curve.end();
  // b0 → a1, b1 → a0: a turn, then a shift.
  const Vec2 da = a0 - a1, db = b1 - b0;
  bt.transform(std::atan2(da.y(), da.x()) - std::atan2(db.y(), db.x()));
  bt.transform(0.0, a1 - bt.edges[static_cast<size_t>(eb)].curve.start());
  const Vec2 d = (a1 - a0).normalized();
  const double side = ccw ? 1.0 : -1.0;  // a's inside is left of a0 → a1 when it runs counter-clockwise
  if (!on_one_side(a, a0, d, side, o.side_tolerance_cm) || !on_one_side(bt, a0, d, -side, o.side_tolerance_cm))
    return false;

  const int na = static_cast<int>(a.edges.size()), nb = static_cast<int>(bt.edges.size());
  map_a->assign(static_cast<size_t>(na), -1);
  map_b->assign(static_cast<size_t>(nb), -1);
  std::vector<Edge> edges;
  std::vector<Vec2> starts;
  for (int i = 1; i < na; ++i) {
    const int k = (ea + i) % na;
    (*map_a)[static_cast<size_t>(k)] = static_cast<int>(edges.size());
    starts.push_back(a.vertices[static_cast<size_t>(a.edges[static_cast<size_t>(k)].v0)]);
    edges.push_back(a.edges[static_cast<size_t>(k)]);
  }
  for (int i = 1; i < nb; ++i) {
    const int k = (eb + i) % nb;
    (*map_b)[static_cast<size_t>(k)] = static_cast<int>(edges.size());
    // The first of b's edges starts where a's loop left off (a0), exactly.
    starts.push_back(i == 1 ? a0 : bt.vertices[static_cast<size_t>(bt.edges[static_cast<size_t>(k)].v0)]);
    edges.push_back(bt.edges[static_cast<size_t>(k)]);
  }
  *out = a;
  out->vertices = starts;
  const int n = static_cast<int>(edges.size());
  for (int k = 0; k < n; ++k) {
    edges[static_cast<size_t>(k)].v0 = k;
    edges[static_cast<size_t>(k)].v1 = (k + 1) % n;
  }
  out->edges = std::move(edges);
  out->marks = PanelMarks{};
  validate_panel(*out);
  return true;
}

}  // namespace

JoinedPattern join_halves(const Pattern& pattern, const JoinOptions& options) {
  JoinedPattern res;
  res.pattern = pattern;
  Pattern& p = res.pattern;
  std::vector<int> labels(p.panels.size());
  for (size_t i = 0; i < p.panels.size(); ++i) labels[i] = label_from_name(p, static_cast<int>(i));
  std::vector<bool> joined(p.panels.size(), false);
  // One draw per stitch, up front, so that looking again after a join does not draw again.
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  std::vector<bool> take(p.stitches.size());
  for (size_t s = 0; s < take.size(); ++s) take[s] = coin(rng) < options.probability;
  for (size_t s = 0; s < p.stitches.size();) {
    const Stitch st = p.stitches[s];
    const int pa = st.a.panel, pb = st.b.panel;
    const size_t ua = static_cast<size_t>(pa), ub = static_cast<size_t>(pb);
    const bool eligible = pa != pb && pa >= 0 && pb >= 0 && !joined[ua] && !joined[ub] && labels[ua] >= 0 &&
                          labels[ua] == labels[ub];
    Panel whole;
    std::vector<int> map_a, map_b;
    if (!eligible || !take[s] ||
        !join_two(p.panels[ua], st.a.edge, p.panels[ub], st.b.edge, options, &whole, &map_a, &map_b)) {
      ++s;
      continue;
    }
    Pattern next = p;
    next.panels[ua] = whole;
    next.panels.erase(next.panels.begin() + pb);
    auto panel_after = [&](int i) { return i > pb ? i - 1 : i; };
    std::vector<Stitch> stitches;
    std::vector<bool> take_next;
    bool ok = true;
    for (size_t t = 0; t < p.stitches.size(); ++t) {
      if (t == s) continue;
      Stitch u = p.stitches[t];
      for (EdgeRef* r : {&u.a, &u.b}) {
        if (r->panel == pa) *r = {panel_after(pa), map_a[static_cast<size_t>(r->edge)]};
        else if (r->panel == pb) *r = {panel_after(pa), map_b[static_cast<size_t>(r->edge)]};
        else r->panel = panel_after(r->panel);
        ok = ok && r->edge >= 0;  // another stitch on a joined edge: leave the pair apart
      }
      stitches.push_back(u);
      take_next.push_back(take[t]);
    }
    const int merged = panel_after(pa);
    if (!ok || label_from_name(next, merged) != labels[ua]) {
      ++s;
      continue;
    }
    next.stitches = std::move(stitches);
    p = std::move(next);
    take = std::move(take_next);
    labels.erase(labels.begin() + pb);
    joined[ua] = true;
    joined.erase(joined.begin() + pb);
    ++res.joined_count;
    s = 0;  // indices moved: look again from the start (joined panels are skipped)
  }
  return res;
}

// --- cut_panels --------------------------------------------------------------------------------------

namespace {

double wrap_position(double s, double length) {
  double r = std::fmod(s, length);
  if (r < 0) r += length;
  return r >= length ? 0.0 : r;
}

// Where the positions of an input panel went: to `piece[0]` alone (not cut), or, cut, position s
// to piece k at s − from[k] when it lies in [from[k], from[k] + len[k]) (wrapping).
struct PieceMap {
  bool cut = false;
  int piece[2] = {-1, -1};
  double from[2] = {0, 0}, len[2] = {0, 0};
  double length = 0;  // of the input panel's loop
  // (piece, position on it) of a position on the input panel.
  std::pair<int, double> at(double s) const {
    if (!cut) return {piece[0], wrap_position(s, length)};
    for (int k = 0; k < 2; ++k) {
      const double d = wrap_position(s - from[k], length);
      if (d < len[k]) return {piece[k], d};
    }
    return {piece[0], 0.0};  // unreachable: the two pieces cover the loop
  }
  // Start on its piece of a stretch of length `len` whose middle lies at `mid` there: within the
  // piece's outline part on a cut piece (never before its start), wrapped on a whole one.
  double start_on_piece(double mid, double len) const {
    return cut ? std::max(0.0, mid - 0.5 * len) : wrap_position(mid - 0.5 * len, length);
  }
  // Fractions (0, 1) of an interval at which it passes from one piece to the other.
  void breaks(const BoundaryInterval& x, std::vector<double>* out) const {
    if (!cut || x.length_cm <= 0) return;
    for (double f : from) {
      const double d = wrap_position(f - x.start_cm, length);
      if (d > 1e-9 && d < x.length_cm - 1e-9) out->push_back(d / x.length_cm);
    }
  }
};

}  // namespace

CutPattern cut_panels(const Pattern& pattern, const std::vector<Seam>& seams, const CutOptions& options) {
  CutPattern out;
  out.pattern = pattern;
  out.pattern.panels.clear();
  out.pattern.stitches.clear();
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<PieceMap> maps(pattern.panels.size());
  std::vector<Seam> cuts;
  using L = PanelLabel;
  for (size_t w = 0; w < pattern.panels.size(); ++w) {
    const Panel& panel = pattern.panels[w];
    PieceMap& m = maps[w];
    m.length = Boundary(panel).length();
    // Both draws always, so that one panel's eligibility does not change the next one's cut.
    const double coin = unit(rng), f = options.min_fraction + (options.max_fraction - options.min_fraction) * unit(rng);
    auto keep_whole = [&]() {
      m.cut = false;
      m.piece[0] = static_cast<int>(out.pattern.panels.size());
      out.pattern.panels.push_back(panel);
    };
    const int label = label_from_name(pattern, static_cast<int>(w));
    const bool eligible = label == static_cast<int>(L::kFrontBodice) || label == static_cast<int>(L::kBackBodice) ||
                          label == static_cast<int>(L::kFrontSkirt) || label == static_cast<int>(L::kBackSkirt) ||
                          label == static_cast<int>(L::kLeftFrontPants) || label == static_cast<int>(L::kRightFrontPants) ||
                          label == static_cast<int>(L::kLeftBackPants) || label == static_cast<int>(L::kRightBackPants);
    const auto [lo, hi] = panel.bbox();
    if (!eligible || coin >= options.probability || hi.x() - lo.x() < options.min_width_cm) {
      keep_whole();
      continue;
    }
    const std::vector<Crossing> x = axis_crossings(panel, lo.x() + f * (hi.x() - lo.x()));
    if (x.size() != 2) {
      keep_whole();
      continue;
    }
    const Boundary b(panel);
    const double s0 = b.position(x[0].edge, x[0].t), s1 = b.position(x[1].edge, x[1].t);
    Pattern probe;
    try {
      probe.panels = {half_panel(panel, x[0], x[1], panel.name + "#1"), half_panel(panel, x[1], x[0], panel.name + "#2")};
      for (const Panel& p : probe.panels) validate_panel(p);
    } catch (const Error&) {
      keep_whole();
      continue;
    }
    if (label_from_name(probe, 0) != label || label_from_name(probe, 1) != label) {
      keep_whole();
      continue;
    }
    m.cut = true;
    m.from[0] = s0;
    m.len[0] = s1 - s0;
    m.from[1] = s1;
    m.len[1] = m.length - (s1 - s0);
    Seam cut;
    for (int k = 0; k < 2; ++k) {
      m.piece[k] = static_cast<int>(out.pattern.panels.size());
      const double total = Boundary(probe.panels[static_cast<size_t>(k)]).length();
      (k == 0 ? cut.a : cut.b) = BoundaryInterval{m.len[k], total - m.len[k]};
      out.pattern.panels.push_back(std::move(probe.panels[static_cast<size_t>(k)]));
    }
    cut.panel_a = m.piece[0];
    cut.panel_b = m.piece[1];
    cut.reversed = true;
    cut.type = SeamType::kOneToOneSingle;
    cuts.push_back(cut);
    ++out.cut_count;
  }

  for (const Seam& s : seams) {
    const PieceMap& ma = maps.at(static_cast<size_t>(s.panel_a));
    const PieceMap& mb = maps.at(static_cast<size_t>(s.panel_b));
    if (!ma.cut && !mb.cut) {
      Seam t = s;
      t.panel_a = ma.piece[0];
      t.panel_b = mb.piece[0];
      out.seams.push_back(t);
      continue;
    }
    std::vector<double> us = {0.0, 1.0};
    ma.breaks(s.a, &us);
    std::vector<double> vs;
    mb.breaks(s.b, &vs);
    for (double v : vs) us.push_back(s.along_knots(s.reversed ? 1.0 - v : v, /*inverse=*/true));
    std::sort(us.begin(), us.end());
    for (size_t i = 0; i + 1 < us.size(); ++i) {
      const double u0 = us[i], u1 = us[i + 1];
      const double w0 = s.along_knots(u0), w1 = s.along_knots(u1);
      const double la = (u1 - u0) * s.a.length_cm, lb = (w1 - w0) * s.b.length_cm;
      if (la < 1e-6 && lb < 1e-6) continue;
      const double a0 = s.a.start_cm + u0 * s.a.length_cm;
      const double b0 = s.b.start_cm + (s.reversed ? 1.0 - w1 : w0) * s.b.length_cm;
      // The piece each side lies on: by its middle.
      const auto pa = ma.at(a0 + 0.5 * la), pb = mb.at(b0 + 0.5 * lb);
      Seam t = s;
      t.panel_a = pa.first;
      t.panel_b = pb.first;
      t.a = BoundaryInterval{ma.start_on_piece(pa.second, la), la};
      t.b = BoundaryInterval{mb.start_on_piece(pb.second, lb), lb};
      t.knots = {{0.0, 0.0}, {1.0, 1.0}};
      t.stitches.clear();
      out.seams.push_back(t);
    }
  }
  out.seams.insert(out.seams.end(), cuts.begin(), cuts.end());
  return out;
}

}  // namespace seamnet
