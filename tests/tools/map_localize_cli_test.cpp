// minav map and minav localize on a recorded sequence: views cut from a photograph.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "tests/navigation/panorama_views.hpp"

namespace {

namespace fs = std::filesystem;
using minav::navigation::testing::PanoramaPath;
using minav::navigation::testing::PanoramaViews;

struct CliRun {
  int exit_code = -1;
  std::string out;
};

CliRun run(const std::string& arguments) {
  const std::string command =
      std::string(MINAV_BINARY_DIR) + "/bin/minav " + arguments + " 2>/dev/null";
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe)
    return r;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path make_sequence() {
  const fs::path dir = fs::path(MINAV_BINARY_DIR) / "test_scratch" / "cli_map" / "frames";
  fs::remove_all(dir.parent_path());
  fs::create_directories(dir);
  const PanoramaViews views;
  const PanoramaPath path;
  for (int i = 0; i < PanoramaPath::kFrames; i += 2) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", i);
    cv::imwrite((dir / name).string(),
                views.view(path.x0, PanoramaPath::heading_rad(i), PanoramaPath::zoom(i)));
  }
  return dir;
}

TEST(MapLocalizeCli, MapsAFolderThenLocalizesOneOfItsImages) {
  const fs::path frames = make_sequence();
  const fs::path map = frames.parent_path() / "map";
  const CliRun mapped = run("map --dir " + frames.string() + " --every 2 --out " + map.string());
  ASSERT_EQ(mapped.exit_code, 0) << mapped.out;
  const auto summary = nlohmann::json::parse(mapped.out);
  const int count = static_cast<int>((PanoramaPath::kFrames + 1) / 2);
  EXPECT_EQ(summary["frames"], (count + 1) / 2);
  const auto key_frames = summary["key_frames"].get<std::vector<int>>();
  ASSERT_GE(key_frames.size(), 3u);
  EXPECT_EQ(summary["key_images"], key_frames.size());
  EXPECT_EQ(key_frames.front(), 0);
  for (std::size_t k = 1; k < key_frames.size(); ++k) {
    EXPECT_GT(key_frames[k], key_frames[k - 1]);
    EXPECT_EQ(key_frames[k] % 2, 0);  // positions in the given list, every 2nd used
  }
  EXPECT_TRUE(fs::is_regular_file(map / "map.yaml"));

  // A frame between two key images (list position 20 = frame_0040.png).
  const CliRun found = run("localize " + map.string() + " " + (frames / "frame_0040.png").string());
  ASSERT_EQ(found.exit_code, 0) << found.out;
  const auto where = nlohmann::json::parse(found.out);
  const int previous = where["previous"];
  const int next = where["next"];
  EXPECT_EQ(next, previous + 1);
  EXPECT_LE(key_frames[previous], 20 + 2);
  EXPECT_GE(key_frames[next], 20 - 2);
  EXPECT_EQ(where["mi"].size(), key_frames.size());
}

TEST(MapLocalizeCli, MissingOrUnreadableInputExitsTwo) {
  const fs::path scratch = fs::path(MINAV_BINARY_DIR) / "test_scratch" / "cli_bad";
  fs::remove_all(scratch);
  fs::create_directories(scratch / "empty");
  EXPECT_EQ(
      run("map --dir " + (scratch / "nowhere").string() + " --out " + (scratch / "m").string())
          .exit_code,
      2);
  EXPECT_EQ(run("map --dir " + (scratch / "empty").string() + " --out " + (scratch / "m").string())
                .exit_code,
            2);
  EXPECT_EQ(run("map " + (scratch / "a.png").string() + " " + (scratch / "b.png").string() +
                " --out " + (scratch / "m").string())
                .exit_code,
            2);
  EXPECT_EQ(run("localize " + (scratch / "empty").string() + " x.png").exit_code, 2);
  EXPECT_EQ(run("map --out " + (scratch / "m").string()).exit_code, 2);
}

}  // namespace
