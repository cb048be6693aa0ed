#include "seamnet/pattern/styles.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "seamnet/core/error.h"
#include "seamnet/io/garmentcode.h"
#include "seamnet/pattern/labels.h"

namespace seamnet {

namespace {

bool is_skirt(const Pattern& pattern, int index) {
  const int label = label_from_name(pattern, index);
  return label == static_cast<int>(PanelLabel::kFrontSkirt) || label == static_cast<int>(PanelLabel::kBackSkirt);
}

// The piece of `c` between arc lengths s0 < s1 (exact splits).
Curve sub_curve(const Curve& c, double s0, double s1) {
  Curve left = c;
  const double t1 = c.param_at_length(s1);
  if (t1 < 1.0 - 1e-12) left = c.split(t1).first;
  const double t0 = left.param_at_length(s0);
  return t0 > 1e-12 ? left.split(t0).second : left;
}

// Unit vector pointing into the panel from a boundary point with direction of travel `tangent`.
Vec2 inward(const Panel& panel, const Vec2& tangent) {
  return panel.signed_area() > 0 ? perp(tangent) : Vec2(-perp(tangent));
}

Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

Panel new_piece(const Panel& like, std::string name, const std::vector<Curve>& loop) {
  Panel p;
  p.name = std::move(name);
  p.translation = like.translation;
  p.rotation_deg = like.rotation_deg;
  const int n = static_cast<int>(loop.size());
  for (int i = 0; i < n; ++i) {
    p.vertices.push_back(loop[static_cast<size_t>(i)].start());
    Edge e;
    e.v0 = i;
    e.v1 = (i + 1) % n;
    e.curve = loop[static_cast<size_t>(i)];
    p.edges.push_back(e);
  }
  return p;
}

// The edges of panel `index` that a stitch names.
std::set<int> sewn_edges(const Pattern& pattern, int index) {
  std::set<int> sewn;
  for (const Stitch& s : pattern.stitches) {
    if (s.a.panel == index) sewn.insert(s.a.edge);
    if (s.b.panel == index) sewn.insert(s.b.edge);
  }
  return sewn;
}

// Appends to `chain` the hem piece ending at s, then a V cut s → apex → e, its three vertices
// added to the panel; returns the vertex at e (where the next piece starts).
int append_cut(Panel& panel, std::vector<Edge>& chain, Edge piece, const Vec2& s, const Vec2& apex, const Vec2& e) {
  const int vs = static_cast<int>(panel.vertices.size());
  panel.vertices.push_back(s);
  panel.vertices.push_back(apex);
  panel.vertices.push_back(e);
  piece.v1 = vs;
  chain.push_back(piece);
  Edge down, up;
  down.v0 = vs;
  down.v1 = vs + 1;
  down.curve = Curve::line(s, apex);
  up.v0 = vs + 1;
  up.v1 = vs + 2;
  up.curve = Curve::line(apex, e);
  chain.push_back(down);
  chain.push_back(up);
  return vs + 2;
}

}  // namespace

std::optional<int> skirt_hem(const Pattern& pattern, int index) {
  if (!is_skirt(pattern, index)) return std::nullopt;
  const Panel& panel = pattern.panels.at(static_cast<size_t>(index));
  const std::set<int> sewn = sewn_edges(pattern, index);
  const auto [lo, hi] = panel.bbox();
  const double limit = lo.y() + 0.25 * (hi.y() - lo.y());
  std::optional<int> best;
  double best_len = 5.0;
  for (int k = 0; k < static_cast<int>(panel.edges.size()); ++k) {
    if (sewn.count(k)) continue;
    const Curve& c = panel.edges[static_cast<size_t>(k)].curve;
    if (c.point(0.5).y() > limit) continue;
    const double len = c.length();
    if (len >= best_len) {
      best = k;
      best_len = len;
    }
  }
  return best;
}

StyledPattern add_godets(const Pattern& pattern, const GodetOptions& o) {
  SEAMNET_CHECK(o.min_inserts >= 1 && o.max_inserts >= o.min_inserts, "godets: insert counts must satisfy 1 ≤ min ≤ max");
  StyledPattern out;
  out.pattern = pattern;
  Pattern& p = out.pattern;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Panel> inserts;
  std::vector<Stitch> added_stitches;
  const int n0 = static_cast<int>(pattern.panels.size());
  for (int w = 0; w < n0; ++w) {
    // All draws always, so that one panel's eligibility does not change the next one's inserts.
    const double coin = unit(rng), count_u = unit(rng), side_u = unit(rng), cut_u = unit(rng), flare_u = unit(rng);
    const std::optional<int> hem = skirt_hem(pattern, w);
    if (!hem || coin >= o.probability) continue;
    const int k = *hem;
    Panel& panel = p.panels[static_cast<size_t>(w)];
    const Panel before = panel;
    const size_t inserts_before = inserts.size(), stitches_before = added_stitches.size();
    const Edge hem_edge = panel.edges[static_cast<size_t>(k)];
    const Curve& c = hem_edge.curve;
    const double length = c.length();
    const auto [lo, hi] = panel.bbox();
    const int n = std::min(o.max_inserts, o.min_inserts + static_cast<int>(count_u * (o.max_inserts - o.min_inserts + 1)));
    const double side = std::min(o.min_side_cm + side_u * (o.max_side_cm - o.min_side_cm), 0.6 * (hi.y() - lo.y()));
    const double cut = std::min(length / n * (o.min_cut_fraction + cut_u * (o.max_cut_fraction - o.min_cut_fraction)), 1.6 * side);
    const double depth = std::sqrt(side * side - 0.25 * cut * cut);
    const double flare = o.min_flare + flare_u * (o.max_flare - o.min_flare);
    const double half_open = std::asin(std::min(0.5 * flare * cut / side, 0.9));

    std::vector<Edge> chain;
    double from = 0.0;
    int prev_vertex = hem_edge.v0;
    for (int i = 0; i < n; ++i) {
      const double mid = (i + 0.5) * length / n, s0 = mid - 0.5 * cut, s1 = mid + 0.5 * cut;
      Edge piece = hem_edge;
      piece.curve = sub_curve(c, from, s0);
      piece.v0 = prev_vertex;
      const Curve after = sub_curve(c, s1, i + 1 < n ? (i + 1.5) * length / n - 0.5 * cut : length);
      const double tm = c.param_at_length(mid);
      const Vec2 into = inward(panel, c.tangent(tm));
      const Vec2 apex = c.point(tm) + depth * into;
      const Vec2 s = piece.curve.end(), e = after.start();
      prev_vertex = append_cut(panel, chain, piece, s, apex, e);
      from = s1;

      // The insert: apex at the cut's apex, its sides as long as the cut's, opened wider.
      const Vec2 towards_hem = -into;
      const Vec2 d1 = (s - apex).normalized(), d2 = (e - apex).normalized();
      const double open = half_open - 0.5 * std::acos(std::clamp(d1.dot(d2), -1.0, 1.0));
      auto opened = [&](const Vec2& d) { return rotate(d, cross(towards_hem, d) > 0 ? open : -open); };
      const Vec2 s_ins = apex + (s - apex).norm() * opened(d1), e_ins = apex + (e - apex).norm() * opened(d2);
      const int index = n0 + static_cast<int>(inserts.size());
      inserts.push_back(new_piece(panel, "godet_" + panel.name + "_" + std::to_string(i),
                                  {Curve::line(e_ins, apex), Curve::line(apex, s_ins), Curve::line(s_ins, e_ins)}));
      const int first = k + 1 + 3 * i;  // s → apex, then apex → e
      added_stitches.push_back({EdgeRef{w, first}, EdgeRef{index, 1}, false});
      added_stitches.push_back({EdgeRef{w, first + 1}, EdgeRef{index, 0}, false});
    }
    Edge last = hem_edge;
    last.curve = sub_curve(c, from, length);
    last.v0 = prev_vertex;
    chain.push_back(last);
    panel.edges.erase(panel.edges.begin() + k);
    panel.edges.insert(panel.edges.begin() + k, chain.begin(), chain.end());
    bool crossing = !find_self_intersection(panel).empty();
    for (size_t i = inserts_before; i < inserts.size(); ++i) crossing = crossing || !find_self_intersection(inserts[i]).empty();
    if (crossing) {  // a cut through a dart or a narrow hem: this panel stays as it was
      panel = before;
      inserts.resize(inserts_before);
      added_stitches.resize(stitches_before);
      continue;
    }
    for (Stitch& st : p.stitches)
      for (EdgeRef* r : {&st.a, &st.b})
        if (r->panel == w && r->edge > k) r->edge += 3 * n;
  }
  out.added = static_cast<int>(inserts.size());
  for (Panel& ins : inserts) p.panels.push_back(std::move(ins));
  p.stitches.insert(p.stitches.end(), added_stitches.begin(), added_stitches.end());
  for (const Panel& panel : p.panels) validate_panel(panel);
  return out;
}

StyledPattern add_godet_skirt(const Pattern& pattern, const GodetSkirtOptions& o) {
  SEAMNET_CHECK(o.min_inserts >= 1 && o.max_inserts >= o.min_inserts, "godet skirt: insert counts must satisfy 1 ≤ min ≤ max");
  StyledPattern out;
  out.pattern = pattern;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double count_u = unit(rng), width_u = unit(rng), depth_u = unit(rng), gap_u = unit(rng);
  const int n = std::min(o.max_inserts, o.min_inserts + static_cast<int>(count_u * (o.max_inserts - o.min_inserts + 1)));
  const double width = o.min_width_cm + width_u * (o.max_width_cm - o.min_width_cm);
  const double depth = o.min_depth_cm + depth_u * (o.max_depth_cm - o.min_depth_cm);
  const double gap = std::max(0.5, gap_u * o.max_gap_cm);  // no hem piece shorter than 0.25 cm
  const double side = std::hypot(0.5 * width, depth);  // of the insert, and of every cut
  const int n0 = static_cast<int>(pattern.panels.size());
  // Every skirt panel must be a base: a straight, level hem and no slit.
  std::vector<std::pair<int, int>> bases;  // (panel, hem edge)
  for (int w = 0; w < n0; ++w) {
    if (!is_skirt(pattern, w)) continue;
    const std::optional<int> hem = skirt_hem(pattern, w);
    if (!hem) return out;
    const Panel& panel = pattern.panels[static_cast<size_t>(w)];
    const Curve& c = panel.edges[static_cast<size_t>(*hem)].curve;
    const Vec2 chord = c.end() - c.start();
    if (c.kind() != CurveKind::kLine || std::abs(chord.y()) > std::tan(o.max_hem_tilt_deg * 3.14159265358979323846 / 180.0) * std::abs(chord.x()))
      return out;
    const std::set<int> sewn = sewn_edges(pattern, w);
    const auto [lo, hi] = panel.bbox();
    for (int k = 0; k < static_cast<int>(panel.edges.size()); ++k)
      if (k != *hem && !sewn.count(k) && panel.edges[static_cast<size_t>(k)].curve.length() >= 2.0 &&
          panel.edges[static_cast<size_t>(k)].curve.point(0.5).y() < 0.5 * (lo.y() + hi.y()))
        return out;  // a slit (Skirt2's cuts of a few mm at the hem's corners do not count)
    bases.push_back({w, *hem});
  }
  if (bases.empty()) return out;
  Pattern& p = out.pattern;
  std::vector<Panel> inserts;
  std::vector<Stitch> added_stitches;
  for (const auto& [w, k] : bases) {
    Panel& panel = p.panels[static_cast<size_t>(w)];
    const Edge hem_edge = panel.edges[static_cast<size_t>(k)];
    const Curve& c = hem_edge.curve;
    const double length = c.length();
    double cut = (length - gap * n) / n, gap_here = gap;
    if (cut < 1.0) {  // as GarmentCode: 1 cm cuts, the gaps what is left
      cut = 1.0;
      gap_here = (length - cut * n) / n;
    }
    double cut_depth;
    if (side > 0.5 * cut) {
      cut_depth = std::sqrt(side * side - 0.25 * cut * cut);
    } else {  // the cut would be wider than the insert's sides reach: 1 cm deep, narrower
      cut_depth = 1.0;
      cut = 2.0 * std::sqrt(side * side - 1.0);
    }
    const Vec2 along = (c.end() - c.start()).normalized();
    const Vec2 into = inward(panel, along);
    std::vector<Edge> chain;
    int prev_vertex = hem_edge.v0;
    double from = 0.0;
    for (int i = 0; i < n; ++i) {
      const double s0 = 0.5 * gap_here + i * (cut + gap_here), s1 = s0 + cut;
      const Vec2 s = c.start() + s0 * along, e = c.start() + s1 * along;
      const Vec2 apex = 0.5 * (s + e) + cut_depth * into;
      Edge piece = hem_edge;
      piece.curve = Curve::line(c.start() + from * along, s);
      piece.v0 = prev_vertex;
      prev_vertex = append_cut(panel, chain, piece, s, apex, e);
      from = s1;
      // The insert as GarmentCode draws it, the same piece for every cut: (0, 0) → (w/2, d) → (w, 0),
      // its base below the hem, apex up whatever the hem's direction; each side sewn to the cut's
      // side on the same hand, hem end to hem end.
      const Vec2 bl = apex + Vec2(-0.5 * width, -depth), br = apex + Vec2(0.5 * width, -depth);
      const int index = n0 + static_cast<int>(inserts.size());
      inserts.push_back(new_piece(panel, "godet_" + panel.name + "_" + std::to_string(i),
                                  {Curve::line(bl, apex), Curve::line(apex, br), Curve::line(br, bl)}));
      const int first = k + 1 + 3 * i;  // s → apex, then apex → e
      const bool s_left = s.x() < e.x();
      // s → apex runs up; edge 0 (bl → apex) up too, edge 1 (apex → br) down.
      added_stitches.push_back({EdgeRef{w, first}, EdgeRef{index, s_left ? 0 : 1}, s_left});
      added_stitches.push_back({EdgeRef{w, first + 1}, EdgeRef{index, s_left ? 1 : 0}, s_left});
    }
    Edge last = hem_edge;
    last.curve = Curve::line(c.start() + from * along, c.end());
    last.v0 = prev_vertex;
    chain.push_back(last);
    panel.edges.erase(panel.edges.begin() + k);
    panel.edges.insert(panel.edges.begin() + k, chain.begin(), chain.end());
    for (Stitch& st : p.stitches)
      for (EdgeRef* r : {&st.a, &st.b})
        if (r->panel == w && r->edge > k) r->edge += 3 * n;
  }
  bool crossing = false;
  for (const auto& [w, k] : bases) crossing = crossing || !find_self_intersection(p.panels[static_cast<size_t>(w)]).empty();
  if (crossing) {  // a cut through a dart: the garment stays as it was
    out.pattern = pattern;
    return out;
  }
  out.added = static_cast<int>(inserts.size());
  for (Panel& ins : inserts) p.panels.push_back(std::move(ins));
  p.stitches.insert(p.stitches.end(), added_stitches.begin(), added_stitches.end());
  for (const Panel& panel : p.panels) validate_panel(panel);
  return out;
}

StyledPattern add_tiers(const Pattern& pattern, const TierOptions& o) {
  SEAMNET_CHECK(o.min_tiers >= 1 && o.max_tiers >= o.min_tiers, "tiers: counts must satisfy 1 ≤ min ≤ max");
  SEAMNET_CHECK(o.min_ruffle >= 1.0 && o.max_ruffle >= o.min_ruffle, "tiers: ruffles must satisfy 1 ≤ min ≤ max");
  StyledPattern out;
  out.pattern = pattern;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double count_u = unit(rng), gather_u = unit(rng), ruffle_u = unit(rng), depth_u = unit(rng), flare_u = unit(rng);
  const int tiers = std::min(o.max_tiers, o.min_tiers + static_cast<int>(count_u * (o.max_tiers - o.min_tiers + 1)));
  const double ruffle = gather_u < o.gather_probability ? o.min_ruffle + ruffle_u * (o.max_ruffle - o.min_ruffle) : 1.0;
  double depth = o.min_depth_cm + depth_u * (o.max_depth_cm - o.min_depth_cm);
  if (o.depth_is_total) depth = std::max(5.0, depth / tiers);
  const double flare = flare_u * o.max_flare;

  // Rows: the skirt panels with a hem; corners: (row, 0) at the hem's start, (row, 1) at its end.
  struct Row {
    int panel, hem;
  };
  std::vector<Row> rows;
  std::map<int, int> row_of;
  for (int w = 0; w < static_cast<int>(pattern.panels.size()); ++w)
    if (const auto hem = skirt_hem(pattern, w)) {
      row_of[w] = static_cast<int>(rows.size());
      rows.push_back({w, *hem});
    }
  if (rows.empty()) return out;
  if (o.max_skirt_panels > 0 && static_cast<int>(rows.size()) > o.max_skirt_panels) return out;
  // The side edge at each corner: the first sewn edge from the hem's end, past unsewn edges
  // shorter than 1 cm (GarmentCode leaves zero-length slits there).
  std::set<std::pair<int, int>> sewn;
  for (const Stitch& st : pattern.stitches) {
    sewn.insert({st.a.panel, st.a.edge});
    sewn.insert({st.b.panel, st.b.edge});
  }
  std::map<std::pair<int, int>, std::pair<int, int>> corner_of;  // (panel, side edge) -> (row, corner)
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const Panel& panel = pattern.panels[static_cast<size_t>(rows[r].panel)];
    const int E = static_cast<int>(panel.edges.size());
    for (int corner = 0; corner < 2; ++corner) {
      const int step = corner == 0 ? E - 1 : 1;
      int e = (rows[r].hem + step) % E;
      for (int guard = 0; guard < E && !sewn.count({rows[r].panel, e}) &&
                          panel.edges[static_cast<size_t>(e)].curve.length() < 1.0;
           ++guard)
        e = (e + step) % E;
      corner_of[{rows[r].panel, e}] = {r, corner};
    }
  }
  // partner[(row, corner)] = (row, corner) whose side is sewn to this corner's side.
  std::map<std::pair<int, int>, std::pair<int, int>> partner;
  for (const Stitch& st : pattern.stitches) {
    const auto x = corner_of.find({st.a.panel, st.a.edge}), y = corner_of.find({st.b.panel, st.b.edge});
    if (x == corner_of.end() || y == corner_of.end()) continue;
    partner[x->second] = y->second;
    partner[y->second] = x->second;
  }
  for (int r = 0; r < static_cast<int>(rows.size()); ++r)
    for (int corner = 0; corner < 2; ++corner) {
      const auto it = partner.find({r, corner});
      if (it == partner.end()) return out;  // a slit or an unsewn side: no tiers
      const auto back = partner.find(it->second);
      if (back == partner.end() || back->second != std::make_pair(r, corner)) return out;
    }

  Pattern& p = out.pattern;
  for (int t = 0; t < tiers; ++t) {
    std::vector<Row> next;
    for (const Row& row : rows) {
      const Panel& above = p.panels[static_cast<size_t>(row.panel)];
      const Curve c = above.edges[static_cast<size_t>(row.hem)].curve;
      const Vec2 a = c.start(), b = c.end(), m = 0.5 * (a + b);
      const double chord = (b - a).norm();
      if (chord < 1e-6) return StyledPattern{pattern, 0};
      const Vec2 away = -inward(above, (b - a) / chord);
      const Curve top = c.transformed(ruffle, 0.0, m - ruffle * m);
      Curve bottom;
      if (top.kind() == CurveKind::kArc) {
        // A circle skirt's hem: the tier is a band of the circle, as GarmentCode's circle levels.
        const double k = (top.radius() + depth) / top.radius();
        bottom = top.transformed(k, 0.0, top.center() - k * top.center());
      } else {
        const double s_bottom = ruffle + 2.0 * flare * depth / chord;
        bottom = c.transformed(s_bottom, 0.0, m - s_bottom * m + depth * away);
      }
      Panel tier = new_piece(above, above.name.substr(0, above.name.find("_tier")) + "_tier" + std::to_string(t),
                             {top.reversed(), Curve::line(top.start(), bottom.start()), bottom,
                              Curve::line(bottom.end(), top.end())});
      if (!find_self_intersection(tier).empty()) return StyledPattern{pattern, 0};
      const int index = static_cast<int>(p.panels.size());
      p.panels.push_back(std::move(tier));
      p.stitches.push_back({EdgeRef{row.panel, row.hem}, EdgeRef{index, 0}, false});
      next.push_back({index, 2});
      ++out.added;
    }
    // Sides: corner 0 of a tier is its edge 1 (top → bottom), corner 1 its edge 3 (bottom → top).
    for (const auto& [from, to] : partner) {
      if (from > to) continue;
      const EdgeRef x{next[static_cast<size_t>(from.first)].panel, from.second == 0 ? 1 : 3};
      const EdgeRef y{next[static_cast<size_t>(to.first)].panel, to.second == 0 ? 1 : 3};
      // Opposite corners run opposite ways (the default stitch); like corners run alike.
      p.stitches.push_back({x, y, from.second == to.second});
    }
    rows = std::move(next);
  }
  for (const Panel& panel : p.panels) validate_panel(panel);
  return out;
}

TierOptions skirt_levels_options(uint64_t seed) {
  TierOptions o;
  o.min_tiers = 1;
  o.max_tiers = 5;
  o.gather_probability = 1.0;
  o.min_ruffle = 1.0;
  o.max_ruffle = 1.7;
  o.min_depth_cm = 15.0;
  o.max_depth_cm = 60.0;
  o.depth_is_total = true;
  o.max_skirt_panels = 2;
  o.seed = seed;
  return o;
}

StyledPattern add_style(const Pattern& pattern, Style style, uint64_t seed) {
  if (style == Style::kLevels) return add_tiers(pattern, skirt_levels_options(seed));
  if (style == Style::kGodets) {
    GodetOptions o;
    o.seed = seed;
    return add_godets(pattern, o);
  }
  if (style == Style::kGodetSkirt) {
    GodetSkirtOptions o;
    o.seed = seed;
    return add_godet_skirt(pattern, o);
  }
  TierOptions o;
  o.seed = seed;
  return add_tiers(pattern, o);
}

}  // namespace seamnet
