// The poses a scenario puts the robot at, checked against a small world before a run: the
// teach start, the repeat start and a kidnap's put-down.
#include "engine/scenario/placement_checks.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "engine/scenario/runner.hpp"
#include "engine/scenario/scenario_io.hpp"
#include "tests/engine/render/obj_scene.hpp"

namespace {

using namespace minav::engine;
using minav::test::ObjMaterial;
using minav::test::ObjQuad;

// A 6 x 4 m room, z up: its floor, four walls 2 m high and a pillar 0.4 m wide at (3, 3), 1 m
// high. Written once per process, in a folder of its own: ctest runs the tests in parallel.
std::filesystem::path write_small_room() {
  const auto dir = minav::test::test_dir("placement_room_" + std::to_string(getpid()));
  using V = Eigen::Vector3d;
  std::vector<ObjQuad> quads{{"floor", "floor", V(0, 0, 0), V(6, 0, 0), V(0, 4, 0)},
                             {"wall_s", "wall", V(0, 0, 0), V(6, 0, 0), V(0, 0, 2)},
                             {"wall_n", "wall", V(6, 4, 0), V(-6, 0, 0), V(0, 0, 2)},
                             {"wall_e", "wall", V(6, 0, 0), V(0, 4, 0), V(0, 0, 2)},
                             {"wall_w", "wall", V(0, 4, 0), V(0, -4, 0), V(0, 0, 2)},
                             {"pillar_s", "wall", V(2.8, 2.8, 0), V(0.4, 0, 0), V(0, 0, 1)},
                             {"pillar_e", "wall", V(3.2, 2.8, 0), V(0, 0.4, 0), V(0, 0, 1)},
                             {"pillar_n", "wall", V(3.2, 3.2, 0), V(-0.4, 0, 0), V(0, 0, 1)},
                             {"pillar_w", "wall", V(2.8, 3.2, 0), V(0, -0.4, 0), V(0, 0, 1)},
                             {"pillar_top", "wall", V(2.8, 2.8, 1), V(0.4, 0, 0), V(0, 0.4, 0)}};
  return minav::test::write_obj(
      dir, "room", quads,
      {ObjMaterial{"floor", {0.6, 0.6, 0.6}, ""}, ObjMaterial{"wall", {0.8, 0.8, 0.8}, ""}});
}

const std::filesystem::path& small_room() {
  static const std::filesystem::path file = write_small_room();
  return file;
}

// Line numbers matter: the file's repeat block starts on line 4, its fields on line 5.
Scenario room_scenario(const std::vector<std::string>& sets = {},
                       const std::string& repeat = "  speed_mps: 0.1\n") {
  const std::string text = "name: placement\nworld: {file: " + small_room().string() +
                           ", up_axis: z}\n"
                           "teach: {waypoints: [[1, 1], [5, 1]]}\n"
                           "repeat:\n" +
                           repeat;
  std::vector<ScenarioOverride> overrides;
  for (const std::string& set : sets)
    overrides.push_back(parse_override(set));
  return parse_scenario(text, "placement.yaml", small_room().parent_path(), overrides);
}

std::string placement_error(const Scenario& scenario) {
  const minav::world::World world =
      minav::world::load_world(scenario.world.file.string(), world_options(scenario));
  try {
    check_placements(scenario, *make_placement_checker(scenario, world));
  } catch (const minav::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PlacementChecks, TheFloorIsTheWorldsTrianglesAtZeroHeight) {
  const Scenario s = room_scenario();
  const minav::world::World world =
      minav::world::load_world(s.world.file.string(), world_options(s));
  const std::vector<FloorTriangle> floor = floor_triangles(world);
  // The floor quad (split for rendering into triangles of at most 0.75 m edges), not the walls
  // nor the pillar's top.
  double area = 0.0;
  for (const FloorTriangle& t : floor) {
    const Eigen::Vector2d a = t[1] - t[0];
    const Eigen::Vector2d b = t[2] - t[0];
    area += 0.5 * std::abs(a.x() * b.y() - a.y() * b.x());
  }
  EXPECT_NEAR(area, 24.0, 1e-6);
}

TEST(PlacementChecks, StartsClearOfTheWallsPass) {
  EXPECT_EQ(placement_error(room_scenario()), "(no error)");
  EXPECT_EQ(placement_error(room_scenario({"repeat.start={x: 2, y: 3, yaw_deg: 90}"})),
            "(no error)");
}

TEST(PlacementChecks, AStartInAWallOrOffTheFloorIsNamed) {
  // In the pillar, given in the file (line 6).
  std::string error =
      placement_error(room_scenario({}, "  speed_mps: 0.1\n  start: {x: 3, y: 3, yaw_deg: 0}\n"));
  EXPECT_EQ(error.rfind("placement.yaml:6:3: repeat.start: the repeat starts at (x 3.000 m, y "
                        "3.000 m, yaw 0.0 deg), but its chassis (0.455 x 0.381 m, 0.060 to 0.237 "
                        "m above the floor) overlaps the world's geometry at (",
                        0),
            0u)
      << error;
  EXPECT_NE(error.find("(expected a pose on the world's floor with the robot clear of walls and "
                       "furniture)"),
            std::string::npos)
      << error;
  // Moved into the south wall by its offset: the message points at the offset.
  error =
      placement_error(room_scenario({}, "  speed_mps: 0.1\n  start_offset: {lateral_m: -0.9}\n"));
  EXPECT_EQ(error.rfind("placement.yaml:6:3: repeat.start: the repeat starts at (x 1.000 m, y "
                        "0.100 m, yaw 0.0 deg) (the taught start), but its chassis",
                        0),
            0u)
      << error;
  // Outside the room, by an override.
  error = placement_error(room_scenario({"repeat.start={x: 8, y: 1, yaw_deg: 0}"}));
  EXPECT_EQ(error,
            "--set repeat.start: repeat.start: the repeat starts at (x 8.000 m, y 1.000 m, yaw 0.0 "
            "deg), but its base origin at (8.000, 1.000) m is off the floor; the pose is outside "
            "the world's extent (are world.up_axis and world.scale right?) (expected a pose on "
            "the world's floor with the robot clear of walls and furniture)");
  // The teach's start too.
  error = placement_error(room_scenario({"teach.waypoints=[[0.1, 1], [5, 1]]"}));
  EXPECT_EQ(error.rfind("--set teach.waypoints: teach.waypoints: the teach starts on waypoint 0 "
                        "at (x 0.100 m, y 1.000 m, yaw 0.0 deg), but its chassis",
                        0),
            0u)
      << error;
}

TEST(PlacementChecks, AKidnapIsCheckedWhereItIsExpectedToPutTheRobotDown) {
  // At 0.1 m/s from (1, 1) the robot is expected at (2, 1) after 10 s, heading +x.
  Scenario s = room_scenario({"repeat.faults=[{type: kidnap, start_s: 10, dx_m: 0.5, dy_m: 0.5}]"});
  const Pose2Config expected = expected_kidnap_pose(s, s.repeat.faults[0]);
  EXPECT_NEAR(expected.x, 2.5, 1e-9);
  EXPECT_NEAR(expected.y, 1.5, 1e-9);
  EXPECT_NEAR(expected.yaw_deg, 0.0, 1e-9);
  EXPECT_EQ(placement_error(s), "(no error)");
  // Past the end of the path the robot is expected at its end.
  s = room_scenario({"repeat.faults=[{type: kidnap, start_s: 1000, dyaw_deg: 30}]"});
  EXPECT_NEAR(expected_kidnap_pose(s, s.repeat.faults[0]).x, 5.0, 1e-9);
  EXPECT_NEAR(expected_kidnap_pose(s, s.repeat.faults[0]).yaw_deg, 30.0, 1e-9);
  // Into the pillar: named by its item, where it was given.
  const std::string error = placement_error(
      room_scenario({},
                    "  speed_mps: 0.1\n  faults:\n    - {type: blackout, start_s: 1, "
                    "duration_s: 1}\n    - {type: kidnap, start_s: 10, dx_m: 1, dy_m: 2}\n"));
  EXPECT_EQ(error.rfind("placement.yaml:8:7: repeat.faults.1: the kidnap is expected to put the "
                        "robot down at (x 3.000 m, y 3.000 m, yaw 0.0 deg) (the taught path at "
                        "repeat.speed_mps after start_s, moved by dx_m, dy_m and dyaw_deg), but "
                        "its chassis",
                        0),
            0u)
      << error;
}

TEST(PlacementChecks, ASceneOfAStartInAWallIsRefusedBeforeAnythingRuns) {
  const Scenario s = room_scenario({"repeat.start={x: 3, y: 3.1, yaw_deg: 45}"});
  try {
    SimulationScene scene(s);
    FAIL() << "the scene was built";
  } catch (const minav::InputError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("--set repeat.start: repeat.start: the repeat starts at", 0),
        0u)
        << e.what();
  }
}

}  // namespace
