#include "engine/scenario/runner.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <thread>

#include "core/error.hpp"
#include "engine/physics/physics_world.hpp"
#include "engine/render/renderer.hpp"
#include "engine/scenario/exposure.hpp"
#include "engine/scenario/polyline.hpp"
#include "engine/scenario/run_plan.hpp"
#include "engine/world/walker.hpp"
#include "engine/world/world.hpp"

namespace minav::engine {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

// Adds the wall time of a scope to a counter.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(total), start_(Clock::now()) {}
  ~ScopedTimer() { total_ += seconds_since(start_); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& total_;
  Clock::time_point start_;
};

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

StampedPose odometry_pose(const Pose2D& odometry, double t_s) {
  StampedPose pose;
  pose.t_s = t_s;
  pose.position_m = {odometry.x_m, odometry.y_m, 0.0};
  pose.orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(odometry.yaw_rad, Eigen::Vector3d::UnitZ()));
  return pose;
}

// A walker's feet frame to its upright capsule's centre.
Eigen::Isometry3d capsule_pose(const Eigen::Isometry3d& X_WF, double height_m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = X_WF.translation() + Eigen::Vector3d(0.0, 0.0, 0.5 * height_m);
  return X;
}

}  // namespace

struct SimulationScene::Impl {
  world::World world;
  std::vector<std::array<std::uint32_t, 3>> collision_triangles;
  render::PinholeCamera camera;
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();

  // Built on first use, on the thread that renders: the teach steps its physics meanwhile.
  render::Renderer& renderer() {
    if (!renderer_)
      renderer_ = std::make_unique<render::Renderer>(world, camera);
    return *renderer_;
  }

 private:
  std::unique_ptr<render::Renderer> renderer_;
};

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
  const CameraConfig& camera = scenario.camera;
  render::CameraMount mount;
  mount.height_m = camera.height_m;
  mount.forward_m = camera.forward_m;
  mount.pitch_deg = camera.pitch_deg;
  s.X_RC = mount.X_RC();
  s.camera = render::PinholeCamera::from_hfov(camera.width, camera.height, camera.hfov_deg);
}

SimulationScene::~SimulationScene() = default;

namespace {

// One phase's simulated world: the shared scene (mesh, renderer) set up for the phase's lighting
// and walkers, and the phase's own Bullet world with the robot and the walkers' kinematic bodies.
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

  SimulatedWorld(const Scenario& scenario, SimulationScene::Impl& scene, bool walkers,
                 double lighting, double emissive_scale, double camera_rate_hz,
                 std::mt19937_64& rng)
      : scene(scene),
        world(scene.world),
        walkers_visible(walkers),
        lighting(lighting),
        emissive_scale(emissive_scale),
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

  // Builds the scene's renderer if no phase has yet (on the calling thread, which is then the
  // one that renders) and sets it up for this phase.
  void prepare_renderer() {
    renderer = &scene.renderer();
    renderer->set_walkers_visible(walkers_visible);
    renderer->set_lighting_scale(lighting);
    renderer->set_emissive_scale(emissive_scale);
    renderer->set_time(0.0);
  }

  // Moves every walker to where it is at time t (reached at the end of the next step).
  void move_walkers(double t_s) {
    for (std::size_t i = 0; i < walker_bodies.size(); ++i) {
      const world::WalkerSpec& spec = world.walkers[i].spec;
      physics->set_kinematic_pose(walker_bodies[i],
                                  capsule_pose(world::walker_pose(spec, t_s), spec.height_m));
    }
  }

  // The camera image at time t with the robot base at `robot`, at the exposure the camera chose
  // from the frames before; the frame is then metered for the next one.
  const cv::Mat& render(double t_s, const StampedPose& robot) {
    frame_exposure = exposure.exposure();
    shoot(t_s, robot);
    exposure.meter(image);
    return image;
  }
  double frame_exposure = 1.0;  // the exposure of the last frame render() returned

  // Lets the auto-exposure settle at the phase's first pose before its first frame (a camera
  // switched on before the robot moves): a few frames metered all the way, none recorded.
  void settle_exposure(double t_s, const StampedPose& robot) {
    if (!exposure.automatic())
      return;
    for (int i = 0; i < 4; ++i) {
      shoot(t_s, robot);
      exposure.meter(image, true);
    }
  }

 private:
  void shoot(double t_s, const StampedPose& robot) {
    renderer->set_lighting_scale(lighting * exposure.exposure());
    renderer->set_emissive_scale(emissive_scale * exposure.exposure());
    renderer->set_time(t_s);
    renderer->render_gray_into(isometry_of(robot) * scene.X_RC, image);
  }
};

// A teach camera frame: when it is taken and where the robot base is.
struct TeachFramePose {
  double t_s = 0.0;
  StampedPose robot;
  Pose2D odometry;
};

// The teach's camera frames, from the thread that steps its physics (the driver follows ground
// truth, so its path does not depend on the images) to the thread that renders them.
class TeachFrameQueue {
 public:
  void push(const TeachFramePose& frame) {
    {
      const std::lock_guard lock(mutex_);
      frames_.push_back(frame);
    }
    changed_.notify_one();
  }
  // No more frames will come.
  void close() {
    {
      const std::lock_guard lock(mutex_);
      closed_ = true;
    }
    changed_.notify_one();
  }
  // Waits for the next frame; false once the queue is closed and empty.
  bool pop(TeachFramePose& frame) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return !frames_.empty() || closed_; });
    if (frames_.empty())
      return false;
    frame = frames_.front();
    frames_.pop_front();
    return true;
  }
  // The renderer gave up (an error): the physics stops at its next step.
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  [[nodiscard]] bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<TeachFramePose> frames_;
  bool closed_ = false;
  std::atomic<bool> cancelled_{false};
};

// Collects trajectories, collisions and timing for one phase.
class PhaseRecorder {
 public:
  PhaseRecorder(RunPhase phase, PhaseResult& result, double dt_s)
      : phase_(phase),
        result_(result),
        record_every_(std::max<std::int64_t>(1, std::llround(kTrajectoryPeriodS / dt_s))) {}

  // Whether this step is one where trajectories are sampled.
  [[nodiscard]] bool is_record_step(const PhysicsWorld& physics) const {
    return physics.step_count() % record_every_ == 0;
  }

  void record_pose(const PhysicsWorld& physics) {
    if (!is_record_step(physics))
      return;
    result_.ground_truth.push_back(physics.ground_truth());
    result_.odometry.push_back(odometry_pose(physics.odometry(), physics.time_s()));
  }

  // Returns true at the onset of a contact.
  bool check_collision(const PhysicsWorld& physics, int frame) {
    const bool collided = physics.robot_collided();
    const bool onset = collided && !was_colliding_;
    was_colliding_ = collided;
    if (onset) {
      ++result_.collisions;
      RunEvent event;
      event.t_s = physics.time_s();
      event.phase = phase_;
      event.kind = RunEventKind::kCollision;
      event.frame = frame;
      event.detail = "chassis contact";
      result_.events.push_back(event);
    }
    return onset;
  }

  // Why the phase ends after this step ("" to go on): a contact of the chassis or the step budget.
  std::string end_after_step(const PhysicsWorld& physics, int frame, std::int64_t step_budget) {
    if (check_collision(physics, frame))
      return "collision";
    if (physics.step_count() >= step_budget)
      return "timeout";
    return "";
  }

  void finish(const PhysicsWorld& physics, const std::string& reason, int frame,
              Clock::time_point start) {
    result_.timing.sim_time_s = physics.time_s();
    result_.timing.wall_time_s = seconds_since(start);
    // The final pose is always part of the trajectory.
    if (result_.ground_truth.empty() || result_.ground_truth.back().t_s < physics.time_s()) {
      result_.ground_truth.push_back(physics.ground_truth());
      result_.odometry.push_back(odometry_pose(physics.odometry(), physics.time_s()));
    }
    result_.end_reason = reason;
    RunEvent event;
    event.t_s = physics.time_s();
    event.phase = phase_;
    event.kind = RunEventKind::kEnd;
    event.frame = frame;
    event.detail = reason;
    result_.events.push_back(event);
  }

 private:
  RunPhase phase_;
  PhaseResult& result_;
  std::int64_t record_every_;
  bool was_colliding_ = false;
};

// A controller output waiting for the camera frame at which its command takes effect.
struct DueOutput {
  int frame = 0;     // the frame at which it takes effect
  double t_s = 0.0;  // capture time of the frame it was computed from
  ControllerOutput output;
};

// The repeat's camera faults (repeat.faults): the frame the controller receives in place of each
// rendered one, and an event at the first frame of each fault and at its first frame after it.
class CameraFaults {
 public:
  explicit CameraFaults(const std::vector<FaultConfig>& faults)
      : faults_(faults),
        active_(faults.size(), 0),
        keep_previous_(std::any_of(faults.begin(), faults.end(),
                                   [](const FaultConfig& f) { return f.frozen; })) {}

  // The frame handed on for `image`, captured as `frame` at `t_s` (valid until the next call).
  const cv::Mat& apply(const cv::Mat& image, int frame, double t_s, std::vector<RunEvent>& events) {
    if (faults_.empty())
      return image;
    std::vector<char> now(faults_.size(), 0);
    for (std::size_t i = 0; i < faults_.size(); ++i) {
      const FaultConfig& f = faults_[i];
      now[i] = f.start_s <= t_s && t_s < f.start_s + f.duration_s;
      if (active_[i] && !now[i])
        events.push_back(event(f, frame, t_s, "end"));
    }
    const FaultConfig* current = nullptr;
    for (std::size_t i = 0; i < faults_.size(); ++i) {
      if (!now[i])
        continue;
      current = &faults_[i];
      if (!active_[i]) {
        events.push_back(event(*current, frame, t_s, "start"));
        if (current->frozen && !previous_.empty())
          previous_.copyTo(held_);
        else
          held_ = cv::Mat::zeros(image.size(), image.type());
      }
    }
    active_ = std::move(now);
    if (keep_previous_)
      image.copyTo(previous_);
    return current != nullptr ? held_ : image;
  }

 private:
  static RunEvent event(const FaultConfig& f, int frame, double t_s, const char* edge) {
    RunEvent e;
    e.t_s = t_s;
    e.phase = RunPhase::kRepeat;
    e.kind = RunEventKind::kFault;
    e.frame = frame;
    e.detail = std::string(to_string(f.type)) + (f.frozen ? " (frozen) " : " ") + edge;
    return e;
  }

  const std::vector<FaultConfig>& faults_;
  std::vector<char> active_;  // per fault: active at the previous frame
  bool keep_previous_;        // a frozen fault needs the frame before it
  cv::Mat previous_;          // the previous rendered frame
  cv::Mat held_;              // what the active fault hands on
};

}  // namespace

PhaseResult run_teach(const Scenario& scenario, TeachFrameSink& sink, std::mt19937_64& rng,
                      const ProgressCallback& progress) {
  const Clock::time_point start = Clock::now();
  SimulationScene scene(scenario);
  return run_teach(scenario, scene, sink, rng, progress, start);
}

PhaseResult run_teach(const Scenario& scenario, SimulationScene& scene, TeachFrameSink& sink,
                      std::mt19937_64& rng, const ProgressCallback& progress,
                      std::optional<std::chrono::steady_clock::time_point> started) {
  const Clock::time_point start = started.value_or(Clock::now());
  PhaseResult result;
  SimulatedWorld sim(scenario, scene.parts(), false, scenario.teach.lighting,
                     scenario.teach.emissive_scale, scenario.teach.camera_rate_hz, rng);

  const Polyline path(scenario.teach.waypoints);
  const PurePursuitParams driver = PurePursuitParams::from(scenario.teach);
  const Pose2Config start_pose = teach_start_pose(scenario.teach);
  sim.physics->spawn_robot(start_pose.x, start_pose.y, radians(start_pose.yaw_deg));

  PhaseRecorder recorder(RunPhase::kTeach, result, scenario.physics.dt_s);
  const double dt = scenario.physics.dt_s;
  const FrameClock camera_clock(dt, scenario.teach.camera_rate_hz);
  const std::int64_t step_budget = camera_clock.steps_for(scenario.teach.timeout_s);

  // The physics drives the whole path on a thread of its own, handing over each camera frame's
  // pose, while this thread builds the renderer (on the first phase) and renders the frames in
  // order. The steps and their results are those of one thread doing both in turn.
  TeachFrameQueue queue;
  std::string end_reason;
  std::exception_ptr physics_error;
  std::thread physics_thread([&] {
    try {
      PurePursuitState driver_state;
      int frames = 0;
      PhysicsWorld& physics = *sim.physics;
      while (end_reason.empty() && !queue.cancelled()) {
        recorder.record_pose(physics);
        if (camera_clock.is_frame_step(physics.step_count())) {
          queue.push({physics.time_s(), physics.ground_truth(), physics.odometry()});
          ++frames;
        }
        const DriveCommand command =
            pure_pursuit_step(driver, path, driver_state, physics.ground_truth_2d(), dt);
        if (driver_state.finished) {
          end_reason = "finished";
          break;
        }
        {
          ScopedTimer timer(result.profile.physics_s);
          physics.set_command(command.v_mps, command.omega_radps);
          physics.step();
        }
        end_reason = recorder.end_after_step(physics, frames - 1, step_budget);
      }
    } catch (...) {
      physics_error = std::current_exception();
    }
    queue.close();
  });
  try {
    sim.prepare_renderer();
    result.profile.setup_s = seconds_since(start);
    TeachFramePose frame;
    while (queue.pop(frame)) {
      const cv::Mat* image = nullptr;
      {
        ScopedTimer timer(result.profile.render_s);
        if (result.frames == 0)
          sim.settle_exposure(frame.t_s, frame.robot);
        image = &sim.render(frame.t_s, frame.robot);
      }
      result.images.add(*image, sim.frame_exposure);
      {
        ScopedTimer timer(result.profile.client_s);
        sink.on_teach_frame(result.frames, frame.t_s, *image, frame.robot, frame.odometry);
      }
      ++result.frames;
      if (progress)
        progress(RunPhase::kTeach, result.frames, frame.t_s, seconds_since(start));
    }
  } catch (...) {
    queue.cancel();
    physics_thread.join();
    throw;
  }
  physics_thread.join();
  if (physics_error)
    std::rethrow_exception(physics_error);
  recorder.finish(*sim.physics, end_reason, result.frames - 1, start);
  return result;
}

PhaseResult run_repeat(const Scenario& scenario, RepeatController& controller, std::mt19937_64& rng,
                       const ProgressCallback& progress) {
  const Clock::time_point start = Clock::now();
  SimulationScene scene(scenario);
  return run_repeat(scenario, scene, controller, rng, progress, start);
}

PhaseResult run_repeat(const Scenario& scenario, SimulationScene& scene,
                       RepeatController& controller, std::mt19937_64& rng,
                       const ProgressCallback& progress,
                       std::optional<std::chrono::steady_clock::time_point> started) {
  const Clock::time_point start = started.value_or(Clock::now());
  PhaseResult result;
  SimulatedWorld sim(scenario, scene.parts(), true, scenario.repeat.lighting,
                     scenario.repeat.emissive_scale, scenario.repeat.camera_rate_hz, rng);
  sim.prepare_renderer();
  result.profile.setup_s = seconds_since(start);

  const Pose2Config start_pose = repeat_start_pose(scenario.repeat);
  sim.physics->spawn_robot(start_pose.x, start_pose.y, radians(start_pose.yaw_deg));

  PhaseRecorder recorder(RunPhase::kRepeat, result, scenario.physics.dt_s);
  const double dt = scenario.physics.dt_s;
  const FrameClock camera_clock(dt, scenario.repeat.camera_rate_hz);
  const std::int64_t step_budget = camera_clock.steps_for(scenario.repeat.timeout_s);
  // The command computed from frame k takes effect when frame k + delay is captured.
  const int delay = scenario.repeat.command_delay_frames;
  std::deque<DueOutput> due;   // outputs in frame order, each waiting for its frame
  double lost_since_s = -1.0;  // < 0: not lost
  CameraFaults faults(scenario.repeat.faults);
  std::string end_reason;
  // Applies the output due at `frame`, if any; returns why the phase ends ("" to go on).
  const auto apply_due = [&](PhysicsWorld& physics, int frame) -> std::string {
    if (due.empty() || due.front().frame != frame)
      return "";
    const DueOutput d = due.front();
    due.pop_front();
    if (d.output.lost) {
      ++result.lost_frames;
      if (lost_since_s < 0.0)
        lost_since_s = d.t_s;
    } else {
      lost_since_s = -1.0;
    }
    if (d.output.finished) {
      physics.set_command(0.0, 0.0);
      return "finished";
    }
    if (lost_since_s >= 0.0 && d.t_s - lost_since_s >= scenario.repeat.lost_timeout_s)
      return "lost";
    physics.set_command(d.output.command.v_mps, d.output.command.omega_radps);
    return "";
  };
  while (end_reason.empty()) {
    PhysicsWorld& physics = *sim.physics;
    const double t = physics.time_s();
    recorder.record_pose(physics);
    if (recorder.is_record_step(physics)) {
      for (std::size_t i = 0; i < sim.walker_bodies.size(); ++i) {
        const Eigen::Vector3d p = world::walker_pose(sim.world.walkers[i].spec, t).translation();
        result.walkers.push_back({t, static_cast<int>(i), p.x(), p.y()});
      }
    }
    if (camera_clock.is_frame_step(physics.step_count())) {
      const int frame = result.frames;
      // With a delay, an earlier frame's verdict may end the phase before this one is looked at.
      if (!(end_reason = apply_due(physics, frame)).empty())
        break;
      const cv::Mat* image = nullptr;
      {
        ScopedTimer timer(result.profile.render_s);
        if (frame == 0)
          sim.settle_exposure(t, physics.ground_truth());
        image = &sim.render(t, physics.ground_truth());
      }
      // The statistics are those of what the controller receives.
      image = &faults.apply(*image, frame, t, result.events);
      result.images.add(*image, sim.frame_exposure);
      ControllerOutput output;
      {
        ScopedTimer timer(result.profile.client_s);
        output = controller.on_frame(frame, t, *image, physics.odometry());
      }
      ++result.frames;
      if (progress)
        progress(RunPhase::kRepeat, result.frames, t, seconds_since(start));
      due.push_back({frame + delay, t, output});
      // Without one, this frame's verdict acts at once.
      if (!(end_reason = apply_due(physics, frame)).empty())
        break;
    }
    {
      ScopedTimer timer(result.profile.physics_s);
      sim.move_walkers(t + dt);
      physics.step();
    }
    end_reason = recorder.end_after_step(physics, result.frames - 1, step_budget);
  }
  recorder.finish(*sim.physics, end_reason, result.frames - 1, start);
  return result;
}

}  // namespace minav::engine
