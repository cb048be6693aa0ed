#pragma once
/// The pattern model: a Pattern holds Panels; a Panel is one closed loop of Edges over its own
/// vertex list, in panel-local 2D coordinates (cm, Y up), plus the 3D placement GarmentCode gives it.
///
/// Orientation: panels are stored exactly as read (GarmentCode mixes clockwise and
/// counter-clockwise loops; the writer must give back the input's loop direction and vertex order).
/// Every arc-length position in seamnet — Boundary, Seam intervals, the `seamnet` output block — is
/// measured along the *stored* loop from the start of edge 0. The clockwise view the paper works in
/// is derived where it is needed (`Boundary::is_clockwise`, `Boundary::to_clockwise`).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "seamnet/geometry/curve.h"

namespace seamnet {

using Json = nlohmann::ordered_json;

/// One boundary edge: from vertex v0 to vertex v1 of its panel, with its exact curve.
struct Edge {
  int v0 = 0;
  int v1 = 0;
  Curve curve;
  Json extra = Json::object();  ///< fields we do not interpret (e.g. GarmentCode's `label`)
};

/// Construction marks that CAD exports carry (DXF-AAMA layers 4/80–83, 13, 8, 7). GarmentCode
/// patterns have none. Panel-local cm, same frame as the vertices.
struct PanelMarks {
  std::vector<Vec2> notches;                     ///< #N notch positions (on or near the boundary)
  std::vector<Vec2> drill_holes;                 ///< #D
  std::vector<std::vector<Vec2>> internal_lines; ///< polylines
  std::vector<Vec2> grain_line;                  ///< 2 points, or empty
  bool empty() const { return notches.empty() && drill_holes.empty() && internal_lines.empty() && grain_line.empty(); }
};

/// One panel: #V vertices, #E edges forming one closed loop (edges[k].v1 == edges[k+1].v0).
struct Panel {
  std::string name;
  std::vector<Vec2> vertices;  ///< #V, cm
  std::vector<Edge> edges;     ///< #E, in loop order
  Vec3 translation = Vec3::Zero();   ///< cm
  Vec3 rotation_deg = Vec3::Zero();  ///< XYZ Euler angles, degrees
  Json extra = Json::object();       ///< fields we do not interpret (e.g. `label`)
  PanelMarks marks;                  ///< from CAD imports; empty for GarmentCode

  /// Sum of the edge lengths (cm).
  double perimeter() const;
  /// Signed area (cm²): positive for counter-clockwise loops.
  double signed_area() const;
  /// Axis-aligned bounding box of the curves flattened to 1e-3 cm: (min, max).
  std::pair<Vec2, Vec2> bbox() const;
  /// 3D position of a panel-local point: R·[x, y, 0] + translation, R = Rx·Ry·Rz.
  Vec3 to_3d(const Vec2& p) const;
  /// Applies p ↦ R(angle)·M(p) + offset (M = x ↦ −x when `mirror_x`; transform_point) to the
  /// vertices, curves and marks. Vertex order, lengths and arc-length positions are unchanged; a
  /// mirror reverses the loop's direction.
  void transform(double angle_rad, const Vec2& offset = Vec2::Zero(), bool mirror_x = false);
  /// Splits edge k at curve parameter t (exactly) into two edges; the new vertex is appended to
  /// `vertices`. Edges after k shift by one. Returns the new vertex index.
  int split_edge(int k, double t);
};

/// A GarmentCode stitch: two whole edges sewn together. By default the end of `a` meets the start
/// of `b` (they run in opposite directions); with `right_wrong` start meets start.
struct EdgeRef {
  int panel = -1;
  int edge = -1;
  bool operator==(const EdgeRef& o) const { return panel == o.panel && edge == o.edge; }
};

struct Stitch {
  EdgeRef a, b;
  bool right_wrong = false;
};

enum class Dialect { kGarmentCode, kPattern2021 };

struct Pattern {
  std::string source;            ///< the file it came from (for messages)
  std::vector<Panel> panels;     ///< in file order (the model must never rely on this order)
  std::vector<Stitch> stitches;
  Dialect dialect = Dialect::kGarmentCode;
  double units_in_meter = 100;   ///< units of the source file; geometry here is always cm
  /// Loop directions follow GarmentCode's drawing: front pieces counter-clockwise, back pieces
  /// drawn mirrored, clockwise (GarmentCode JSON of the current dialect). False for DXF and SVG
  /// input, whose loops run as the file draws them (a mirrored DXF copy the other way), for JSON
  /// converted from them (properties.source_format DXF-… or SVG) and for the 2021 dialect (its
  /// templates mix directions: left and right trouser pieces run opposite ways).
  bool garmentcode_loops = true;
  Json extra = Json::object();   ///< the rest of the source document (parameters, properties …)
  std::vector<std::string> warnings;  ///< problems found while reading that did not stop it

  int panel_index(const std::string& name) const;  ///< −1 when absent
};

/// The same pattern turned by `angle_deg` (counter-clockwise in the Y-up frame) about each panel's
/// local origin: vertices, curves and marks. Loop order, lengths and arc-length positions are
/// unchanged, so seams found on the turned copy apply to the original as they are.
Pattern rotated(const Pattern& pattern, double angle_deg);
/// The same pattern reflected x ↦ −x in each panel's frame (vertex order kept, so every loop runs
/// the other way round; lengths and arc-length positions unchanged).
Pattern mirrored(const Pattern& pattern);
/// The same pattern `factor` times larger (each panel about its local origin): arc-length
/// positions scale by `factor`, the loop order is kept.
Pattern scaled(const Pattern& pattern, double factor);
/// The panels `which` reflected x ↦ −x each in its own frame, as `mirrored` does for all.
Pattern with_panels_mirrored(const Pattern& pattern, const std::vector<int>& which);
/// Whether the pattern was read from, or converted from, a DXF or SVG file
/// (properties.source_format "DXF-…" or "SVG"): its loops run as that file drew them.
bool from_cad_or_svg(const Pattern& pattern);

/// The pattern as the held-out evaluations give it (`eval stitches --anonymise`): panels in an
/// order shuffled by `seed`, named panel_0, panel_1, … in that order, without the `label` fields
/// of panels and edges and with zero translation and rotation; stitches follow their panels. The
/// geometry (vertex order, loop direction, edges) is unchanged. `original` (if given) receives,
/// per panel of the result, its index in `pattern`. The same seed gives the same order on every
/// platform (Fisher–Yates over std::mt19937_64).
Pattern anonymised(const Pattern& pattern, uint64_t seed, std::vector<int>* original = nullptr);
/// The seed `eval stitches --anonymise run_seed` shuffles the file named `filename` (its name
/// without folders) with: each file its own order, the same on every run.
uint64_t anonymise_seed_for_file(uint64_t run_seed, const std::string& filename);

/// Throws seamnet::Error when the panel is not one closed loop or has degenerate geometry.
void validate_panel(const Panel& panel);

}  // namespace seamnet
