#include "navigation/memory/map_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace minav::navigation {
namespace {

namespace fs = std::filesystem;

KeyImageMap small_map() {
  KeyImageMap map;
  map.parameters.nmi_threshold = 0.1 + 0.2;  // not representable in short decimal
  map.parameters.max_heading_change_deg = 2.5;
  map.parameters.bins = 16;
  map.parameters.levels = 2;
  map.camera = CameraIntrinsics::from_hfov(16, 12, 60.0);
  map.frame_count = 10;
  cv::RNG rng(7);
  for (std::size_t frame : {0u, 4u, 9u}) {
    KeyImage key;
    key.image = cv::Mat(12, 16, CV_8UC1);
    rng.fill(key.image, cv::RNG::UNIFORM, 0, 256);
    key.source_frame = frame;
    if (frame != 4)
      key.pose = KeyImagePose{0.1 * frame, 1.0 / 3.0, -2.0 / 7.0, 0.0, 0, 0, 0.1, 0.99498743710662};
    map.key_images.push_back(key);
  }
  return map;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(MINAV_BINARY_DIR) / "test_scratch" / "map_io" / name;
  fs::remove_all(dir);
  return dir;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

// Expects load_map to throw an InputError whose message contains every fragment.
void expect_refused(const fs::path& dir, const std::vector<std::string>& fragments) {
  try {
    (void)load_map(dir);
    FAIL() << "the map in " << dir << " was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& f : fragments) {
      EXPECT_NE(message.find(f), std::string::npos) << "'" << f << "' not in: " << message;
    }
  }
}

TEST(MapIo, RoundTripIsExact) {
  const KeyImageMap map = small_map();
  const fs::path dir = scratch("round_trip");
  save_map(map, dir);
  const KeyImageMap back = load_map(dir);
  EXPECT_EQ(back.parameters.nmi_threshold, map.parameters.nmi_threshold);
  EXPECT_EQ(back.parameters.max_heading_change_deg, map.parameters.max_heading_change_deg);
  EXPECT_EQ(back.parameters.bins, map.parameters.bins);
  EXPECT_EQ(back.parameters.levels, map.parameters.levels);
  EXPECT_EQ(back.camera.width, map.camera.width);
  EXPECT_EQ(back.camera.height, map.camera.height);
  EXPECT_EQ(back.camera.fx, map.camera.fx);
  EXPECT_EQ(back.camera.fy, map.camera.fy);
  EXPECT_EQ(back.camera.cx, map.camera.cx);
  EXPECT_EQ(back.camera.cy, map.camera.cy);
  EXPECT_EQ(back.frame_count, map.frame_count);
  ASSERT_EQ(back.key_images.size(), map.key_images.size());
  for (std::size_t k = 0; k < map.key_images.size(); ++k) {
    EXPECT_EQ(back.key_images[k].source_frame, map.key_images[k].source_frame);
    EXPECT_EQ(back.key_images[k].pose, map.key_images[k].pose);
    EXPECT_EQ(cv::norm(back.key_images[k].image, map.key_images[k].image, cv::NORM_INF), 0.0);
  }
  EXPECT_FALSE(back.key_images[1].pose.has_value());
}

// A shorter map saved over a longer one leaves none of the longer one's key images.
TEST(MapIo, SavingOverALongerMapRemovesItsExtraKeyImages) {
  const fs::path dir = scratch("shorter");
  KeyImageMap longer = small_map();
  longer.key_images.push_back(longer.key_images.back());
  longer.key_images.back().source_frame = 10;
  longer.frame_count = 11;
  save_map(longer, dir);
  ASSERT_TRUE(fs::exists(dir / "key_0003.png"));
  save_map(small_map(), dir);
  EXPECT_TRUE(fs::exists(dir / "key_0002.png"));
  EXPECT_FALSE(fs::exists(dir / "key_0003.png"));
  EXPECT_EQ(load_map(dir).key_images.size(), 3u);
}

// Values out of range name the line and key of map.yaml; a duplicate key is refused.
TEST(MapIo, RefusesOutOfRangeValuesAtTheirLine) {
  const fs::path dir = scratch("ranges");
  save_map(small_map(), dir);
  const std::string good = read_text(dir / "map.yaml");
  write_text(dir / "map.yaml", std::regex_replace(good, std::regex("bins: 16"), "bins: 1"));
  expect_refused(dir, {"map.yaml:7:9: parameters.bins: expected a value in [2, 64], got 1"});
  write_text(dir / "map.yaml", std::regex_replace(good, std::regex("cx: [0-9.]+"), "cx: 1e308"));
  expect_refused(dir, {"map.yaml:10:3: camera: expected the principal point", "got 1e+308"});
  write_text(dir / "map.yaml", std::regex_replace(good, std::regex("fy: [0-9.]+"), "fy: 1e-300"));
  expect_refused(dir, {"camera: expected focal lengths fx, fy in [0.01, 1e6] pixels"});
  write_text(dir / "map.yaml",
             std::regex_replace(good, std::regex("version: 1\n"), "version: 1\nversion: 1\n"));
  expect_refused(dir, {"map.yaml:4:1: map: duplicate key 'version'"});
}

TEST(MapIo, RefusesAFolderWithoutMapYaml) {
  const fs::path dir = scratch("empty");
  fs::create_directories(dir);
  expect_refused(dir, {"map.yaml", "missing"});
}

TEST(MapIo, RefusesUnknownAndMissingKeys) {
  const fs::path dir = scratch("keys");
  save_map(small_map(), dir);
  const std::string good = read_text(dir / "map.yaml");

  write_text(dir / "map.yaml",
             std::regex_replace(good, std::regex("nmi_threshold"), "nmi_treshold"));
  expect_refused(dir, {"map.yaml:", "unknown key 'nmi_treshold'", "parameters"});

  write_text(dir / "map.yaml", std::regex_replace(good, std::regex("  fy: [^\n]*\n"), ""));
  expect_refused(dir, {"map.yaml", "camera", "missing key 'fy'"});

  write_text(dir / "map.yaml",
             std::regex_replace(good, std::regex("source_frame: 4"), "source_frame: four"));
  expect_refused(dir, {"map.yaml:", "key_images[1].source_frame", "four"});

  write_text(dir / "map.yaml",
             std::regex_replace(good, std::regex("source_frame: 4"), "source_frame: -4"));
  expect_refused(dir, {"key_images[1].source_frame"});
}

// Found by fuzzing (tests/fuzz/fuzz_map): a list or a mapping in a key's place threw yaml-cpp's
// bad-conversion exception out of load_map, which the CLI reports as an internal error.
TEST(MapIo, RefusesAListOrAMappingAsAKey) {
  const fs::path dir = scratch("collection_keys");
  save_map(small_map(), dir);
  const std::string good = read_text(dir / "map.yaml");
  write_text(dir / "map.yaml", good + "? - {file: key_0000.png, source_frame: 1}\n");
  expect_refused(dir, {"map.yaml:", ":3: map: expected a key name, got a list"});
  write_text(dir / "map.yaml", std::regex_replace(good, std::regex("bins: 16"), "{bins: 16}: 1"));
  expect_refused(dir, {"map.yaml:7:3: parameters: expected a key name, got a mapping"});
}

TEST(MapIo, RefusesInconsistentFrames) {
  const fs::path dir = scratch("frames");
  save_map(small_map(), dir);
  const std::string good = read_text(dir / "map.yaml");
  write_text(dir / "map.yaml",
             std::regex_replace(good, std::regex("source_frame: 4"), "source_frame: 0"));
  expect_refused(dir, {"map.yaml", "key_images[1]", "does not follow"});
  write_text(dir / "map.yaml",
             std::regex_replace(good, std::regex("frame_count: 10"), "frame_count: 9"));
  expect_refused(dir, {"map.yaml", "key_images[2]", "frame_count"});
}

TEST(MapIo, RefusesMissingCorruptOrWrongSizedImages) {
  const fs::path dir = scratch("images");
  save_map(small_map(), dir);
  fs::remove(dir / "key_0001.png");
  expect_refused(dir, {"map.yaml:", "key_images[1].file", "key_0001.png"});

  save_map(small_map(), dir);
  write_text(dir / "key_0002.png", "not a png");
  expect_refused(dir, {"key_images[2].file", "cannot read"});

  save_map(small_map(), dir);
  cv::imwrite((dir / "key_0000.png").string(), cv::Mat(5, 5, CV_8UC1, cv::Scalar(3)));
  expect_refused(dir, {"map.yaml", "key_images[0]", "5 x 5"});

  save_map(small_map(), dir);
  cv::imwrite((dir / "key_0000.png").string(), cv::Mat(12, 16, CV_8UC3, cv::Scalar(3, 4, 5)));
  expect_refused(dir, {"key_images[0].file", "8-bit gray"});
}

TEST(MapIo, RefusesTruncatedOrBrokenYaml) {
  const fs::path dir = scratch("truncated");
  save_map(small_map(), dir);
  const std::string good = read_text(dir / "map.yaml");
  write_text(dir / "map.yaml", good.substr(0, good.find("key_images")));
  expect_refused(dir, {"map.yaml", "missing key 'key_images'"});
  write_text(dir / "map.yaml", "format: minav-map\nversion: [1\n");
  expect_refused(dir, {"map.yaml:"});
  write_text(dir / "map.yaml", std::regex_replace(good, std::regex("version: 1"), "version: 2"));
  expect_refused(dir, {"map.yaml", "version", "expected 1"});
  // yaml-cpp's own message for collections nested past its limit is "bad file".
  write_text(dir / "map.yaml", "format: " + std::string(600, '[') + std::string(600, ']') + "\n");
  expect_refused(dir, {"map.yaml:1:", "YAML collections nested more than 500 deep"});
}

TEST(MapIo, RefusesToSaveAnInvalidMap) {
  KeyImageMap map = small_map();
  map.key_images.resize(1);
  EXPECT_THROW(save_map(map, scratch("invalid")), InputError);
}

}  // namespace
}  // namespace minav::navigation
