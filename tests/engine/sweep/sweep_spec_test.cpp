#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "engine/scenario/scenario_io.hpp"
#include "engine/sweep/sweep_spec.hpp"
#include "engine/sweep/sweep_tasks.hpp"

namespace {

namespace fs = std::filesystem;
using minav::InputError;
using minav::engine::expand_sweep;
using minav::engine::parse_sweep;
using minav::engine::SweepManifest;
using minav::engine::SweepSpec;

const fs::path kSource = MINAV_SOURCE_DIR;
// Sweeps in these tests stand where sweeps/ would: scenarios are ../scenarios/*.yaml.
const fs::path kBase = kSource / "sweeps";

std::string error_of(const std::string& text) {
  try {
    (void)parse_sweep(text, "s.yaml", kBase);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string expand_error_of(const std::string& text) {
  try {
    (void)expand_sweep(parse_sweep(text, (kBase / "s.yaml").string(), kBase));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SweepSpec, ReadsEveryKey) {
  const SweepSpec spec = parse_sweep(
      "name: robust-1\n"
      "description: a test\n"
      "scenarios: [../scenarios/room.yaml, ../scenarios/corridor_*.yaml]\n"
      "seeds: [1, 2]\n"
      "set: {camera.width: 160, camera.height: 120}\n"
      "grid:\n"
      "  repeat.lighting: [0.3, 1.0]\n"
      "  repeat.start_offset.lateral_m: [-0.05, 0.05]\n"
      "pass: {min_success_rate: 0.9}\n"
      "task_timeout_s: 600\n"
      "slurm: {partition: batch, time_limit: '00:30:00', cpus_per_task: 4, max_parallel: 8,\n"
      "        extra_args: [--qos=low]}\n",
      "s.yaml", kBase);
  EXPECT_EQ(spec.name, "robust-1");
  ASSERT_EQ(spec.scenarios.size(), 3u);
  EXPECT_EQ(spec.scenarios[0].filename(), "room.yaml");
  EXPECT_EQ(spec.scenarios[1].filename(), "corridor_people.yaml");  // glob: sorted
  EXPECT_EQ(spec.scenarios[2].filename(), "corridor_windows.yaml");
  EXPECT_TRUE(spec.scenarios[0].is_absolute());
  EXPECT_EQ(spec.seeds, (std::vector<std::uint64_t>{1, 2}));
  ASSERT_EQ(spec.set.size(), 2u);
  EXPECT_EQ(spec.set[0].path, "camera.width");
  EXPECT_EQ(spec.set[0].value, "160");
  EXPECT_EQ(spec.set[0].where, "s.yaml:5:21");
  ASSERT_EQ(spec.grid.size(), 2u);
  EXPECT_EQ(spec.grid[1].path, "repeat.start_offset.lateral_m");
  EXPECT_EQ(spec.grid[1].values[0].value, "-0.05");
  EXPECT_DOUBLE_EQ(*spec.min_success_rate, 0.9);
  EXPECT_DOUBLE_EQ(spec.task_timeout_s, 600.0);
  EXPECT_EQ(spec.slurm.partition, "batch");
  EXPECT_EQ(spec.slurm.time_limit, "00:30:00");
  EXPECT_EQ(spec.slurm.cpus_per_task, 4);
  EXPECT_EQ(spec.slurm.max_parallel, 8);
  EXPECT_EQ(spec.slurm.extra_args, std::vector<std::string>{"--qos=low"});
}

TEST(SweepSpec, RefusesBadInputWithItsLine) {
  const std::string head = "name: s\nscenarios: [../scenarios/room.yaml]\n";
  EXPECT_EQ(error_of(head + "sed: 1\n"),
            "s.yaml:3:1: unknown key 'sed' in the top level (expected one of: name, description, "
            "scenarios, seeds, set, grid, pass, task_timeout_s, slurm)");
  EXPECT_EQ(error_of(head + "name: t\n"),
            "s.yaml:3:1: duplicate key 'name' in the top level (first at s.yaml:1:1)");
  EXPECT_EQ(error_of("scenarios: [../scenarios/room.yaml]\n"),
            "s.yaml:1:1: missing required key 'name' in the top level");
  EXPECT_EQ(error_of("name: s\n"), "s.yaml:1:1: missing required key 'scenarios' in the top level");
  EXPECT_EQ(error_of("name: a b\nscenarios: [../scenarios/room.yaml]\n"),
            "s.yaml:1:7: name: 'a b' is not a name (expected [A-Za-z0-9_-]+)");
  EXPECT_EQ(error_of(head + "seeds: [1, x]\n"),
            "s.yaml:3:12: seeds: expected a whole number in [0, 18446744073709551615], got 'x'");
  EXPECT_EQ(error_of(head + "seeds: [1, 1]\n"), "s.yaml:3:12: seeds: seed 1 is given twice");
  EXPECT_EQ(error_of(head + "grid: {repeat.lighting: 0.3}\n"),
            "s.yaml:3:25: grid.repeat.lighting: expected a non-empty list of values, got '0.3'");
  EXPECT_EQ(error_of(head + "grid: {repeat.lighting: [0.3, 0.3]}\n"),
            "s.yaml:3:31: grid.repeat.lighting: value '0.3' is given twice (first at s.yaml:3:26)");
  EXPECT_EQ(error_of(head + "set: {repeat.lighting: 1}\ngrid: {repeat.lighting: [0.3]}\n"),
            "s.yaml:4:8: key path 'repeat.lighting' is given twice (first at s.yaml:3:7; expected "
            "each key path in set or grid once)");
  EXPECT_EQ(error_of(head + "pass: {min_success_rate: 1.5}\n"),
            "s.yaml:3:26: pass.min_success_rate: expected a number in [0, 1], got '1.5'");
  EXPECT_EQ(error_of(head + "pass: {min_rate: 0.5}\n"),
            "s.yaml:3:8: unknown key 'min_rate' in pass (expected one of: min_success_rate)");
  EXPECT_EQ(error_of(head + "set: {camera..width: 1}\n"),
            "s.yaml:3:7: set: 'camera..width' is not a key path (expected dotted names, e.g. "
            "camera.width)");
  EXPECT_EQ(error_of("name: s\nscenarios: [../scenarios/nothing_*.yaml]\n"),
            "s.yaml:2:13: scenarios: '../scenarios/nothing_*.yaml' matches no file (looked in " +
                (kBase / "../scenarios").string() + ")");
  EXPECT_EQ(error_of("name: s\nscenarios: []\n"),
            "s.yaml:2:12: scenarios: expected a non-empty list of scenario files or globs, got a "
            "list");
  EXPECT_EQ(
      error_of("name: s\nscenarios: [x.yaml]\n")
          .rfind("s.yaml:2:13: scenarios: " + (kBase / "x.yaml").string() + ": no such file", 0),
      0u);
  EXPECT_EQ(error_of(head + "seeds: [1]\nset: {seed: 3}\n"),
            "s.yaml:4:7: seed: given in set or grid and as seeds (expected one)");
  EXPECT_EQ(error_of("name: s\nscenarios: [a\n").rfind("s.yaml:", 0), 0u);
  EXPECT_EQ(error_of("- 1\n"),
            "s.yaml:1:1: expected a sweep (a mapping with name and scenarios), got a list");
  EXPECT_EQ(error_of(head + "---\nname: t\n"),
            "s.yaml:4:1: text after the sweep (expected one YAML document)");
}

// Found by fuzzing (tests/fuzz/fuzz_sweep): a sweep file that starts with ',' made yaml-cpp 0.7's
// LoadAll loop forever; a byte that is not UTF-8 went through to the sweep's values.
TEST(SweepSpec, RefusesWhatYamlCppWouldLoopOnOrPassThrough) {
  EXPECT_EQ(error_of(",name: s\nscenarios: [../scenarios/room.yaml]\n"),
            "s.yaml:1:1: YAML syntax error: unexpected ',' (a comma separates the items of a "
            "[list] or a {mapping})");
  EXPECT_EQ(error_of("name: s\nscenarios: [../scenarios/room.yaml]\nset: {description: \x80}\n"),
            "s.yaml:3:20: byte 0x80 is not UTF-8 (expected a UTF-8 text file)");
}

TEST(SweepTasks, ExpandsScenariosGridAndSeedsInOrder) {
  const SweepManifest m = expand_sweep(
      parse_sweep("name: s\nscenarios: [../scenarios/room.yaml, ../scenarios/room_dimmed.yaml]\n"
                  "seeds: [7, 8]\nset: {camera.width: 160, camera.height: 120}\n"
                  "grid: {repeat.lighting: [0.3, 1.0], repeat.start_offset.yaw_deg: [-2, 2]}\n",
                  (kBase / "s.yaml").string(), kBase));
  ASSERT_EQ(m.tasks.size(), 16u);
  EXPECT_EQ(m.axes,
            (std::vector<std::string>{"repeat.lighting", "repeat.start_offset.yaw_deg", "seed"}));
  EXPECT_EQ(m.set_paths, (std::vector<std::string>{"camera.width", "camera.height"}));
  EXPECT_EQ(m.tasks[0].id, "room__repeat.lighting=0.3__repeat.start_offset.yaw_deg=-2__seed=7");
  EXPECT_EQ(m.tasks[1].id, "room__repeat.lighting=0.3__repeat.start_offset.yaw_deg=-2__seed=8");
  EXPECT_EQ(m.tasks[2].id, "room__repeat.lighting=0.3__repeat.start_offset.yaw_deg=2__seed=7");
  EXPECT_EQ(m.tasks[4].id, "room__repeat.lighting=1.0__repeat.start_offset.yaw_deg=-2__seed=7");
  EXPECT_EQ(m.tasks[8].scenario, "room_dimmed");
  EXPECT_EQ(m.tasks[1].seed, 8u);
  EXPECT_NE(m.tasks[0].resolved_yaml.find("width: 160"), std::string::npos);
  EXPECT_NE(m.tasks[0].resolved_yaml.find("lighting: 0.3"), std::string::npos);
  EXPECT_NE(m.tasks[0].hash, m.tasks[1].hash);
  EXPECT_EQ(m.tasks[0].hash, minav::engine::content_hash(m.tasks[0].resolved_yaml));
  // The same sweep expands to the same tasks.
  const SweepManifest again = expand_sweep(
      parse_sweep("name: s\nscenarios: [../scenarios/room.yaml, ../scenarios/room_dimmed.yaml]\n"
                  "seeds: [7, 8]\nset: {camera.width: 160, camera.height: 120}\n"
                  "grid: {repeat.lighting: [0.3, 1.0], repeat.start_offset.yaw_deg: [-2, 2]}\n",
                  (kBase / "s.yaml").string(), kBase));
  EXPECT_EQ(again.tasks, m.tasks);
}

TEST(SweepTasks, WithoutSeedsEachScenarioKeepsItsOwn) {
  const SweepManifest m = expand_sweep(parse_sweep("name: s\nscenarios: [../scenarios/room.yaml]\n",
                                                   (kBase / "s.yaml").string(), kBase));
  ASSERT_EQ(m.tasks.size(), 1u);
  EXPECT_EQ(m.tasks[0].id, "room");
  EXPECT_EQ(m.tasks[0].seed, 1u);
}

TEST(SweepTasks, LongIdsNameTheAxesByTheirEnds) {
  const SweepManifest m = expand_sweep(parse_sweep(
      "name: s\nscenarios: [../scenarios/corridor_people.yaml]\n"
      "grid: {repeat.start_offset.lateral_m: [-0.05], repeat.start_offset.yaw_deg: [-2.0],\n"
      "       repeat.lighting: [0.6], teach.lighting: [1.0]}\n",
      (kBase / "s.yaml").string(), kBase));
  ASSERT_EQ(m.tasks.size(), 1u);
  // "lighting" is not distinct: repeat.lighting and teach.lighting keep two parts.
  EXPECT_EQ(
      m.tasks[0].id,
      "corridor_people__lateral_m=-0.05__yaw_deg=-2.0__repeat.lighting=0.6__teach.lighting=1.0");
}

TEST(SweepTasks, IdsOfOtherCharactersEndInAHash) {
  using minav::engine::task_id;
  const std::string a = task_id("room", {{"teach.waypoints", "[[0, 0], [1, 0]]"}});
  const std::string b = task_id("room", {{"teach.waypoints", "[[0, 0], [2, 0]]"}});
  EXPECT_EQ(a.rfind("room__teach.waypoints=__0__0____1__0____", 0), 0u) << a;
  EXPECT_NE(a, b);
  EXPECT_EQ(task_id("room", {{"repeat.lighting", "0.3"}}), "room__repeat.lighting=0.3");
  EXPECT_LE(task_id(std::string(300, 'x'), {}).size(), 100u);
}

TEST(SweepTasks, EveryTaskIsCheckedBeforeAnyRuns) {
  const std::string head = "name: s\nscenarios: [../scenarios/room.yaml]\n";
  EXPECT_EQ(expand_error_of(head + "grid: {repeat.lightning: [0.3]}\n"),
            (kBase / "s.yaml").string() +
                ":3:27: unknown key 'lightning' in repeat (expected one of: start, start_offset, "
                "speed_mps, turn_speed_mps, camera_rate_hz, lighting, emissive_scale, timeout_s, "
                "lost_timeout_s, command_delay_frames, walkers, faults) (in the sweep's task " +
                (kSource / "scenarios/room.yaml").string() + ", repeat.lightning=0.3)");
  EXPECT_NE(expand_error_of(head + "grid: {repeat.lighting: [0.3, dark]}\n")
                .find("s.yaml:3:31: repeat.lighting: expected a number"),
            std::string::npos);
  // A value that is wrong only with one scenario (its walkers) fails the sweep too.
  EXPECT_NE(expand_error_of("name: s\nscenarios: [../scenarios/room.yaml, "
                            "../scenarios/corridor_people.yaml]\n"
                            "set: {repeat.walkers.0.speed_mps: 0.5}\n")
                .find("'0' is not an item of repeat.walkers (it has 0 items)"),
            std::string::npos);
}

TEST(SweepTasks, AGridSetsWholeListsOfFaults) {
  const std::string head =
      "name: s\nscenarios: [../scenarios/room.yaml]\n"
      "grid:\n"
      "  repeat.faults:\n"
      "    - []\n"
      "    - [{type: blackout, start_s: 10, duration_s: 2}]\n";
  const SweepManifest m = expand_sweep(
      parse_sweep(head + "    - [{type: blackout, start_s: 10, duration_s: 2, frozen: true}]\n",
                  (kBase / "s.yaml").string(), kBase));
  ASSERT_EQ(m.tasks.size(), 3u);
  EXPECT_EQ(m.tasks[0].overrides.at(0).second, "[]");
  const auto faults_of = [](const minav::engine::SweepTask& task) {
    return minav::engine::parse_scenario(task.resolved_yaml, "task.yaml", kBase).repeat.faults;
  };
  EXPECT_TRUE(faults_of(m.tasks[0]).empty());
  ASSERT_EQ(faults_of(m.tasks[1]).size(), 1u);
  EXPECT_EQ(faults_of(m.tasks[1])[0].start_s, 10.0);
  EXPECT_FALSE(faults_of(m.tasks[1])[0].frozen);
  ASSERT_EQ(faults_of(m.tasks[2]).size(), 1u);
  EXPECT_TRUE(faults_of(m.tasks[2])[0].frozen);
  EXPECT_NE(m.tasks[1].id, m.tasks[2].id);
  // A fault the scenario loader refuses stops the sweep at its value.
  const std::string err =
      expand_error_of(head + "    - [{type: fog, start_s: 10, duration_s: 2}]\n");
  EXPECT_NE(err.find("s.yaml:7:7: repeat.faults.0.type: expected one of blackout, frame_drop, "
                     "occlusion, lights_off, kidnap, slip, wheel_torque, got 'fog'"),
            std::string::npos)
      << err;
}

TEST(SweepTasks, RelativePathsOfOverridesStartAtTheSweepFile) {
  const std::string err = expand_error_of(
      "name: s\nscenarios: [../scenarios/room.yaml]\nset: {world: ../worlds/none.glb}\n");
  EXPECT_NE(
      err.find((kBase / "../worlds/none.glb").lexically_normal().string() + " does not exist"),
      std::string::npos)
      << err;
}

}  // namespace
