#include "engine/io/tum.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"

namespace {

using minav::engine::StampedPose;

std::filesystem::path temp_file(const char* name) {
  return std::filesystem::temp_directory_path() / name;
}

TEST(Tum, RoundTripsPosesExactly) {
  std::vector<StampedPose> poses(2);
  poses[0].t_s = 0.1;
  poses[0].position_m = {1.0 / 3.0, -2.0e-7, 0.0};
  poses[1].t_s = 0.2;
  poses[1].orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const auto file = temp_file("minav_tum_roundtrip.tum");
  minav::engine::write_tum(file, poses);
  const auto back = minav::engine::read_tum(file);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].t_s, poses[0].t_s);
  EXPECT_EQ(back[0].position_m, poses[0].position_m);
  EXPECT_NEAR(back[1].orientation.angularDistance(poses[1].orientation), 0.0, 1e-15);
}

TEST(Tum, MalformedLineNamesFileAndLine) {
  const auto file = temp_file("minav_tum_bad.tum");
  {
    std::ofstream out(file);
    out << "# header\n0 1 2 3 0 0 0 1\n0 1 2\n";
  }
  try {
    (void)minav::engine::read_tum(file);
    FAIL() << "expected an InputError";
  } catch (const minav::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("minav_tum_bad.tum:3"), std::string::npos) << e.what();
  }
}

}  // namespace
