// `minav drive`: its JSON, its trajectory file, and exit code 2 on bad command lines.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/io/tum.hpp"

namespace {

struct Result {
  int exit_code = -1;
  std::string output;  // stdout, and stderr when asked
};

Result run_minav(const std::string& args, bool with_stderr = false) {
  const std::string command =
      std::string("'") + MINAV_EXE + "' " + args + (with_stderr ? " 2>&1" : " 2>/dev/null");
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr)
    return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(DriveCommand, PrintsTheFinalPosesAsJson) {
  const Result r = run_minav("drive --v 0.3 --w 0.2 --seconds 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  for (const char* key : {"x", "y", "yaw_rad", "odom_x", "odom_y", "odom_yaw_rad", "sim_time_s"}) {
    ASSERT_TRUE(json.contains(key)) << key;
    EXPECT_TRUE(json[key].is_number()) << key;
  }
  EXPECT_DOUBLE_EQ(json["sim_time_s"].get<double>(), 2.0);
  EXPECT_GT(json["x"].get<double>(), 0.1);  // forward and turning left
  EXPECT_GT(json["y"].get<double>(), 0.0);
  EXPECT_GT(json["yaw_rad"].get<double>(), 0.0);
  EXPECT_NEAR(json["odom_x"].get<double>(), json["x"].get<double>(), 0.01);
}

TEST(DriveCommand, WritesOneTumLinePerPhysicsStepIdenticallyTwice) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto a = dir / "minav_drive_test_a.tum";
  const auto b = dir / "minav_drive_test_b.tum";
  const Result ra = run_minav("drive --v -0.2 --w 0.5 --seconds 1.5 --out '" + a.string() + "'");
  const Result rb = run_minav("drive --v -0.2 --w 0.5 --seconds 1.5 --out '" + b.string() + "'");
  ASSERT_EQ(ra.exit_code, 0);
  ASSERT_EQ(rb.exit_code, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_EQ(ra.output, rb.output);
  const auto poses = minav::engine::read_tum(a);
  ASSERT_EQ(poses.size(), 361u);  // t = 0 and 360 steps of 1/240 s
  EXPECT_EQ(poses.front().t_s, 0.0);
  EXPECT_DOUBLE_EQ(poses.back().t_s, 1.5);
  const auto json = nlohmann::json::parse(ra.output);
  EXPECT_EQ(poses.back().position_m.x(), json["x"].get<double>());
  EXPECT_EQ(poses.back().position_m.y(), json["y"].get<double>());
  EXPECT_LT(poses.back().position_m.x(), 0.0);  // backwards
}

// A refused command line leaves an existing --out file as it was (before, the writability probe
// truncated it and the run then ran out of memory), and a symbolic link given as --out stays a
// link, the trajectory written where it points.
TEST(DriveCommand, RefusedRunsKeepTheOutputFileAndLinksStay) {
  const auto dir = std::filesystem::temp_directory_path() / "minav_drive_keep";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto kept = dir / "kept.tum";
  ASSERT_EQ(run_minav("drive --v 0.2 --seconds 1 --out '" + kept.string() + "'").exit_code, 0);
  const std::string before = slurp(kept);
  ASSERT_FALSE(before.empty());
  EXPECT_EQ(run_minav("drive --seconds 3600 --dt 1e-5 --out '" + kept.string() + "'").exit_code, 2);
  EXPECT_EQ(slurp(kept), before);
  const auto link = dir / "link.tum";
  std::filesystem::create_symlink(dir / "target.tum", link);  // to nothing yet
  ASSERT_EQ(run_minav("drive --v 0.2 --seconds 1 --out '" + link.string() + "'").exit_code, 0);
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(slurp(dir / "target.tum"), before);
}

TEST(DriveCommand, BadCommandLinesExitWithTwoAndSayWhy) {
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"drive --v 0.3", "--seconds"},
      {"drive --v fast --seconds 1", "--v"},
      {"drive --seconds -1", "--seconds"},
      {"drive --seconds nan", "--seconds"},
      {"drive --seconds 1 --dt 0.01", "--dt"},
      {"drive --seconds 1 --encoder-noise -0.1", "--encoder-noise"},
      {"drive --seconds 1 --out /nonexistent-dir/x.tum", "/nonexistent-dir/x.tum"},
      {"drive --seconds 1 --speed 3", "--speed"},
      {"drive --seconds", "--seconds"},
      {"drive --seconds 1 --dt 1e-300", "--dt: value 1e-300, expected 1e-05 <= dt"},
      {"drive --seconds 1 --seed -1", "--seed: expected a whole number"},
      {"drive --seconds 1 --seed 99999999999999999999999", "--seed: expected a whole number"},
      {"drive --seconds 3600 --dt 1e-5 --out /tmp/minav_drive_long.tum",
       "would write 360000000 trajectory lines"},
  };
  for (const auto& c : cases) {
    const Result r = run_minav(c.args, /*with_stderr=*/true);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
}

}  // namespace
