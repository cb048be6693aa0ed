#pragma once
/// Arc-length parametrisation of a panel's closed boundary.
///
/// A boundary position s ∈ [0, L) is measured along the stored loop from the start of edge 0
/// (see pattern.h for why the stored loop, not the clockwise one). `locate` maps s to (edge, t),
/// `position` maps back; both are exact up to the 1e-12 of the curve length inversion.

#include <vector>

#include "seamnet/pattern/pattern.h"

namespace seamnet {

/// A place on a boundary: edge index and curve parameter t ∈ [0, 1].
struct BoundaryPoint {
  int edge = 0;
  double t = 0;
};

/// Keeps a pointer to its panel: the panel must outlive the Boundary and not move or change
/// (after copying or editing a Pattern, call make_boundaries again).
class Boundary {
 public:
  Boundary() = default;
  explicit Boundary(const Panel& panel);

  double length() const { return cumulative_.back(); }
  int edge_count() const { return static_cast<int>(edge_lengths_.size()); }
  /// Length of edge k (cm).
  double edge_length(int k) const { return edge_lengths_[k]; }
  /// Position where edge k starts.
  double edge_start(int k) const { return cumulative_[k]; }
  /// Wraps s into [0, L).
  double wrap(double s) const;
  /// Edge and parameter at position s (wrapped). A position exactly on a vertex belongs to the edge
  /// that starts there.
  BoundaryPoint locate(double s) const;
  /// Position of (edge, t).
  double position(int edge, double t) const;
  Vec2 point_at(double s) const;
  /// Unit tangent in the direction of the stored loop.
  Vec2 tangent_at(double s) const;
  /// True when the stored loop runs clockwise (negative signed area).
  bool is_clockwise() const { return clockwise_; }
  /// Maps a stored-loop position to the position on the clockwise loop that starts at the same
  /// point: s for clockwise panels, L − s otherwise (an involution).
  double to_clockwise(double s) const;
  /// n points at equal arc-length spacing, starting at s = 0: #n by 2.
  std::vector<Vec2> sample_uniform(int n) const;
  /// Polyline of the whole loop, chord error ≤ tol_cm, first point not repeated at the end.
  std::vector<Vec2> polyline(double tol_cm) const;
  /// Forward distance from a to b along the stored loop, in [0, L).
  double forward_distance(double a, double b) const { return wrap(b - a); }
  /// Distance between two positions along the loop, the shorter way round.
  double loop_distance(double a, double b) const {
    const double d = forward_distance(a, b);
    return d < length() - d ? d : length() - d;
  }

 private:
  const Panel* panel_ = nullptr;
  std::vector<double> edge_lengths_;
  std::vector<double> cumulative_{0.0};  // #E + 1
  bool clockwise_ = false;
};

}  // namespace seamnet
