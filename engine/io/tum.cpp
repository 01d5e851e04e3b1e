#include "engine/io/tum.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace minav::engine {
namespace {

void put(std::ostream& out, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  out << buffer;
}

}  // namespace

void write_tum_line(std::ostream& out, const StampedPose& pose) {
  const Eigen::Quaterniond q = pose.orientation.normalized();
  const double values[] = {
      pose.t_s, pose.position_m.x(), pose.position_m.y(), pose.position_m.z(), q.x(), q.y(), q.z(),
      q.w()};
  for (int i = 0; i < 8; ++i) {
    if (i > 0)
      out << ' ';
    put(out, values[i]);
  }
  out << '\n';
}

void write_tum(const std::filesystem::path& file, const std::vector<StampedPose>& poses) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out)
    throw InputError(where_what(file.string(), "cannot open for writing"));
  out << "# timestamp tx ty tz qx qy qz qw\n";
  for (const StampedPose& pose : poses)
    write_tum_line(out, pose);
  out.flush();
  if (!out)
    throw InputError(where_what(file.string(), "write failed"));
}

std::vector<StampedPose> read_tum(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(where_what(file.string(), "cannot open for reading"));
  std::vector<StampedPose> poses;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream fields(line);
    double v[8];
    for (double& x : v) {
      if (!(fields >> x)) {
        throw InputError(where_what(file.string() + ":" + std::to_string(line_number),
                                    "expected 8 numbers 't x y z qx qy qz qw'"));
      }
    }
    StampedPose pose;
    pose.t_s = v[0];
    pose.position_m = {v[1], v[2], v[3]};
    pose.orientation = Eigen::Quaterniond(v[7], v[4], v[5], v[6]);
    poses.push_back(pose);
  }
  return poses;
}

}  // namespace minav::engine
