#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <iosfwd>
#include <vector>

namespace minav::engine {

/// One timestamped pose of a trajectory: the robot base frame in the world (z up).
struct StampedPose {
  double t_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// Writes one TUM line "t x y z qx qy qz qw" with enough digits to round-trip doubles exactly,
/// so that two identical runs give identical bytes.
void write_tum_line(std::ostream& out, const StampedPose& pose);

/// Writes a whole trajectory in TUM format. Throws minav::InputError naming the file when it
/// cannot be written.
void write_tum(const std::filesystem::path& file, const std::vector<StampedPose>& poses);

/// Reads a TUM trajectory (comments with '#' allowed). Throws minav::InputError naming the file
/// and line on malformed input.
[[nodiscard]] std::vector<StampedPose> read_tum(const std::filesystem::path& file);

}  // namespace minav::engine
