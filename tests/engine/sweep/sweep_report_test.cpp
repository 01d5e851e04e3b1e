#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/sweep/sweep_report.hpp"
#include "engine/sweep/sweep_spec.hpp"

namespace {

namespace fs = std::filesystem;
using namespace minav::engine;

const fs::path kBase = fs::path(MINAV_SOURCE_DIR) / "sweeps";

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

std::string metrics(bool passed, double max_m, const std::string& end) {
  nlohmann::json j{{"passed", passed},
                   {"end_reason", end},
                   {"lateral_drift_m", {{"max", max_m}, {"rms", max_m / 2}, {"final", -0.01}}},
                   {"key_images", 70},
                   {"collisions", end == "collision" ? 1 : 0},
                   {"lost_frames", 3},
                   {"wall_time_s", 4.5},
                   {"cpu_time_s", 7.0},
                   {"failures", passed ? nlohmann::json::array()
                                       : nlohmann::json::array({"max |lateral drift| too large"})}};
  return j.dump();
}

class SweepFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    paths.dir = fs::path(MINAV_BINARY_DIR) / "test_sweep_folder" /
                ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(paths.dir);
    manifest = expand_sweep(
        parse_sweep("name: s\nscenarios: [../scenarios/room.yaml, ../scenarios/room_dimmed.yaml]\n"
                    "set: {camera.width: 160}\ngrid: {repeat.lighting: [0.5, 1.0]}\n",
                    (kBase / "s.yaml").string(), kBase));
    write_sweep_manifest(paths, manifest);
  }
  // Writes what a run and its supervisor leave for task `t`.
  void complete(int t, TaskStatus status, bool passed, double max_m, const std::string& end) {
    const SweepTask& task = manifest.tasks[static_cast<std::size_t>(t)];
    TaskResult r;
    r.id = task.id;
    r.status = status;
    r.exit_code = status == TaskStatus::kPassed ? 0 : status == TaskStatus::kFailed ? 1 : -1;
    r.signal = status == TaskStatus::kCrashed ? 9 : 0;
    r.wall_time_s = 5.0;
    r.cpu_time_s = 8.0;
    r.hash = task.hash;
    r.stderr_tail = "line one\nthe last line\n";
    write_file_atomically(paths.result(task.id), task_result_json(r));
    if (status == TaskStatus::kPassed || status == TaskStatus::kFailed) {
      write(paths.run_dir(task.id) / "metrics.json", metrics(passed, max_m, end));
      write(paths.run_dir(task.id) / "scenario.resolved.yaml", task.resolved_yaml);
    }
  }
  SweepPaths paths;
  SweepManifest manifest;
};

TEST(Wilson, KnownIntervals) {
  const Interval a = wilson_interval(8, 10);
  EXPECT_NEAR(a.low, 0.4902, 1e-4);
  EXPECT_NEAR(a.high, 0.9433, 1e-4);
  const Interval b = wilson_interval(10, 10);
  EXPECT_NEAR(b.low, 0.7225, 1e-4);
  EXPECT_DOUBLE_EQ(b.high, 1.0);
  const Interval c = wilson_interval(0, 0);
  EXPECT_DOUBLE_EQ(c.low, 0.0);
  EXPECT_DOUBLE_EQ(c.high, 1.0);
}

TEST_F(SweepFolder, ManifestReadsBackAsWritten) {
  EXPECT_EQ(read_sweep_manifest(paths), manifest);
}

TEST_F(SweepFolder, SummaryCountsAndExitCodes) {
  SweepSummary s = summarize_sweep(paths);
  EXPECT_EQ(s.pending, 4);
  EXPECT_EQ(s.exit_code, 3);  // tasks without a result

  complete(0, TaskStatus::kPassed, true, 0.05, "finished");
  complete(1, TaskStatus::kPassed, true, 0.03, "finished");
  complete(2, TaskStatus::kFailed, false, 0.12, "finished");
  complete(3, TaskStatus::kPassed, true, 0.04, "finished");
  s = summarize_sweep(paths);
  EXPECT_EQ(s.passed, 3);
  EXPECT_EQ(s.failed, 1);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.75);
  EXPECT_FALSE(s.pass_holds);
  EXPECT_EQ(s.exit_code, 1);

  complete(2, TaskStatus::kCrashed, false, 0.0, "");
  s = summarize_sweep(paths);
  EXPECT_EQ(s.crashed, 1);
  EXPECT_EQ(s.exit_code, 3);
  EXPECT_EQ(s.rows[2].end_reason, "crashed");
  EXPECT_FALSE(s.rows[2].have_metrics);
}

TEST_F(SweepFolder, ARuleOfSuccessRateDecides) {
  manifest.min_success_rate = 0.7;
  write_sweep_manifest(paths, manifest);
  complete(0, TaskStatus::kPassed, true, 0.05, "finished");
  complete(1, TaskStatus::kPassed, true, 0.03, "finished");
  complete(2, TaskStatus::kFailed, false, 0.12, "collision");
  complete(3, TaskStatus::kPassed, true, 0.04, "finished");
  const SweepSummary s = summarize_sweep(paths);
  EXPECT_TRUE(s.pass_holds);
  EXPECT_EQ(s.exit_code, 0);
}

TEST_F(SweepFolder, AResultOfAnotherScenarioDoesNotCount) {
  complete(0, TaskStatus::kPassed, true, 0.05, "finished");
  EXPECT_TRUE(task_is_complete(paths, manifest.tasks[0]));
  SweepTask changed = manifest.tasks[0];
  changed.hash = "0000000000000000";
  EXPECT_FALSE(task_is_complete(paths, changed));
  // A run folder whose scenario is not the task's.
  write(paths.run_dir(manifest.tasks[0].id) / "scenario.resolved.yaml", "name: other\n");
  EXPECT_FALSE(task_is_complete(paths, manifest.tasks[0]));
  // A failed run is complete; a crashed one is not.
  complete(1, TaskStatus::kFailed, false, 0.2, "lost");
  EXPECT_TRUE(task_is_complete(paths, manifest.tasks[1]));
  complete(2, TaskStatus::kCrashed, false, 0.0, "");
  EXPECT_FALSE(task_is_complete(paths, manifest.tasks[2]));
}

TEST_F(SweepFolder, ReportAgreesWithTheMetrics) {
  complete(0, TaskStatus::kPassed, true, 0.05, "finished");
  complete(1, TaskStatus::kPassed, true, 0.03, "finished");
  complete(2, TaskStatus::kFailed, false, 0.12, "lost");
  complete(3, TaskStatus::kCrashed, false, 0.0, "");
  const SweepSummary s = summarize_sweep(paths);
  write_sweep_report(paths, s);
  for (const char* name : {"summary.csv", "summary.json", "report.md", "report.html"})
    EXPECT_TRUE(fs::is_regular_file(paths.dir / name)) << name;

  const std::string csv = summary_csv(s);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "id,scenario,seed,camera.width,repeat.lighting,status,passed,end_reason,drift_max_m,"
            "drift_rms_m,drift_final_m,key_images,collisions,lost_frames,wall_time_s,cpu_time_s,"
            "run_wall_time_s,exit_code,signal");
  EXPECT_NE(csv.find("room__repeat.lighting=0.5,room,1,160,0.5,passed,true,finished,0.05,0.025,"
                     "-0.01,70,0,3,5,8,4.5,0,\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("room_dimmed__repeat.lighting=1.0,room_dimmed,2,160,1.0,crashed,false,"
                     "crashed,,,,,,,5,8,,,9\n"),
            std::string::npos)
      << csv;

  const nlohmann::json j = nlohmann::json::parse(summary_json(s));
  EXPECT_EQ(j["counts"]["passed"], 2);
  EXPECT_EQ(j["counts"]["crashed"], 1);
  EXPECT_DOUBLE_EQ(j["success_rate"].get<double>(), 0.5);
  EXPECT_EQ(j["exit_code"], 3);
  EXPECT_EQ(j["by_axis"]["scenario"][0]["value"], "room");
  EXPECT_EQ(j["by_axis"]["scenario"][0]["passed"], 2);
  EXPECT_DOUBLE_EQ(j["by_axis"]["scenario"][0]["median_drift_max_m"].get<double>(), 0.04);
  EXPECT_EQ(j["rows"][3]["stderr_tail"], "line one\nthe last line\n");

  const std::string md = report_markdown(s);
  EXPECT_NE(md.find("4 tasks: 2 passed, 1 failed, 1 crashed."), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.5 | 2 | 1 | 50.0 % | 8.5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("- **lost** (1):"), std::string::npos);
  EXPECT_NE(md.find("`room_dimmed__repeat.lighting=1.0`: signal 9; the last line"),
            std::string::npos)
      << md;

  const std::string html = report_html(s);
  EXPECT_NE(html.find("<table id=\"tasks\">"), std::string::npos);
  EXPECT_NE(html.find("<h3>scenario × repeat.lighting</h3>"), std::string::npos);
  EXPECT_NE(html.find("<svg id=\"drift-histogram\""), std::string::npos);
  EXPECT_NE(html.find("href=\"runs/room__repeat.lighting=0.5/\""), std::string::npos);
}

}  // namespace
