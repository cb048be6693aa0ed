#include "seamnet/reconstruct/stitch_writer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "seamnet/core/error.h"
#include "seamnet/io/garmentcode.h"
#include "seamnet/pattern/labels.h"

namespace seamnet {

namespace {
constexpr double kCutEps = 1e-6;  // cm
}  // namespace

namespace {

// Fraction along B (in the seam's knot space) → fraction along A: the inverse of the knot map.
double u_a_of_u_b(const Seam& s, double ub) {
  for (size_t i = 1; i < s.knots.size(); ++i) {
    if (ub <= s.knots[i].second || i + 1 == s.knots.size()) {
      double db = s.knots[i].second - s.knots[i - 1].second;
      double f = db > 0 ? (ub - s.knots[i - 1].second) / db : 0.0;
      return s.knots[i - 1].first + f * (s.knots[i].first - s.knots[i - 1].first);
    }
  }
  return ub;
}

// Knot-space fraction on B of a stored-loop position inside B's interval.
double u_b_of_position(const Seam& s, double pos, const Boundary& bb) {
  double f = bb.forward_distance(s.b.start_cm, pos) / s.b.length_cm;
  return s.reversed ? 1.0 - f : f;
}

// Splits panel edges so that a vertex sits at every position (within snap of an existing one is
// enough). Returns nothing; the panel changes in place.
void insert_vertices(Panel& panel, std::vector<double> positions, double snap) {
  std::sort(positions.begin(), positions.end());
  for (double pos : positions) {
    Boundary b(panel);
    bool near = false;
    for (int k = 0; k < b.edge_count() && !near; ++k) {
      double d = std::abs(b.wrap(pos) - b.edge_start(k));
      near = std::min(d, b.length() - d) <= snap;
    }
    if (near) continue;
    BoundaryPoint at = b.locate(pos);
    if (at.t <= 1e-9 || at.t >= 1 - 1e-9) continue;
    panel.split_edge(at.edge, at.t);
  }
}

// The edge of a panel that starts at `pos` (within snap).
int edge_starting_at(const Boundary& b, double pos, double snap) {
  int best = -1;
  double best_d = snap;
  for (int k = 0; k < b.edge_count(); ++k) {
    double d = std::abs(b.wrap(pos) - b.edge_start(k));
    d = std::min(d, b.length() - d);
    if (d <= best_d) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

}  // namespace

StitchedPattern apply_seams(const Pattern& input, const std::vector<Seam>& seams, const StitchWriterOptions& opt) {
  StitchedPattern out;
  out.pattern = input;
  out.pattern.stitches.clear();
  out.seams = seams;
  const int np = static_cast<int>(input.panels.size());
  std::vector<Boundary> orig = make_boundaries(input);

  // Cut fractions per seam: its ends, every vertex inside either side, mapped to the other side.
  std::vector<std::vector<double>> cuts(seams.size());
  for (size_t i = 0; i < seams.size(); ++i) {
    const Seam& s = seams[i];
    SEAMNET_CHECK(s.panel_a >= 0 && s.panel_a < np && s.panel_b >= 0 && s.panel_b < np, "seam names a missing panel");
    SEAMNET_CHECK(s.a.length_cm > 0 && s.b.length_cm > 0, "seam " << i << " has an empty side");
    std::vector<double> u{0.0, 1.0};
    const Boundary& ba = orig[s.panel_a];
    const Boundary& bb = orig[s.panel_b];
    for (int k = 0; k < ba.edge_count(); ++k) {
      // A vertex within snap_cm of an end (bounds included, up to rounding) is where that end
      // snaps to, not an inner cut: a cut there would make a sliver piece on the next edge.
      double d = ba.forward_distance(s.a.start_cm, ba.edge_start(k));
      if (d > opt.snap_cm + kCutEps && d < s.a.length_cm - opt.snap_cm - kCutEps) u.push_back(d / s.a.length_cm);
    }
    for (int k = 0; k < bb.edge_count(); ++k) {
      double d = bb.forward_distance(s.b.start_cm, bb.edge_start(k));
      if (d > opt.snap_cm + kCutEps && d < s.b.length_cm - opt.snap_cm - kCutEps)
        u.push_back(u_a_of_u_b(s, u_b_of_position(s, bb.edge_start(k), bb)));
    }
    // Knot boundaries of merged seams too, so each piece has one gathering ratio.
    for (const auto& k : s.knots) u.push_back(k.first);
    std::sort(u.begin(), u.end());
    std::vector<double> clean;
    const double tol = opt.snap_cm / std::min(s.a.length_cm, s.b.length_cm);
    for (double x : u)
      if (clean.empty() || x - clean.back() > tol) clean.push_back(std::clamp(x, 0.0, 1.0));
    if (clean.back() < 1.0) clean.back() = 1.0;
    cuts[i] = clean;
  }
  // Required vertex positions per panel.
  std::vector<std::vector<double>> need(np);
  for (size_t i = 0; i < seams.size(); ++i) {
    const Seam& s = seams[i];
    for (double u : cuts[i]) {
      need[s.panel_a].push_back(orig[s.panel_a].wrap(s.a.start_cm + u * s.a.length_cm));
      need[s.panel_b].push_back(s.partner_position(u, orig[s.panel_b]));
    }
  }
  for (int p = 0; p < np; ++p) insert_vertices(out.pattern.panels[p], need[p], opt.snap_cm);
  std::vector<Boundary> bs = make_boundaries(out.pattern);

  // One stitch per piece: A's edge starting at the piece's start; B's edge starting at the
  // partner of the piece's end for reversed seams (B runs backwards), of its start otherwise.
  std::set<std::pair<int, int>> used;
  for (size_t i = 0; i < seams.size(); ++i) {
    const Seam& s = seams[i];
    for (size_t c = 0; c + 1 < cuts[i].size(); ++c) {
      double u0 = cuts[i][c], u1 = cuts[i][c + 1];
      int ea = edge_starting_at(bs[s.panel_a], s.a.start_cm + u0 * s.a.length_cm, 2 * opt.snap_cm);
      int eb = edge_starting_at(bs[s.panel_b], s.partner_position(s.reversed ? u1 : u0, bs[s.panel_b]), 2 * opt.snap_cm);
      SEAMNET_CHECK(ea >= 0 && eb >= 0, "seam " << i << ": no edge starts at a cut (internal error)");
      for (auto key : {std::make_pair(s.panel_a, ea), std::make_pair(s.panel_b, eb)}) {
        if (!used.insert(key).second)
          throw Error("seams overlap: edge " + std::to_string(key.second) + " of panel '" +
                      out.pattern.panels[key.first].name + "' would be in two stitches");
      }
      Stitch st;
      st.a = {s.panel_a, ea};
      st.b = {s.panel_b, eb};
      st.right_wrong = !s.reversed;
      out.pattern.stitches.push_back(st);
    }
  }
  return out;
}

Json seamnet_block(const StitchedPattern& sp, const PredictionInfo& info) {
  const Pattern& p = sp.pattern;
  Json block = Json::object();
  block["version"] = 1;
  if (!info.model.empty()) block["model"] = info.model;
  block["positions"] = "cm along the stored loop from the start of edge 0";
  if (info.turn_deg != 0) block["turn_deg"] = info.turn_deg;
  Json panels = Json::object();
  for (size_t i = 0; i < p.panels.size(); ++i) {
    Json pj = Json::object();
    if (i < info.labels.size()) pj["label"] = label_key(info.labels[i]);
    if (i < info.label_confidence.size()) pj["label_confidence"] = info.label_confidence[i];
    pj["perimeter_cm"] = p.panels[i].perimeter();
    panels[p.panels[i].name] = pj;
  }
  block["panels"] = panels;
  Json pairs = Json::array();
  for (size_t i = 0; i < info.connectivity.size(); ++i)
    for (size_t j = i + 1; j < info.connectivity[i].size(); ++j)
      pairs.push_back({{"panels", {p.panels[i].name, p.panels[j].name}}, {"probability", info.connectivity[i][j]}});
  block["pairs"] = pairs;
  std::vector<Boundary> bs = make_boundaries(p);
  Json seams = Json::array();
  for (const Seam& s : sp.seams) {
    auto side = [&](int panel, const BoundaryInterval& iv) {
      return Json{{"panel", p.panels[panel].name},
                  {"from_cm", iv.start_cm},
                  {"to_cm", iv.end_cm(bs[panel].length())},
                  {"length_cm", iv.length_cm}};
    };
    seams.push_back({{"a", side(s.panel_a, s.a)},
                     {"b", side(s.panel_b, s.b)},
                     {"direction", s.reversed ? "opposite" : "same"},
                     {"type", seam_type_name(s.type)},
                     {"gathering", s.gathering()},
                     {"confidence", s.confidence}});
  }
  block["seams"] = seams;
  return block;
}

Json to_stitched_json(const StitchedPattern& sp, const PredictionInfo& info) {
  GarmentCodeWriteOptions o;
  o.force_dialect = true;
  o.dialect = Dialect::kGarmentCode;
  o.units_in_meter = 100;
  Json j = to_garmentcode_json(sp.pattern, o);
  j["seamnet"] = seamnet_block(sp, info);
  return j;
}

}  // namespace seamnet
