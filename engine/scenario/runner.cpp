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
#include "engine/scenario/camera_sensor.hpp"
#include "engine/scenario/faults.hpp"
#include "engine/scenario/polyline.hpp"
#include "engine/scenario/run_plan.hpp"
#include "engine/scenario/simulated_world.hpp"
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

using internal::DevelopFrame;
using internal::odometry_pose;
using internal::SimulatedWorld;

// A teach camera frame: when it is taken, where the robot base is and how it moves.
struct TeachFramePose {
  double t_s = 0.0;
  StampedPose robot;
  Pose2D odometry;
  BodyVelocity velocity;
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
  SimulationScene::Impl& parts = scene.parts();
  SimulatedWorld sim(scenario, parts, false, scenario.teach.lighting, scenario.teach.emissive_scale,
                     scenario.teach.camera_rate_hz, rng);
  // The sensor's noise draws from a generator of its own, forked here before the physics thread
  // starts: the run's generator is not shared between threads.
  const CameraSensor sensor(scenario.camera, parts.camera, parts.X_RC);
  std::mt19937_64 sensor_rng;
  if (sensor.draws_random())
    sensor_rng.seed(rng());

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
          queue.push({physics.time_s(), physics.ground_truth(), physics.odometry(),
                      sensor.enabled() ? physics.robot_state().velocity : BodyVelocity{}});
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
    DevelopFrame develop;
    if (sensor.enabled()) {
      develop = [&](cv::Mat& image) {
        sensor.apply_blur(image, frame.velocity);
        sensor.apply_sensor(image, sensor_rng);
      };
    }
    while (queue.pop(frame)) {
      const cv::Mat* image = nullptr;
      {
        ScopedTimer timer(result.profile.render_s);
        if (result.frames == 0)
          sim.settle_exposure(frame.t_s, frame.robot, sim.lighting, develop);
        image = &sim.render(frame.t_s, frame.robot, sim.lighting, develop);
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
  SimulationScene::Impl& parts = scene.parts();
  SimulatedWorld sim(scenario, parts, true, scenario.repeat.lighting,
                     scenario.repeat.emissive_scale, scenario.repeat.camera_rate_hz, rng);
  sim.prepare_renderer();
  result.profile.setup_s = seconds_since(start);
  // Generators of the sensor's noise and of the faults, forked from the run's in this order, each
  // only when it is needed.
  const CameraSensor sensor(scenario.camera, parts.camera, parts.X_RC);
  std::mt19937_64 sensor_rng;
  if (sensor.draws_random())
    sensor_rng.seed(rng());
  RepeatFaults faults(scenario.repeat.faults, sim.physics->params(), rng, parts.placement.get());

  const Pose2Config start_pose = repeat_start_pose(scenario.repeat);
  sim.physics->spawn_robot(start_pose.x, start_pose.y, radians(start_pose.yaw_deg));

  PhaseRecorder recorder(RunPhase::kRepeat, result, scenario.physics.dt_s);
  const double dt = scenario.physics.dt_s;
  const FrameClock camera_clock(dt, scenario.repeat.camera_rate_hz);
  const std::int64_t step_budget = camera_clock.steps_for(scenario.repeat.timeout_s);
  // The command computed from frame k takes effect when frame k + delay is captured.
  const int delay = scenario.repeat.command_delay_frames;
  // Frame k reaches the controller at its frame step n_k and was captured latency steps before
  // (at the phase's start when that is earlier: the robot stood there, at rest).
  const std::int64_t latency_steps = std::llround(scenario.camera.latency_s / dt);
  std::deque<CameraFrame> in_flight;  // captured frames, in order, waiting for their frame step
  std::vector<cv::Mat> spare;         // image buffers of delivered frames, reused
  int captured = 0;
  std::deque<DueOutput> due;   // outputs in frame order, each waiting for its frame
  double lost_since_s = -1.0;  // < 0: not lost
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
  // Takes camera frame `k` now: rendered, blurred by the robot's motion, occluded, through the
  // sensor, blacked out; then on its way to the controller.
  const auto capture = [&](PhysicsWorld& physics, int k, double t) {
    CameraFrame f;
    f.frame = k;
    f.t_s = t;
    faults.begin_capture(f);
    const double lighting = faults.lighting(f, sim.lighting);
    const BodyVelocity velocity =
        sensor.enabled() ? physics.robot_state().velocity : BodyVelocity{};
    const DevelopFrame develop = [&](cv::Mat& image) {
      sensor.apply_blur(image, velocity);
      faults.occlude(f, image, lighting * sim.exposure.exposure());
      sensor.apply_sensor(image, sensor_rng);
    };
    {
      ScopedTimer timer(result.profile.render_s);
      const StampedPose robot = physics.ground_truth();
      if (k == 0)
        sim.settle_exposure(t, robot, lighting, develop);
      const cv::Mat& image = sim.render(t, robot, lighting, develop);
      if (!spare.empty()) {
        f.image = std::move(spare.back());
        spare.pop_back();
      }
      image.copyTo(f.image);
    }
    f.exposure = sim.frame_exposure;
    faults.black_out(f);
    in_flight.push_back(std::move(f));
  };
  while (end_reason.empty()) {
    PhysicsWorld& physics = *sim.physics;
    const double t = physics.time_s();
    const std::int64_t step = physics.step_count();
    recorder.record_pose(physics);
    if (recorder.is_record_step(physics)) {
      for (std::size_t i = 0; i < sim.walker_bodies.size(); ++i) {
        const Eigen::Vector3d p = world::walker_pose(sim.world.walkers[i].spec, t).translation();
        result.walkers.push_back({t, static_cast<int>(i), p.x(), p.y()});
      }
    }
    const bool frame_step = camera_clock.is_frame_step(step);
    const int frame = result.frames;
    // With a delay, an earlier frame's verdict may end the phase before this one is looked at.
    if (frame_step && !(end_reason = apply_due(physics, frame)).empty())
      break;
    while (captured < camera_clock.frames_through(step + latency_steps))
      capture(physics, captured++, t);
    if (frame_step) {
      CameraFrame f = std::move(in_flight.front());
      in_flight.pop_front();
      // A lost frame never reaches the controller: it is not called, its last command holds.
      if (faults.deliver(f, t, result.events)) {
        // The statistics are those of what the controller receives.
        result.images.add(f.image, f.exposure);
        ControllerOutput output;
        {
          ScopedTimer timer(result.profile.client_s);
          output = controller.on_frame(frame, t, f.image, physics.odometry());
        }
        due.push_back({frame + delay, t, output});
      }
      spare.push_back(std::move(f.image));
      ++result.frames;
      if (progress)
        progress(RunPhase::kRepeat, result.frames, t, seconds_since(start));
      // Without one, this frame's verdict acts at once.
      if (!(end_reason = apply_due(physics, frame)).empty())
        break;
    }
    if (!(end_reason = faults.before_step(physics, result.frames - 1, result.events)).empty())
      break;
    {
      ScopedTimer timer(result.profile.physics_s);
      sim.move_walkers(t + dt);
      physics.step();
    }
    end_reason = recorder.end_after_step(physics, result.frames - 1, step_budget);
  }
  faults.finish(sim.physics->time_s(), result.frames - 1, result.events);
  result.faults = faults.reports();
  recorder.finish(*sim.physics, end_reason, result.frames - 1, start);
  return result;
}

}  // namespace minav::engine
