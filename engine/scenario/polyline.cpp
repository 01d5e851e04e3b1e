#include "engine/scenario/polyline.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"

namespace minav::engine {
namespace {

double cross(const Point2& a, const Point2& b) {
  return a.x * b.y - a.y * b.x;
}
Point2 sub(const Point2& a, const Point2& b) {
  return {a.x - b.x, a.y - b.y};
}
double norm(const Point2& a) {
  return std::hypot(a.x, a.y);
}

}  // namespace

Polyline::Polyline(const std::vector<Point2>& points) {
  for (const Point2& p : points) {
    if (!points_.empty() && norm(sub(p, points_.back())) < 1e-9)
      continue;
    points_.push_back(p);
  }
  if (points_.size() < 2) {
    throw InputError("a path needs at least 2 distinct points, got " +
                     std::to_string(points_.size()));
  }
  arc_.push_back(0.0);
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Point2 d = sub(points_[i + 1], points_[i]);
    const double l = norm(d);
    arc_.push_back(arc_.back() + l);
    tangent_.push_back({d.x / l, d.y / l});
  }
}

double Polyline::turn_at_vertex(int i) const {
  if (i <= 0 || i + 1 >= static_cast<int>(points_.size()))
    return 0.0;
  const Point2& a = tangent_[static_cast<std::size_t>(i - 1)];
  const Point2& b = tangent_[static_cast<std::size_t>(i)];
  return std::atan2(cross(a, b), a.x * b.x + a.y * b.y);
}

Point2 Polyline::point_at(double arc_m) const {
  const std::size_t n = tangent_.size();
  std::size_t i = 0;
  while (i + 1 < n && arc_m > arc_[i + 1])
    ++i;
  const double u = arc_m - arc_[i];
  return {points_[i].x + u * tangent_[i].x, points_[i].y + u * tangent_[i].y};
}

PolylineProjection Polyline::project(const Point2& q) const {
  return project(q, -std::numeric_limits<double>::infinity(),
                 std::numeric_limits<double>::infinity());
}

PolylineProjection Polyline::project(const Point2& q, double min_arc_m, double max_arc_m,
                                     const Point2* heading) const {
  constexpr double kTie_m = 1e-9;
  const int n = static_cast<int>(tangent_.size());
  PolylineProjection best;
  double best_distance = std::numeric_limits<double>::infinity();
  double best_along = 0.0;  // the best segment's direction . heading
  for (int i = 0; i < n; ++i) {
    const auto si = static_cast<std::size_t>(i);
    // Segment i covers [arc_[i], arc_[i+1]]; the first and last extend to -inf and +inf.
    const double lo = i == 0 ? -std::numeric_limits<double>::infinity() : arc_[si];
    const double hi = i == n - 1 ? std::numeric_limits<double>::infinity() : arc_[si + 1];
    if (hi < min_arc_m || lo > max_arc_m)
      continue;
    const double length = arc_[si + 1] - arc_[si];
    const Point2 r = sub(q, points_[si]);
    double u = r.x * tangent_[si].x + r.y * tangent_[si].y;
    if (i > 0)
      u = std::max(u, 0.0);
    if (i < n - 1)
      u = std::min(u, length);
    const Point2 foot{points_[si].x + u * tangent_[si].x, points_[si].y + u * tangent_[si].y};
    const double distance = norm(sub(q, foot));
    const double along =
        heading != nullptr ? tangent_[si].x * heading->x + tangent_[si].y * heading->y : 0.0;
    if (heading != nullptr && std::abs(distance - best_distance) <= kTie_m) {
      if (!(best_along < 0.0 && along > 0.0))
        continue;  // a tie keeps the smaller arc unless that one runs against the heading
    } else if (distance >= best_distance) {
      continue;  // strict: ties keep the smaller arc
    }
    best_distance = distance;
    best_along = along;
    best.foot = foot;
    best.arc_m = arc_[si] + u;
    best.segment = i;
    // Direction for the sign: the segment's, or the bisector at an interior vertex.
    Point2 t = tangent_[si];
    const bool at_start_vertex = i > 0 && u <= 0.0;
    const bool at_end_vertex = i < n - 1 && u >= length;
    if (at_start_vertex || at_end_vertex) {
      const Point2& a = at_start_vertex ? tangent_[si - 1] : tangent_[si];
      const Point2& b = at_start_vertex ? tangent_[si] : tangent_[si + 1];
      const Point2 bisector{a.x + b.x, a.y + b.y};
      if (norm(bisector) > 1e-12)
        t = bisector;
    }
    const double side = cross(t, sub(q, foot));
    best.lateral_m = side >= 0.0 ? distance : -distance;
  }
  return best;
}

}  // namespace minav::engine
