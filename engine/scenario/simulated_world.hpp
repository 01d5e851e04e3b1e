#pragma once
// What the phases of a run simulate, shared by runner.cpp: the scene (world, renderer, camera
// mount, placement checks) and one phase's world (its Bullet world, walkers, lighting and the
// camera's exposure). Internal to engine/scenario/.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <random>
#include <vector>

#include "engine/io/tum.hpp"
#include "engine/physics/odometry.hpp"
#include "engine/physics/physics_world.hpp"
#include "engine/physics/placement.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/renderer.hpp"
#include "engine/scenario/exposure.hpp"
#include "engine/scenario/runner.hpp"
#include "engine/scenario/scenario.hpp"
#include "engine/world/world.hpp"

namespace minav::engine {

struct SimulationScene::Impl {
  world::World world;
  std::vector<std::array<std::uint32_t, 3>> collision_triangles;
  render::PinholeCamera camera;
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();
  /// Where the robot fits in the world (start poses, a kidnap's put-down).
  std::unique_ptr<PlacementChecker> placement;

  // Built on first use, on the thread that renders: the teach steps its physics meanwhile.
  render::Renderer& renderer() {
    if (!renderer_)
      renderer_ = std::make_unique<render::Renderer>(world, camera);
    return *renderer_;
  }

 private:
  std::unique_ptr<render::Renderer> renderer_;
};

namespace internal {

/// The TUM pose of a planar odometry pose at time t.
[[nodiscard]] StampedPose odometry_pose(const Pose2D& odometry, double t_s);

/// What the camera does to a rendered frame before it is metered and handed on (motion blur, an
/// occlusion, the sensor's noise); empty: nothing.
using DevelopFrame = std::function<void(cv::Mat&)>;

/// One phase's simulated world: the shared scene (mesh, renderer) set up for the phase's lighting
/// and walkers, and the phase's own Bullet world with the robot and the walkers' kinematic
/// bodies.
struct SimulatedWorld {
  SimulationScene::Impl& scene;
  const world::World& world;
  std::unique_ptr<PhysicsWorld> physics;
  std::vector<KinematicBodyId> walker_bodies;
  render::Renderer* renderer = nullptr;  // set by prepare_renderer()
  bool walkers_visible;
  double lighting, emissive_scale;
  ExposureControl exposure;
  cv::Mat image;
  double frame_exposure = 1.0;  // the exposure of the last frame render() returned

  SimulatedWorld(const Scenario& scenario, SimulationScene::Impl& scene, bool walkers,
                 double lighting, double emissive_scale, double camera_rate_hz,
                 std::mt19937_64& rng);

  /// Builds the scene's renderer if no phase has yet (on the calling thread, which is then the
  /// one that renders) and sets it up for this phase.
  void prepare_renderer();

  /// Moves every walker to where it is at time t (reached at the end of the next step).
  void move_walkers(double t_s);

  /// The camera image at time t with the robot base at `robot` under the lighting scale
  /// `lighting_scale`, at the exposure the camera chose from the frames before, developed by
  /// `develop`; the developed frame is then metered for the next one.
  const cv::Mat& render(double t_s, const StampedPose& robot, double lighting_scale,
                        const DevelopFrame& develop = {});

  /// Lets the auto-exposure settle at the phase's first pose before its first frame (a camera
  /// switched on before the robot moves): a few frames metered all the way, none recorded.
  void settle_exposure(double t_s, const StampedPose& robot, double lighting_scale,
                       const DevelopFrame& develop = {});

 private:
  void shoot(double t_s, const StampedPose& robot, double lighting_scale);
};

}  // namespace internal
}  // namespace minav::engine
