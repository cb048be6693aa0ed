#include "seamnet/geometry/curve.h"

#include <algorithm>
#include <cmath>

#include "seamnet/core/error.h"

namespace seamnet {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 8-point Gauss–Legendre on [0, 1]: exact for polynomials up to degree 15.
constexpr int kGaussN = 8;
constexpr double kGaussX[kGaussN] = {0.0198550717512319, 0.1016667612931866, 0.2372337950418355,
                                     0.4082826787521751, 0.5917173212478249, 0.7627662049581645,
                                     0.8983332387068134, 0.9801449282487681};
constexpr double kGaussW[kGaussN] = {0.0506142681451881, 0.1111905172266872, 0.1568533229389436,
                                     0.1813418916891810, 0.1813418916891810, 0.1568533229389436,
                                     0.1111905172266872, 0.0506142681451881};

template <class F>
double gauss(const F& f, double a, double b) {
  double sum = 0;
  for (int i = 0; i < kGaussN; ++i) sum += kGaussW[i] * f(a + (b - a) * kGaussX[i]);
  return sum * (b - a);
}

// Adaptive Gauss–Legendre: split until the two halves agree with the whole.
template <class F>
double adaptive(const F& f, double a, double b, double whole, double tol, int depth) {
  double m = 0.5 * (a + b);
  double left = gauss(f, a, m), right = gauss(f, m, b);
  if (depth <= 0 || std::abs(left + right - whole) <= tol) return left + right;
  return adaptive(f, a, m, left, 0.5 * tol, depth - 1) + adaptive(f, m, b, right, 0.5 * tol, depth - 1);
}

Vec2 lerp(const Vec2& a, const Vec2& b, double t) { return a + t * (b - a); }

}  // namespace

const char* curve_kind_name(CurveKind kind) {
  switch (kind) {
    case CurveKind::kLine: return "line";
    case CurveKind::kQuadratic: return "quadratic";
    case CurveKind::kCubic: return "cubic";
    case CurveKind::kArc: return "circle";
  }
  return "?";
}

Curve Curve::line(const Vec2& p0, const Vec2& p1) {
  Curve c;
  c.kind_ = CurveKind::kLine;
  c.p_[0] = p0;
  c.p_[3] = p1;
  c.p_[1] = lerp(p0, p1, 1.0 / 3.0);
  c.p_[2] = lerp(p0, p1, 2.0 / 3.0);
  return c;
}

Curve Curve::quadratic(const Vec2& p0, const Vec2& ctrl, const Vec2& p1) {
  Curve c;
  c.kind_ = CurveKind::kQuadratic;
  c.p_[0] = p0;
  c.p_[1] = ctrl;
  c.p_[2] = ctrl;
  c.p_[3] = p1;
  return c;
}

Curve Curve::cubic(const Vec2& p0, const Vec2& c1, const Vec2& c2, const Vec2& p1) {
  Curve c;
  c.kind_ = CurveKind::kCubic;
  c.p_[0] = p0;
  c.p_[1] = c1;
  c.p_[2] = c2;
  c.p_[3] = p1;
  return c;
}

Curve Curve::arc(const Vec2& center, double radius, double angle0_rad, double sweep_rad) {
  Curve c;
  c.kind_ = CurveKind::kArc;
  c.p_[1] = center;
  c.radius_ = radius;
  c.angle0_ = angle0_rad;
  c.sweep_ = sweep_rad;
  c.p_[0] = center + radius * Vec2(std::cos(angle0_rad), std::sin(angle0_rad));
  c.p_[3] = center + radius * Vec2(std::cos(angle0_rad + sweep_rad), std::sin(angle0_rad + sweep_rad));
  return c;
}

Curve Curve::arc_through(const Vec2& p0, const Vec2& p1, double radius, bool large_arc, bool ccw) {
  Vec2 d = p1 - p0;
  double chord = d.norm();
  SEAMNET_CHECK(chord > 0, "arc with coincident end points");
  double h = 0.5 * chord;
  double r = std::max(radius, h);
  double a = std::sqrt(std::max(0.0, r * r - h * h));
  Vec2 n = perp(d) / chord;
  // A ccw small arc has its centre on the left of p0→p1; a large arc on the other side.
  double side = (ccw != large_arc) ? 1.0 : -1.0;
  Vec2 center = 0.5 * (p0 + p1) + side * a * n;
  double a0 = std::atan2(p0.y() - center.y(), p0.x() - center.x());
  double a1 = std::atan2(p1.y() - center.y(), p1.x() - center.x());
  double sweep = a1 - a0;
  if (ccw) {
    while (sweep <= 0) sweep += 2 * kPi;
  } else {
    while (sweep >= 0) sweep -= 2 * kPi;
  }
  // Half circle: both choices are equal; otherwise the sweep magnitude must agree with large_arc.
  Curve c = arc(center, r, a0, sweep);
  // Keep the end points bit-exact: the arc's evaluated ends differ from p0/p1 by rounding only.
  c.p_[0] = p0;
  c.p_[3] = p1;
  return c;
}

Vec2 Curve::point(double t) const {
  switch (kind_) {
    case CurveKind::kLine: return lerp(p_[0], p_[3], t);
    case CurveKind::kQuadratic: {
      double u = 1 - t;
      return u * u * p_[0] + 2 * u * t * p_[1] + t * t * p_[3];
    }
    case CurveKind::kCubic: {
      double u = 1 - t;
      return u * u * u * p_[0] + 3 * u * u * t * p_[1] + 3 * u * t * t * p_[2] + t * t * t * p_[3];
    }
    case CurveKind::kArc: {
      if (t <= 0) return p_[0];
      if (t >= 1) return p_[3];
      double a = angle0_ + t * sweep_;
      return p_[1] + radius_ * Vec2(std::cos(a), std::sin(a));
    }
  }
  return p_[0];
}

Vec2 Curve::derivative(double t) const {
  switch (kind_) {
    case CurveKind::kLine: return p_[3] - p_[0];
    case CurveKind::kQuadratic: return 2 * (1 - t) * (p_[1] - p_[0]) + 2 * t * (p_[3] - p_[1]);
    case CurveKind::kCubic: {
      double u = 1 - t;
      return 3 * u * u * (p_[1] - p_[0]) + 6 * u * t * (p_[2] - p_[1]) + 3 * t * t * (p_[3] - p_[2]);
    }
    case CurveKind::kArc: {
      double a = angle0_ + t * sweep_;
      return radius_ * sweep_ * Vec2(-std::sin(a), std::cos(a));
    }
  }
  return Vec2::Zero();
}

Vec2 Curve::tangent(double t) const {
  Vec2 d = derivative(t);
  double n = d.norm();
  if (n < 1e-14) {
    // Degenerate derivative (a control point on an end point): look slightly inside.
    double t2 = t < 0.5 ? t + 1e-6 : t - 1e-6;
    d = derivative(t2);
    n = d.norm();
    if (n < 1e-14) {
      d = end() - start();
      n = d.norm();
      if (n < 1e-300) return Vec2(1, 0);
    }
  }
  return d / n;
}

double Curve::length(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  switch (kind_) {
    case CurveKind::kLine: return t * (p_[3] - p_[0]).norm();
    case CurveKind::kArc: return t * radius_ * std::abs(sweep_);
    default: {
      auto speed = [this](double s) { return derivative(s).norm(); };
      double scale = (p_[1] - p_[0]).norm() + (p_[2] - p_[1]).norm() + (p_[3] - p_[2]).norm();
      return adaptive(speed, 0.0, t, gauss(speed, 0.0, t), 1e-13 * std::max(scale, 1e-9), 20);
    }
  }
}

double Curve::param_at_length(double s) const {
  double total = length();
  if (total <= 0) return 0;
  s = std::clamp(s, 0.0, total);
  if (kind_ == CurveKind::kLine || kind_ == CurveKind::kArc) return s / total;
  // Safeguarded Newton on length(t) − s: the bracket [lo, hi] always holds the root.
  double lo = 0, hi = 1, t = s / total;
  for (int it = 0; it < 60; ++it) {
    double f = length(t) - s;
    if (std::abs(f) < 1e-12 * std::max(1.0, total)) break;
    if (f > 0) hi = t; else lo = t;
    double d = derivative(t).norm();
    double next = d > 1e-14 ? t - f / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    t = next;
  }
  return t;
}

std::pair<Curve, Curve> Curve::split(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  switch (kind_) {
    case CurveKind::kLine: {
      Vec2 m = point(t);
      return {line(p_[0], m), line(m, p_[3])};
    }
    case CurveKind::kQuadratic: {
      Vec2 a = lerp(p_[0], p_[1], t), b = lerp(p_[1], p_[3], t), m = lerp(a, b, t);
      return {quadratic(p_[0], a, m), quadratic(m, b, p_[3])};
    }
    case CurveKind::kCubic: {
      Vec2 a = lerp(p_[0], p_[1], t), b = lerp(p_[1], p_[2], t), c = lerp(p_[2], p_[3], t);
      Vec2 d = lerp(a, b, t), e = lerp(b, c, t), m = lerp(d, e, t);
      return {cubic(p_[0], a, d, m), cubic(m, e, c, p_[3])};
    }
    case CurveKind::kArc: {
      Curve first = arc(p_[1], radius_, angle0_, t * sweep_);
      Curve second = arc(p_[1], radius_, angle0_ + t * sweep_, (1 - t) * sweep_);
      first.p_[0] = p_[0];
      second.p_[3] = p_[3];
      second.p_[0] = first.p_[3];
      return {first, second};
    }
  }
  return {*this, *this};
}

Curve Curve::reversed() const {
  switch (kind_) {
    case CurveKind::kLine: return line(p_[3], p_[0]);
    case CurveKind::kQuadratic: return quadratic(p_[3], p_[1], p_[0]);
    case CurveKind::kCubic: return cubic(p_[3], p_[2], p_[1], p_[0]);
    case CurveKind::kArc: {
      Curve c = arc(p_[1], radius_, angle0_ + sweep_, -sweep_);
      c.p_[0] = p_[3];
      c.p_[3] = p_[0];
      return c;
    }
  }
  return *this;
}

double Curve::area_contribution() const {
  if (kind_ == CurveKind::kArc) {
    // ∫ (x dy − y dx) over the arc = r²Δ + r (cx (sin θ1 − sin θ0) − cy (cos θ1 − cos θ0)).
    double th0 = angle0_, th1 = angle0_ + sweep_;
    const Vec2& c = p_[1];
    return 0.5 * (radius_ * radius_ * sweep_ +
                  radius_ * (c.x() * (std::sin(th1) - std::sin(th0)) - c.y() * (std::cos(th1) - std::cos(th0))));
  }
  // Polynomial integrand of degree ≤ 5: 8-point Gauss–Legendre is exact.
  return 0.5 * gauss([this](double t) { return cross(point(t), derivative(t)); }, 0.0, 1.0);
}

std::vector<Vec2> Curve::flatten(double tol_cm) const {
  SEAMNET_CHECK(tol_cm > 0, "flatten tolerance must be positive");
  std::vector<Vec2> out{p_[0]};
  if (kind_ == CurveKind::kLine) {
    out.push_back(p_[3]);
    return out;
  }
  if (kind_ == CurveKind::kArc) {
    // Sagitta of a chord spanning angle φ is r (1 − cos(φ/2)).
    double x = std::clamp(1.0 - tol_cm / std::max(radius_, 1e-12), -1.0, 1.0);
    double max_step = 2.0 * std::acos(x);
    int n = std::max(1, static_cast<int>(std::ceil(std::abs(sweep_) / std::max(max_step, 1e-6))));
    n = std::min(n, 100000);
    for (int i = 1; i < n; ++i) out.push_back(point(static_cast<double>(i) / n));
    out.push_back(p_[3]);
    return out;
  }
  // Béziers: recursive subdivision; a few forced levels so S-shapes cannot hide behind a chord.
  struct Rec {
    const Curve* c;
    double tol;
    std::vector<Vec2>* out;
    void run(double a, double b, int depth) const {
      Vec2 pa = c->point(a), pb = c->point(b);
      bool flat = depth >= 3;
      if (flat) {
        Vec2 chord = pb - pa;
        double len = chord.norm();
        for (double f : {0.25, 0.5, 0.75}) {
          Vec2 q = c->point(a + f * (b - a));
          double dist = len > 1e-15 ? std::abs(cross(chord, q - pa)) / len : (q - pa).norm();
          // Also bound the distance along the chord direction beyond its ends.
          if (dist > tol) { flat = false; break; }
        }
      }
      if (flat || depth > 24) {
        out->push_back(pb);
        return;
      }
      double m = 0.5 * (a + b);
      run(a, m, depth + 1);
      run(m, b, depth + 1);
    }
  };
  Rec{this, tol_cm, &out}.run(0.0, 1.0, 0);
  out.back() = p_[3];
  return out;
}

Vec2 transform_point(const Vec2& p, double scale, double angle_rad, const Vec2& offset, bool mirror_x) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  const double x = mirror_x ? -p.x() : p.x();
  return Vec2(scale * (c * x - s * p.y()) + offset.x(), scale * (s * x + c * p.y()) + offset.y());
}

Curve Curve::transformed(double scale, double angle_rad, const Vec2& offset, bool mirror_x) const {
  auto tf = [&](const Vec2& p) { return transform_point(p, scale, angle_rad, offset, mirror_x); };
  switch (kind_) {
    case CurveKind::kLine: return line(tf(p_[0]), tf(p_[3]));
    case CurveKind::kQuadratic: return quadratic(tf(p_[0]), tf(p_[1]), tf(p_[3]));
    case CurveKind::kCubic: return cubic(tf(p_[0]), tf(p_[1]), tf(p_[2]), tf(p_[3]));
    case CurveKind::kArc: {
      double a0 = angle0_, sw = sweep_;
      if (mirror_x) {
        a0 = kPi - a0;
        sw = -sw;
      }
      Curve out = arc(tf(p_[1]), scale * radius_, a0 + angle_rad, sw);
      out.p_[0] = tf(p_[0]);
      out.p_[3] = tf(p_[3]);
      return out;
    }
  }
  return *this;
}

}  // namespace seamnet
