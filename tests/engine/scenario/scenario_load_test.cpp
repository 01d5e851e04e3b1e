#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "engine/scenario/scenario_io.hpp"

namespace {

using minav::InputError;
using minav::engine::parse_override;
using minav::engine::parse_scenario;
using minav::engine::Scenario;
using minav::engine::ScenarioOverride;

// Line numbers matter in these tests: keep the layout.
const char* const kMinimal =
    "name: room\n"                                   // 1
    "world: ../worlds/room/room.glb\n"               // 2
    "teach:\n"                                       // 3
    "  waypoints: [[0, 0], [3, 0], [4, 1]]\n"        // 4
    "repeat:\n"                                      // 5
    "  speed_mps: 0.08\n"                            // 6
    "  walkers: [{waypoints: [[5, 1], [5, -1]]}]\n"  // 7
    "pass: {max_lateral_drift_m: 0.1}\n";            // 8

std::string error_of(const std::string& text, const std::vector<ScenarioOverride>& overrides = {}) {
  try {
    (void)parse_scenario(text, "scenarios/room.yaml", "/base/scenarios", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ScenarioLoad, MinimalFileGetsDefaultsAndFileValues) {
  const Scenario s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios");
  EXPECT_EQ(s.name, "room");
  EXPECT_EQ(s.world.file, std::filesystem::path("/base/worlds/room/room.glb"));
  ASSERT_EQ(s.teach.waypoints.size(), 3u);
  EXPECT_EQ(s.teach.waypoints[2].x, 4.0);
  EXPECT_EQ(s.repeat.speed_mps, 0.08);
  EXPECT_EQ(s.repeat.turn_speed_mps, 0.05);  // default
  ASSERT_EQ(s.repeat.walkers.size(), 1u);
  EXPECT_EQ(s.repeat.walkers[0].speed_mps, 1.0);  // default
  EXPECT_TRUE(s.repeat.walkers[0].loop);
  EXPECT_EQ(s.pass.max_lateral_drift_m, 0.1);
  EXPECT_EQ(s.physics.dt_s, 1.0 / 240.0);
  // No start in the file: the taught start, heading to the second waypoint.
  EXPECT_EQ(s.repeat.start.x, 0.0);
  EXPECT_EQ(s.repeat.start.y, 0.0);
  EXPECT_EQ(s.repeat.start.yaw_deg, 0.0);
}

TEST(ScenarioLoad, StartOffsetMovesTheStartInItsOwnFrame) {
  // The taught start is (0, 0) heading +x; a start given at heading 90 deg turns the offset's
  // forward into +y and its left into -x.
  Scenario s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios",
                              {parse_override("repeat.start_offset.lateral_m=0.05"),
                               parse_override("repeat.start_offset.yaw_deg=-3")});
  minav::engine::Pose2Config p = minav::engine::repeat_start_pose(s.repeat);
  EXPECT_DOUBLE_EQ(p.x, 0.0);
  EXPECT_DOUBLE_EQ(p.y, 0.05);
  EXPECT_DOUBLE_EQ(p.yaw_deg, -3.0);
  s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios",
                     {parse_override("repeat.start={x: 1, y: 2, yaw_deg: 90}"),
                      parse_override("repeat.start_offset={forward_m: 0.5, lateral_m: 0.1}")});
  p = minav::engine::repeat_start_pose(s.repeat);
  EXPECT_NEAR(p.x, 1.0 - 0.1, 1e-12);
  EXPECT_NEAR(p.y, 2.0 + 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(p.yaw_deg, 90.0);
  // repeat.start=taught: the taught start whatever the file or earlier overrides said.
  s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios",
                     {parse_override("repeat.start={x: 1, y: 2, yaw_deg: 90}"),
                      parse_override("repeat.start.y=3"), parse_override("repeat.start=taught"),
                      parse_override("repeat.start_offset.lateral_m=0.05")});
  EXPECT_EQ(s.repeat.start, minav::engine::teach_start_pose(s.teach));
  EXPECT_DOUBLE_EQ(minav::engine::repeat_start_pose(s.repeat).y, 0.05);
  s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios",
                     {parse_override("repeat.start=taught"), parse_override("repeat.start.y=3")});
  EXPECT_DOUBLE_EQ(s.repeat.start.y, 3.0);
  EXPECT_DOUBLE_EQ(s.repeat.start.x, 0.0);
  // Without an offset the start is repeat.start as it was.
  s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios");
  EXPECT_EQ(minav::engine::repeat_start_pose(s.repeat), s.repeat.start);
}

TEST(ScenarioLoad, PaperPresetGivesThePublishedValuesWhereTheFileGivesNone) {
  Scenario s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios");
  EXPECT_EQ(s.navigation.preset, minav::engine::NavigationPreset::kNone);
  EXPECT_DOUBLE_EQ(s.navigation.lambda, 2.0);
  s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios",
                     {parse_override("navigation.preset=paper")});
  EXPECT_DOUBLE_EQ(s.navigation.lambda, 1.0);
  EXPECT_EQ(s.navigation.bins, 8);
  EXPECT_DOUBLE_EQ(s.navigation.epsilon, 0.15);
  // A value the file or an override gives stays.
  s = parse_scenario(
      kMinimal, "scenarios/room.yaml", "/base/scenarios",
      {parse_override("navigation.lambda=3"), parse_override("navigation.preset=paper")});
  EXPECT_DOUBLE_EQ(s.navigation.lambda, 3.0);
  // The resolved scenario reads back the same.
  s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios",
                     {parse_override("navigation.preset=paper")});
  EXPECT_EQ(parse_scenario(minav::engine::resolved_scenario_yaml(s), "r.yaml", "/base"), s);
}

TEST(ScenarioLoad, UnknownKeyNamesLineColumnSectionAndKnownKeys) {
  const std::string text = replace(kMinimal, "  speed_mps: 0.08", "  sped_mps: 0.08");
  EXPECT_EQ(error_of(text),
            "scenarios/room.yaml:6:3: unknown key 'sped_mps' in repeat (expected one of: start, "
            "start_offset, "
            "speed_mps, turn_speed_mps, camera_rate_hz, lighting, emissive_scale, timeout_s, "
            "lost_timeout_s, command_delay_frames, walkers, faults)");
}

TEST(ScenarioLoad, UnknownKeyAtTopLevelAndInListItems) {
  EXPECT_EQ(
      error_of(std::string(kMinimal) + "colour: red\n")
          .rfind("scenarios/room.yaml:9:1: unknown key 'colour' in the top level (expected one of: "
                 "name, ",
                 0),
      0u);
  const std::string text = replace(kMinimal, "{waypoints:", "{speed: 1, waypoints:");
  EXPECT_EQ(
      error_of(text).rfind(
          "scenarios/room.yaml:7:14: unknown key 'speed' in repeat.walkers.0 (expected one of: "
          "waypoints, speed_mps,",
          0),
      0u)
      << error_of(text);
}

TEST(ScenarioLoad, WrongTypeNamesKeyPathAndExpectation) {
  EXPECT_EQ(error_of(replace(kMinimal, "speed_mps: 0.08", "speed_mps: fast")),
            "scenarios/room.yaml:6:14: repeat.speed_mps: expected a number, got 'fast'");
  EXPECT_EQ(error_of(replace(kMinimal, "speed_mps: 0.08", "speed_mps: \"0.08\"")),
            "scenarios/room.yaml:6:14: repeat.speed_mps: expected a number, got the quoted string "
            "'0.08'");
  EXPECT_EQ(error_of(replace(kMinimal, "speed_mps: 0.08", "speed_mps: [1]")),
            "scenarios/room.yaml:6:14: repeat.speed_mps: expected a number, got a list");
  EXPECT_EQ(
      error_of(replace(kMinimal, "[4, 1]]", "[4, 1, 2]]")),
      "scenarios/room.yaml:4:31: teach.waypoints.2: expected a point [x, y] of 2 numbers, got "
      "a list");
  EXPECT_EQ(error_of(replace(kMinimal, "[4, 1]]", "[4, x]]")),
            "scenarios/room.yaml:4:35: teach.waypoints.2.y: expected a number, got 'x'");
  EXPECT_EQ(error_of(std::string(kMinimal) + "camera: {width: 64.5}\n"),
            "scenarios/room.yaml:9:17: camera.width: expected an integer, got '64.5'");
  EXPECT_EQ(error_of(std::string(kMinimal) + "camera: 3\n"),
            "scenarios/room.yaml:9:9: camera: expected a mapping, got '3'");
  EXPECT_EQ(error_of(replace(kMinimal, "[5, -1]]}", "[5, -1]], loop: yes}")),
            "scenarios/room.yaml:7:50: repeat.walkers.0.loop: expected true or false, got 'yes'");
}

TEST(ScenarioLoad, LightTypesAreThoseTheRendererDraws) {
  // Refused while loading, so that `minav validate` refuses it too and a run writes nothing.
  EXPECT_EQ(error_of(std::string(kMinimal) + "lights: [{type: directional}]\n"),
            "scenarios/room.yaml:9:17: lights.0.type: the renderer draws no directional lights "
            "(expected point or spot)");
  EXPECT_EQ(error_of(std::string(kMinimal) + "lights: [{type: sun}]\n"),
            "scenarios/room.yaml:9:17: lights.0.type: expected one of point, spot, got 'sun'");
  EXPECT_EQ(
      error_of(std::string(kMinimal) + "lights: [{type: spot, direction: [0, 0, 0]}]\n"),
      "scenarios/room.yaml:9:23: lights.0.direction: expected a non-zero direction for a spot "
      "light");
}

// Values the run refuses are refused while loading, so that `minav validate` refuses them too.
TEST(ScenarioLoad, ValuesTheRunCannotTakeAreOutOfRange) {
  EXPECT_EQ(error_of(replace(kMinimal, "[[0, 0], [3, 0], [4, 1]]", "[[1e308, 0], [3, 0]]")),
            "scenarios/room.yaml:4:16: teach.waypoints.0.x: 1e308 is out of range (expected >= "
            "-10000 and <= 10000)");
  EXPECT_EQ(error_of(replace(kMinimal, "[5, -1]]}", "[5, -1]], speed_mps: 0}")),
            "scenarios/room.yaml:7:55: repeat.walkers.0.speed_mps: 0 is out of range (expected > 0 "
            "and <= 3)");
  EXPECT_EQ(error_of(std::string(kMinimal) + "navigation: {h1: 0}\n"),
            "scenarios/room.yaml:9:18: navigation.h1: 0 is out of range (expected > 0 and <= 1)");
  EXPECT_EQ(error_of(std::string(kMinimal) + "physics: {dt_s: 1e-9}\n"),
            "scenarios/room.yaml:9:17: physics.dt_s: 1e-9 is out of range (expected >= 1e-05 and "
            "<= 0.004166666666666667)");
  EXPECT_EQ(error_of(kMinimal, {parse_override("repeat.start={x: 2e4, y: 0, yaw_deg: 0}")}),
            "--set repeat.start: repeat.start.x: 2e4 is out of range (expected >= -10000 and <= "
            "10000)");
}

// A binary file is refused at its first NUL byte, and control characters of a value are shown as
// \xNN in the message.
TEST(ScenarioLoad, BinaryBytesAreNamedNotEchoed) {
  EXPECT_EQ(error_of(std::string(kMinimal) + std::string("colour: \0red\n", 12)),
            "scenarios/room.yaml:9: a NUL byte (expected a UTF-8 text file)");
  EXPECT_EQ(error_of(replace(kMinimal, "speed_mps: 0.08", "speed_mps: \"\x1b[31m\"")),
            "scenarios/room.yaml:6:14: repeat.speed_mps: expected a number, got the quoted string "
            "'\\x1b[31m'");
}

// Found by fuzzing (tests/fuzz/fuzz_scenario): a byte that is not UTF-8 went through to the
// Scenario, and its resolved YAML (where the writer puts U+FFFD in its place) did not read back
// the same. It is refused where it stands; UTF-8 text of any script loads.
TEST(ScenarioLoad, BytesThatAreNotUtf8AreRefusedWhereTheyStand) {
  const auto described = [](const std::string& text) {
    return replace(kMinimal, "name: room\n", "name: room\ndescription: Fig. 5" + text + "\n");
  };
  EXPECT_EQ(error_of(described("\xb6).")),
            "scenarios/room.yaml:2:20: byte 0xb6 is not UTF-8 (expected a UTF-8 text file)");
  // An overlong '/', a UTF-16 surrogate, a character cut at the end of the file.
  EXPECT_EQ(error_of(described("\xc0\xaf")),
            "scenarios/room.yaml:2:20: byte 0xc0 is not UTF-8 (expected a UTF-8 text file)");
  EXPECT_EQ(error_of(described("\xed\xa0\x80")),
            "scenarios/room.yaml:2:20: byte 0xed is not UTF-8 (expected a UTF-8 text file)");
  EXPECT_EQ(error_of(std::string(kMinimal) + "# \xe2\x82"),
            "scenarios/room.yaml:9:3: byte 0xe2 is not UTF-8 (expected a UTF-8 text file)");
  EXPECT_EQ(error_of(kMinimal, {parse_override("description=\xff")}),
            "--set description: cannot read '\xff' as YAML: byte 0xff is not UTF-8 (expected a "
            "UTF-8 text file)");
  const Scenario s = parse_scenario(described(" \xc3\xa9\xce\xa9\xe2\x82\xac\xf0\x9f\xa4\x96"),
                                    "scenarios/room.yaml", "/base/scenarios");
  EXPECT_EQ(s.description, "Fig. 5 \xc3\xa9\xce\xa9\xe2\x82\xac\xf0\x9f\xa4\x96");
  EXPECT_EQ(parse_scenario(minav::engine::resolved_scenario_yaml(s), "r.yaml", "/base"), s);
}

// Found by fuzzing (fuzz_scenario, fuzz_sweep): yaml-cpp 0.7's LoadAll never returned on a
// document that starts with ',' (its parser gave an empty document there again and again). It is
// a syntax error at the ',', in the file and in an override's value.
TEST(ScenarioLoad, ACommaThatStartsADocumentIsASyntaxError) {
  const std::string what =
      "YAML syntax error: unexpected ',' (a comma separates the items of a [list] or a {mapping})";
  EXPECT_EQ(error_of(", 1.2], windows\n" + std::string(kMinimal)),
            "scenarios/room.yaml:1:1: " + what);
  EXPECT_EQ(error_of(std::string(kMinimal) + "---\n!tag , x\n"),
            "scenarios/room.yaml:10:6: " + what);
  EXPECT_EQ(error_of(kMinimal, {parse_override("description=,")}),
            "--set description: cannot read ',' as YAML: " + what.substr(19));
}

// Text after the scenario, or after an override's value, is not dropped silently.
TEST(ScenarioLoad, OneDocumentAndOneValueOnly) {
  EXPECT_EQ(error_of(std::string(kMinimal) + "---\nbogus: 1\n"),
            "scenarios/room.yaml:10:1: text after the scenario (expected one YAML document)");
  // A bare end marker starts an empty document: valid YAML, and no second scenario.
  EXPECT_EQ(error_of(std::string(kMinimal) + "---\n"), "(no error)");
  EXPECT_EQ(error_of(std::string(kMinimal) + "...\n"), "(no error)");
  EXPECT_EQ(error_of(kMinimal, {parse_override("teach.waypoints=[[0, 0], [1, 0]] garbage")}),
            "--set teach.waypoints: cannot read '[[0, 0], [1, 0]] garbage' as one YAML value: text "
            "follows it at column 18");
}

TEST(ScenarioLoad, MissingRequiredFieldNamesItsSection) {
  EXPECT_EQ(error_of(replace(kMinimal, "world: ../worlds/room/room.glb\n", "")),
            "scenarios/room.yaml:1:1: missing required key 'world' in the top level");
  EXPECT_EQ(
      error_of(replace(kMinimal, "  waypoints: [[0, 0], [3, 0], [4, 1]]\n", "  speed_mps: 1\n")),
      "scenarios/room.yaml:4:3: missing required key 'waypoints' in teach");
  EXPECT_EQ(error_of(replace(kMinimal, "  speed_mps: 0.08\n", "  start: {x: 1, y: 2}\n")),
            "scenarios/room.yaml:6:10: missing required key 'yaw_deg' in repeat.start");
}

TEST(ScenarioLoad, OutOfRangeNamesTheRange) {
  EXPECT_EQ(
      error_of(replace(kMinimal, "speed_mps: 0.08", "speed_mps: 0")),
      "scenarios/room.yaml:6:14: repeat.speed_mps: 0 is out of range (expected > 0 and <= 1.5)");
  EXPECT_EQ(
      error_of(replace(kMinimal, "max_lateral_drift_m: 0.1", "max_lateral_drift_m: 0.2")),
      "scenarios/room.yaml:8:29: pass.max_lateral_drift_m: 0.2 is out of range (expected > 0 and "
      "<= 0.15)");
  EXPECT_EQ(error_of(replace(kMinimal, "[[0, 0], [3, 0], [4, 1]]", "[[0, 0]]")),
            "scenarios/room.yaml:4:14: teach.waypoints: expected at least 2 items, got 1");
}

TEST(ScenarioLoad, CrossFieldChecksNameTheField) {
  EXPECT_EQ(
      error_of(replace(kMinimal, "[3, 0], [4, 1]", "[0, 0], [4, 1]")),
      "scenarios/room.yaml:4:3: teach.waypoints: waypoints 0 and 1 coincide (expected distinct "
      "consecutive waypoints)");
  EXPECT_EQ(error_of(replace(kMinimal, "  speed_mps: 0.08\n", "  speed_mps: 0.04\n")),
            "scenarios/room.yaml:5:1: repeat.turn_speed_mps: expected <= repeat.speed_mps (0.04)");
  EXPECT_EQ(
      error_of(replace(kMinimal, "name: room", "name: my room")),
      "scenarios/room.yaml:1:1: name: 'my room' is not a valid name (expected [A-Za-z0-9_-]+)");
}

TEST(ScenarioLoad, DuplicateKeysAndSyntaxErrorsAreReported) {
  EXPECT_EQ(error_of(std::string(kMinimal) + "name: again\n"),
            "scenarios/room.yaml:9:1: duplicate key 'name' in the top level (first at "
            "scenarios/room.yaml:1:1)");
  EXPECT_EQ(error_of("name: [\n").rfind("scenarios/room.yaml:", 0), 0u);
  EXPECT_NE(error_of("name: [\n").find("YAML syntax error"), std::string::npos);
  // yaml-cpp's own message for collections nested past its limit is "bad file".
  const std::string deep = "name: " + std::string(600, '[') + std::string(600, ']') + "\n";
  EXPECT_EQ(error_of(deep).rfind("scenarios/room.yaml:1:", 0), 0u) << error_of(deep);
  EXPECT_NE(
      error_of(deep).find(": YAML collections nested more than 500 deep (expected a scenario"),
      std::string::npos)
      << error_of(deep);
  EXPECT_EQ(error_of(""), "scenarios/room.yaml: scenario: expected a mapping, got nothing");
}

// kMinimal with two faults in repeat, on lines 9 and 10.
std::string with_faults(const std::string& first, const std::string& second) {
  std::string faults = "  faults:\n";
  faults += "    - {" + first + "}\n";
  faults += "    - {" + second + "}\n";
  return replace(kMinimal, "pass: {", faults + "pass: {");
}

const char* const kBlackout = "type: blackout, start_s: 2, duration_s: 1.5";
const char* const kFrozen = "type: blackout, start_s: 5, duration_s: 0.5, frozen: true";

TEST(ScenarioFaults, AListOfBlackoutsLoadsAndRoundTrips) {
  EXPECT_TRUE(
      parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios").repeat.faults.empty());
  const Scenario s =
      parse_scenario(with_faults(kBlackout, kFrozen), "scenarios/room.yaml", "/base/scenarios");
  ASSERT_EQ(s.repeat.faults.size(), 2u);
  EXPECT_EQ(s.repeat.faults[0].type, minav::engine::FaultType::kBlackout);
  EXPECT_EQ(s.repeat.faults[0].start_s, 2.0);
  EXPECT_EQ(s.repeat.faults[0].duration_s, 1.5);
  EXPECT_FALSE(s.repeat.faults[0].frozen);  // default
  EXPECT_EQ(s.repeat.faults[1].start_s, 5.0);
  EXPECT_TRUE(s.repeat.faults[1].frozen);
  const std::string text = minav::engine::resolved_scenario_yaml(s);
  EXPECT_NE(text.find("faults:"), std::string::npos) << text;
  EXPECT_EQ(parse_scenario(text, "resolved.yaml", "/elsewhere"), s) << text;
  // Overrides set the list whole or one item's field.
  const Scenario o = parse_scenario(
      kMinimal, "scenarios/room.yaml", "/base/scenarios",
      {parse_override("repeat.faults=[{type: blackout, start_s: 0, duration_s: 0.4}]"),
       parse_override("repeat.faults.0.frozen=true")});
  ASSERT_EQ(o.repeat.faults.size(), 1u);
  EXPECT_EQ(o.repeat.faults[0].start_s, 0.0);
  EXPECT_EQ(o.repeat.faults[0].duration_s, 0.4);
  EXPECT_TRUE(o.repeat.faults[0].frozen);
  // Faults that only touch do not overlap.
  EXPECT_EQ(error_of(with_faults(kBlackout, "type: blackout, start_s: 3.5, duration_s: 1")),
            "(no error)");
}

// Every fault type, as the loader lists them.
const char* const kFaultTypeNames =
    "blackout, frame_drop, occlusion, lights_off, kidnap, slip, wheel_torque";

TEST(ScenarioFaults, BadFaultsNameTheirKeyPath) {
  EXPECT_EQ(error_of(with_faults("type: fog, start_s: 2, duration_s: 1.5", kFrozen)),
            std::string("scenarios/room.yaml:9:14: repeat.faults.0.type: expected one of ") +
                kFaultTypeNames + ", got 'fog'");
  EXPECT_EQ(error_of(with_faults(kBlackout, "type: blackout, start: 5, duration_s: 0.5")),
            "scenarios/room.yaml:10:24: unknown key 'start' in repeat.faults.1 (expected one of: "
            "type, start_s, duration_s, frozen, probability, fraction, lighting, dx_m, dy_m, "
            "dyaw_deg, region, friction, wheel)");
  EXPECT_EQ(error_of(with_faults("type: blackout, start_s: -1, duration_s: 1.5", kFrozen)),
            "scenarios/room.yaml:9:33: repeat.faults.0.start_s: -1 is out of range (expected >= 0 "
            "and <= 86400)");
  EXPECT_EQ(error_of(with_faults(kBlackout, "type: blackout, start_s: 5, duration_s: 0")),
            "scenarios/room.yaml:10:48: repeat.faults.1.duration_s: 0 is out of range (expected > "
            "0 and <= 86400)");
  EXPECT_EQ(
      error_of(with_faults(kBlackout, "type: blackout, start_s: 5, duration_s: 1, frozen: yes")),
      "scenarios/room.yaml:10:59: repeat.faults.1.frozen: expected true or false, got 'yes'");
  EXPECT_EQ(error_of(with_faults(kBlackout, "type: blackout, start_s: 5")),
            "scenarios/room.yaml:10:7: missing required key 'duration_s' in repeat.faults.1 (a "
            "blackout fault requires type, start_s, duration_s)");
  EXPECT_EQ(error_of(with_faults(kBlackout, "type: blackout, start_s: 3, duration_s: 1")),
            "scenarios/room.yaml:10:24: repeat.faults.1.start_s: [3, 4) s overlaps "
            "repeat.faults.0 [2, 3.5) s (expected blackout faults that do not overlap)");
  EXPECT_EQ(error_of(kMinimal, {parse_override("repeat.faults=blackout")}),
            "--set repeat.faults: expected a list, got 'blackout'");
  EXPECT_EQ(error_of(kMinimal,
                     {parse_override("repeat.faults=[{type: smoke, start_s: 1, duration_s: 1}]")}),
            std::string("--set repeat.faults: repeat.faults.0.type: expected one of ") +
                kFaultTypeNames + ", got 'smoke'");
  EXPECT_EQ(
      error_of(with_faults(kBlackout, kFrozen), {parse_override("repeat.faults.1.type=x")}),
      std::string("--set repeat.faults.1.type: expected one of ") + kFaultTypeNames + ", got 'x'");
}

TEST(ScenarioOverrides, ApplyAfterTheFileInOrder) {
  const Scenario s = parse_scenario(
      kMinimal, "scenarios/room.yaml", "/base/scenarios",
      {parse_override("repeat.speed_mps=0.1"), parse_override("camera.width=160"),
       parse_override("camera.width=320"), parse_override("repeat.walkers.0.loop=false"),
       parse_override("teach.waypoints=[[1, 1], [2, 1]]"),
       parse_override("lights=[{type: spot, position: [1, 2, 3]}]")});
  EXPECT_EQ(s.repeat.speed_mps, 0.1);
  EXPECT_EQ(s.camera.width, 320);
  EXPECT_FALSE(s.repeat.walkers[0].loop);
  ASSERT_EQ(s.teach.waypoints.size(), 2u);
  EXPECT_EQ(s.teach.waypoints[0].x, 1.0);
  // The derived start follows the final waypoints.
  EXPECT_EQ(s.repeat.start.x, 1.0);
  EXPECT_EQ(s.repeat.start.y, 1.0);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, minav::engine::LightType::kSpot);
  EXPECT_EQ(s.lights[0].position[2], 3.0);
}

TEST(ScenarioOverrides, SingleStartFieldAppliesOnTopOfTheDerivedStart) {
  const Scenario s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios",
                                    {parse_override("repeat.start.y=0.05")});
  EXPECT_EQ(s.repeat.start.x, 0.0);
  EXPECT_EQ(s.repeat.start.y, 0.05);
  EXPECT_EQ(s.repeat.start.yaw_deg, 0.0);
}

TEST(ScenarioOverrides, ErrorsNameTheOverride) {
  EXPECT_EQ(error_of(kMinimal, {parse_override("repeat.speed_mps=fast")}),
            "--set repeat.speed_mps: expected a number, got 'fast'");
  // A check between two fields points at the one a --set changed, the other coming from the file
  // or the defaults.
  EXPECT_EQ(error_of(kMinimal, {parse_override("teach.waypoints.0=[1, 2]")}),
            "--set teach.waypoints.0: 'teach.waypoints' is a list of values: set it whole (--set "
            "teach.waypoints=[...]), not its part '0'");
  EXPECT_EQ(error_of(kMinimal, {parse_override("teach.lookahead_m=0.1")}),
            "--set teach.lookahead_m: teach.min_lookahead_m: expected <= teach.lookahead_m (0.1)");
  EXPECT_EQ(error_of(kMinimal, {parse_override("repeat.speed_mps=-1")}),
            "--set repeat.speed_mps: -1 is out of range (expected > 0 and <= 1.5)");
  // The range the MI histograms support (above it the navigation itself refused, naming no
  // scenario key).
  EXPECT_EQ(error_of(kMinimal, {parse_override("navigation.bins=65")}),
            "--set navigation.bins: 65 is out of range (expected >= 2 and <= 64)");
  EXPECT_EQ(error_of(kMinimal, {parse_override("repeat.sped_mps=1")})
                .rfind("--set repeat.sped_mps: unknown key 'sped_mps' in repeat (expected one of: "
                       "start, start_offset, ",
                       0),
            0u);
  EXPECT_EQ(error_of(kMinimal, {parse_override("camera.width.x=1")}),
            "--set camera.width.x: 'camera.width' is a value, not a mapping; cannot set 'x' in it");
  EXPECT_EQ(error_of(kMinimal, {parse_override("repeat.walkers.3.loop=true")}),
            "--set repeat.walkers.3.loop: '3' is not an item of repeat.walkers (it has 1 items)");
  EXPECT_EQ(error_of(kMinimal, {parse_override("repeat.start={x: 1}")}),
            "--set repeat.start: missing required key 'y' in repeat.start");
  // A cross-field check broken by an override names the override.
  EXPECT_EQ(
      error_of(kMinimal, {parse_override("repeat.turn_speed_mps=0.5")}),
      "--set repeat.turn_speed_mps: repeat.turn_speed_mps: expected <= repeat.speed_mps (0.08)");
  EXPECT_THROW((void)parse_override("camera.width"), InputError);
  EXPECT_THROW((void)parse_override("=3"), InputError);
  try {
    (void)parse_override("camera.width");
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--set camera.width: expected key.path=value");
  }
}

TEST(ScenarioResolved, WritesEveryValueAndLoadsBackEqual) {
  Scenario s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios",
                              {parse_override("lights=[{type: spot, direction: [0.1, 0.2, -1]}]"),
                               parse_override("repeat.start={x: 0.1, y: 0.05, yaw_deg: 2}"),
                               parse_override("description='a: \"quoted\", # not a comment'")});
  s.teach.speed_mps = 0.1 + 0.2;  // not a short decimal: must still round-trip exactly
  s.seed = 18446744073709551615ull;
  const std::string text = minav::engine::resolved_scenario_yaml(s);
  for (const char* key :
       {"lookahead_m:", "dt_s:", "max_collisions:", "switch_iterations:", "min_normalized_mi:",
        "radius_m:", "spot_angle_deg:", "emissive_scale:"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
  const Scenario back = parse_scenario(text, "resolved.yaml", "/elsewhere");
  EXPECT_EQ(back, s) << text;
  EXPECT_EQ(back.description, "a: \"quoted\", # not a comment");
  EXPECT_EQ(minav::engine::resolved_scenario_yaml(back), text);
}

TEST(ScenarioResolved, FileWriterWritesTheSameText) {
  const Scenario s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios");
  const auto file = std::filesystem::path(MINAV_BINARY_DIR) / "scenario_resolved_test.yaml";
  minav::engine::write_resolved_scenario(file, s);
  EXPECT_EQ(minav::engine::load_scenario(file), s);
  std::filesystem::remove(file);
  EXPECT_THROW(minav::engine::write_resolved_scenario("/nonexistent/dir/x.yaml", s), InputError);
}

TEST(ScenarioFiles, OnlyRegularFilesAreRead) {
  for (const char* file : {"/dev/zero", "/dev/null"}) {
    try {
      (void)minav::engine::load_scenario(file);
      ADD_FAILURE() << file;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string(file) + ": is not a regular file (expected a scenario YAML file)");
    }
  }
}

TEST(ScenarioFiles, WorldExistenceIsCheckedSeparately) {
  const auto files_error = [](const Scenario& scenario) -> std::string {
    try {
      minav::engine::check_scenario_files(scenario);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  const Scenario s = parse_scenario(kMinimal, "scenarios/room.yaml", "/base/scenarios");
  EXPECT_EQ(files_error(s),
            "scenarios/room.yaml:2:1: world: /base/worlds/room/room.glb does not exist (expected a "
            "mesh file)");
  // A scenario built in code has no location: the message names it.
  Scenario built = s;
  built.world_source = {};
  EXPECT_EQ(files_error(built),
            "scenario 'room': world: /base/worlds/room/room.glb does not exist (expected a mesh "
            "file)");
  Scenario here = s;
  here.world.file = std::filesystem::path(MINAV_SOURCE_DIR) / "CMakeLists.txt";
  EXPECT_NO_THROW(minav::engine::check_scenario_files(here));
}

TEST(ScenarioFiles, EveryShippedScenarioLoadsAndRoundTrips) {
  const auto dir = std::filesystem::path(MINAV_SOURCE_DIR) / "scenarios";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml")
      continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = minav::engine::load_scenario(entry.path());
    EXPECT_EQ(s.name, entry.path().stem().string()) << "file name and scenario name differ";
    EXPECT_LE(s.pass.max_lateral_drift_m, 0.15);
    EXPECT_EQ(s.world.file.parent_path().parent_path().filename(), "worlds");
    EXPECT_EQ(parse_scenario(minav::engine::resolved_scenario_yaml(s), "resolved", "/"), s);
    ++count;
  }
  EXPECT_GE(count, 5);
}

TEST(ScenarioFields, TableListsEveryKeyOfTheSchema) {
  const auto fields = minav::engine::scenario_fields();
  auto has = [&](const std::string& path) {
    for (const auto& f : fields) {
      if (f.path == path)
        return true;
    }
    return false;
  };
  for (const char* p :
       {"name", "world", "seed", "camera.width", "teach.waypoints", "repeat.start.yaw_deg",
        "repeat.walkers[].loop", "navigation.mapping.max_shift_deg", "physics.dt_s",
        "lights[].type", "pass.reach_end", "repeat.lost_timeout_s", "repeat.emissive_scale"}) {
    EXPECT_TRUE(has(p)) << p;
  }
  for (const auto& f : fields) {
    EXPECT_FALSE(f.meaning.empty()) << f.path;
    EXPECT_FALSE(f.type.empty()) << f.path;
  }
  const std::string md = minav::engine::scenario_fields_markdown();
  EXPECT_NE(md.find("| `repeat.speed_mps` | number, > 0 and <= 1.5 | 0.08 |"), std::string::npos)
      << md;
}

}  // namespace
