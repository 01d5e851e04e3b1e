#pragma once
// The simulated phases of a run: teach (pure pursuit on ground truth, camera frames handed to a
// sink) and repeat (camera frames handed to a controller whose command drives the robot). They
// share a SimulationScene (the mesh loaded with assimp, the off-screen renderer); each builds a
// fresh Bullet world with the robot.

#include <chrono>
#include <functional>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "engine/io/tum.hpp"
#include "engine/physics/odometry.hpp"
#include "engine/scenario/frame_stats.hpp"
#include "engine/scenario/run_outputs.hpp"
#include "engine/scenario/scenario.hpp"
#include "engine/scenario/teach_driver.hpp"
#include "engine/world/world.hpp"

namespace minav::engine {

/// Receives every camera frame of the teach phase, in order (the mapping runs here).
class TeachFrameSink {
 public:
  virtual ~TeachFrameSink() = default;
  /// `gray` is the camera image (8-bit, camera-sized; valid only during the call), `robot` the
  /// ground-truth pose of the robot base when it was taken, `odometry` the robot's wheel
  /// odometry then (what a real robot knows: dead reckoning from where the phase started).
  virtual void on_teach_frame(int frame, double t_s, const cv::Mat& gray, const StampedPose& robot,
                              const Pose2D& odometry) = 0;
};

/// What a controller answers to one repeat camera frame.
struct ControllerOutput {
  DriveCommand command;   ///< Held until the next frame.
  bool finished = false;  ///< The controller reached its goal: the run ends.
  bool lost = false;      ///< The controller does not know where it is (commands should be 0).
};

/// Drives the robot in the repeat phase: image and time in, velocity command out. This is the
/// only way the simulator sees a navigation stack.
class RepeatController {
 public:
  virtual ~RepeatController() = default;
  /// Called once per camera frame that reaches the controller, in order: `frame` is the camera
  /// frame's index (a frame lost by a frame_drop fault leaves a gap: the controller is not called
  /// for it, and its last command holds), `t_s` the time of the call, `gray` the image, captured
  /// camera.latency_s before `t_s` and carrying the camera's faults (black, frozen, occluded,
  /// dark). `odometry`: the robot's wheel odometry at `t_s` (dead reckoning from the pose where
  /// the repeat started; a controller should only use its changes). Nothing says when a fault
  /// acts: a kidnapped robot's images show the world it was put down in while its odometry goes
  /// on from where it was lifted.
  virtual ControllerOutput on_frame(int frame, double t_s, const cv::Mat& gray,
                                    const Pose2D& odometry) = 0;
};

/// What one simulated phase produced.
struct PhaseResult {
  std::vector<StampedPose> ground_truth;  ///< Robot base pose, every trajectory period.
  std::vector<StampedPose> odometry;      ///< Encoder dead reckoning at the same times.
  int frames = 0;  ///< Camera frames taken (repeat: those lost by a frame_drop included).
  PhaseTiming timing;
  PhaseProfile profile;
  std::string end_reason;        ///< finished | timeout | collision | lost
  int collisions = 0;            ///< Contacts of the chassis with the world or a walker (onsets).
  int lost_frames = 0;           ///< Frames the controller reported lost (repeat).
  std::vector<RunEvent> events;  ///< Collisions and the end of the phase.
  std::vector<WalkerSample> walkers;  ///< Walker positions, every trajectory period (repeat).
  FrameStats images;                  ///< What the camera frames were like.
  std::vector<FaultReport> faults;    ///< What each of repeat.faults did (repeat).
};

/// Reports progress: phase, frames so far, simulated and wall time of the phase.
using ProgressCallback = std::function<void(RunPhase, int frames, double sim_s, double wall_s)>;

/// Trajectories are recorded at this period of simulated time (and at the end of a phase).
inline constexpr double kTrajectoryPeriodS = 0.05;

/// How the scenario's world file is read: its up axis, scale and two-sidedness, the scenario's
/// lights (when it gives any) and its walkers.
[[nodiscard]] world::WorldOptions world_options(const Scenario& scenario);

/// What the phases of one run share: the world loaded with assimp (with the repeat's walkers), its
/// collision triangles and the off-screen renderer (textures, baked lighting, compiled shaders:
/// about half a second at 640 x 480), which the first phase builds while its physics starts. The
/// teach phase renders it with the walkers hidden, so its images are those of the world without
/// them. Built from the scenario the phases run.
class SimulationScene {
 public:
  /// Throws minav::InputError when the world or a texture cannot be read, or when the scenario
  /// puts the robot in a wall or off the floor (check_placements). The first phase throws
  /// std::runtime_error when no OpenGL context can be created.
  explicit SimulationScene(const Scenario& scenario);
  ~SimulationScene();
  SimulationScene(const SimulationScene&) = delete;
  SimulationScene& operator=(const SimulationScene&) = delete;

  /// The scene's parts, defined in simulated_world.hpp for the phases.
  struct Impl;
  [[nodiscard]] Impl& parts() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// The teach phase: the robot starts at the first waypoint facing the second, the pure-pursuit
/// driver follows the waypoints at the teach speed under the teach lighting, and every camera
/// frame (teach.camera_rate_hz) goes to `sink`. Ends when the driver finishes (end_reason
/// "finished"), on timeout or on a collision. Throws minav::InputError when the world cannot be
/// loaded.
[[nodiscard]] PhaseResult run_teach(const Scenario& scenario, TeachFrameSink& sink,
                                    std::mt19937_64& rng, const ProgressCallback& progress = {});
/// The same in a scene built from `scenario`; the phase's setup time counts from `started` when
/// given (e.g. when the scene was built for it), else from the call.
[[nodiscard]] PhaseResult run_teach(
    const Scenario& scenario, SimulationScene& scene, TeachFrameSink& sink, std::mt19937_64& rng,
    const ProgressCallback& progress = {},
    std::optional<std::chrono::steady_clock::time_point> started = std::nullopt);

/// The repeat phase: the robot starts at repeat.start with the walkers moving, under the repeat
/// lighting; every camera frame (repeat.camera_rate_hz) goes to `controller`, whose command
/// takes effect repeat.command_delay_frames frames later (0: at once) and is held until the next
/// command does. Ends when the controller finishes, on timeout, on a collision, when the
/// controller has been lost for repeat.lost_timeout_s, or when a kidnap cannot put the robot
/// down ("kidnap_blocked"). The camera's sensor effects (scenario.camera) and the faults of
/// repeat.faults act on the frames and the robot as RepeatFaults says; `fault` events mark them.
[[nodiscard]] PhaseResult run_repeat(const Scenario& scenario, RepeatController& controller,
                                     std::mt19937_64& rng, const ProgressCallback& progress = {});
/// The same in a scene built from `scenario` (see run_teach).
[[nodiscard]] PhaseResult run_repeat(
    const Scenario& scenario, SimulationScene& scene, RepeatController& controller,
    std::mt19937_64& rng, const ProgressCallback& progress = {},
    std::optional<std::chrono::steady_clock::time_point> started = std::nullopt);

}  // namespace minav::engine
