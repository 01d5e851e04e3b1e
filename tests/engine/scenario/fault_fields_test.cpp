// The scenario fields of the camera's sensor and of the repeat's faults: loaded strictly, set by
// --set, written back, and refused with their key path where they do not fit.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "engine/scenario/scenario_io.hpp"

namespace {

using namespace minav::engine;

// Line numbers matter: the repeat's faults are on lines 5 and on.
const char* const kHead =
    "name: room\n"                            // 1
    "world: ../worlds/room/room.glb\n"        // 2
    "teach: {waypoints: [[0, 0], [3, 0]]}\n"  // 3
    "repeat:\n";                              // 4

Scenario load(const std::string& repeat, const std::vector<std::string>& sets = {}) {
  std::vector<ScenarioOverride> overrides;
  for (const std::string& set : sets)
    overrides.push_back(parse_override(set));
  return parse_scenario(kHead + repeat, "scenarios/room.yaml", "/base/scenarios", overrides);
}

std::string error_of(const std::string& repeat, const std::vector<std::string>& sets = {}) {
  try {
    (void)load(repeat, sets);
  } catch (const minav::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A fault list of one item per line, from line 6.
std::string faults(const std::vector<std::string>& items) {
  std::string text = "  faults:\n";
  for (const std::string& item : items)
    text += "    - {" + item + "}\n";
  return text;
}

TEST(FaultFields, EveryTypeLoadsWithItsFieldsAndRoundTrips) {
  const Scenario s = load(faults({
      "type: frame_drop, start_s: 1, duration_s: 2, probability: 0.3",
      "type: occlusion, start_s: 4, duration_s: 1, fraction: 0.25",
      "type: lights_off, start_s: 6, duration_s: 2",
      "type: kidnap, start_s: 9, dx_m: 0.5, dy_m: -0.2, dyaw_deg: 10",
      "type: slip, region: [[1, -1], [2, 1]], friction: 0.1",
      "type: wheel_torque, start_s: 3, duration_s: 4, wheel: right, fraction: 0.5",
      "type: blackout, start_s: 1.5, duration_s: 0.5, frozen: true",
  }));
  const std::vector<FaultConfig>& f = s.repeat.faults;
  ASSERT_EQ(f.size(), 7u);
  EXPECT_EQ(f[0].type, FaultType::kFrameDrop);
  EXPECT_EQ(f[0].probability, 0.3);
  EXPECT_EQ(f[1].type, FaultType::kOcclusion);
  EXPECT_EQ(f[1].fraction, 0.25);
  EXPECT_EQ(f[2].type, FaultType::kLightsOff);
  EXPECT_EQ(f[2].lighting, 0.0);  // default: off
  EXPECT_EQ(f[3].type, FaultType::kKidnap);
  EXPECT_EQ(f[3].dx_m, 0.5);
  EXPECT_EQ(f[3].dyaw_deg, 10.0);
  EXPECT_EQ(f[4].type, FaultType::kSlip);
  EXPECT_EQ(f[4].region[1], (Point2{2, 1}));
  EXPECT_EQ(f[5].wheel, WheelSide::kRight);
  EXPECT_TRUE(f[6].frozen);
  const std::string text = resolved_scenario_yaml(s);
  EXPECT_EQ(parse_scenario(text, "resolved.yaml", "/elsewhere"), s) << text;
  // A fault is written with its own fields only.
  EXPECT_NE(
      text.find("    - type: slip\n      region: [[1, -1], [2, 1]]\n      friction: 0.1\n    - "
                "type: wheel_torque\n"),
      std::string::npos)
      << text;
  EXPECT_EQ(text.find("probability: 0\n"), std::string::npos) << text;
}

TEST(FaultFields, FieldsAreCheckedAgainstTheirType) {
  // A field of another type, a missing required field.
  EXPECT_EQ(error_of(faults({"type: blackout, start_s: 1, duration_s: 1, probability: 0.5"})),
            "scenarios/room.yaml:6:51: repeat.faults.0.probability: a blackout fault has no "
            "'probability' (expected its fields: type, start_s, duration_s, frozen)");
  EXPECT_EQ(error_of(faults({"type: frame_drop, start_s: 1, duration_s: 1"})),
            "scenarios/room.yaml:6:7: missing required key 'probability' in repeat.faults.0 (a "
            "frame_drop fault requires type, start_s, duration_s, probability)");
  EXPECT_EQ(error_of(faults({"type: kidnap, start_s: 1, duration_s: 1, dx_m: 1"})),
            "scenarios/room.yaml:6:34: repeat.faults.0.duration_s: a kidnap fault has no "
            "'duration_s' (expected its fields: type, start_s, dx_m, dy_m, dyaw_deg)");
  EXPECT_EQ(error_of(faults({"type: slip, start_s: 1, region: [[0, 0], [1, 1]], friction: 0"})),
            "scenarios/room.yaml:6:20: repeat.faults.0.start_s: a slip fault has no 'start_s' "
            "(expected its fields: type, region, friction)");
  EXPECT_EQ(error_of(faults({"type: wheel_torque, start_s: 1, duration_s: 1, fraction: 0.5"})),
            "scenarios/room.yaml:6:7: missing required key 'wheel' in repeat.faults.0 (a "
            "wheel_torque fault requires type, start_s, duration_s, wheel, fraction)");
  // Ranges and values.
  EXPECT_EQ(error_of(faults({"type: frame_drop, start_s: 1, duration_s: 1, probability: 1.5"})),
            "scenarios/room.yaml:6:66: repeat.faults.0.probability: 1.5 is out of range (expected "
            ">= 0 and <= 1)");
  EXPECT_EQ(error_of(faults({"type: wheel_torque, start_s: 1, duration_s: 1, wheel: middle, "
                             "fraction: 0.5"})),
            "scenarios/room.yaml:6:62: repeat.faults.0.wheel: expected one of left, right, got "
            "'middle'");
  EXPECT_EQ(error_of(faults({"type: slip, region: [[2, 0], [1, 1]], friction: 0.1"})),
            "scenarios/room.yaml:6:20: repeat.faults.0.region: [[2, 0], [1, 1]] is not a "
            "rectangle from its lower to its upper corner (expected [[x0, y0], [x1, y1]] with x0 "
            "< x1 and y0 < y1)");
  EXPECT_EQ(error_of(faults({"type: slip, region: [1, 2], friction: 0.1"})),
            "scenarios/room.yaml:6:29: repeat.faults.0.region.0: expected a point [x, y] of 2 "
            "numbers, got '1'");
  EXPECT_EQ(error_of(faults({"type: kidnap, start_s: 1, dyaw_deg: 200"})),
            "scenarios/room.yaml:6:44: repeat.faults.0.dyaw_deg: 200 is out of range (expected >= "
            "-180 and <= 180)");
}

TEST(FaultFields, TimedFaultsOfOneKindMayNotOverlap) {
  EXPECT_EQ(error_of(faults({"type: occlusion, start_s: 1, duration_s: 2, fraction: 0.2",
                             "type: occlusion, start_s: 2, duration_s: 2, fraction: 0.3"})),
            "scenarios/room.yaml:7:25: repeat.faults.1.start_s: [2, 4) s overlaps repeat.faults.0 "
            "[1, 3) s (expected occlusion faults that do not overlap)");
  EXPECT_EQ(error_of(faults({"type: wheel_torque, start_s: 1, duration_s: 2, wheel: left, "
                             "fraction: 0.2",
                             "type: wheel_torque, start_s: 2, duration_s: 2, wheel: left, "
                             "fraction: 0.3"})),
            "scenarios/room.yaml:7:28: repeat.faults.1.start_s: [2, 4) s overlaps repeat.faults.0 "
            "[1, 3) s (expected wheel_torque faults of one wheel that do not overlap)");
  // Different kinds, different wheels, kidnaps and slip regions may.
  EXPECT_EQ(error_of(faults({
                "type: wheel_torque, start_s: 1, duration_s: 2, wheel: left, fraction: 0.2",
                "type: wheel_torque, start_s: 2, duration_s: 2, wheel: right, fraction: 0.3",
                "type: occlusion, start_s: 1, duration_s: 2, fraction: 0.2",
                "type: blackout, start_s: 1, duration_s: 2",
                "type: kidnap, start_s: 2",
                "type: kidnap, start_s: 2",
                "type: slip, region: [[0, 0], [2, 2]], friction: 0.1",
                "type: slip, region: [[1, 1], [3, 3]], friction: 0.2",
            })),
            "(no error)");
}

TEST(FaultFields, OverridesReplaceWholeFaultsAndTheirLocations) {
  // The file's frame_drop replaced by a kidnap: the file's probability does not come along.
  const Scenario s = load(faults({"type: frame_drop, start_s: 1, duration_s: 2, probability: 0.3"}),
                          {"repeat.faults=[{type: kidnap, start_s: 4, dy_m: 0.5}]"});
  ASSERT_EQ(s.repeat.faults.size(), 1u);
  EXPECT_EQ(s.repeat.faults[0].type, FaultType::kKidnap);
  EXPECT_EQ(s.repeat.faults[0].dy_m, 0.5);
  EXPECT_EQ(s.repeat.faults[0].probability, 0.0);
  // One field of an item; a type change that leaves a field of the old type is refused.
  EXPECT_EQ(load(faults({"type: frame_drop, start_s: 1, duration_s: 2, probability: 0.3"}),
                 {"repeat.faults.0.probability=0.6"})
                .repeat.faults[0]
                .probability,
            0.6);
  EXPECT_EQ(error_of(faults({"type: frame_drop, start_s: 1, duration_s: 2, probability: 0.3"}),
                     {"repeat.faults.0.type=blackout"}),
            "scenarios/room.yaml:6:53: repeat.faults.0.probability: a blackout fault has no "
            "'probability' (expected its fields: type, start_s, duration_s, frozen)");
  EXPECT_EQ(error_of("  speed_mps: 0.1\n",
                     {"repeat.faults=[{type: occlusion, start_s: 1, duration_s: 1}]"}),
            "--set repeat.faults: missing required key 'fraction' in repeat.faults.0 (an "
            "occlusion fault requires type, start_s, duration_s, fraction)");
}

TEST(CameraFields, SensorEffectsLoadAndDefaultToOff) {
  const Scenario plain = load("  speed_mps: 0.1\n");
  EXPECT_EQ(plain.camera.noise_sigma, 0.0);
  EXPECT_EQ(plain.camera.gain, 1.0);
  EXPECT_EQ(plain.camera.vignetting, 0.0);
  EXPECT_EQ(plain.camera.motion_blur.strength, 0.0);
  EXPECT_EQ(plain.camera.latency_s, 0.0);
  EXPECT_EQ(plain.camera.exposure_time_s, 0.02);
  const Scenario s =
      load("  speed_mps: 0.1\n",
           {"camera.noise_sigma=3", "camera.gain=1.5", "camera.vignetting=0.4",
            "camera.motion_blur=true", "camera.latency_s=0.25", "camera.exposure_time_s=0.01"});
  EXPECT_EQ(s.camera.noise_sigma, 3.0);
  EXPECT_EQ(s.camera.gain, 1.5);
  EXPECT_EQ(s.camera.vignetting, 0.4);
  EXPECT_EQ(s.camera.motion_blur.strength, 1.0);
  EXPECT_EQ(s.camera.latency_s, 0.25);
  EXPECT_EQ(parse_scenario(resolved_scenario_yaml(s), "resolved.yaml", "/elsewhere"), s);
  EXPECT_EQ(load("  speed_mps: 0.1\n", {"camera.motion_blur=2.5"}).camera.motion_blur.strength,
            2.5);
  EXPECT_EQ(load("  speed_mps: 0.1\n", {"camera.motion_blur=false"}).camera.motion_blur.strength,
            0.0);
  EXPECT_EQ(error_of("  speed_mps: 0.1\n", {"camera.motion_blur=fast"}),
            "--set camera.motion_blur: expected true, false or a number, got 'fast'");
  EXPECT_EQ(error_of("  speed_mps: 0.1\n", {"camera.motion_blur=-1"}),
            "--set camera.motion_blur: -1 is out of range (expected >= 0 and <= 10)");
  EXPECT_EQ(error_of("  speed_mps: 0.1\n", {"camera.latency_s=6"}),
            "--set camera.latency_s: 6 is out of range (expected >= 0 and <= 5)");
  EXPECT_EQ(error_of("  speed_mps: 0.1\n", {"camera.gain=0"}),
            "--set camera.gain: 0 is out of range (expected > 0 and <= 100)");
}

}  // namespace
