// Runs tools/plot/plot_run.py (with /usr/bin/python3 and matplotlib, declared dependencies) on
// a synthetic run folder written by the engine's own writers, and checks the figures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "engine/io/tum.hpp"
#include "engine/scenario/drift.hpp"
#include "engine/scenario/run_outputs.hpp"

namespace {

namespace fs = std::filesystem;
using namespace minav::engine;

StampedPose pose_at(double t, double x, double y, double yaw) {
  StampedPose p;
  p.t_s = t;
  p.position_m = {x, y, 0.0};
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

/// A taught L-shaped path with a rounded corner, and a repeat that wanders around it.
void write_synthetic_run(const fs::path& dir) {
  std::vector<StampedPose> teach;
  std::vector<StampedPose> repeat;
  std::vector<KeyImageRecord> keys;
  auto taught_point = [](double s, double& x, double& y, double& yaw) {
    const double r = 0.5;
    const double straight = 3.0;
    const double arc = r * std::numbers::pi / 2;
    if (s < straight) {
      x = s, y = 0, yaw = 0;
    } else if (s < straight + arc) {
      const double a = (s - straight) / r;
      x = straight + r * std::sin(a), y = r - r * std::cos(a), yaw = a;
    } else {
      x = straight + r, y = r + (s - straight - arc), yaw = std::numbers::pi / 2;
    }
  };
  const double length = 3.0 + 0.5 * std::numbers::pi / 2 + 2.0;
  int frame = 0;
  for (double s = 0; s <= length; s += 0.02, ++frame) {
    double x = 0, y = 0, yaw = 0;
    taught_point(s, x, y, yaw);
    teach.push_back(pose_at(s / 0.3, x, y, yaw));
    if (frame % 25 == 0) {
      const int index = static_cast<int>(keys.size());
      keys.push_back(
          {index, frame, s / 0.3, {x, y, yaw}, "keyimages/" + std::to_string(index) + ".png"});
    }
  }
  for (double s = 0; s <= length; s += 0.01) {
    double x = 0, y = 0, yaw = 0;
    taught_point(s, x, y, yaw);
    const double d = 0.04 * std::sin(2.0 * s) + 0.01;
    repeat.push_back(pose_at(s / 0.08, x - d * std::sin(yaw), y + d * std::cos(yaw), yaw));
  }
  write_tum(dir / "teach.tum", teach);
  write_tum(dir / "repeat.tum", repeat);
  write_keyimages_csv(dir / "keyimages.csv", keys);
  const DriftResult drift = score_lateral_drift(teach, repeat);
  write_drift_csv(dir / "drift.csv", drift.samples);

  std::vector<WalkerSample> walkers;
  for (int i = 0; i <= 50; ++i) {
    walkers.push_back({0.1 * i, 0, 4.5 - 0.1 * i, -0.6});
    walkers.push_back({0.1 * i, 1, 3.9, -1.0 + 0.06 * i});
  }
  write_walkers_csv(dir / "walkers.csv", walkers);

  std::vector<LocalizationScore> scores;
  for (int k = 0; k < static_cast<int>(keys.size()); ++k) {
    const double mi = 0.3 + 0.9 * std::exp(-0.5 * (k - 0.4) * (k - 0.4));
    scores.push_back({k, mi, k == 0 ? "P" : k == 1 ? "N" : ""});
  }
  write_localization_csv(dir / "localization.csv", scores);

  std::vector<RunEvent> events;
  RunEvent loc;
  loc.t_s = 0;
  loc.kind = RunEventKind::kLocalized;
  loc.frame = 0;
  loc.key_p = 0;
  loc.key_n = 1;
  loc.mi_p = scores[0].mi;
  loc.mi_n = scores[1].mi;
  events.push_back(loc);
  for (int k = 1; k + 1 < static_cast<int>(keys.size()); ++k) {
    RunEvent sw;
    sw.t_s = keys[static_cast<std::size_t>(k)].t_s * 0.3 / 0.08;
    sw.kind = RunEventKind::kSwitch;
    sw.key_p = k;
    sw.key_n = k + 1;
    sw.detail = "nn_greater";
    events.push_back(sw);
  }
  write_events_csv(dir / "events.csv", events);

  RunMetrics m;
  m.scenario = "synthetic";
  m.passed = true;
  m.reached_end = drift.reached_end;
  m.lateral_drift = drift.stats;
  m.key_images = static_cast<int>(keys.size());
  m.thresholds.max_lateral_drift_m = 0.07;
  m.thresholds.rms_lateral_drift_m = 0.05;
  write_metrics_json(dir / "metrics.json", m);
}

bool is_png(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic, 8) == "\x89PNG\r\n\x1a\n";
}

int run_plot(const fs::path& dir, const fs::path& log) {
  const std::string command = "/usr/bin/python3 " MINAV_SOURCE_DIR "/tools/plot/plot_run.py '" +
                              dir.string() + "' > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(PlotRun, WritesTheThreeFigures) {
  const fs::path dir = fs::path(MINAV_BINARY_DIR) / "test_scratch" / "plot_run";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_synthetic_run(dir);
  ASSERT_EQ(run_plot(dir, dir / "plot.log"), 0) << "see " << (dir / "plot.log");
  for (const char* name : {"trajectory.png", "lateral_drift.png", "localization_mi.png"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(fs::exists(dir / name));
    EXPECT_GT(fs::file_size(dir / name), 10000u);
    EXPECT_TRUE(is_png(dir / name));
  }
}

TEST(PlotRun, FailsWithoutTheTaughtTrajectory) {
  const fs::path dir = fs::path(MINAV_BINARY_DIR) / "test_scratch" / "plot_run_empty";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_EQ(run_plot(dir, dir.parent_path() / "plot_run_empty.log"), 2);
  EXPECT_FALSE(fs::exists(dir / "trajectory.png"));
}

}  // namespace
