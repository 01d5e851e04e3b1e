#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace minav::engine {

/// A point of the ground plane in the world frame (x forward, y left), in metres.
struct Point2 {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const Point2&) const = default;
};

/// A planar pose in the world frame: position in metres and heading in degrees (as in the file).
struct Pose2Config {
  double x = 0.0;
  double y = 0.0;
  double yaw_deg = 0.0;
  bool operator==(const Pose2Config&) const = default;
};

/// How the camera sets its exposure.
enum class ExposureMode { kAuto, kFixed };

/// The camera's exposure: a multiplier of the scene's brightness before the 8-bit image is
/// formed. `auto` meters every frame and moves the exposure toward the one that brings the mean
/// gray level to `target_gray`, with a time constant, as real cameras do; each phase starts
/// converged at its first pose (a camera switched on before the robot moves). `fixed` keeps
/// `value`.
struct ExposureConfig {
  ExposureMode mode = ExposureMode::kFixed;
  double value = 1.0;            ///< The exposure of `fixed`.
  double target_gray = 120.0;    ///< auto: the mean gray level metered for.
  double time_constant_s = 0.5;  ///< auto: time constant of the adjustment.
  double min = 0.05;             ///< auto: the exposure's range.
  double max = 20.0;
  bool operator==(const ExposureConfig&) const = default;
};

/// The strength of the camera's motion blur: 0 is off, 1 the blur of the image motion over the
/// exposure time (`true` in a file), other values scale it.
struct MotionBlurConfig {
  double strength = 0.0;
  bool operator==(const MotionBlurConfig&) const = default;
};

/// The robot's camera: image size, field of view, mounting on the robot base, and the sensor's
/// imperfections (all off by default, so that images are the renderer's own).
struct CameraConfig {
  int width = 640;                ///< Image width in pixels.
  int height = 480;               ///< Image height in pixels.
  double hfov_deg = 60.0;         ///< Horizontal field of view.
  double height_m = 0.45;         ///< Optical centre above the floor.
  double forward_m = 0.15;        ///< Optical centre ahead of the robot's base origin.
  double pitch_deg = 0.0;         ///< Pitch of the optical axis, positive looking down.
  ExposureConfig exposure;        ///< Fixed at 1 by default.
  double noise_sigma = 0.0;       ///< Gaussian sensor noise, gray levels (before the gain).
  double gain = 1.0;              ///< Multiplies signal and noise.
  double vignetting = 0.0;        ///< Brightness falls as 1 - vignetting r^2 (r = 1 at a corner).
  MotionBlurConfig motion_blur;   ///< Blur along the image motion during the exposure.
  double exposure_time_s = 0.02;  ///< Shutter time of a frame: the span the motion blur covers.
  /// Delay from a frame's capture to the navigator receiving it (repeat).
  double latency_s = 0.0;
  bool operator==(const CameraConfig&) const = default;
};

/// The teach phase: a path-following driver (pure pursuit on ground truth) drives the waypoints.
struct TeachConfig {
  std::vector<Point2> waypoints;         ///< Required; the robot starts at the first one.
  double speed_mps = 0.3;                ///< Cruise speed on straight stretches.
  double camera_rate_hz = 15.0;          ///< Rate of recorded camera frames (simulated time).
  double lighting = 1.0;                 ///< Scale of every light's intensity.
  double emissive_scale = 1.0;           ///< Scale of emissive materials (windows, lamps).
  double lookahead_m = 0.4;              ///< Pure-pursuit lookahead at cruise speed.
  double min_lookahead_m = 0.12;         ///< Lookahead floor at low speed (in corners).
  double corner_speed_mps = 0.08;        ///< Speed through a 90 degree corner.
  double max_angular_speed_radps = 0.8;  ///< Angular speed limit of the driver.
  double max_accel_mps2 = 0.3;           ///< Acceleration and braking limit of the driver.
  double goal_tolerance_m = 0.03;        ///< The driver stops this close to the last waypoint.
  double timeout_s = 600.0;              ///< The teach phase fails after this simulated time.
  bool operator==(const TeachConfig&) const = default;
};

/// A person walking through the scene during the repeat phase (rendered, and an obstacle).
struct WalkerConfig {
  std::vector<Point2> waypoints;  ///< Required; walked in order from the first one.
  double speed_mps = 1.0;         ///< Walking speed.
  bool loop = true;               ///< Back to the first waypoint at the end (else stop there).
  double start_time_s = 0.0;      ///< Repeat time at which the walker starts moving.
  double radius_m = 0.25;         ///< Radius of the walker's body (collision cylinder).
  double height_m = 1.7;          ///< Height of the walker.
  bool operator==(const WalkerConfig&) const = default;
};

/// An offset of the repeat's start from `repeat.start`, in the frame of that pose (forward along
/// its heading, lateral to its left): a start error that means the same in every scenario.
struct StartOffsetConfig {
  double forward_m = 0.0;  ///< Along the start heading.
  double lateral_m = 0.0;  ///< To the left of the start heading.
  double yaw_deg = 0.0;    ///< Added to the start heading (positive: to the left).
  bool operator==(const StartOffsetConfig&) const = default;
};

/// The kind of a fault of the repeat.
enum class FaultType {
  kBlackout,    ///< The frames the navigator receives are black (or frozen).
  kFrameDrop,   ///< Frames are lost before they reach the navigator.
  kOcclusion,   ///< A patch near the lens covers part of the view.
  kLightsOff,   ///< The lights are dimmed or switched off.
  kKidnap,      ///< The robot is lifted and put down elsewhere.
  kSlip,        ///< A floor region where the drive wheels grip less.
  kWheelTorque  ///< One drive motor gives only part of its torque.
};

/// A drive wheel of the robot.
enum class WheelSide { kLeft, kRight };

/// A fault of the repeat. Which fields a type takes is in fault_field_rules() (scenario_schema):
/// timed faults are active while start_s <= time < start_s + duration_s (for the camera's faults,
/// the time a frame is captured), a kidnap happens once at start_s, a slip region acts all the
/// time.
struct FaultConfig {
  FaultType type = FaultType::kBlackout;
  double start_s = 0.0;     ///< Repeat time at which the fault begins.
  double duration_s = 1.0;  ///< How long it lasts.
  /// blackout: the last frame captured before the fault instead of black (black if none).
  bool frozen = false;
  double probability = 0.0;  ///< frame_drop: chance of losing each frame.
  /// occlusion: fraction of the view covered; wheel_torque: fraction of the torque limit left.
  double fraction = 0.0;
  double lighting = 0.0;  ///< lights_off: the lighting scale meanwhile.
  double dx_m = 0.0;      ///< kidnap: displacement in the world frame.
  double dy_m = 0.0;
  double dyaw_deg = 0.0;               ///< kidnap: turn about the robot's base origin.
  std::array<Point2, 2> region{};      ///< slip: corners [x0, y0], [x1, y1] with x0 < x1, y0 < y1.
  double friction = 0.0;               ///< slip: the wheels' friction coefficient inside.
  WheelSide wheel = WheelSide::kLeft;  ///< wheel_torque: which drive wheel.
  bool operator==(const FaultConfig&) const = default;
};

/// The repeat phase: the navigation stack drives the robot from `start` along the memory.
struct RepeatConfig {
  Pose2Config start;                  ///< Start pose; default: the taught start and heading.
  StartOffsetConfig start_offset;     ///< Moves the start pose in its own frame.
  double speed_mps = 0.08;            ///< Forward speed on straight stretches (paper: 0.08).
  double turn_speed_mps = 0.05;       ///< Forward speed while turning (paper: 0.05).
  double camera_rate_hz = 5.0;        ///< Navigator rate = camera rate (paper: 5 Hz).
  double lighting = 1.0;              ///< Scale of every light's intensity (0.4: dimmed).
  double emissive_scale = 1.0;        ///< Scale of emissive materials (brighter windows: > 1).
  double timeout_s = 900.0;           ///< The run ends (failed) after this simulated time.
  double lost_timeout_s = 10.0;       ///< The run ends (failed) when lost this long.
  int command_delay_frames = 0;       ///< Frames from a frame's capture to its command acting.
  std::vector<WalkerConfig> walkers;  ///< People walking during the repeat.
  std::vector<FaultConfig> faults;    ///< Faults of the camera and the robot during the repeat.
  bool operator==(const RepeatConfig&) const = default;
};

/// Mapping (key-image selection) thresholds, paper Sect. II-C.
struct MappingConfig {
  double min_normalized_mi = 0.45;  ///< New key image when MI / MI(I_c, I_c) falls below this.
  double max_shift_deg = 3.0;       ///< ... or the registered shift exceeds this heading angle.
  bool operator==(const MappingConfig&) const = default;
};

/// Where the navigation's parameters start from.
enum class NavigationPreset { kNone, kPaper };

/// Parameters of the navigation stack, as plain data (engine/ does not include navigation/; the
/// CLI maps this onto the navigation library's own parameters).
struct NavigationConfig {
  /// `paper`: the paper's published values (Sect. III) for every field the scenario does not
  /// give; `none`: minav's defaults.
  NavigationPreset preset = NavigationPreset::kNone;
  int bins = 8;                   ///< Histogram bins of MI (paper: 8).
  int levels = 3;                 ///< Pyramid levels of registration (paper: 3).
  double epsilon = 0.15;          ///< Switching threshold on normalized MI, Sect. II-E.
  double lambda = 2.0;            ///< Gain of the omega law, eq. (26) (paper: 1.0).
  double h1 = 0.7;                ///< Weight of I_N in eq. (26).
  double h2 = 0.3;                ///< Weight of I_NN in eq. (26).
  int switch_iterations = 4;      ///< Coarse registration iterations for switching.
  double turn_omega_radps = 0.1;  ///< |omega| above which the robot slows to turn_speed_mps.
  /// Use the robot's odometry as well as appearance: progress along the memory, the taught turn
  /// rates, driving through frames that say nothing (paper: appearance only).
  bool odometry = true;
  MappingConfig mapping;
  bool operator==(const NavigationConfig&) const = default;
};

/// Simulation settings.
struct PhysicsConfig {
  double dt_s = 1.0 / 240.0;  ///< Fixed physics step (at most 1/240 s).
  bool operator==(const PhysicsConfig&) const = default;
};

/// Which axis of a world file points up (glTF 2.0 is Y up by its specification).
enum class WorldUpAxis { kY, kZ };

/// The world's mesh file and how to read it: written as a path, or as a mapping when the file is
/// not Y up in metres (most OBJ, STL and Collada files from CAD and robotics tools are Z up, many
/// in millimetres).
struct WorldFileConfig {
  std::filesystem::path file;             ///< Required; absolute after loading.
  WorldUpAxis up_axis = WorldUpAxis::kY;  ///< The file's up axis.
  double scale = 1.0;                     ///< Metres per file unit (0.001: millimetres).
  bool two_sided = false;                 ///< Draw every surface from both sides.
  bool operator==(const WorldFileConfig&) const = default;
};

/// The kind of a light source.
/// The renderer draws point and spot lights only, so a scenario has no directional ones.
enum class LightType { kPoint, kSpot };

/// One light added to the world (when `lights` is empty, the world file's own lights are used).
struct LightConfig {
  LightType type = LightType::kPoint;
  std::array<double, 3> position{0.0, 0.0, 2.5};    ///< World position in metres (point, spot).
  std::array<double, 3> direction{0.0, 0.0, -1.0};  ///< Direction of a spot.
  double intensity = 1.0;                           ///< Relative intensity (before `lighting`).
  double spot_angle_deg = 45.0;                     ///< Half-angle of a spot's cone.
  bool operator==(const LightConfig&) const = default;
};

/// Pass thresholds of a run.
struct PassConfig {
  double max_lateral_drift_m = 0.07;  ///< Largest |lateral drift| allowed (at most 0.15).
  double rms_lateral_drift_m = 0.05;  ///< Largest RMS lateral drift allowed.
  bool reach_end = true;              ///< Whether the run must reach the taught end.
  double end_tolerance_m = 0.3;       ///< End reached within this distance (see DriftOptions).
  int max_collisions = 0;             ///< Collisions allowed.
  bool operator==(const PassConfig&) const = default;
};

/// Where a value was given, for messages: "file:line:column" of its key, or "--set key.path".
/// It is not part of the value: scenarios that differ only in where their values came from are
/// equal.
struct SourceNote {
  std::string text;  ///< Empty when unknown (a Scenario built in code).
  bool operator==(const SourceNote&) const { return true; }
};

/// Where each value of a scenario was given, for the checks that need the world (a start pose in
/// a wall): like SourceNote, not part of the value.
struct SourceNotes {
  /// Key path ("repeat.start.x", "repeat.faults.0") to "file:line:column" or "--set key.path".
  std::map<std::string, std::string> where;
  std::string file;  ///< The scenario's source, for values left at their defaults.
  /// Where `path` (or the nearest enclosing key given) was set; `file` when none was.
  [[nodiscard]] std::string at(std::string path) const;
  bool operator==(const SourceNotes&) const { return true; }
};

/// A whole experiment: one world, one taught path, one repeat run and its pass thresholds.
/// Every field has the unit of its name; angles are in degrees where the name says `_deg`.
struct Scenario {
  std::string name;         ///< Required; [A-Za-z0-9_-]+, names the output folder.
  std::string description;  ///< Free text.
  WorldFileConfig world;    ///< Required; the path is file-relative in YAML.
  std::uint64_t seed = 1;   ///< Seed of the run's one RNG.
  CameraConfig camera;
  TeachConfig teach;
  RepeatConfig repeat;
  NavigationConfig navigation;
  PhysicsConfig physics;
  std::vector<LightConfig> lights;
  PassConfig pass;
  SourceNote world_source;  ///< Where `world` was given (set by the loader).
  SourceNotes sources;      ///< Where every value was given (set by the loader).
  bool operator==(const Scenario&) const = default;
};

/// The name of a light type as written in scenario files ("point", "spot").
[[nodiscard]] const char* to_string(LightType type);
/// The name of a navigation preset as written in scenario files ("none", "paper").
[[nodiscard]] const char* to_string(NavigationPreset preset);
/// The navigation parameters the paper publishes (Sect. III): minav's defaults but lambda 1.0.
[[nodiscard]] NavigationConfig paper_navigation();
/// The name of an exposure mode as written in scenario files ("auto", "fixed").
[[nodiscard]] const char* to_string(ExposureMode mode);
/// The name of an up axis as written in scenario files ("y", "z").
[[nodiscard]] const char* to_string(WorldUpAxis axis);
/// The name of a fault type as written in scenario files ("blackout", "frame_drop", ...).
[[nodiscard]] const char* to_string(FaultType type);
/// The name of a wheel as written in scenario files ("left", "right").
[[nodiscard]] const char* to_string(WheelSide wheel);

/// The pose where the teach phase starts: the first waypoint, heading to the second.
[[nodiscard]] Pose2Config teach_start_pose(const TeachConfig& teach);

/// The pose where the repeat phase starts: `start` moved by `start_offset`.
[[nodiscard]] Pose2Config repeat_start_pose(const RepeatConfig& repeat);

}  // namespace minav::engine
