// World files that are not Y up in metres, declared in the scenario (world: {file, up_axis,
// scale}): the same room written Y up in metres, Z up in metres and Z up in millimetres loads to
// the same world and gives the same run, byte for byte.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/image_file.hpp"
#include "engine/scenario/runner.hpp"
#include "engine/scenario/scenario_io.hpp"
#include "engine/world/world.hpp"

namespace {

namespace fs = std::filesystem;

struct Variant {
  const char* name;
  bool z_up;
  double units_per_m;  // file units per metre
};
constexpr std::array<Variant, 3> kVariants{
    {{"y_up_m", false, 1.0}, {"z_up_m", true, 1.0}, {"z_up_mm", true, 1000.0}}};

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int run_minav(const std::string& args, std::string& output) {
  const std::string command = std::string("'") + MINAV_EXE + "' " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr)
    return -1;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A blocky texture with structure at several scales (what MI registration needs).
cv::Mat texture(std::uint32_t seed) {
  cv::Mat image(256, 256, CV_8UC3);
  std::uint32_t state = seed;
  const auto next = [&state] {
    state = state * 1664525u + 1013904223u;
    return state >> 24;
  };
  for (int by = 0; by < 256; by += 32) {
    for (int bx = 0; bx < 256; bx += 32) {
      const cv::Vec3b colour(static_cast<std::uint8_t>(next()), static_cast<std::uint8_t>(next()),
                             static_cast<std::uint8_t>(next()));
      for (int y = by; y < by + 32; ++y) {
        for (int x = bx; x < bx + 32; ++x) {
          const int stripe = ((x / 8 + y / 8) % 2) * 40;
          image.at<cv::Vec3b>(y, x) = cv::Vec3b(
              static_cast<std::uint8_t>(std::min(255, colour[0] + stripe)), colour[1], colour[2]);
        }
      }
    }
  }
  return image;
}

// A 6 m x 4 m x 2.5 m room of textured walls (minav's frame: x forward, y left, z up), written
// as OBJ in the variant's convention. The floor is an object named "floor".
void write_room(const fs::path& dir, const Variant& v) {
  fs::create_directories(dir);
  ASSERT_TRUE(minav::io::write_image(dir / "wall.png", texture(7)));
  ASSERT_TRUE(minav::io::write_image(dir / "floor.png", texture(11)));
  std::ofstream mtl(dir / "room.mtl");
  mtl << "newmtl wall\nKd 1 1 1\nmap_Kd wall.png\nnewmtl floor\nKd 1 1 1\nmap_Kd floor.png\n";
  std::ofstream obj(dir / "room.obj");
  obj << "mtllib room.mtl\n";
  int vertices = 0;
  // A point of minav's frame in the file's: y up maps (x, y, z) -> (x, z, -y).
  const auto vertex = [&](double x, double y, double z) {
    const double s = v.units_per_m;
    if (v.z_up)
      obj << "v " << x * s << " " << y * s << " " << z * s << "\n";
    else
      obj << "v " << x * s << " " << z * s << " " << -y * s << "\n";
    ++vertices;
  };
  // A quad from corner p along a (u) and b (v), textured once per 2 m, facing a x b.
  const auto quad = [&](std::array<double, 3> p, std::array<double, 3> a, std::array<double, 3> b,
                        double length_a, double length_b) {
    const int first = vertices + 1;
    vertex(p[0], p[1], p[2]);
    vertex(p[0] + a[0], p[1] + a[1], p[2] + a[2]);
    vertex(p[0] + a[0] + b[0], p[1] + a[1] + b[1], p[2] + a[2] + b[2]);
    vertex(p[0] + b[0], p[1] + b[1], p[2] + b[2]);
    obj << "vt 0 0\nvt " << length_a / 2 << " 0\nvt " << length_a / 2 << " " << length_b / 2
        << "\nvt 0 " << length_b / 2 << "\n";
    obj << "f " << first << "/" << first << " " << first + 1 << "/" << first + 1 << " " << first + 2
        << "/" << first + 2 << " " << first + 3 << "/" << first + 3 << "\n";
  };
  obj << "o floor\nusemtl floor\n";
  quad({0, 0, 0}, {6, 0, 0}, {0, 4, 0}, 6, 4);
  obj << "o walls\nusemtl wall\n";
  quad({0, 0, 0}, {6, 0, 0}, {0, 0, 2.5}, 6, 2.5);   // y = 0
  quad({6, 4, 0}, {-6, 0, 0}, {0, 0, 2.5}, 6, 2.5);  // y = 4
  quad({6, 0, 0}, {0, 4, 0}, {0, 0, 2.5}, 4, 2.5);   // x = 6
  quad({0, 4, 0}, {0, -4, 0}, {0, 0, 2.5}, 4, 2.5);  // x = 0
  quad({0, 0, 2.5}, {0, 4, 0}, {6, 0, 0}, 4, 6);     // ceiling
}

std::string scenario_text(const Variant& v) {
  std::string world = std::string("{file: ") + v.name + "/room.obj";
  if (v.z_up)
    world += ", up_axis: z";
  if (v.units_per_m != 1.0)
    world += ", scale: 0.001";
  world += "}";
  return "name: import_" + std::string(v.name) + "\nworld: " + world +
         "\ncamera: {width: 160, height: 120}\n"
         "teach: {waypoints: [[1.0, 2.0], [3.5, 2.0]]}\n"
         "repeat: {start_offset: {lateral_m: 0.03, yaw_deg: 1.0}}\n"
         "lights: [{position: [2, 2, 2.4], intensity: 3}, {position: [4.5, 2, 2.4], intensity: "
         "3}]\n";
}

class WorldImport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test in a process of its own, in parallel: a folder per process.
    dir_ = fs::path(MINAV_BINARY_DIR) / "world_import" / std::to_string(getpid());
    fs::remove_all(dir_);
    for (const Variant& v : kVariants) {
      write_room(dir_ / v.name, v);
      std::ofstream(dir_ / (std::string(v.name) + ".yaml")) << scenario_text(v);
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path WorldImport::dir_;

TEST_F(WorldImport, TheThreeConventionsLoadToTheSameWorld) {
  std::vector<minav::world::World> worlds;
  for (const Variant& v : kVariants) {
    const minav::engine::Scenario s =
        minav::engine::load_scenario(dir_ / (std::string(v.name) + ".yaml"));
    worlds.push_back(
        minav::world::load_world(s.world.file.string(), minav::engine::world_options(s)));
  }
  const minav::world::World& reference = worlds[0];
  EXPECT_NEAR(reference.bounds_max.z(), 2.5, 1e-6);
  EXPECT_NEAR(reference.bounds_max.y(), 4.0, 1e-6);
  for (std::size_t w = 1; w < worlds.size(); ++w) {
    EXPECT_LT((worlds[w].bounds_min - reference.bounds_min).norm(), 1e-6) << kVariants[w].name;
    EXPECT_LT((worlds[w].bounds_max - reference.bounds_max).norm(), 1e-6) << kVariants[w].name;
    ASSERT_EQ(worlds[w].meshes.size(), reference.meshes.size());
    for (std::size_t m = 0; m < reference.meshes.size(); ++m) {
      ASSERT_EQ(worlds[w].meshes[m].positions.size(), reference.meshes[m].positions.size());
      for (std::size_t p = 0; p < reference.meshes[m].positions.size(); ++p) {
        EXPECT_LT((worlds[w].meshes[m].positions[p] - reference.meshes[m].positions[p]).norm(),
                  1e-5f);
        EXPECT_LT((worlds[w].meshes[m].normals[p] - reference.meshes[m].normals[p]).norm(), 1e-5f);
      }
    }
    EXPECT_EQ(worlds[w].collision.triangle_count(), reference.collision.triangle_count());
  }
}

TEST_F(WorldImport, TheThreeConventionsGiveTheSameRun) {
  std::vector<std::string> trajectories;
  for (const Variant& v : kVariants) {
    const fs::path out = dir_ / "runs" / v.name;
    std::string output;
    const int code = run_minav("run '" + (dir_ / (std::string(v.name) + ".yaml")).string() +
                                   "' --out '" + out.string() + "' --no-plots --quiet",
                               output);
    ASSERT_TRUE(code == 0 || code == 1) << output;
    EXPECT_EQ(output.find("warning"), std::string::npos) << output;
    trajectories.push_back(slurp(out / "repeat.tum"));
    ASSERT_FALSE(trajectories.back().empty());
  }
  EXPECT_EQ(trajectories[1], trajectories[0]) << "Z up in metres";
  EXPECT_EQ(trajectories[2], trajectories[0]) << "Z up in millimetres";
}

TEST_F(WorldImport, AWrongUpAxisIsNamedBeforeTheRunMeansNothing) {
  // The Z-up file read as Y up: the floor stands as a wall, the taught path outside the world.
  // The robot would start off the floor: refused (exit 2), after the warnings that say why.
  std::string output;
  const int code = run_minav(
      "validate '" + (dir_ / "z_up_m.yaml").string() + "' --check-files --set world.up_axis=y",
      output);
  EXPECT_EQ(code, 2) << output;
  EXPECT_NE(output.find("z_up_m.yaml:4:9: teach.waypoints: the teach starts on waypoint 0 at (x "
                        "1.000 m, y 2.000 m, yaw 0.0 deg), but its base origin at (1.000, 2.000) "
                        "m is off the floor; the pose is outside the world's extent (are "
                        "world.up_axis and world.scale right?)"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("bounds x [0.000, 6.000], y [-2.500, 0.000], z [0.000, 4.000] m"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("warning: teach.waypoints 0 (1.000, 2.000) lies outside the world's "
                        "bounds (are world.up_axis and world.scale right?)"),
            std::string::npos)
      << output;
  // Millimetres read as metres: a world 2500 m tall.
  output.clear();
  (void)run_minav(
      "validate '" + (dir_ / "z_up_mm.yaml").string() + "' --check-files --set world.scale=1",
      output);
  EXPECT_NE(output.find("warning: the world is 2500.000 m tall"), std::string::npos) << output;
}

TEST_F(WorldImport, ARunOnADegenerateSceneSaysSo) {
  // The Z-up file read as Y up: the taught path lies outside the world, so the run is refused
  // before it writes anything, naming the likely cause.
  const fs::path refused = dir_ / "runs" / "wrong_up_axis_refused";
  std::string output;
  EXPECT_EQ(run_minav("run '" + (dir_ / "z_up_m.yaml").string() + "' --set world.up_axis=y " +
                          "--out '" + refused.string() + "' --no-plots --quiet",
                      output),
            2)
      << output;
  EXPECT_NE(output.find("are world.up_axis and world.scale right?"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(refused / "metrics.json"));
  // The world read right but taught in the dark: the teach frames show nothing, and the run
  // says why.
  const fs::path out = dir_ / "runs" / "dark_teach";
  output.clear();
  (void)run_minav("run '" + (dir_ / "z_up_m.yaml").string() + "' --set teach.lighting=0 --out '" +
                      out.string() + "' --no-plots --quiet",
                  output);
  EXPECT_NE(output.find("minav run: warning: "), std::string::npos) << output;
  EXPECT_NE(output.find("likely causes: the mesh's up axis or scale"), std::string::npos) << output;
  EXPECT_NE(slurp(out / "events.csv").find(",teach,warning,"), std::string::npos);
}

}  // namespace
