#include "seamnet/raster/canonical.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "seamnet/core/error.h"
#include "seamnet/geometry/boundary.h"

namespace seamnet::raster {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;
// Two positions closer than this are the same place (cm).
constexpr double kTieCm = 1e-6;
// Edges shorter than this carry no shape (cm).
constexpr double kMinPieceCm = 1e-9;

double signed_angle(const Vec2& a, const Vec2& b) { return std::atan2(cross(a, b), a.dot(b)); }

bool is_full_circle(const Curve& c) {
  return c.kind() == CurveKind::kArc && std::abs(c.sweep_rad()) >= kTwoPi - 1e-9;
}

// Whether an arc of this sweep is the large one of its circle. Sweeps within 1e-6 rad of π (half
// circles) count as small: their two readings differ by ~1e-6·r, but rounding must not pick one
// for an arc and the other for the merge of its halves.
bool large_arc(double sweep) { return std::abs(sweep) > kPi + 1e-6; }

double quantise(double x, double grid) { return std::nearbyint(x / grid) * grid; }
Vec2 quantise(const Vec2& p, double grid) { return Vec2(quantise(p.x(), grid), quantise(p.y(), grid)); }

// Every arc rebuilt from its end points, radius and turn, so that an arc and the merge of its two
// halves are the same numbers (see the header). Full circles keep their centre.
Curve canonical_arc(const Curve& c) {
  if (is_full_circle(c)) return c;
  if ((c.end() - c.start()).norm() < 1e-9) return c;
  return Curve::arc_through(c.start(), c.end(), c.radius(), large_arc(c.sweep_rad()), c.sweep_rad() > 0);
}

Curve quantised(const Curve& c, double grid) {
  if (grid <= 0) return c;
  switch (c.kind()) {
    case CurveKind::kQuadratic: return Curve::quadratic(c.start(), quantise(c.control(0), grid), c.end());
    case CurveKind::kCubic:
      return Curve::cubic(c.start(), quantise(c.control(0), grid), quantise(c.control(1), grid), c.end());
    case CurveKind::kArc:
      if (is_full_circle(c)) {
        return Curve::arc(quantise(c.center(), grid), quantise(c.radius(), grid), c.angle0_rad(),
                          c.sweep_rad() > 0 ? kTwoPi : -kTwoPi);
      }
      return c;
    case CurveKind::kLine: return c;
  }
  return c;
}

double max_deviation(const Curve& x, const Curve& y) {
  double d = std::max((x.start() - y.start()).norm(), (x.end() - y.end()).norm());
  if (x.kind() == CurveKind::kQuadratic) d = std::max(d, (x.control(0) - y.control(0)).norm());
  if (x.kind() == CurveKind::kCubic) {
    d = std::max(d, (x.control(0) - y.control(0)).norm());
    d = std::max(d, (x.control(1) - y.control(1)).norm());
  }
  return d;
}

struct Candidate {
  int piece;
  double t;
  Vec2 p;
};

// Two passes so that the choice is a function of the point set, not of the order it is visited in:
// the highest y (within kTieCm), then the smallest x, then the smallest y.
int pick_top_left(const std::vector<Candidate>& c) {
  double ymax = -std::numeric_limits<double>::infinity();
  for (const Candidate& k : c) ymax = std::max(ymax, k.p.y());
  int best = -1;
  for (int i = 0; i < static_cast<int>(c.size()); ++i) {
    if (c[i].p.y() < ymax - kTieCm) continue;
    if (best < 0 || c[i].p.x() < c[best].p.x() || (c[i].p.x() == c[best].p.x() && c[i].p.y() < c[best].p.y()))
      best = i;
  }
  return best;
}

}  // namespace

// ------------------------------------------------------------------------------------------------
uint64_t SplitMix::next() {
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double SplitMix::uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }

double SplitMix::normal() {
  double u1 = uniform(), u2 = uniform();
  if (u1 < 1e-300) u1 = 1e-300;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

uint64_t mix_seed(uint64_t a, uint64_t b) {
  SplitMix m(a ^ (b * 0xD6E8FEB86659FD93ull + 0x632BE59BD9B4E019ull));
  return m.next();
}

// ------------------------------------------------------------------------------------------------
std::vector<double> axis_extrema(const Curve& c, int axis) {
  std::vector<double> out;
  auto keep = [&](double t) {
    if (t > 1e-12 && t < 1 - 1e-12) out.push_back(t);
  };
  switch (c.kind()) {
    case CurveKind::kLine: break;
    case CurveKind::kQuadratic: {
      double p0 = c.start()[axis], p1 = c.control(0)[axis], p2 = c.end()[axis];
      double den = p0 - 2 * p1 + p2;
      if (std::abs(den) > 1e-300) keep((p0 - p1) / den);
      break;
    }
    case CurveKind::kCubic: {
      double p0 = c.start()[axis], p1 = c.control(0)[axis], p2 = c.control(1)[axis], p3 = c.end()[axis];
      // d/dt / 3 = a t² + b t + k.
      double a = -p0 + 3 * p1 - 3 * p2 + p3, b = 2 * (p0 - 2 * p1 + p2), k = p1 - p0;
      double scale = std::abs(p0) + std::abs(p1) + std::abs(p2) + std::abs(p3) + 1e-300;
      if (std::abs(a) < 1e-14 * scale) {
        if (std::abs(b) > 1e-300) keep(-k / b);
      } else {
        double disc = b * b - 4 * a * k;
        if (disc >= 0) {
          double sq = std::sqrt(disc);
          // Numerically stable pair of roots.
          double q = -0.5 * (b + (b >= 0 ? sq : -sq));
          keep(q / a);
          if (std::abs(q) > 1e-300) keep(k / q);
        }
      }
      break;
    }
    case CurveKind::kArc: {
      double sweep = c.sweep_rad();
      if (std::abs(sweep) < 1e-300) break;
      // x is extreme at angles 0 and π, y at π/2 and 3π/2.
      const double targets[2] = {axis == 0 ? 0.0 : 0.5 * kPi, axis == 0 ? kPi : 1.5 * kPi};
      for (double target : targets) {
        double d = sweep > 0 ? target - c.angle0_rad() : c.angle0_rad() - target;
        d = std::fmod(d, kTwoPi);
        if (d < 0) d += kTwoPi;
        for (double t = d / std::abs(sweep); t < 1; t += kTwoPi / std::abs(sweep)) keep(t);
      }
      break;
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool merge_curves(const Curve& a, const Curve& b, double tol, Curve* merged) {
  if (a.kind() != b.kind()) return false;
  if ((a.end() - b.start()).norm() > tol) return false;
  switch (a.kind()) {
    case CurveKind::kLine: {
      Vec2 p0 = a.start(), m = a.end(), p3 = b.end();
      Vec2 d = p3 - p0;
      double len = d.norm();
      if (len <= tol) return false;
      if (std::abs(cross(d, m - p0)) / len > tol) return false;
      if ((m - p0).dot(d) <= 0 || (p3 - m).dot(d) <= 0) return false;
      *merged = Curve::line(p0, p3);
      return true;
    }
    case CurveKind::kArc: {
      if ((a.sweep_rad() > 0) != (b.sweep_rad() > 0)) return false;
      if ((a.center() - b.center()).norm() > tol || std::abs(a.radius() - b.radius()) > tol) return false;
      double total = a.sweep_rad() + b.sweep_rad();
      if (std::abs(total) > kTwoPi + 1e-6) return false;
      // The first piece's circle, not an average: a chain merged in any grouping then ends up
      // with the same radius, so a split arc merges back to the same numbers.
      const Vec2 c = a.center();
      const double r = a.radius();
      if (std::abs(total) >= kTwoPi - 1e-6) {
        if ((b.end() - a.start()).norm() > tol) return false;
        Vec2 d = a.start() - c;
        *merged = Curve::arc(c, r, std::atan2(d.y(), d.x()), total > 0 ? kTwoPi : -kTwoPi);
        return true;
      }
      if ((b.end() - a.start()).norm() < 1e-9) return false;
      *merged = Curve::arc_through(a.start(), b.end(), r, large_arc(total), total > 0);
      return true;
    }
    case CurveKind::kQuadratic: {
      Vec2 p0 = a.start(), a1 = a.control(0), m = a.end(), b1 = b.control(0), p3 = b.end();
      double la = (m - a1).norm(), lb = (b1 - m).norm();
      if (la + lb <= 0) return false;
      double t = la / (la + lb);
      if (t < 1e-6 || t > 1 - 1e-6) return false;
      Vec2 c = 0.5 * ((p0 + (a1 - p0) / t) + (b1 - t * p3) / (1 - t));
      Curve parent = Curve::quadratic(p0, c, p3);
      auto [x, y] = parent.split(t);
      if (max_deviation(x, a) > tol || max_deviation(y, b) > tol) return false;
      *merged = parent;
      return true;
    }
    case CurveKind::kCubic: {
      Vec2 p0 = a.start(), a1 = a.control(0), a2 = a.control(1), m = a.end();
      Vec2 b1 = b.control(0), b2 = b.control(1), p3 = b.end();
      double la = (m - a2).norm(), lb = (b1 - m).norm();
      if (la + lb <= 0) return false;
      double t = la / (la + lb);
      if (t < 1e-6 || t > 1 - 1e-6) return false;
      Vec2 c1 = p0 + (a1 - p0) / t;
      Vec2 c2 = p3 + (b2 - p3) / (1 - t);
      Curve parent = Curve::cubic(p0, c1, c2, p3);
      auto [x, y] = parent.split(t);
      if (max_deviation(x, a) > tol || max_deviation(y, b) > tol) return false;
      *merged = parent;
      return true;
    }
  }
  return false;
}

// ------------------------------------------------------------------------------------------------
CanonicalBoundary::CanonicalBoundary(const Panel& panel, const CanonOptions& options) : options_(options) {
  SEAMNET_CHECK(!panel.edges.empty(), "panel '" << panel.name << "' has no edges");
  Boundary stored(panel);
  stored_length_ = stored.length();
  SEAMNET_CHECK(stored_length_ > kMinPieceCm, "panel '" << panel.name << "' has a boundary of zero length");

  std::vector<CanonicalPiece> pieces;
  pieces.reserve(panel.edges.size());
  for (int k = 0; k < stored.edge_count(); ++k) {
    const Curve& c = panel.edges[k].curve;
    double len = stored.edge_length(k);
    if (len < kMinPieceCm && !pieces.empty()) {
      // No shape: the previous piece covers its stretch of the stored loop.
      pieces.back().stored_len_cm += len;
      continue;
    }
    pieces.push_back({c.kind() == CurveKind::kArc ? canonical_arc(c) : c, stored.edge_start(k), len});
  }
  // A zero-length first edge was kept; fold it into the last piece.
  if (pieces.size() > 1 && pieces.front().curve.length() < kMinPieceCm) {
    pieces.back().stored_len_cm += pieces.front().stored_len_cm;
    pieces.erase(pieces.begin());
  }

  // Merge until no junction joins one curve continuing. Each merge keeps the first piece's start.
  bool changed = true;
  while (changed && pieces.size() > 1) {
    changed = false;
    size_t j = 0;
    while (j < pieces.size() && pieces.size() > 1) {
      size_t k = (j + 1) % pieces.size();
      Curve merged;
      if (merge_curves(pieces[j].curve, pieces[k].curve, options.merge_tol_cm, &merged)) {
        pieces[j].curve = merged;
        pieces[j].stored_len_cm += pieces[k].stored_len_cm;
        pieces.erase(pieces.begin() + static_cast<long>(k));
        if (k < j) --j;
        changed = true;
      } else {
        ++j;
      }
    }
  }
  for (CanonicalPiece& p : pieces) p.curve = quantised(p.curve, options.control_grid_cm);
  pieces_ = std::move(pieces);
  finish();
  if (options.resample_spacing_cm > 0) resample(options.resample_spacing_cm);
}

void CanonicalBoundary::finish() {
  SEAMNET_CHECK(!pieces_.empty(), "canonical boundary has no pieces");
  double area = 0;
  for (const CanonicalPiece& p : pieces_) area += p.curve.area_contribution();
  if (area > 0) {
    std::reverse(pieces_.begin(), pieces_.end());
    for (CanonicalPiece& p : pieces_) p.curve = p.curve.reversed();
    reversed_ = !reversed_;
  }
  const int n = static_cast<int>(pieces_.size());
  std::vector<double> turn(n);
  for (int j = 0; j < n; ++j) {
    const Curve& prev = pieces_[(j + n - 1) % n].curve;
    double a = std::abs(signed_angle(prev.tangent(1.0), pieces_[j].curve.tangent(0.0)));
    turn[j] = a * 180.0 / kPi;
  }
  std::vector<Candidate> cands;
  for (int j = 0; j < n; ++j)
    if (turn[j] > options_.corner_deg) cands.push_back({j, 0.0, pieces_[j].curve.start()});

  int start = 0;
  if (!cands.empty()) {
    start = cands[pick_top_left(cands)].piece;
  } else if (n == 1 && is_full_circle(pieces_[0].curve)) {
    // One whole circle: restart it at its top, exactly.
    const Curve& c = pieces_[0].curve;
    double sweep = c.sweep_rad();
    double d = sweep > 0 ? 0.5 * kPi - c.angle0_rad() : c.angle0_rad() - 0.5 * kPi;
    d = std::fmod(d, kTwoPi);
    if (d < 0) d += kTwoPi;
    double u = d / kTwoPi;
    CanonicalPiece& p = pieces_[0];
    p.stored_from_cm += (reversed_ ? (1 - u) : u) * p.stored_len_cm;
    p.stored_from_cm = std::fmod(p.stored_from_cm, stored_length_);
    p.curve = Curve::arc(c.center(), c.radius(), 0.5 * kPi, sweep);
  } else {
    // No corner: start at the highest point, splitting the piece there.
    for (int j = 0; j < n; ++j) {
      const Curve& c = pieces_[j].curve;
      cands.push_back({j, 0.0, c.start()});
      for (double t : axis_extrema(c, 1)) cands.push_back({j, t, c.point(t)});
    }
    const Candidate& best = cands[pick_top_left(cands)];
    start = best.piece;
    if (best.t > 0) {
      CanonicalPiece p = pieces_[start];
      auto [first, second] = p.curve.split(best.t);
      double l1 = first.length(), l2 = second.length();
      double u = l1 / (l1 + l2);
      CanonicalPiece a = p, b = p;
      a.curve = first;
      b.curve = second;
      // The canonical order runs first → second; on the stored loop that is forward unless reversed.
      if (!reversed_) {
        a.stored_len_cm = u * p.stored_len_cm;
        b.stored_from_cm = p.stored_from_cm + a.stored_len_cm;
        b.stored_len_cm = p.stored_len_cm - a.stored_len_cm;
      } else {
        b.stored_len_cm = (1 - u) * p.stored_len_cm;
        a.stored_from_cm = p.stored_from_cm + b.stored_len_cm;
        a.stored_len_cm = p.stored_len_cm - b.stored_len_cm;
      }
      pieces_[start] = a;
      pieces_.insert(pieces_.begin() + start + 1, b);
      turn.insert(turn.begin() + start + 1, 0.0);
      start += 1;
    }
  }
  const int m = static_cast<int>(pieces_.size());
  std::rotate(pieces_.begin(), pieces_.begin() + start, pieces_.end());
  std::rotate(turn.begin(), turn.begin() + start, turn.end());
  turn_deg_ = turn;
  corners_.clear();
  for (int j = 0; j < m; ++j)
    if (turn_deg_[j] > options_.corner_deg) corners_.push_back(j);
  cumulative_.assign(1, 0.0);
  for (const CanonicalPiece& p : pieces_) cumulative_.push_back(cumulative_.back() + p.curve.length());
  SEAMNET_CHECK(length() > kMinPieceCm, "canonical boundary has zero length");
}

void CanonicalBoundary::resample(double spacing) {
  // Segment ends: the corners, or the start for a loop without corners.
  std::vector<double> ends;
  for (int j : corners_) ends.push_back(piece_start(j));
  if (ends.empty()) ends.push_back(0.0);
  std::vector<CanonicalPiece> out;
  const double L = length();
  for (size_t i = 0; i < ends.size(); ++i) {
    double a = ends[i], b = i + 1 < ends.size() ? ends[i + 1] : L;
    int n = std::max(1, static_cast<int>(std::lround((b - a) / spacing)));
    if (ends.size() == 1) n = std::max(n, 3);  // a closed loop needs at least three sides
    Vec2 prev = point_at(a);
    double sprev = to_stored(a);
    for (int k = 1; k <= n; ++k) {
      // The last point is the next corner (or the start) exactly; point_at and to_stored wrap L to 0.
      const double sig = k == n ? b : a + (b - a) * k / n;
      const Vec2 p = point_at(sig);
      const double s = to_stored(sig);
      CanonicalPiece piece;
      piece.curve = Curve::line(prev, p);
      double span = std::fmod(reversed_ ? sprev - s : s - sprev, stored_length_);
      if (span < 0) span += stored_length_;
      piece.stored_from_cm = reversed_ ? s : sprev;
      piece.stored_len_cm = span;
      out.push_back(piece);
      prev = p;
      sprev = s;
    }
  }
  pieces_ = std::move(out);
  finish();
}

double CanonicalBoundary::turn_deg(int j) const { return turn_deg_.at(j); }

double CanonicalBoundary::wrap(double sigma) const {
  double L = length();
  double w = std::fmod(sigma, L);
  if (w < 0) w += L;
  if (w >= L) w -= L;
  return w;
}

std::pair<int, double> CanonicalBoundary::locate(double sigma) const {
  sigma = wrap(sigma);
  auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), sigma);
  int j = std::clamp(static_cast<int>(it - cumulative_.begin()) - 1, 0, piece_count() - 1);
  double local = sigma - cumulative_[j];
  const Curve& c = pieces_[j].curve;
  return {j, std::clamp(c.param_at_length(local), 0.0, 1.0)};
}

Vec2 CanonicalBoundary::point_at(double sigma) const {
  auto [j, t] = locate(sigma);
  return pieces_[j].curve.point(t);
}

Vec2 CanonicalBoundary::tangent_at(double sigma) const {
  auto [j, t] = locate(sigma);
  return pieces_[j].curve.tangent(t);
}

double CanonicalBoundary::signed_area() const {
  double a = 0;
  for (const CanonicalPiece& p : pieces_) a += p.curve.area_contribution();
  return a;
}

std::pair<Vec2, Vec2> CanonicalBoundary::bbox() const {
  Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const CanonicalPiece& p : pieces_) {
    auto add = [&](const Vec2& q) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    };
    add(p.curve.start());
    add(p.curve.end());
    for (int axis = 0; axis < 2; ++axis)
      for (double t : axis_extrema(p.curve, axis)) add(p.curve.point(t));
  }
  return {lo, hi};
}

double CanonicalBoundary::to_stored(double sigma) const {
  sigma = wrap(sigma);
  auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), sigma);
  int j = std::clamp(static_cast<int>(it - cumulative_.begin()) - 1, 0, piece_count() - 1);
  double lambda = piece_length(j);
  double u = lambda > 0 ? (sigma - cumulative_[j]) / lambda : 0.0;
  const CanonicalPiece& p = pieces_[j];
  double s = p.stored_from_cm + (reversed_ ? 1 - u : u) * p.stored_len_cm;
  s = std::fmod(s, stored_length_);
  if (s < 0) s += stored_length_;
  return s;
}

double CanonicalBoundary::from_stored(double s) const {
  int best = 0;
  double best_over = std::numeric_limits<double>::infinity();
  double best_d = 0;
  for (int j = 0; j < piece_count(); ++j) {
    const CanonicalPiece& p = pieces_[j];
    double d = std::fmod(s - p.stored_from_cm, stored_length_);
    if (d < 0) d += stored_length_;
    double over = d - p.stored_len_cm;
    // Close to the stretch's start from below counts as inside too (wrap rounding).
    if (stored_length_ - d < 1e-9) {
      d = 0;
      over = -p.stored_len_cm;
    }
    if (over <= 0) {
      best = j;
      best_d = d;
      best_over = over;
      break;
    }
    if (over < best_over) {
      best = j;
      best_d = d;
      best_over = over;
    }
  }
  const CanonicalPiece& p = pieces_[best];
  double u = p.stored_len_cm > 0 ? std::clamp(best_d / p.stored_len_cm, 0.0, 1.0) : 0.0;
  if (reversed_) u = 1 - u;
  return wrap(cumulative_[best] + u * piece_length(best));
}

BoundaryInterval CanonicalBoundary::interval_from_stored(const BoundaryInterval& stored) const {
  const double L = length();
  if (stored.length_cm >= stored_length_ * (1 - 1e-9)) return {from_stored(stored.start_cm), L};
  double a = from_stored(stored.start_cm), b = from_stored(stored.start_cm + stored.length_cm);
  BoundaryInterval out;
  out.start_cm = reversed_ ? b : a;
  out.length_cm = wrap(reversed_ ? a - b : b - a);
  double expected = stored.length_cm * L / stored_length_;
  if (out.length_cm - expected > 0.5 * L) out.length_cm -= L;
  if (expected - out.length_cm > 0.5 * L) out.length_cm += L;
  out.length_cm = std::clamp(out.length_cm, 0.0, L);
  // A start a rounding error short of L is σ = 0.
  if (L - out.start_cm < 1e-9 * std::max(1.0, L)) out.start_cm = 0;
  return out;
}

BoundaryInterval CanonicalBoundary::interval_to_stored(const BoundaryInterval& canonical) const {
  const double L = length(), S = stored_length_;
  if (canonical.length_cm >= L * (1 - 1e-9)) return {to_stored(canonical.start_cm), S};
  const double a = to_stored(canonical.start_cm), b = to_stored(canonical.start_cm + canonical.length_cm);
  BoundaryInterval out;
  out.start_cm = reversed_ ? b : a;
  out.length_cm = std::fmod(reversed_ ? a - b : b - a, S);
  if (out.length_cm < 0) out.length_cm += S;
  const double expected = canonical.length_cm * S / L;
  if (out.length_cm - expected > 0.5 * S) out.length_cm -= S;
  if (expected - out.length_cm > 0.5 * S) out.length_cm += S;
  out.length_cm = std::clamp(out.length_cm, 0.0, S);
  if (S - out.start_cm < 1e-9 * std::max(1.0, S)) out.start_cm = 0;
  return out;
}

std::vector<int> group_panels(int n, const std::function<bool(int, int)>& same) {
  std::vector<int> group(static_cast<size_t>(n), -1);
  int next = 0;
  for (int i = 0; i < n; ++i) {
    if (group[i] >= 0) continue;
    group[i] = next;
    for (int j = i + 1; j < n; ++j)
      if (group[j] < 0 && same(i, j)) group[j] = next;
    ++next;
  }
  return group;
}

std::vector<int> congruent_panels(const std::vector<CanonicalBoundary>& panels, double tol_cm) {
  constexpr int kSamples = 128;
  const size_t n = panels.size();
  std::vector<std::vector<Vec2>> shape(n);
  for (size_t i = 0; i < n; ++i) {
    const double L = panels[i].length();
    const Vec2 origin = panels[i].point_at(0);
    for (int k = 0; k < kSamples; ++k) shape[i].push_back(panels[i].point_at(L * k / kSamples) - origin);
  }
  return group_panels(static_cast<int>(n), [&](int i, int j) {
    if (std::abs(panels[i].length() - panels[j].length()) > tol_cm) return false;
    for (int k = 0; k < kSamples; ++k)
      if ((shape[i][k] - shape[j][k]).norm() > tol_cm) return false;
    return true;
  });
}

CanonicalBoundary CanonicalBoundary::transformed(double scale, double angle_rad, bool mirror_x) const {
  CanonicalBoundary out = *this;
  for (CanonicalPiece& p : out.pieces_) p.curve = p.curve.transformed(scale, angle_rad, Vec2::Zero(), mirror_x);
  out.finish();
  return out;
}

CanonicalBoundary CanonicalBoundary::jittered(double sigma_cm, uint64_t seed) const {
  CanonicalBoundary out = *this;
  const int n = piece_count();
  if (n == 1 && is_full_circle(pieces_[0].curve)) {
    SplitMix rng(seed);
    Vec2 d(sigma_cm * rng.normal(), sigma_cm * rng.normal());
    const Curve& c = pieces_[0].curve;
    out.pieces_[0].curve = Curve::arc(c.center() + d, c.radius(), c.angle0_rad(), c.sweep_rad());
    out.finish();
    return out;
  }
  SplitMix rng(seed);
  std::vector<Vec2> d(n);
  for (int j = 0; j < n; ++j) d[j] = Vec2(sigma_cm * rng.normal(), sigma_cm * rng.normal());
  for (int j = 0; j < n; ++j) {
    const Curve& c = pieces_[j].curve;
    const Vec2 d0 = d[j], d1 = d[(j + 1) % n];
    Vec2 a = c.start() + d0, b = c.end() + d1;
    switch (c.kind()) {
      case CurveKind::kLine: out.pieces_[j].curve = Curve::line(a, b); break;
      case CurveKind::kQuadratic: out.pieces_[j].curve = Curve::quadratic(a, c.control(0) + 0.5 * (d0 + d1), b); break;
      case CurveKind::kCubic:
        out.pieces_[j].curve = Curve::cubic(a, c.control(0) + (2 * d0 + d1) / 3, c.control(1) + (d0 + 2 * d1) / 3, b);
        break;
      case CurveKind::kArc:
        if ((b - a).norm() < 1e-9) break;
        out.pieces_[j].curve = Curve::arc_through(a, b, c.radius(), large_arc(c.sweep_rad()), c.sweep_rad() > 0);
        break;
    }
  }
  out.finish();
  return out;
}

std::vector<CanonicalBoundary> canonicalise(const Pattern& pattern, const CanonOptions& options) {
  std::vector<CanonicalBoundary> out;
  out.reserve(pattern.panels.size());
  for (const Panel& p : pattern.panels) out.emplace_back(p, options);
  return out;
}

Pattern with_canonical_starts(const Pattern& pattern, std::vector<double>* offset_cm, const CanonOptions& options) {
  Pattern out = pattern;
  std::vector<int> shift(pattern.panels.size(), 0);
  if (offset_cm) offset_cm->assign(pattern.panels.size(), 0.0);
  for (size_t i = 0; i < pattern.panels.size(); ++i) {
    Panel& panel = out.panels[i];
    const int n = static_cast<int>(panel.edges.size());
    const CanonicalBoundary canon(pattern.panels[i], options);
    if (canon.corner_pieces().empty() || n < 2) continue;  // the canonical start lies inside an edge
    const Boundary b(pattern.panels[i]);
    const double s0 = canon.to_stored(0.0), L = b.length();
    int first = -1;
    double best = 1e-6 * std::max(1.0, L);
    for (int k = 0; k < n; ++k) {
      const double d = std::abs(b.edge_start(k) - s0);
      if (std::min(d, L - d) <= best) {
        best = std::min(d, L - d);
        first = k;
      }
    }
    if (first <= 0) continue;
    std::rotate(panel.edges.begin(), panel.edges.begin() + first, panel.edges.end());
    shift[i] = first;
    if (offset_cm) (*offset_cm)[i] = b.edge_start(first);
  }
  for (Stitch& st : out.stitches)
    for (EdgeRef* r : {&st.a, &st.b})
      if (r->panel >= 0 && static_cast<size_t>(r->panel) < shift.size() && r->edge >= 0) {
        const int n = static_cast<int>(out.panels[static_cast<size_t>(r->panel)].edges.size());
        r->edge = (r->edge - shift[static_cast<size_t>(r->panel)] + n) % n;
      }
  return out;
}

Pattern with_split_vertices_merged(const Pattern& pattern, const CanonOptions& options) {
  Pattern out = pattern;
  for (Panel& panel : out.panels) {
    // Merge forward from edge 0: the loop's start vertex stays, so positions keep their meaning.
    std::vector<Edge> edges;
    for (const Edge& e : panel.edges) {
      Curve merged;
      if (!edges.empty() && merge_curves(edges.back().curve, e.curve, options.merge_tol_cm, &merged)) {
        edges.back().curve = merged;
        edges.back().v1 = e.v1;
      } else {
        edges.push_back(e);
      }
    }
    if (edges.size() < 2) continue;  // a loop needs two edges: leave such a panel as it was
    std::vector<Vec2> vertices;
    for (size_t k = 0; k < edges.size(); ++k) {
      vertices.push_back(edges[k].curve.start());
      edges[k].v0 = static_cast<int>(k);
      edges[k].v1 = static_cast<int>((k + 1) % edges.size());
    }
    panel.vertices = std::move(vertices);
    panel.edges = std::move(edges);
  }
  out.stitches.clear();
  return out;
}

}  // namespace seamnet::raster
