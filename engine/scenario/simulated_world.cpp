#include "engine/scenario/simulated_world.hpp"

#include <string>

#include "engine/scenario/placement_checks.hpp"
#include "engine/world/walker.hpp"

namespace minav::engine {
namespace {

world::Light to_world_light(const LightConfig& config) {
  world::Light light;
  light.name = std::string("scenario ") + to_string(config.type);
  light.position_m = {config.position[0], config.position[1], config.position[2]};
  light.intensity = config.intensity;
  switch (config.type) {
    case LightType::kPoint:
      light.type = world::Light::Type::kPoint;
      break;
    case LightType::kSpot:
      light.type = world::Light::Type::kSpot;
      light.direction =
          Eigen::Vector3d(config.direction[0], config.direction[1], config.direction[2])
              .normalized();
      light.outer_cone_deg = config.spot_angle_deg;
      light.inner_cone_deg = 0.75 * config.spot_angle_deg;
      break;
  }
  return light;
}

world::WalkerSpec to_walker_spec(const WalkerConfig& config, std::size_t index) {
  world::WalkerSpec spec;
  spec.name = "walker " + std::to_string(index);
  for (const Point2& p : config.waypoints)
    spec.waypoints_m.emplace_back(p.x, p.y);
  spec.speed_mps = config.speed_mps;
  spec.loop = config.loop;
  spec.start_time_s = config.start_time_s;
  spec.radius_m = config.radius_m;
  spec.height_m = config.height_m;
  return spec;
}

Eigen::Isometry3d isometry_of(const StampedPose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = pose.orientation.normalized().toRotationMatrix();
  X.translation() = pose.position_m;
  return X;
}

// A walker's feet frame to its upright capsule's centre.
Eigen::Isometry3d capsule_pose(const Eigen::Isometry3d& X_WF, double height_m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = X_WF.translation() + Eigen::Vector3d(0.0, 0.0, 0.5 * height_m);
  return X;
}

}  // namespace

world::WorldOptions world_options(const Scenario& scenario) {
  world::WorldOptions options;
  for (const LightConfig& light : scenario.lights)
    options.lights.push_back(to_world_light(light));
  for (std::size_t i = 0; i < scenario.repeat.walkers.size(); ++i)
    options.walkers.push_back(to_walker_spec(scenario.repeat.walkers[i], i));
  options.up_axis =
      scenario.world.up_axis == WorldUpAxis::kZ ? world::UpAxis::kZ : world::UpAxis::kY;
  options.scale = scenario.world.scale;
  options.two_sided = scenario.world.two_sided;
  return options;
}

SimulationScene::SimulationScene(const Scenario& scenario) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.world = world::load_world(scenario.world.file.string(), world_options(scenario));
  const world::CollisionMesh& collision = s.world.collision;
  s.collision_triangles.resize(collision.triangle_count());
  for (std::size_t t = 0; t < s.collision_triangles.size(); ++t) {
    s.collision_triangles[t] = {collision.indices[3 * t], collision.indices[3 * t + 1],
                                collision.indices[3 * t + 2]};
  }
  // A start pose in a wall or off the floor is bad input, refused before anything runs.
  s.placement = make_placement_checker(scenario, s.world);
  check_placements(scenario, *s.placement);
  const CameraConfig& camera = scenario.camera;
  render::CameraMount mount;
  mount.height_m = camera.height_m;
  mount.forward_m = camera.forward_m;
  mount.pitch_deg = camera.pitch_deg;
  s.X_RC = mount.X_RC();
  s.camera = render::PinholeCamera::from_hfov(camera.width, camera.height, camera.hfov_deg);
}

SimulationScene::~SimulationScene() = default;

namespace internal {

StampedPose odometry_pose(const Pose2D& odometry, double t_s) {
  StampedPose pose;
  pose.t_s = t_s;
  pose.position_m = {odometry.x_m, odometry.y_m, 0.0};
  pose.orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(odometry.yaw_rad, Eigen::Vector3d::UnitZ()));
  return pose;
}

SimulatedWorld::SimulatedWorld(const Scenario& scenario, SimulationScene::Impl& scene_parts,
                               bool walkers, double lighting_scale, double emissive,
                               double camera_rate_hz, std::mt19937_64& rng)
    : scene(scene_parts),
      world(scene_parts.world),
      walkers_visible(walkers),
      lighting(lighting_scale),
      emissive_scale(emissive),
      exposure(scenario.camera.exposure, 1.0 / camera_rate_hz) {
  PioneerParams params;
  params.time_step_s = scenario.physics.dt_s;
  physics = std::make_unique<PhysicsWorld>(params, rng);
  if (!scene.collision_triangles.empty()) {
    physics->add_static_mesh(world.collision.vertices, scene.collision_triangles,
                             scenario.world.file.string());
  }
  if (walkers) {
    for (const world::Walker& walker : world.walkers) {
      const Eigen::Isometry3d X_WF = world::walker_pose(walker.spec, 0.0);
      walker_bodies.push_back(physics->add_kinematic_capsule(
          walker.spec.radius_m, walker.spec.height_m, capsule_pose(X_WF, walker.spec.height_m)));
    }
  }
}

void SimulatedWorld::prepare_renderer() {
  renderer = &scene.renderer();
  renderer->set_walkers_visible(walkers_visible);
  renderer->set_lighting_scale(lighting);
  renderer->set_emissive_scale(emissive_scale);
  renderer->set_time(0.0);
}

void SimulatedWorld::move_walkers(double t_s) {
  for (std::size_t i = 0; i < walker_bodies.size(); ++i) {
    const world::WalkerSpec& spec = world.walkers[i].spec;
    physics->set_kinematic_pose(walker_bodies[i],
                                capsule_pose(world::walker_pose(spec, t_s), spec.height_m));
  }
}

const cv::Mat& SimulatedWorld::render(double t_s, const StampedPose& robot, double lighting_scale,
                                      const DevelopFrame& develop) {
  frame_exposure = exposure.exposure();
  shoot(t_s, robot, lighting_scale);
  if (develop)
    develop(image);
  exposure.meter(image);
  return image;
}

void SimulatedWorld::settle_exposure(double t_s, const StampedPose& robot, double lighting_scale,
                                     const DevelopFrame& develop) {
  if (!exposure.automatic())
    return;
  for (int i = 0; i < 4; ++i) {
    shoot(t_s, robot, lighting_scale);
    if (develop)
      develop(image);
    exposure.meter(image, true);
  }
}

void SimulatedWorld::shoot(double t_s, const StampedPose& robot, double lighting_scale) {
  renderer->set_lighting_scale(lighting_scale * exposure.exposure());
  renderer->set_emissive_scale(emissive_scale * exposure.exposure());
  renderer->set_time(t_s);
  renderer->render_gray_into(isometry_of(robot) * scene.X_RC, image);
}

}  // namespace internal
}  // namespace minav::engine
