#include "engine/scenario/run_outputs.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "engine/scenario/scenario_schema.hpp"

namespace minav::engine {

const char* to_string(RunPhase phase) {
  switch (phase) {
    case RunPhase::kTeach:
      return "teach";
    case RunPhase::kMapping:
      return "mapping";
    case RunPhase::kRepeat:
      return "repeat";
  }
  return "repeat";
}

const char* to_string(RunEventKind kind) {
  switch (kind) {
    case RunEventKind::kKeyImage:
      return "key_image";
    case RunEventKind::kLocalized:
      return "localized";
    case RunEventKind::kSwitch:
      return "switch";
    case RunEventKind::kLost:
      return "lost";
    case RunEventKind::kBlind:
      return "blind";
    case RunEventKind::kRecovered:
      return "recovered";
    case RunEventKind::kCollision:
      return "collision";
    case RunEventKind::kEnd:
      return "end";
    case RunEventKind::kWarning:
      return "warning";
    case RunEventKind::kFault:
      return "fault";
  }
  return "end";
}

namespace internal {

std::string csv_number(double value) {
  return std::isfinite(value) ? format_number(value) : "";
}

std::string csv_text(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos)
    return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"')
      quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

}  // namespace internal

namespace {

using Json = nlohmann::ordered_json;

Json number_or_null(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json phase_json(const PhaseTiming& t) {
  return Json{{"sim_time_s", t.sim_time_s},
              {"wall_time_s", t.wall_time_s},
              {"real_time_factor", number_or_null(t.real_time_factor())}};
}

void write_text(const std::filesystem::path& file, const std::string& text, const char* what) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out)
    throw InputError(where_what(file.string(), std::string("cannot write ") + what));
}

std::string cell(double v) {
  return internal::csv_number(v);
}
std::string cell(int v) {
  return v < 0 ? "" : std::to_string(v);
}

}  // namespace

std::string metrics_json_text(const RunMetrics& m) {
  PhaseTiming total;
  total.sim_time_s = m.teach.sim_time_s + m.mapping.sim_time_s + m.repeat.sim_time_s;
  const double phases_s = m.teach.wall_time_s + m.mapping.wall_time_s + m.repeat.wall_time_s;
  total.wall_time_s = m.run_wall_time_s > 0.0 ? m.run_wall_time_s : phases_s;
  Json j;
  j["scenario"] = m.scenario;
  j["passed"] = m.passed;
  j["reached_end"] = m.reached_end;
  j["lateral_drift_m"] = Json{{"max", m.lateral_drift.max_m},
                              {"rms", m.lateral_drift.rms_m},
                              {"mean", m.lateral_drift.mean_m},
                              {"p95", m.lateral_drift.p95_m},
                              {"final", m.lateral_drift.final_m}};
  j["key_images"] = m.key_images;
  j["teach_frames"] = m.teach_frames;
  j["repeat_frames"] = m.repeat_frames;
  j["sim_time_s"] = total.sim_time_s;
  j["wall_time_s"] = total.wall_time_s;
  j["cpu_time_s"] = m.run_cpu_time_s;
  j["real_time_factor"] = Json{{"teach", number_or_null(m.teach.real_time_factor())},
                               {"mapping", number_or_null(m.mapping.real_time_factor())},
                               {"repeat", number_or_null(m.repeat.real_time_factor())},
                               {"total", number_or_null(total.real_time_factor())}};
  j["phases"] = Json{{"teach", phase_json(m.teach)},
                     {"mapping", phase_json(m.mapping)},
                     {"repeat", phase_json(m.repeat)}};
  // Wall time per part of each simulated phase, for profiling (not reproducible bytes).
  j["profile_s"] = Json{{"teach", Json{{"setup", m.teach_profile.setup_s},
                                       {"physics", m.teach_profile.physics_s},
                                       {"render", m.teach_profile.render_s},
                                       {"mapping_wait", m.teach_profile.client_s}}},
                        {"mapping_thread", m.mapping_thread_s},
                        {"repeat", Json{{"setup", m.repeat_profile.setup_s},
                                        {"physics", m.repeat_profile.physics_s},
                                        {"render", m.repeat_profile.render_s},
                                        {"navigation", m.repeat_profile.client_s}}},
                        // Outside the phases: reading the scenario, scoring, writing the outputs.
                        {"outside_phases", std::max(0.0, total.wall_time_s - phases_s)}};
  j["collisions"] = m.collisions;
  j["lost_frames"] = m.lost_frames;
  const auto images = [](const FrameStats& s) {
    return Json{
        {"frames", s.frames},
        {"saturated_fraction", s.saturated_fraction()},
        {"black_fraction", s.black_fraction()},
        {"flat_fraction", s.flat_fraction()},
        {"exposure",
         Json{{"mean", s.exposure_mean()}, {"min", s.exposure_min}, {"max", s.exposure_max}}}};
  };
  j["images"] = Json{{"teach", images(m.teach_images)}, {"repeat", images(m.repeat_images)}};
  j["thresholds"] = Json{{"max_lateral_drift_m", m.thresholds.max_lateral_drift_m},
                         {"rms_lateral_drift_m", m.thresholds.rms_lateral_drift_m},
                         {"reach_end", m.thresholds.reach_end},
                         {"end_tolerance_m", m.thresholds.end_tolerance_m},
                         {"max_collisions", m.thresholds.max_collisions}};
  j["end_reason"] = m.end_reason;
  j["failures"] = m.failures;
  j["seed"] = m.seed;
  // Only a run with faults has the key: the metrics of a run without are as they were.
  if (!m.faults.empty()) {
    Json faults = Json::array();
    for (const FaultReport& f : m.faults) {
      Json entry{{"index", f.index}, {"type", to_string(f.type)}};
      if (f.type != FaultType::kSlip)
        entry["start_s"] = f.start_s;
      if (f.type != FaultType::kSlip && f.type != FaultType::kKidnap) {
        entry["end_s"] = f.end_s;
        entry["frames_in_window"] = f.frames_in_window;
      }
      entry["frames_affected"] = f.frames_affected;
      if (f.type == FaultType::kSlip)
        entry["entries"] = f.entries;
      if (f.type == FaultType::kKidnap) {
        entry["applied"] = f.applied;
        entry["put_down"] = Json{{"x", f.put_down.x_m},
                                 {"y", f.put_down.y_m},
                                 {"yaw_deg", f.put_down.yaw_rad * 180.0 / std::numbers::pi}};
      }
      faults.push_back(entry);
    }
    j["faults"] = faults;
  }
  return j.dump(2) + "\n";
}

void write_metrics_json(const std::filesystem::path& file, const RunMetrics& metrics) {
  write_text(file, metrics_json_text(metrics), "metrics");
}

void write_events_csv(const std::filesystem::path& file, const std::vector<RunEvent>& events) {
  std::ostringstream out;
  out << "t_s,phase,event,frame,key_p,key_n,key_nn,mi_p,mi_n,mi_nn,detail\n";
  for (const RunEvent& e : events) {
    out << cell(e.t_s) << ',' << to_string(e.phase) << ',' << to_string(e.kind) << ','
        << cell(e.frame) << ',' << cell(e.key_p) << ',' << cell(e.key_n) << ',' << cell(e.key_nn)
        << ',' << cell(e.mi_p) << ',' << cell(e.mi_n) << ',' << cell(e.mi_nn) << ','
        << internal::csv_text(e.detail) << '\n';
  }
  write_text(file, out.str(), "events");
}

void write_keyimages_csv(const std::filesystem::path& file,
                         const std::vector<KeyImageRecord>& key_images) {
  std::ostringstream out;
  out << "index,frame,t_s,x_m,y_m,yaw_rad,image\n";
  for (const KeyImageRecord& k : key_images) {
    out << k.index << ',' << k.frame << ',' << cell(k.t_s) << ',' << cell(k.pose.x_m) << ','
        << cell(k.pose.y_m) << ',' << cell(k.pose.yaw_rad) << ',' << internal::csv_text(k.image)
        << '\n';
  }
  write_text(file, out.str(), "key images");
}

void write_localization_csv(const std::filesystem::path& file,
                            const std::vector<LocalizationScore>& scores) {
  std::ostringstream out;
  out << "key_image,mi,role\n";
  for (const LocalizationScore& s : scores) {
    out << s.key_image << ',' << cell(s.mi) << ',' << internal::csv_text(s.role) << '\n';
  }
  write_text(file, out.str(), "localization scores");
}

void write_navigation_csv(const std::filesystem::path& file,
                          const std::vector<NavigationFrame>& frames) {
  std::ostringstream out;
  out << "t_s,frame,state,key_p,key_n,key_nn,mi_n,nmi_n,mi_nn,nmi_nn,step_n_rad,step_nn_rad,v_mps,"
         "omega_radps,distance_m,heading_error_rad,blind_m\n";
  for (const NavigationFrame& f : frames) {
    out << cell(f.t_s) << ',' << f.frame << ',' << internal::csv_text(f.state) << ',' << f.key_p
        << ',' << f.key_n << ',' << f.key_nn << ',' << cell(f.mi_n) << ',' << cell(f.nmi_n) << ','
        << cell(f.mi_nn) << ',' << cell(f.nmi_nn) << ',' << cell(f.step_n_rad) << ','
        << cell(f.step_nn_rad) << ',' << cell(f.v_mps) << ',' << cell(f.omega_radps) << ','
        << cell(f.distance_m) << ',' << cell(f.heading_error_rad) << ',' << cell(f.blind_m) << '\n';
  }
  write_text(file, out.str(), "navigation log");
}

void write_walkers_csv(const std::filesystem::path& file,
                       const std::vector<WalkerSample>& samples) {
  std::ostringstream out;
  out << "t_s,walker,x_m,y_m\n";
  for (const WalkerSample& s : samples) {
    out << cell(s.t_s) << ',' << s.walker << ',' << cell(s.x_m) << ',' << cell(s.y_m) << '\n';
  }
  write_text(file, out.str(), "walker positions");
}

void write_drift_csv(const std::filesystem::path& file, const std::vector<DriftSample>& samples) {
  std::ostringstream out;
  out << "t_s,travelled_m,along_m,lateral_m\n";
  for (const DriftSample& s : samples) {
    out << cell(s.t_s) << ',' << cell(s.travelled_m) << ',' << cell(s.along_m) << ','
        << cell(s.lateral_m) << '\n';
  }
  write_text(file, out.str(), "drift samples");
}

}  // namespace minav::engine
