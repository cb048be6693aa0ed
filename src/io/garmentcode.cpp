#include "seamnet/io/garmentcode.h"

#include <cmath>
#include <map>
#include <set>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"

namespace seamnet {
namespace {

constexpr double kMaxCoordCm = 1e4;   // 100 m: anything larger is not a garment
constexpr size_t kMaxPanels = 5000;
constexpr size_t kMaxVertices = 100000;
constexpr double kMinEdgeCm = 1e-6;

// Walks a JSON document keeping the element path for messages.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& msg) const {
    throw ParseError(source_, path, msg);
  }
  const Json& member(const Json& obj, const std::string& key, const std::string& path) const {
    if (!obj.is_object()) fail(path, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(path, "missing field '" + key + "'");
    return *it;
  }
  double number(const Json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number, got " + type_name(v));
    double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, "number is not finite");
    return x;
  }
  int integer(const Json& v, const std::string& path) const {
    if (!v.is_number_integer() && !(v.is_number_float() && std::floor(v.get<double>()) == v.get<double>()))
      fail(path, "expected an integer, got " + type_name(v));
    double x = v.get<double>();
    if (std::abs(x) > 1e9) fail(path, "integer out of range");
    return static_cast<int>(x);
  }
  const Json& array(const Json& v, const std::string& path, size_t min_size = 0, size_t max_size = SIZE_MAX) const {
    if (!v.is_array()) fail(path, "expected a list, got " + type_name(v));
    if (v.size() < min_size || v.size() > max_size) {
      std::string want = min_size == max_size ? std::to_string(min_size)
                                              : std::to_string(min_size) + " or more";
      fail(path, "expected " + want + " items, got " + std::to_string(v.size()));
    }
    return v;
  }
  Vec2 vec2(const Json& v, const std::string& path) const {
    array(v, path, 2, 2);
    return Vec2(number(v[0], path + "[0]"), number(v[1], path + "[1]"));
  }
  Vec3 vec3(const Json& v, const std::string& path) const {
    array(v, path, 3, 3);
    return Vec3(number(v[0], path + "[0]"), number(v[1], path + "[1]"), number(v[2], path + "[2]"));
  }
  static std::string type_name(const Json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "a list";
    return "an object";
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

std::string edge_path(const std::string& panel, size_t k) {
  return "pattern.panels." + panel + ".edges[" + std::to_string(k) + "]";
}

Vec2 rel_to_abs(const Vec2& p0, const Vec2& p1, const Vec2& uv) {
  Vec2 d = p1 - p0;
  return p0 + uv.x() * d + uv.y() * perp(d);
}

Vec2 abs_to_rel(const Vec2& p0, const Vec2& p1, const Vec2& c) {
  Vec2 d = p1 - p0;
  double dd = d.squaredNorm();
  Vec2 r = c - p0;
  return Vec2(r.dot(d) / dd, r.dot(perp(d)) / dd);
}

struct Context {
  double to_cm = 1;        // multiply file units by this
  bool absolute = false;   // curvature_coords == "absolute"
  bool saw_list_curvature = false;
  bool saw_object_curvature = false;
};

Curve read_curve(const Reader& rd, const Json& edge, const std::string& path, const Vec2& p0, const Vec2& p1,
                 Context& ctx) {
  auto it = edge.find("curvature");
  if (it == edge.end() || it->is_null()) return Curve::line(p0, p1);
  const Json& cv = *it;
  const std::string cpath = path + ".curvature";
  auto control = [&](const Json& v, const std::string& p) {
    Vec2 uv = rd.vec2(v, p);
    if (ctx.absolute) return Vec2(uv * ctx.to_cm);
    return rel_to_abs(p0, p1, uv);
  };
  if (cv.is_array()) {
    ctx.saw_list_curvature = true;
    return Curve::quadratic(p0, control(cv, cpath), p1);
  }
  if (!cv.is_object()) rd.fail(cpath, "expected a [u, v] list or a {type, params} object, got " + Reader::type_name(cv));
  ctx.saw_object_curvature = true;
  const Json& type = rd.member(cv, "type", cpath);
  if (!type.is_string()) rd.fail(cpath + ".type", "expected a string");
  const std::string t = type.get<std::string>();
  const Json& params = rd.member(cv, "params", cpath);
  const std::string ppath = cpath + ".params";
  rd.array(params, ppath);
  if (t == "quadratic") {
    // [[u, v]] (GarmentCode) or a flat [u, v].
    if (params.size() == 2 && params[0].is_number()) return Curve::quadratic(p0, control(params, ppath), p1);
    rd.array(params, ppath, 1, 1);
    return Curve::quadratic(p0, control(params[0], ppath + "[0]"), p1);
  }
  if (t == "cubic") {
    rd.array(params, ppath, 2, 2);
    return Curve::cubic(p0, control(params[0], ppath + "[0]"), control(params[1], ppath + "[1]"), p1);
  }
  if (t == "circle") {
    rd.array(params, ppath, 3, 3);
    double r = rd.number(params[0], ppath + "[0]") * ctx.to_cm;
    double large = rd.number(params[1], ppath + "[1]");
    double right = rd.number(params[2], ppath + "[2]");
    if (!(r > 0)) rd.fail(ppath + "[0]", "circle radius must be positive");
    double half = 0.5 * (p1 - p0).norm();
    if (r < half * (1 - 1e-3))
      rd.fail(ppath + "[0]", "circle radius " + std::to_string(r) + " cm is shorter than half the chord (" +
                                 std::to_string(half) + " cm)");
    return Curve::arc_through(p0, p1, r, large != 0, right != 0);
  }
  rd.fail(cpath + ".type", "unknown curvature type '" + t + "' (expected quadratic, cubic or circle)");
}

Panel read_panel(const Reader& rd, const std::string& name, const Json& pj, Context& ctx) {
  const std::string path = "pattern.panels." + name;
  if (!pj.is_object()) rd.fail(path, "expected an object, got " + Reader::type_name(pj));
  Panel panel;
  panel.name = name;
  const Json& verts = rd.array(rd.member(pj, "vertices", path), path + ".vertices", 2, kMaxVertices);
  for (size_t i = 0; i < verts.size(); ++i) {
    std::string vp = path + ".vertices[" + std::to_string(i) + "]";
    Vec2 v = rd.vec2(verts[i], vp) * ctx.to_cm;
    if (v.cwiseAbs().maxCoeff() > kMaxCoordCm) rd.fail(vp, "coordinate beyond 100 m: not a garment (wrong units?)");
    panel.vertices.push_back(v);
  }
  const Json& edges = rd.array(rd.member(pj, "edges", path), path + ".edges", 2, kMaxVertices);
  const int nv = static_cast<int>(panel.vertices.size());
  for (size_t k = 0; k < edges.size(); ++k) {
    const std::string ep = edge_path(name, k);
    const Json& ej = edges[k];
    if (!ej.is_object()) rd.fail(ep, "expected an object, got " + Reader::type_name(ej));
    const Json& endpoints = rd.array(rd.member(ej, "endpoints", ep), ep + ".endpoints", 2, 2);
    Edge e;
    e.v0 = rd.integer(endpoints[0], ep + ".endpoints[0]");
    e.v1 = rd.integer(endpoints[1], ep + ".endpoints[1]");
    for (int i : {0, 1}) {
      int v = i == 0 ? e.v0 : e.v1;
      if (v < 0 || v >= nv)
        rd.fail(ep + ".endpoints[" + std::to_string(i) + "]",
                "vertex index " + std::to_string(v) + " out of range (panel has " + std::to_string(nv) + " vertices)");
    }
    if (e.v0 == e.v1) rd.fail(ep + ".endpoints", "edge starts and ends at the same vertex");
    const Vec2& p0 = panel.vertices[e.v0];
    const Vec2& p1 = panel.vertices[e.v1];
    if ((p1 - p0).norm() < kMinEdgeCm) rd.fail(ep, "zero-length edge (its two vertices coincide)");
    e.curve = read_curve(rd, ej, ep, p0, p1, ctx);
    double len = e.curve.length();
    if (!std::isfinite(len) || len < kMinEdgeCm) rd.fail(ep, "edge has zero or non-finite length");
    for (auto it = ej.begin(); it != ej.end(); ++it)
      if (it.key() != "endpoints" && it.key() != "curvature") e.extra[it.key()] = it.value();
    panel.edges.push_back(std::move(e));
  }
  for (size_t k = 0; k < panel.edges.size(); ++k) {
    size_t next = (k + 1) % panel.edges.size();
    if (panel.edges[k].v1 != panel.edges[next].v0)
      rd.fail(edge_path(name, next) + ".endpoints",
              "edges do not form one closed loop: edge " + std::to_string(k) + " ends at vertex " +
                  std::to_string(panel.edges[k].v1) + " but edge " + std::to_string(next) + " starts at vertex " +
                  std::to_string(panel.edges[next].v0));
  }
  if (pj.contains("translation")) panel.translation = rd.vec3(pj["translation"], path + ".translation") * ctx.to_cm;
  if (pj.contains("rotation")) panel.rotation_deg = rd.vec3(pj["rotation"], path + ".rotation");
  for (auto it = pj.begin(); it != pj.end(); ++it) {
    const std::string& k = it.key();
    if (k != "vertices" && k != "edges" && k != "translation" && k != "rotation") panel.extra[k] = it.value();
  }
  double area = panel.signed_area();
  if (!std::isfinite(area) || std::abs(area) < 1e-6) rd.fail(path, "panel has zero area");
  return panel;
}

bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

}  // namespace

std::string find_self_intersection(const Panel& panel) {
  // Flatten each edge, remember which edge each segment belongs to.
  std::vector<Vec2> pts;
  std::vector<int> seg_edge;
  for (size_t k = 0; k < panel.edges.size(); ++k) {
    std::vector<Vec2> p = panel.edges[k].curve.flatten(0.02);
    for (size_t i = 0; i + 1 < p.size(); ++i) {
      pts.push_back(p[i]);
      seg_edge.push_back(static_cast<int>(k));
    }
  }
  const size_t n = pts.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 &a = pts[i], &b = pts[(i + 1) % n];
    Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours across the loop start
      const Vec2 &c = pts[j], &d = pts[(j + 1) % n];
      if (std::max(c.x(), d.x()) < lo.x() || std::min(c.x(), d.x()) > hi.x() ||
          std::max(c.y(), d.y()) < lo.y() || std::min(c.y(), d.y()) > hi.y())
        continue;
      if (segments_cross(a, b, c, d))
        return "edges " + std::to_string(seg_edge[i]) + " and " + std::to_string(seg_edge[j]) + " cross";
    }
  }
  return "";
}

Pattern parse_garmentcode(const std::string& text, const std::string& source, const GarmentCodeReadOptions& options) {
  Reader rd(source);
  Json doc;
  try {
    doc = Json::parse(text, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::exception& e) {
    size_t byte = 0;
    if (auto* pe = dynamic_cast<const nlohmann::json::parse_error*>(&e)) byte = pe->byte;
    // Turn the byte offset into a line number a person can go to.
    size_t line = 1;
    for (size_t i = 0; i < std::min(byte, text.size()); ++i) line += text[i] == '\n';
    if (byte == 0) throw ParseError(source, "", std::string("invalid JSON: ") + e.what());
    throw ParseError(source, "", "invalid JSON at line " + std::to_string(line) + " (byte " + std::to_string(byte) +
                                     "): " + e.what());
  }
  if (!doc.is_object()) rd.fail("", "expected a JSON object at the top level, got " + Reader::type_name(doc));
  const Json& pat = rd.member(doc, "pattern", "");
  if (!pat.is_object()) rd.fail("pattern", "expected an object");
  const Json& panels = rd.member(pat, "panels", "pattern");
  if (!panels.is_object()) rd.fail("pattern.panels", "expected an object of named panels, got " + Reader::type_name(panels));
  if (panels.empty()) rd.fail("pattern.panels", "pattern has no panels");
  if (panels.size() > kMaxPanels) rd.fail("pattern.panels", "more than " + std::to_string(kMaxPanels) + " panels");

  Pattern out;
  out.source = source;
  Context ctx;
  if (doc.contains("properties")) {
    const Json& props = doc["properties"];
    if (!props.is_object()) rd.fail("properties", "expected an object");
    if (props.contains("units_in_meter")) {
      double u = rd.number(props["units_in_meter"], "properties.units_in_meter");
      if (!(u > 0) || u > 1e6) rd.fail("properties.units_in_meter", "must be a positive number of units per metre");
      out.units_in_meter = u;
    }
    if (props.contains("curvature_coords")) {
      const Json& cc = props["curvature_coords"];
      if (!cc.is_string() || (cc != "relative" && cc != "absolute"))
        rd.fail("properties.curvature_coords", "expected \"relative\" or \"absolute\"");
      ctx.absolute = cc == "absolute";
    }
  }
  ctx.to_cm = 100.0 / out.units_in_meter;

  for (auto it = panels.begin(); it != panels.end(); ++it) {
    out.panels.push_back(read_panel(rd, it.key(), it.value(), ctx));
    std::string why = find_self_intersection(out.panels.back());
    if (!why.empty()) {
      if (options.strict) rd.fail("pattern.panels." + it.key(), "boundary intersects itself: " + why);
      out.warnings.push_back("pattern.panels." + it.key() + ": boundary intersects itself: " + why);
    }
  }
  if (ctx.saw_list_curvature && !ctx.saw_object_curvature) out.dialect = Dialect::kPattern2021;
  else if (!ctx.saw_object_curvature && out.units_in_meter != 100 && !pat.contains("panel_order"))
    out.dialect = Dialect::kPattern2021;

  std::map<std::pair<int, int>, size_t> used;  // (panel, edge) → stitch index
  if (pat.contains("stitches")) {
    const Json& st = rd.array(pat["stitches"], "pattern.stitches");
    for (size_t s = 0; s < st.size(); ++s) {
      const std::string sp = "pattern.stitches[" + std::to_string(s) + "]";
      const Json& sj = rd.array(st[s], sp, 2);
      if (sj.size() > 3) rd.fail(sp, "expected 2 edge references and an optional \"right_wrong\", got " +
                                         std::to_string(sj.size()) + " items");
      Stitch stitch;
      for (int side = 0; side < 2; ++side) {
        const std::string rp = sp + "[" + std::to_string(side) + "]";
        const Json& ref = sj[side];
        const Json& pn = rd.member(ref, "panel", rp);
        if (!pn.is_string()) rd.fail(rp + ".panel", "expected a panel name");
        int pi = out.panel_index(pn.get<std::string>());
        if (pi < 0) rd.fail(rp + ".panel", "no panel named '" + pn.get<std::string>() + "'");
        int ei = rd.integer(rd.member(ref, "edge", rp), rp + ".edge");
        int ne = static_cast<int>(out.panels[pi].edges.size());
        if (ei < 0 || ei >= ne)
          rd.fail(rp + ".edge", "edge " + std::to_string(ei) + " out of range (panel '" + pn.get<std::string>() +
                                    "' has " + std::to_string(ne) + " edges)");
        auto [pos, fresh] = used.emplace(std::make_pair(pi, ei), s);
        if (!fresh)
          rd.fail(rp, "edge " + std::to_string(ei) + " of panel '" + pn.get<std::string>() +
                          "' is already in stitch " + std::to_string(pos->second));
        (side == 0 ? stitch.a : stitch.b) = EdgeRef{pi, ei};
      }
      if (sj.size() == 3) {
        if (!sj[2].is_string() || sj[2] != "right_wrong")
          rd.fail(sp + "[2]", "expected \"right_wrong\" as the third item");
        stitch.right_wrong = true;
      }
      out.stitches.push_back(stitch);
    }
  }

  // Everything else is kept verbatim.
  out.extra = Json::object();
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (it.key() != "pattern") {
      out.extra[it.key()] = it.value();
      continue;
    }
    Json rest = Json::object();
    for (auto pt = pat.begin(); pt != pat.end(); ++pt)
      if (pt.key() != "panels" && pt.key() != "stitches") rest[pt.key()] = pt.value();
    out.extra["pattern"] = rest;
  }
  // Loop directions carry GarmentCode's front/back convention only in its current dialect, and not
  // in files seamnet converted from DXF or SVG (their properties name the source format).
  out.garmentcode_loops = out.dialect == Dialect::kGarmentCode && !from_cad_or_svg(out);
  return out;
}

Pattern read_garmentcode(const std::string& path, const GarmentCodeReadOptions& options) {
  return parse_garmentcode(read_input_file(path), path, options);
}

Json to_garmentcode_json(const Pattern& pattern, const GarmentCodeWriteOptions& options) {
  const Dialect dialect = options.force_dialect ? options.dialect : pattern.dialect;
  const double units = options.units_in_meter > 0 ? options.units_in_meter : pattern.units_in_meter;
  const double from_cm = units / 100.0;

  Json panels = Json::object();
  for (const Panel& p : pattern.panels) {
    Json pj = Json::object();
    pj["translation"] = {p.translation.x() * from_cm, p.translation.y() * from_cm, p.translation.z() * from_cm};
    pj["rotation"] = {p.rotation_deg.x(), p.rotation_deg.y(), p.rotation_deg.z()};
    Json verts = Json::array();
    for (const Vec2& v : p.vertices) verts.push_back({v.x() * from_cm, v.y() * from_cm});
    pj["vertices"] = verts;
    Json edges = Json::array();
    for (const Edge& e : p.edges) {
      Json ej = Json::object();
      ej["endpoints"] = {e.v0, e.v1};
      const Curve& c = e.curve;
      const Vec2& p0 = c.start();
      const Vec2& p1 = c.end();
      switch (c.kind()) {
        case CurveKind::kLine: break;
        case CurveKind::kQuadratic: {
          Vec2 uv = abs_to_rel(p0, p1, c.control(0));
          if (dialect == Dialect::kPattern2021) ej["curvature"] = {uv.x(), uv.y()};
          else ej["curvature"] = {{"type", "quadratic"}, {"params", {{uv.x(), uv.y()}}}};
          break;
        }
        case CurveKind::kCubic: {
          Vec2 a = abs_to_rel(p0, p1, c.control(0)), b = abs_to_rel(p0, p1, c.control(1));
          ej["curvature"] = {{"type", "cubic"}, {"params", {{a.x(), a.y()}, {b.x(), b.y()}}}};
          break;
        }
        case CurveKind::kArc: {
          const double kPi = 3.14159265358979323846;
          int large = std::abs(c.sweep_rad()) > kPi ? 1 : 0;
          int right = c.sweep_rad() > 0 ? 1 : 0;
          ej["curvature"] = {{"type", "circle"}, {"params", {c.radius() * from_cm, large, right}}};
          break;
        }
      }
      for (auto it = e.extra.begin(); it != e.extra.end(); ++it) ej[it.key()] = it.value();
      edges.push_back(ej);
    }
    pj["edges"] = edges;
    for (auto it = p.extra.begin(); it != p.extra.end(); ++it) pj[it.key()] = it.value();
    panels[p.name] = pj;
  }
  Json stitches = Json::array();
  for (const Stitch& s : pattern.stitches) {
    Json sj = Json::array();
    sj.push_back({{"panel", pattern.panels.at(s.a.panel).name}, {"edge", s.a.edge}});
    sj.push_back({{"panel", pattern.panels.at(s.b.panel).name}, {"edge", s.b.edge}});
    if (s.right_wrong) sj.push_back("right_wrong");
    stitches.push_back(sj);
  }
  Json pat = Json::object();
  pat["panels"] = panels;
  pat["stitches"] = stitches;
  Json out = Json::object();
  bool wrote_pattern = false;
  for (auto it = pattern.extra.begin(); it != pattern.extra.end(); ++it) {
    if (it.key() == "pattern") {
      for (auto pt = it->begin(); pt != it->end(); ++pt) pat[pt.key()] = pt.value();
      out["pattern"] = pat;
      wrote_pattern = true;
    } else {
      out[it.key()] = it.value();
    }
  }
  if (!wrote_pattern) out["pattern"] = pat;
  if (!out.contains("properties") || !out["properties"].is_object()) out["properties"] = Json::object();
  if (units == std::floor(units) && units < 1e9) out["properties"]["units_in_meter"] = static_cast<int>(units);
  else out["properties"]["units_in_meter"] = units;
  out["properties"]["curvature_coords"] = "relative";  // the writer always writes relative control points
  return out;
}

void write_garmentcode(const Pattern& pattern, const std::string& path, const GarmentCodeWriteOptions& options) {
  write_file_atomic(path, to_garmentcode_json(pattern, options).dump(2) + "\n");
}

}  // namespace seamnet
