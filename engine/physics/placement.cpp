#include "engine/physics/placement.hpp"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "core/error.hpp"
#include "engine/physics/internal/bullet_common.hpp"

namespace minav::engine {

using namespace internal;

namespace {

// The chassis' collision margin in PhysicsWorld (pioneer_robot.cpp): the same box meets walls.
constexpr double kChassisMarginM = 0.005;

// Reports the first contact at or inside zero distance, as PhysicsWorld's collision test does.
struct FirstContact : btCollisionWorld::ContactResultCallback {
  std::optional<btVector3> at;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    if (!at && cp.getDistance() <= 0.0)
      at = cp.getPositionWorldOnB();
    return 0.0;
  }
};

std::string point_text(double x, double y) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.3f, %.3f) m", x, y);
  return text;
}

// Twice the signed area of (a, b, p).
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
}

}  // namespace

struct PlacementChecker::Bullet {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};
  std::unique_ptr<btTriangleMesh> mesh;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  btCollisionObject walls;
  btBoxShape chassis_shape;
  explicit Bullet(const btVector3& half_extents) : chassis_shape(half_extents) {
    chassis_shape.setMargin(kChassisMarginM);
  }
  ~Bullet() {
    if (mesh)
      world.removeCollisionObject(&walls);
  }
};

PlacementChecker::PlacementChecker(const PioneerParams& params,
                                   std::span<const Eigen::Vector3d> vertices_m,
                                   std::span<const std::array<std::uint32_t, 3>> triangles,
                                   std::vector<FloorTriangle> floor)
    : params_(params),
      floor_(std::move(floor)),
      extent_min_(Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity())),
      extent_max_(Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity())) {
  validate(params_);
  for (const FloorTriangle& t : floor_) {
    for (const Eigen::Vector2d& p : t) {
      extent_min_ = extent_min_.cwiseMin(p);
      extent_max_ = extent_max_.cwiseMax(p);
    }
  }
  for (const Eigen::Vector3d& v : vertices_m) {
    extent_min_ = extent_min_.cwiseMin(v.head<2>());
    extent_max_ = extent_max_.cwiseMax(v.head<2>());
  }
  const double lz = params_.chassis_top_z_m - params_.chassis_bottom_z_m;
  bullet_ = std::make_unique<Bullet>(
      btVector3(0.5 * params_.chassis_length_m, 0.5 * params_.chassis_width_m, 0.5 * lz));
  if (triangles.empty())
    return;
  bullet_->mesh = std::make_unique<btTriangleMesh>(true, true);
  for (const auto& t : triangles) {
    for (const std::uint32_t index : t) {
      if (index >= vertices_m.size())
        throw InputError("PlacementChecker: a triangle refers to a missing vertex");
    }
    bullet_->mesh->addTriangle(to_bt(vertices_m[t[0]]), to_bt(vertices_m[t[1]]),
                               to_bt(vertices_m[t[2]]));
  }
  bullet_->shape = std::make_unique<btBvhTriangleMeshShape>(bullet_->mesh.get(), true);
  bullet_->walls.setCollisionShape(bullet_->shape.get());
  bullet_->world.addCollisionObject(&bullet_->walls);
}

PlacementChecker::~PlacementChecker() = default;

bool PlacementChecker::within_extent(double x_m, double y_m) const {
  if (!(extent_min_.x() <= extent_max_.x()))
    return true;
  return extent_min_.x() <= x_m && x_m <= extent_max_.x() && extent_min_.y() <= y_m &&
         y_m <= extent_max_.y();
}

bool PlacementChecker::on_floor(const Eigen::Vector2d& p) const {
  for (const FloorTriangle& t : floor_) {
    const double d0 = cross(t[0], t[1], p);
    const double d1 = cross(t[1], t[2], p);
    const double d2 = cross(t[2], t[0], p);
    // Inside or on an edge, whatever the triangle's winding.
    const bool has_negative = d0 < 0.0 || d1 < 0.0 || d2 < 0.0;
    const bool has_positive = d0 > 0.0 || d1 > 0.0 || d2 > 0.0;
    if (!(has_negative && has_positive))
      return true;
  }
  return false;
}

std::string PlacementChecker::problem_at(double x_m, double y_m, double yaw_rad) const {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  // A point of the base frame (forward, left) in the world.
  const auto world_point = [&](double forward, double left) {
    return Eigen::Vector2d(x_m + c * forward - s * left, y_m + s * forward + c * left);
  };
  if (bullet_->mesh) {
    const Eigen::Vector2d centre = world_point(params_.chassis_center_x_m, 0.0);
    const double cz = 0.5 * (params_.chassis_bottom_z_m + params_.chassis_top_z_m);
    btCollisionObject chassis;
    chassis.setCollisionShape(&bullet_->chassis_shape);
    chassis.setWorldTransform(btTransform(btQuaternion(btVector3(0.0, 0.0, 1.0), yaw_rad),
                                          btVector3(centre.x(), centre.y(), cz)));
    FirstContact contact;
    bullet_->world.contactTest(&chassis, contact);
    if (contact.at) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "its chassis (%.3f x %.3f m, %.3f to %.3f m above the floor) overlaps the "
                    "world's geometry at (%.3f, %.3f, %.3f) m",
                    params_.chassis_length_m, params_.chassis_width_m, params_.chassis_bottom_z_m,
                    params_.chassis_top_z_m, contact.at->x(), contact.at->y(), contact.at->z());
      return text;
    }
  }
  if (!floor_.empty()) {
    const double half_track = 0.5 * params_.track_m;
    const double caster_x = params_.caster_swivel_x_m - params_.caster_trail_m;
    const struct {
      const char* name;
      Eigen::Vector2d at;
    } supports[] = {{"base origin", world_point(0.0, 0.0)},
                    {"left wheel", world_point(0.0, half_track)},
                    {"right wheel", world_point(0.0, -half_track)},
                    {"caster", world_point(caster_x, 0.0)}};
    for (const auto& support : supports) {
      if (!on_floor(support.at)) {
        return std::string("its ") + support.name + " at " +
               point_text(support.at.x(), support.at.y()) + " is off the floor";
      }
    }
  }
  return "";
}

}  // namespace minav::engine
