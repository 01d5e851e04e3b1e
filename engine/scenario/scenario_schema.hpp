#pragma once

// The one description of every scenario field (name, documentation, constraints), shared by the
// loader, the --set overrides, the resolved-scenario writer and the field table of the README.
// Internal to engine/scenario/.

#include <limits>
#include <string_view>
#include <vector>

#include "engine/scenario/scenario.hpp"

namespace minav::engine::internal {

/// What a field accepts: its documentation, whether it is required, a numeric range and, for
/// lists, the minimum number of items.
struct Spec {
  const char* doc = "";
  bool required = false;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  int min_items = 0;

  [[nodiscard]] constexpr Spec needed() const {
    Spec s = *this;
    s.required = true;
    return s;
  }
  [[nodiscard]] constexpr Spec positive() const { return above(0.0); }
  [[nodiscard]] constexpr Spec non_negative() const { return at_least(0.0); }
  [[nodiscard]] constexpr Spec at_least(double v) const {
    Spec s = *this;
    s.min = v;
    s.min_open = false;
    return s;
  }
  [[nodiscard]] constexpr Spec above(double v) const {
    Spec s = *this;
    s.min = v;
    s.min_open = true;
    return s;
  }
  [[nodiscard]] constexpr Spec at_most(double v) const {
    Spec s = *this;
    s.max = v;
    s.max_open = false;
    return s;
  }
  [[nodiscard]] constexpr Spec below(double v) const {
    Spec s = *this;
    s.max = v;
    s.max_open = true;
    return s;
  }
  [[nodiscard]] constexpr Spec items(int n) const {
    Spec s = *this;
    s.min_items = n;
    return s;
  }
};

constexpr Spec doc(const char* text) {
  return Spec{text};
}

/// The largest coordinate of a world point or vector in a scenario, metres.
inline constexpr double kMaxCoordinateM = 10000.0;
/// The longest simulated time a phase may be given (a day), seconds: with the shortest physics
/// step (1e-5 s) its step count stays far inside the counters' range.
inline constexpr double kMaxSimTimeS = 86400.0;
/// The largest displacement of a kidnap along each axis, metres (a room or a building).
inline constexpr double kMaxKidnapM = 100.0;

/// Schema<T>::describe(visitor, value) calls visitor.field(key, member, spec) for every field of
/// a struct, in file order. Specialized for every struct that is a YAML mapping.
template <class T>
struct Schema {
  static constexpr bool kIsMapping = false;
};

template <class T>
inline constexpr bool kIsMapping = Schema<T>::kIsMapping;

template <>
struct Schema<Pose2Config> {
  static constexpr bool kIsMapping = true;
  template <class V, class P>
  static void describe(V& v, P& p) {
    v.field("x", p.x,
            doc("x position in the world frame [m]")
                .needed()
                .at_least(-kMaxCoordinateM)
                .at_most(kMaxCoordinateM));
    v.field("y", p.y,
            doc("y position in the world frame (left) [m]")
                .needed()
                .at_least(-kMaxCoordinateM)
                .at_most(kMaxCoordinateM));
    v.field("yaw_deg", p.yaw_deg,
            doc("heading, counter-clockwise from +x [deg]").needed().at_least(-360).at_most(360));
  }
};

template <>
struct Schema<ExposureConfig> {
  static constexpr bool kIsMapping = true;
  /// `exposure: fixed` is the mode alone, the other fields at their defaults.
  static constexpr const char* kShorthand = "mode";
  template <class V, class E>
  static void describe(V& v, E& e) {
    v.field("mode", e.mode, doc("auto: metered every frame; fixed: `value`"));
    v.field(
        "value", e.value,
        doc("the exposure of fixed (multiplies the scene's brightness)").above(0).at_most(1000));
    v.field("target_gray", e.target_gray,
            doc("auto: the mean gray level metered for").above(0).below(255));
    v.field("time_constant_s", e.time_constant_s,
            doc("auto: time constant of the adjustment [s]").above(0).at_most(60));
    v.field("min", e.min, doc("auto: the smallest exposure").above(0).at_most(1000));
    v.field("max", e.max, doc("auto: the largest exposure").above(0).at_most(1000));
  }
};

template <>
struct Schema<CameraConfig> {
  static constexpr bool kIsMapping = true;
  template <class V, class C>
  static void describe(V& v, C& c) {
    v.field("width", c.width,
            doc("image width [px]; lower it for fast runs").at_least(16).at_most(8192));
    v.field("height", c.height, doc("image height [px]").at_least(16).at_most(8192));
    v.field("hfov_deg", c.hfov_deg, doc("horizontal field of view [deg]").above(1).below(179));
    v.field("height_m", c.height_m, doc("optical centre above the floor [m]").above(0).at_most(3));
    v.field("forward_m", c.forward_m,
            doc("optical centre ahead of the robot base origin [m]").at_least(-1).at_most(1));
    v.field(
        "pitch_deg", c.pitch_deg,
        doc("pitch of the optical axis, positive looking down [deg]").at_least(-89).at_most(89));
    v.field("exposure", c.exposure,
            doc("fixed (default) or auto, or {mode, value, target_gray, time_constant_s, min, "
                "max}; teach and repeat expose independently"));
    v.field("noise_sigma", c.noise_sigma,
            doc("Gaussian sensor noise, standard deviation in gray levels before the gain (teach "
                "and repeat; 0: off)")
                .non_negative()
                .at_most(100));
    v.field("gain", c.gain,
            doc("multiplies signal and noise (teach and repeat; 1: off)").above(0).at_most(100));
    v.field("vignetting", c.vignetting,
            doc("brightness falls as 1 - vignetting r^2, r = 1 at a corner (teach and repeat; 0: "
                "off)")
                .non_negative()
                .at_most(1));
    v.field("motion_blur", c.motion_blur,
            doc("blur along the image motion of the exposure time, from the robot's velocity: "
                "true (1), false (0, off) or a strength that scales it (teach and repeat)"));
    v.field(
        "exposure_time_s", c.exposure_time_s,
        doc("shutter time of a frame, the span the motion blur covers [s]").above(0).at_most(1));
    v.field("latency_s", c.latency_s,
            doc("repeat: delay from a frame's capture to the navigator receiving it; the "
                "navigator gets the image captured this long before the call [s]")
                .non_negative()
                .at_most(5));
  }
};

template <>
struct Schema<TeachConfig> {
  static constexpr bool kIsMapping = true;
  template <class V, class T>
  static void describe(V& v, T& t) {
    v.field("waypoints", t.waypoints,
            doc("taught path [[x, y], ...] in the world frame [m]; the robot starts on the first, "
                "heading to the second")
                .needed()
                .items(2));
    v.field("speed_mps", t.speed_mps, doc("driver cruise speed [m/s]").above(0).at_most(1.5));
    v.field("camera_rate_hz", t.camera_rate_hz,
            doc("recorded frames per simulated second [Hz]").above(0).at_most(240));
    v.field("lighting", t.lighting,
            doc("scale of every light's intensity").at_least(0).at_most(10));
    v.field("emissive_scale", t.emissive_scale,
            doc("scale of emissive materials (windows, lamps)").at_least(0).at_most(100));
    v.field("lookahead_m", t.lookahead_m,
            doc("pure-pursuit lookahead at cruise speed [m]").above(0).at_most(5));
    v.field("min_lookahead_m", t.min_lookahead_m,
            doc("lookahead at low speed, in corners [m]").above(0).at_most(5));
    v.field("corner_speed_mps", t.corner_speed_mps,
            doc("driver speed through a 90 deg corner [m/s]").above(0).at_most(1.5));
    v.field("max_angular_speed_radps", t.max_angular_speed_radps,
            doc("driver angular speed limit [rad/s]").above(0).at_most(10));
    v.field("max_accel_mps2", t.max_accel_mps2,
            doc("driver acceleration and braking limit [m/s^2]").above(0).at_most(10));
    v.field("goal_tolerance_m", t.goal_tolerance_m,
            doc("the driver stops this close to the last waypoint [m]").above(0).at_most(1));
    v.field("timeout_s", t.timeout_s,
            doc("teach fails after this simulated time [s]").above(0).at_most(kMaxSimTimeS));
  }
};

template <>
struct Schema<WalkerConfig> {
  static constexpr bool kIsMapping = true;
  template <class V, class W>
  static void describe(V& v, W& w) {
    v.field("waypoints", w.waypoints, doc("walked path [[x, y], ...] [m]").needed().items(1));
    v.field("speed_mps", w.speed_mps, doc("walking speed [m/s]").above(0).at_most(3));
    v.field("loop", w.loop,
            doc("walk back to the first waypoint and repeat (else stop at the end)"));
    v.field("start_time_s", w.start_time_s,
            doc("repeat time at which the walker starts [s]").non_negative());
    v.field("radius_m", w.radius_m,
            doc("body radius (collision cylinder) [m]").above(0).at_most(1));
    v.field("height_m", w.height_m, doc("body height [m]").above(0).at_most(2.5));
  }
};

template <>
struct Schema<FaultConfig> {
  static constexpr bool kIsMapping = true;
  template <class V, class F>
  static void describe(V& v, F& f) {
    v.field("type", f.type,
            doc("blackout: black (or frozen) frames; frame_drop: frames lost; occlusion: a patch "
                "covers part of the view; lights_off: the lights dimmed; kidnap: the robot moved; "
                "slip: a floor region of low wheel friction; wheel_torque: one weak drive motor "
                "(docs/faults.md)")
                .needed());
    v.field("start_s", f.start_s,
            doc("repeat time at which the fault begins (kidnap: when it happens) [s]")
                .non_negative()
                .at_most(kMaxSimTimeS));
    v.field("duration_s", f.duration_s,
            doc("how long it lasts: active while start_s <= time < start_s + duration_s [s]")
                .positive()
                .at_most(kMaxSimTimeS));
    v.field("frozen", f.frozen,
            doc("the last frame captured before the fault instead of black (black if there was "
                "none)"));
    v.field("probability", f.probability,
            doc("chance that each frame is lost (the navigator is not called for it)")
                .non_negative()
                .at_most(1));
    v.field("fraction", f.fraction,
            doc("the fraction of the view covered (occlusion) or of the motor's torque limit "
                "it still gives (wheel_torque)")
                .non_negative()
                .at_most(1));
    v.field("lighting", f.lighting,
            doc("the lighting scale meanwhile (0: lights off; emissive surfaces keep theirs)")
                .non_negative()
                .at_most(10));
    v.field("dx_m", f.dx_m,
            doc("displacement along world x [m]").at_least(-kMaxKidnapM).at_most(kMaxKidnapM));
    v.field("dy_m", f.dy_m,
            doc("displacement along world y [m]").at_least(-kMaxKidnapM).at_most(kMaxKidnapM));
    v.field("dyaw_deg", f.dyaw_deg,
            doc("turn about the robot's base origin, positive to the left [deg]")
                .at_least(-180)
                .at_most(180));
    v.field("region", f.region,
            doc("[[x0, y0], [x1, y1]], x0 < x1 and y0 < y1: the floor rectangle (world frame) "
                "where a drive wheel gets `friction`"));
    v.field("friction", f.friction,
            doc("friction coefficient of a drive wheel on the floor inside the region (outside: "
                "the tyres' own)")
                .non_negative()
                .at_most(2));
    v.field("wheel", f.wheel, doc("the drive wheel whose motor is weak"));
  }
};

/// One field a fault type takes beside `type`, and whether that type requires it.
struct FaultFieldRule {
  const char* key;
  bool required;
};

/// The fields each fault type takes (beside `type`): the loader refuses the others and the
/// missing required ones, the resolved scenario writes only these, and the field table lists the
/// types of each field from here.
[[nodiscard]] inline std::vector<FaultFieldRule> fault_field_rules(FaultType type) {
  switch (type) {
    case FaultType::kBlackout:
      return {{"start_s", true}, {"duration_s", true}, {"frozen", false}};
    case FaultType::kFrameDrop:
      return {{"start_s", true}, {"duration_s", true}, {"probability", true}};
    case FaultType::kOcclusion:
      return {{"start_s", true}, {"duration_s", true}, {"fraction", true}};
    case FaultType::kLightsOff:
      return {{"start_s", true}, {"duration_s", true}, {"lighting", false}};
    case FaultType::kKidnap:
      return {{"start_s", true}, {"dx_m", false}, {"dy_m", false}, {"dyaw_deg", false}};
    case FaultType::kSlip:
      return {{"region", true}, {"friction", true}};
    case FaultType::kWheelTorque:
      return {{"start_s", true}, {"duration_s", true}, {"wheel", true}, {"fraction", true}};
  }
  return {};
}

/// Every fault type, in the order of the field table.
inline constexpr FaultType kFaultTypes[] = {
    FaultType::kBlackout, FaultType::kFrameDrop, FaultType::kOcclusion,  FaultType::kLightsOff,
    FaultType::kKidnap,   FaultType::kSlip,      FaultType::kWheelTorque};

/// Whether a fault of `type` takes the field `key` (`type` itself: always).
[[nodiscard]] inline bool fault_takes(FaultType type, std::string_view key) {
  if (key == "type")
    return true;
  for (const FaultFieldRule& rule : fault_field_rules(type)) {
    if (key == rule.key)
      return true;
  }
  return false;
}

template <>
struct Schema<StartOffsetConfig> {
  static constexpr bool kIsMapping = true;
  template <class V, class O>
  static void describe(V& v, O& o) {
    v.field("forward_m", o.forward_m, doc("along the start heading [m]").at_least(-10).at_most(10));
    v.field("lateral_m", o.lateral_m,
            doc("to the left of the start heading [m]").at_least(-10).at_most(10));
    v.field("yaw_deg", o.yaw_deg,
            doc("added to the start heading, positive to the left").at_least(-180).at_most(180));
  }
};

template <>
struct Schema<RepeatConfig> {
  static constexpr bool kIsMapping = true;
  template <class V, class R>
  static void describe(V& v, R& r) {
    v.field("start", r.start,
            doc("start pose {x, y, yaw_deg}; default (or --set repeat.start=taught): the taught "
                "start, heading to waypoint 2"));
    v.field("start_offset", r.start_offset,
            doc("moves the start pose in its own frame {forward_m, lateral_m, yaw_deg}"));
    v.field("speed_mps", r.speed_mps,
            doc("forward speed [m/s] (paper: 0.08)").above(0).at_most(1.5));
    v.field("turn_speed_mps", r.turn_speed_mps,
            doc("forward speed while turning [m/s] (paper: 0.05)").above(0).at_most(1.5));
    v.field("camera_rate_hz", r.camera_rate_hz,
            doc("camera and navigator rate [Hz] (paper: 5)").above(0).at_most(240));
    v.field("lighting", r.lighting,
            doc("scale of every light's intensity (0.4: dimmed)").at_least(0).at_most(10));
    v.field("emissive_scale", r.emissive_scale,
            doc("scale of emissive materials (> 1: brighter windows)").at_least(0).at_most(100));
    v.field(
        "timeout_s", r.timeout_s,
        doc("the run ends, failed, after this simulated time [s]").above(0).at_most(kMaxSimTimeS));
    v.field(
        "lost_timeout_s", r.lost_timeout_s,
        doc("the run ends, failed, after being lost this long [s]").above(0).at_most(kMaxSimTimeS));
    v.field("command_delay_frames", r.command_delay_frames,
            doc("camera frames from a frame's capture to its command reaching the wheels (0: at "
                "once; 1: the navigator computes for one camera period)")
                .at_least(0)
                .at_most(10));
    v.field("walkers", r.walkers, doc("people walking during the repeat (list)"));
    v.field("faults", r.faults,
            doc("faults of the camera and the robot during the repeat (list; two timed faults of "
                "one type, or two wheel_torque faults of one wheel, may not overlap; "
                "docs/faults.md)"));
  }
};

template <>
struct Schema<MappingConfig> {
  static constexpr bool kIsMapping = true;
  template <class V, class M>
  static void describe(V& v, M& m) {
    v.field(
        "min_normalized_mi", m.min_normalized_mi,
        doc("new key image when MI(I_c, I_k) / MI(I_c, I_c) falls below this").above(0).below(1));
    v.field("max_shift_deg", m.max_shift_deg,
            doc("... or when the registered shift exceeds this heading angle [deg]")
                .above(0)
                .at_most(45));
  }
};

template <>
struct Schema<NavigationConfig> {
  static constexpr bool kIsMapping = true;
  template <class V, class N>
  static void describe(V& v, N& n) {
    v.field("preset", n.preset,
            doc("paper: the paper's published values (lambda 1.0) for the fields not given; "
                "none: minav's defaults"));
    v.field("bins", n.bins, doc("histogram bins of MI (paper: 8)").at_least(2).at_most(64));
    v.field("levels", n.levels,
            doc("pyramid levels of registration (paper: 3)").at_least(1).at_most(8));
    v.field("epsilon", n.epsilon,
            doc("switching threshold on normalized MI (paper: 0.15)").above(0).below(1));
    v.field("lambda", n.lambda,
            doc("gain of the omega law, eq. (26) (paper: 1.0)").above(0).at_most(100));
    v.field("h1", n.h1, doc("weight of I_N in eq. (26) (paper: 0.7)").above(0).at_most(1));
    v.field("h2", n.h2, doc("weight of I_NN in eq. (26) (paper: 0.3)").at_least(0).at_most(1));
    v.field(
        "switch_iterations", n.switch_iterations,
        doc("coarse registration iterations when switching (paper: 3-4)").at_least(1).at_most(100));
    v.field("turn_omega_radps", n.turn_omega_radps,
            doc("|omega| above which the robot slows to turn_speed_mps [rad/s]").above(0));
    v.field("odometry", n.odometry,
            doc("use the odometry as well as appearance: distance along the memory bounds "
                "switching and ends the run, the taught turn rates feed the omega law, frames "
                "that say nothing are driven through for a bounded distance (paper: false)"));
    v.field("mapping", n.mapping, doc("key-image selection thresholds"));
  }
};

template <>
struct Schema<PhysicsConfig> {
  static constexpr bool kIsMapping = true;
  template <class V, class P>
  static void describe(V& v, P& p) {
    v.field("dt_s", p.dt_s,
            doc("fixed physics step [s] (at most 1/240 s)").at_least(1e-5).at_most(1.0 / 240.0));
  }
};

template <>
struct Schema<LightConfig> {
  static constexpr bool kIsMapping = true;
  template <class V, class L>
  static void describe(V& v, L& l) {
    v.field("type", l.type, doc("point or spot"));
    v.field("position", l.position, doc("[x, y, z] in the world frame [m] (point, spot)"));
    v.field("direction", l.direction, doc("[x, y, z] direction of a spot's axis"));
    v.field("intensity", l.intensity,
            doc("relative intensity, scaled by `lighting`").at_least(0).at_most(1000));
    v.field("spot_angle_deg", l.spot_angle_deg,
            doc("half-angle of a spot's cone [deg]").above(0).at_most(90));
  }
};

template <>
struct Schema<PassConfig> {
  static constexpr bool kIsMapping = true;
  template <class V, class P>
  static void describe(V& v, P& p) {
    v.field("max_lateral_drift_m", p.max_lateral_drift_m,
            doc("largest |lateral drift| allowed [m] (paper: within 0.07)").above(0).at_most(0.15));
    v.field("rms_lateral_drift_m", p.rms_lateral_drift_m,
            doc("largest RMS lateral drift allowed [m]").above(0).at_most(0.15));
    v.field("reach_end", p.reach_end, doc("whether the run must reach the taught end"));
    v.field("end_tolerance_m", p.end_tolerance_m,
            doc("end reached = a position matched this near the taught length comes this close to "
                "the taught end [m]")
                .above(0)
                .at_most(2));
    v.field("max_collisions", p.max_collisions, doc("collisions allowed").at_least(0));
  }
};

template <>
struct Schema<WorldFileConfig> {
  static constexpr bool kIsMapping = true;
  /// A scalar in the file's place is the file alone, the other fields at their defaults.
  static constexpr const char* kShorthand = "file";
  template <class V, class W>
  static void describe(V& v, W& w) {
    v.field(
        "file", w.file,
        doc("the mesh file (any assimp-readable format), relative to the scenario file").needed());
    v.field("up_axis", w.up_axis, doc("the file's up axis (glTF files are y up by specification)"));
    v.field("scale", w.scale,
            doc("metres per file unit (0.001: a file in millimetres)").above(0).at_most(1000));
    v.field("two_sided", w.two_sided,
            doc("draw every surface from both sides (else glTF's doubleSided flags; other "
                "formats are drawn from both sides)"));
  }
};

template <>
struct Schema<Scenario> {
  static constexpr bool kIsMapping = true;
  template <class V, class S>
  static void describe(V& v, S& s) {
    v.field("name", s.name, doc("scenario name, [A-Za-z0-9_-]+; names the output folder").needed());
    v.field("description", s.description, doc("free text"));
    v.field("world", s.world,
            doc("world mesh: a path (relative to the scenario file), or {file, up_axis, scale, "
                "two_sided}; checked when a run starts")
                .needed());
    v.field("seed", s.seed, doc("seed of the run's one RNG"));
    v.field("camera", s.camera, doc("camera"));
    v.field("teach", s.teach, doc("teach phase"));
    v.field("repeat", s.repeat, doc("repeat phase"));
    v.field("navigation", s.navigation, doc("navigation stack parameters"));
    v.field("physics", s.physics, doc("simulation"));
    v.field("lights", s.lights, doc("lights (list); empty: the world file's own lights"));
    v.field("pass", s.pass, doc("pass thresholds"));
  }
};

}  // namespace minav::engine::internal

#include <map>
#include <string>

namespace minav::engine::internal {

/// The cross-field checks of a loaded scenario (scenario_checks.cpp). `locations` maps each key
/// path set by the file or an override to where it was set ("file:line:column" or "--set key");
/// `source` is the file's name, for keys left at their defaults. Throws minav::InputError.
void check_scenario_fields(const Scenario& scenario,
                           const std::map<std::string, std::string>& locations,
                           const std::string& source);

/// The shortest decimal text that reads back to exactly `value` (std::to_chars).
[[nodiscard]] std::string format_number(double value);

/// A number cell of the run's CSV files: format_number, empty when not finite.
[[nodiscard]] std::string csv_number(double value);

/// A text cell of the run's CSV files, RFC 4180-quoted when it holds a comma, a quote or a line
/// break.
[[nodiscard]] std::string csv_text(const std::string& text);

/// `text` with its control characters as \xNN, for echoing input in a message (a binary file's
/// bytes then do not reach the terminal).
[[nodiscard]] std::string printable(const std::string& text);

/// "a.b" from "a" and "b"; "b" when the prefix is empty.
[[nodiscard]] inline std::string join_path(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

/// The text of a range constraint, e.g. "> 0 and <= 1.5"; empty when unconstrained.
[[nodiscard]] std::string range_text(const Spec& spec);

}  // namespace minav::engine::internal
