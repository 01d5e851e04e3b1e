#pragma once

// Shared by the Bullet-facing sources of engine/physics/ only; never included by public headers.
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace minav::engine::internal {

// Collision groups: wheels and caster meet only the floor; the chassis meets everything.
inline constexpr int kGroupFloor = 1 << 6;
inline constexpr int kGroupChassis = 1 << 7;
inline constexpr int kGroupWheel = 1 << 8;
inline constexpr int kGroupStatic = 1 << 9;
inline constexpr int kGroupKinematic = 1 << 10;

// Tags in btCollisionObject::getUserIndex(), to classify contacts.
inline constexpr int kTagFloor = 1;
inline constexpr int kTagStatic = 2;
inline constexpr int kTagKinematic = 3;
inline constexpr int kTagChassis = 4;
inline constexpr int kTagWheel = 5;

inline btVector3 to_bt(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

inline btTransform to_bt(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.rotation());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), to_bt(X.translation()));
}

inline double wrap_angle(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

}  // namespace minav::engine::internal
