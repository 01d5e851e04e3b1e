#include "engine/scenario/run_outputs.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"

namespace {

namespace fs = std::filesystem;
using namespace minav::engine;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(MINAV_BINARY_DIR) / "test_scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(MetricsJson, HasTheDocumentedFieldsInOrder) {
  RunMetrics m;
  m.scenario = "room";
  m.seed = 7;
  m.passed = false;
  m.failures = {"max lateral drift 0.080 m > 0.070 m"};
  m.end_reason = "finished";
  m.reached_end = true;
  m.lateral_drift = {0.08, 0.04, -0.01, 0.07, 0.02};
  m.key_images = 10;
  m.teach_frames = 1278;
  m.repeat_frames = 600;
  m.teach = {80.0, 4.0};
  m.mapping = {0.0, 2.0};
  m.repeat = {120.0, 6.0};
  m.run_cpu_time_s = 21.5;
  m.collisions = 1;
  m.lost_frames = 3;
  m.thresholds.max_lateral_drift_m = 0.07;
  const auto j = nlohmann::ordered_json::parse(metrics_json_text(m));
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items())
    keys.push_back(key);
  const std::vector<std::string> expected{
      "scenario",         "passed",        "reached_end", "lateral_drift_m", "key_images",
      "teach_frames",     "repeat_frames", "sim_time_s",  "wall_time_s",     "cpu_time_s",
      "real_time_factor", "phases",        "profile_s",   "collisions",      "lost_frames",
      "images",           "thresholds",    "end_reason",  "failures",        "seed"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["scenario"], "room");
  EXPECT_EQ(j["passed"], false);
  EXPECT_EQ(j["lateral_drift_m"]["max"], 0.08);
  EXPECT_EQ(j["lateral_drift_m"]["mean"], -0.01);
  EXPECT_EQ(j["lateral_drift_m"]["final"], 0.02);
  EXPECT_EQ(j["sim_time_s"], 200.0);
  EXPECT_EQ(j["wall_time_s"], 12.0);
  EXPECT_EQ(j["cpu_time_s"], 21.5);
  EXPECT_EQ(j["real_time_factor"]["teach"], 20.0);
  EXPECT_TRUE(j["real_time_factor"]["mapping"].is_null());
  EXPECT_EQ(j["real_time_factor"]["repeat"], 20.0);
  EXPECT_NEAR(j["real_time_factor"]["total"].get<double>(), 200.0 / 12.0, 1e-12);
  EXPECT_EQ(j["phases"]["mapping"]["wall_time_s"], 2.0);
  EXPECT_EQ(j["thresholds"]["max_lateral_drift_m"], 0.07);
  EXPECT_EQ(j["thresholds"]["reach_end"], true);
  EXPECT_EQ(j["collisions"], 1);
  EXPECT_EQ(j["lost_frames"], 3);
  EXPECT_EQ(j["failures"][0], "max lateral drift 0.080 m > 0.070 m");
}

TEST(RunCsv, EventsUseEmptyCellsForMissingValuesAndQuoteText) {
  const fs::path dir = scratch("events");
  RunEvent key;
  key.t_s = 1.5;
  key.phase = RunPhase::kMapping;
  key.kind = RunEventKind::kKeyImage;
  key.frame = 22;
  key.key_n = 3;
  key.mi_p = 0.25;
  key.detail = "mi";
  RunEvent sw;
  sw.t_s = 40.0;
  sw.kind = RunEventKind::kSwitch;
  sw.frame = 200;
  sw.key_p = 2;
  sw.key_n = 3;
  sw.key_nn = 4;
  sw.mi_n = 0.5;
  sw.mi_nn = 0.625;
  sw.detail = "nn > n, \"first\"";
  write_events_csv(dir / "events.csv", {key, sw});
  EXPECT_EQ(slurp(dir / "events.csv"),
            "t_s,phase,event,frame,key_p,key_n,key_nn,mi_p,mi_n,mi_nn,detail\n"
            "1.5,mapping,key_image,22,,3,,0.25,,,mi\n"
            "40,repeat,switch,200,2,3,4,,0.5,0.625,\"nn > n, \"\"first\"\"\"\n");
}

TEST(RunCsv, OtherTablesHaveTheirDocumentedHeaders) {
  const fs::path dir = scratch("tables");
  write_keyimages_csv(dir / "keyimages.csv", {{0, 0, 0.0, {1.0, 2.0, 0.5}, "keyimages/0000.png"}});
  EXPECT_EQ(slurp(dir / "keyimages.csv"),
            "index,frame,t_s,x_m,y_m,yaw_rad,image\n0,0,0,1,2,0.5,keyimages/0000.png\n");
  write_localization_csv(dir / "localization.csv", {{0, 0.5, "P"}, {1, 0.75, "N"}, {2, 0.125, ""}});
  EXPECT_EQ(slurp(dir / "localization.csv"), "key_image,mi,role\n0,0.5,P\n1,0.75,N\n2,0.125,\n");
  NavigationFrame f;
  f.t_s = 0.4;
  f.frame = 2;
  f.state = "navigating";
  f.key_p = 0;
  f.key_n = 1;
  f.key_nn = 2;
  f.mi_n = 0.5;
  f.nmi_n = 0.75;
  f.v_mps = 0.08;
  f.omega_radps = -0.125;
  f.distance_m = 1.5;
  f.blind_m = 0.25;
  write_navigation_csv(dir / "navigation.csv", {f});
  EXPECT_EQ(slurp(dir / "navigation.csv"),
            "t_s,frame,state,key_p,key_n,key_nn,mi_n,nmi_n,mi_nn,nmi_nn,step_n_rad,step_nn_rad,"
            "v_mps,omega_radps,distance_m,heading_error_rad,blind_m\n"
            "0.4,2,navigating,0,1,2,0.5,0.75,,,,,0.08,-0.125,1.5,,0.25\n");
  write_walkers_csv(dir / "walkers.csv", {{0.2, 1, 3.0, -0.5}});
  EXPECT_EQ(slurp(dir / "walkers.csv"), "t_s,walker,x_m,y_m\n0.2,1,3,-0.5\n");
  write_drift_csv(dir / "drift.csv", {{0.1, 0.3, 0.25, -0.0625}});
  EXPECT_EQ(slurp(dir / "drift.csv"), "t_s,travelled_m,along_m,lateral_m\n0.1,0.3,0.25,-0.0625\n");
  // Shortest round-trip text: the same double comes back.
  write_drift_csv(dir / "drift2.csv", {{0.1 + 0.2, 0, 0, 0}});
  EXPECT_NE(slurp(dir / "drift2.csv").find("0.30000000000000004,"), std::string::npos);
  EXPECT_THROW(write_drift_csv("/nonexistent/dir/drift.csv", {}), minav::InputError);
}

}  // namespace
