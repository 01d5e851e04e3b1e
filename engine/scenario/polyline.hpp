#pragma once

#include <vector>

#include "engine/scenario/scenario.hpp"

namespace minav::engine {

/// The projection of a point onto a Polyline.
struct PolylineProjection {
  Point2 foot;         ///< Closest point of the (end-extended) polyline.
  double arc_m = 0.0;  ///< Arc length of the foot (< 0 before the start, > length after the end).
  double lateral_m = 0.0;  ///< Signed distance to the foot: positive left of the path direction.
  int segment = 0;         ///< Index of the segment of the foot.
};

/// An immutable planar polyline with its arc lengths: the taught path. Consecutive points closer
/// than 1e-9 m are merged. Before its start and after its end the polyline continues as the
/// straight extension of its first and last segments, so that a point beside the end (or
/// slightly past it) has a lateral distance rather than a distance to the end point.
class Polyline {
 public:
  /// Throws minav::InputError when fewer than 2 distinct points remain.
  explicit Polyline(const std::vector<Point2>& points);

  [[nodiscard]] const std::vector<Point2>& points() const { return points_; }
  [[nodiscard]] double length_m() const { return arc_.back(); }
  /// Arc length of vertex i.
  [[nodiscard]] double arc_at_vertex(int i) const { return arc_[static_cast<std::size_t>(i)]; }
  /// Signed heading change at interior vertex i (1 .. size-2), in (-pi, pi], positive = left.
  [[nodiscard]] double turn_at_vertex(int i) const;
  /// The point at arc length s (extended past both ends).
  [[nodiscard]] Point2 point_at(double arc_m) const;

  /// The closest point among the segments that overlap the arc interval [min_arc_m, max_arc_m]
  /// (all segments when the interval covers the whole path). A foot at an interior vertex gets
  /// its sign from the bisector of the two segments' directions. Ties go to the smaller arc,
  /// except that with a `heading` (any length) a segment running along it wins a tie (within
  /// 1e-9 m) against one running against it: on a path that comes back along itself (a round
  /// trip), the leg being driven.
  [[nodiscard]] PolylineProjection project(const Point2& q, double min_arc_m, double max_arc_m,
                                           const Point2* heading = nullptr) const;
  /// project() over the whole path.
  [[nodiscard]] PolylineProjection project(const Point2& q) const;

 private:
  std::vector<Point2> points_;
  std::vector<double> arc_;      // arc_[i] = arc length of points_[i]
  std::vector<Point2> tangent_;  // unit direction of segment i
};

}  // namespace minav::engine
