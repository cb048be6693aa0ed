#pragma once
/// One boundary curve of a panel: a line, a quadratic or cubic Bézier, or a circular arc, in
/// panel-local 2D coordinates (cm, Y up).
///
/// Every curve is parametrised by t ∈ [0, 1] from `start()` to `end()`. Evaluation is exact;
/// lengths of Béziers are computed by adaptive Gauss–Legendre quadrature to ~1e-12 relative.
/// Splitting is exact (de Casteljau for Béziers, the same circle for arcs), so a split curve traces
/// the same points as the original.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace seamnet {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// perp(x, y) = (−y, x): the left normal of a direction in the Y-up frame.
inline Vec2 perp(const Vec2& v) { return Vec2(-v.y(), v.x()); }
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// p ↦ s·R(θ)·M(p) + offset, M = (x ↦ −x) when `mirror_x`: the map Curve::transformed applies.
Vec2 transform_point(const Vec2& p, double scale, double angle_rad, const Vec2& offset, bool mirror_x = false);

enum class CurveKind { kLine, kQuadratic, kCubic, kArc };

const char* curve_kind_name(CurveKind kind);

class Curve {
 public:
  Curve() = default;
  static Curve line(const Vec2& p0, const Vec2& p1);
  static Curve quadratic(const Vec2& p0, const Vec2& c, const Vec2& p1);
  static Curve cubic(const Vec2& p0, const Vec2& c1, const Vec2& c2, const Vec2& p1);
  /// Arc of the circle (center, radius) from angle `angle0_rad`, sweeping `sweep_rad` (positive =
  /// counter-clockwise in the Y-up frame).
  static Curve arc(const Vec2& center, double radius, double angle0_rad, double sweep_rad);
  /// SVG-style arc from p0 to p1 with the given radius; `large_arc` picks the longer of the two
  /// arcs, `ccw` its direction (GarmentCode's `right` = 1 is ccw). A radius shorter than half the
  /// chord is raised to half the chord, as SVG does.
  static Curve arc_through(const Vec2& p0, const Vec2& p1, double radius, bool large_arc, bool ccw);

  CurveKind kind() const { return kind_; }
  const Vec2& start() const { return p_[0]; }
  const Vec2& end() const { return p_[3]; }
  /// Control points: quadratic → control(0); cubic → control(0), control(1).
  const Vec2& control(int i) const { return p_[1 + i]; }
  const Vec2& center() const { return p_[1]; }
  double radius() const { return radius_; }
  double angle0_rad() const { return angle0_; }
  double sweep_rad() const { return sweep_; }

  /// Point at parameter t ∈ [0, 1].
  Vec2 point(double t) const;
  /// dC/dt at t.
  Vec2 derivative(double t) const;
  /// Unit tangent at t (direction of travel).
  Vec2 tangent(double t) const;
  /// Arc length from 0 to t.
  double length(double t = 1.0) const;
  /// Parameter t at which length(t) == s (s clamped to [0, length()]).
  double param_at_length(double s) const;
  /// Exact split at t: (curve on [0, t], curve on [t, 1]).
  std::pair<Curve, Curve> split(double t) const;
  /// The same curve traversed from end to start.
  Curve reversed() const;
  /// Sum of (x dy − y dx) / 2 along the curve; summed over a closed loop this is its signed area.
  double area_contribution() const;
  /// Polyline approximation whose chord error is ≤ tol_cm. Includes both end points.
  std::vector<Vec2> flatten(double tol_cm) const;
  /// Applies p ↦ s·R(θ)·p + offset (with an optional mirror x ↦ −x first).
  Curve transformed(double scale, double angle_rad, const Vec2& offset, bool mirror_x = false) const;

 private:
  CurveKind kind_ = CurveKind::kLine;
  Vec2 p_[4] = {Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};  // start, c1/center, c2, end
  double radius_ = 0, angle0_ = 0, sweep_ = 0;
};

}  // namespace seamnet
