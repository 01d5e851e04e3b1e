// Runs tools/plot/plot_run.py (with /usr/bin/python3 and matplotlib, declared dependencies) on
// a synthetic run folder written by the engine's own writers, and checks the figures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <opencv2/core.hpp>

#include "core/image_file.hpp"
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

// The number of pixels of `image` (BGR) within 3 gray levels of `bgr` in each channel.
int pixels_near(const cv::Mat& image, cv::Vec3b bgr) {
  int n = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      n += std::abs(p[0] - bgr[0]) <= 3 && std::abs(p[1] - bgr[1]) <= 3 &&
           std::abs(p[2] - bgr[2]) <= 3;
    }
  }
  return n;
}

RunEvent fault_event(double t_s, const std::string& detail) {
  RunEvent e;
  e.t_s = t_s;
  e.kind = RunEventKind::kFault;
  e.detail = detail;
  return e;
}

TEST(PlotRun, ShadesTheFaultsOnTheDriftPlot) {
  const fs::path dir = fs::path(MINAV_BINARY_DIR) / "test_scratch" / "plot_run_faults";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_synthetic_run(dir);
  ASSERT_EQ(run_plot(dir, dir / "plot.log"), 0) << "see " << (dir / "plot.log");
  // tab:purple (148, 103, 189) at alpha 0.18 over white, in BGR.
  const cv::Vec3b frame_drop_shade(243, 228, 236);
  const cv::Mat clean =
      minav::io::read_image(dir / "lateral_drift.png", minav::io::ImageMode::kColor);
  ASSERT_FALSE(clean.empty());
  const int before = pixels_near(clean, frame_drop_shade);
  write_events_csv(
      dir / "events.csv",
      {fault_event(10.0, "frame_drop start: probability 0.30"),
       fault_event(20.0, "frame_drop end: 7 of 50 frames lost"),
       fault_event(40.0, "slip enter: left wheel enters repeat.faults.1 (friction 0.10)"),
       fault_event(45.0, "slip leave: left wheel leaves repeat.faults.1"),
       fault_event(50.0, "blackout (frozen) start"), fault_event(52.0, "blackout (frozen) end"),
       fault_event(60.0,
                   "kidnap: moved by (0.300, 0.000) m and 0.0 deg, from (1, 2, "
                   "3 deg) to (1.3, 2, 3 deg)"),
       fault_event(70.0, "occlusion start: 30 % of the view from the left")});
  ASSERT_EQ(run_plot(dir, dir / "plot.log"), 0) << "see " << (dir / "plot.log");
  const cv::Mat faulty =
      minav::io::read_image(dir / "lateral_drift.png", minav::io::ImageMode::kColor);
  ASSERT_FALSE(faulty.empty());
  // The frame drop's 10 s of the 85 s repeat: a band of the plot, with its legend entry.
  EXPECT_GT(pixels_near(faulty, frame_drop_shade), before + 5000);
  // The intervals as the plot reads them from events.csv (an occlusion to the end of the data).
  const fs::path out = dir / "intervals.txt";
  const std::string command = "cd " MINAV_SOURCE_DIR
                              "/tools/plot && /usr/bin/python3 -c "
                              "'import plot_run; print(plot_run.fault_intervals(\"" +
                              dir.string() + "\"))' > '" + out.string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text,
            "([('frame_drop', 10.0, 20.0), ('slip', 40.0, 45.0), ('blackout', 50.0, 52.0), "
            "('occlusion', 70.0, None)], [('kidnap', 60.0)])\n");
}

TEST(PlotRun, FailsWithoutTheTaughtTrajectory) {
  const fs::path dir = fs::path(MINAV_BINARY_DIR) / "test_scratch" / "plot_run_empty";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_EQ(run_plot(dir, dir.parent_path() / "plot_run_empty.log"), 2);
  EXPECT_FALSE(fs::exists(dir / "trajectory.png"));
}

}  // namespace
