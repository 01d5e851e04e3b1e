// `minav render`: output image, exit code 2 naming the file for unreadable input.
#include <gtest/gtest.h>
#include <sched.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

struct Result {
  int exit_code;
  std::string stderr_text;
};

Result run_minav(const std::string& args, const std::string& env = "") {
  // One file per test case: ctest runs them in parallel processes.
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto err = std::filesystem::temp_directory_path() /
                   (std::string("minav_render_test_") + info->name() + ".stderr");
  const std::string cmd = env + " " + std::string(MINAV_BINARY_DIR) + "/bin/minav " + args +
                          " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

// The "renderer" line of `minav render`'s JSON (its stdout).
std::string renderer_line(const std::string& env) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto out = std::filesystem::temp_directory_path() /
                   (std::string("minav_render_test_") + info->name() + ".json");
  const std::string cmd =
      env + " " + std::string(MINAV_BINARY_DIR) + "/bin/minav render " +
      std::string(MINAV_SOURCE_DIR) +
      "/worlds/room/room.glb --pose 1,1.5,0 --width 64 --height 48 --out " +
      (std::filesystem::temp_directory_path() / "minav_render_threads.png").string() + " >" +
      out.string() + " 2>/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("\"renderer\"") != std::string::npos)
      return line;
  }
  return "";
}

TEST(RenderCommand, WritesTheImage) {
  const auto out = std::filesystem::temp_directory_path() / "minav_render_test.png";
  std::filesystem::remove(out);
  const Result r = run_minav("render " + std::string(MINAV_SOURCE_DIR) +
                             "/worlds/room/room.glb --pose 1,1.5,0 --width 160 --height 120 "
                             "--lighting 0.4 --out " +
                             out.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const cv::Mat img = cv::imread(out.string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 160);
  EXPECT_EQ(img.rows, 120);
  EXPECT_EQ(img.channels(), 1);
}

TEST(RenderCommand, MissingWorldExitsTwoNamingTheFile) {
  const Result r =
      run_minav("render /nonexistent/nowhere.glb --pose 0,0,0 --out /nonexistent_dir/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find("/nonexistent/nowhere.glb"), std::string::npos) << r.stderr_text;
}

TEST(RenderCommand, MissingTextureExitsTwoNamingTheTexture) {
  const auto dir = std::filesystem::path(MINAV_BINARY_DIR) / "test_data" / "cli_missing_texture";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "w.mtl") << "newmtl m\nKd 1 1 1\nmap_Kd gone_texture.jpg\n";
  std::ofstream(dir / "w.obj") << "mtllib w.mtl\nusemtl m\nv 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n";
  const Result r = run_minav("render " + (dir / "w.obj").string() +
                             " --pose 0,0,0 --out /nonexistent_dir/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find("gone_texture.jpg"), std::string::npos) << r.stderr_text;
}

TEST(RenderCommand, CorruptWorldExitsTwoWithAssimpReason) {
  const auto file = std::filesystem::path(MINAV_BINARY_DIR) / "test_data" / "cli_corrupt.glb";
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << "glTF not really";
  const Result r =
      run_minav("render " + file.string() + " --pose 0,0,0 --out /nonexistent_dir/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find("cli_corrupt.glb"), std::string::npos) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("cannot load world"), std::string::npos) << r.stderr_text;
}

TEST(RenderCommand, BadPoseExitsTwo) {
  const Result r = run_minav("render " + std::string(MINAV_SOURCE_DIR) +
                             "/worlds/room/room.glb --pose 1,2 --out /nonexistent_dir/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find("--pose"), std::string::npos) << r.stderr_text;
}

// Values a camera cannot have are refused before anything is rendered: a pose that is not finite,
// a camera below the floor or looking past straight down, negative noise, a NaN gain.
TEST(RenderCommand, OutOfRangeCameraValuesExitTwoNamingTheOption) {
  const std::string world = std::string(MINAV_SOURCE_DIR) + "/worlds/room/room.glb";
  for (const auto& [args, option] :
       {std::pair<std::string, std::string>{"--pose 1,1,nan", "--pose"},
        {"--pose 1,1,0 --camera-height -1", "--camera-height"},
        {"--pose 1,1,0 --camera-height 0", "--camera-height: Value 0 not in (0, 3]"},
        {"--pose 1,1,0 --camera-pitch-deg 95", "--camera-pitch-deg"},
        {"--pose 1,1,0 --noise-sigma -3", "--noise-sigma"},
        {"--pose 1,1,0 --gain nan", "--gain"},
        {"--pose 1,1,0 --vignetting 5", "--vignetting"},
        {"--pose 1,1,0,4", "--pose"},
        {"--pose 1,1,0,", "--pose"},
        {"--pose 1,1,0 --lighting inf", "--lighting"},
        {"--pose 1,1,0 --emissive 1e9", "--emissive"}}) {
    const Result r = run_minav("render " + world + " " + args + " --out /nonexistent_dir/x.png");
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.stderr_text.find(option), std::string::npos) << args << ": " << r.stderr_text;
  }
}

// llvmpipe splits the frame into tiles among LP_NUM_THREADS threads (0: none, the calling
// thread rasterizes); the image must not depend on how, nor on the draw order of a view.
TEST(RenderCommand, SameBytesForAnyNumberOfRasterizerThreads) {
  std::vector<cv::Mat> images;
  for (const char* threads : {"0", "1", "3"}) {
    const auto out = std::filesystem::temp_directory_path() /
                     (std::string("minav_render_threads_") + threads + ".png");
    std::filesystem::remove(out);
    const Result r = run_minav("render " + std::string(MINAV_SOURCE_DIR) +
                                   "/worlds/room/room.glb --pose 3,2,45 --out " + out.string(),
                               std::string("LP_NUM_THREADS=") + threads);
    ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
    images.push_back(cv::imread(out.string(), cv::IMREAD_UNCHANGED));
    ASSERT_FALSE(images.back().empty());
  }
  EXPECT_EQ(cv::norm(images[0], images[1], cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(images[0], images[2], cv::NORM_INF), 0.0);
}

// Without LP_NUM_THREADS minav starts one rasterizer thread more than the CPUs it may use
// (none is set with one CPU); a value in the environment is the user's and stays.
TEST(RenderCommand, RasterizerThreadsAreOneMoreThanTheCpusUnlessTheEnvironmentSetsThem) {
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  ASSERT_EQ(sched_getaffinity(0, sizeof cpus, &cpus), 0);
  const int count = CPU_COUNT(&cpus);
  const std::string unset = renderer_line("env -u LP_NUM_THREADS");
  ASSERT_NE(unset, "");
  if (count >= 2) {
    EXPECT_NE(unset.find("LP_NUM_THREADS=" + std::to_string(count + 1) + "\""), std::string::npos)
        << unset;
  } else {
    EXPECT_EQ(unset.find("LP_NUM_THREADS"), std::string::npos) << unset;
  }
  int first_cpu = 0;
  while (first_cpu + 1 < CPU_SETSIZE && !CPU_ISSET(first_cpu, &cpus))
    ++first_cpu;
  const std::string one_cpu =
      renderer_line("env -u LP_NUM_THREADS taskset -c " + std::to_string(first_cpu));
  ASSERT_NE(one_cpu, "");
  EXPECT_EQ(one_cpu.find("LP_NUM_THREADS"), std::string::npos) << one_cpu;
  const std::string chosen = renderer_line("LP_NUM_THREADS=1");
  EXPECT_NE(chosen.find("LP_NUM_THREADS=1\""), std::string::npos) << chosen;
}

}  // namespace
