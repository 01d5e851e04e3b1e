// A sweep folder's results merged: task results, metrics, the summary files.
#include "engine/sweep/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "engine/scenario/scenario_schema.hpp"

namespace minav::engine {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

double median(std::vector<double> values) {
  if (values.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

Json number_or_null(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

}  // namespace

const char* to_string(TaskStatus status) {
  switch (status) {
    case TaskStatus::kPassed:
      return "passed";
    case TaskStatus::kFailed:
      return "failed";
    case TaskStatus::kCrashed:
      return "crashed";
    case TaskStatus::kTimeout:
      return "timeout";
    case TaskStatus::kError:
      return "error";
    case TaskStatus::kPending:
      break;
  }
  return "pending";
}

TaskStatus task_status_from(const std::string& text) {
  for (const TaskStatus s : {TaskStatus::kPassed, TaskStatus::kFailed, TaskStatus::kCrashed,
                             TaskStatus::kTimeout, TaskStatus::kError}) {
    if (text == to_string(s))
      return s;
  }
  return TaskStatus::kPending;
}

std::string task_result_json(const TaskResult& r) {
  const Json j{{"id", r.id},         {"status", to_string(r.status)}, {"exit_code", r.exit_code},
               {"signal", r.signal}, {"wall_time_s", r.wall_time_s},  {"cpu_time_s", r.cpu_time_s},
               {"hash", r.hash},     {"stderr_tail", r.stderr_tail}};
  return j.dump(2) + "\n";
}

std::optional<TaskResult> read_task_result(const fs::path& file) {
  const std::string text = file_text_or_empty(file);
  if (text.empty())
    return std::nullopt;
  try {
    const Json j = Json::parse(text);
    TaskResult r;
    r.id = j.at("id").get<std::string>();
    r.status = task_status_from(j.at("status").get<std::string>());
    r.exit_code = j.at("exit_code").get<int>();
    r.signal = j.at("signal").get<int>();
    r.wall_time_s = j.at("wall_time_s").get<double>();
    r.cpu_time_s = j.at("cpu_time_s").get<double>();
    r.hash = j.at("hash").get<std::string>();
    r.stderr_tail = j.at("stderr_tail").get<std::string>();
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

bool task_is_complete(const SweepPaths& paths, const SweepTask& task) {
  const std::optional<TaskResult> r = read_task_result(paths.result(task.id));
  if (!r || r->hash != task.hash ||
      (r->status != TaskStatus::kPassed && r->status != TaskStatus::kFailed))
    return false;
  const fs::path run = paths.run_dir(task.id);
  std::error_code ec;
  if (!fs::is_regular_file(run / "metrics.json", ec))
    return false;
  return content_hash(file_text_or_empty(run / "scenario.resolved.yaml")) == task.hash;
}

Interval wilson_interval(int successes, int trials, double z) {
  if (trials <= 0)
    return {0.0, 1.0};
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::vector<std::string> report_axes(const SweepSummary& summary) {
  std::vector<std::string> axes{"scenario"};
  axes.insert(axes.end(), summary.manifest.axes.begin(), summary.manifest.axes.end());
  return axes;
}

std::string axis_value(const SummaryRow& row, const std::string& axis) {
  if (axis == "scenario")
    return row.task.scenario;
  for (const auto& [p, v] : row.task.overrides) {
    if (p == axis)
      return v;
  }
  if (axis == "seed")
    return std::to_string(row.task.seed);
  return "";
}

std::vector<AxisGroup> axis_groups(const SweepSummary& summary, const std::string& axis) {
  std::vector<AxisGroup> groups;
  std::vector<std::vector<double>> drifts;
  for (const SummaryRow& row : summary.rows) {
    const std::string v = axis_value(row, axis);
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const AxisGroup& g) { return g.value == v; });
    if (it == groups.end()) {
      groups.push_back(AxisGroup{v, "", 0, 0, 0.0});
      drifts.emplace_back();
      it = groups.end() - 1;
    }
    const std::size_t i = static_cast<std::size_t>(it - groups.begin());
    ++it->tasks;
    it->passed += row.passed ? 1 : 0;
    if (row.have_metrics)
      drifts[i].push_back(row.drift_max_m);
  }
  for (std::size_t i = 0; i < groups.size(); ++i)
    groups[i].median_max_m = median(drifts[i]);
  return groups;
}

std::vector<AxisGroup> pair_groups(const SweepSummary& summary, const std::string& a,
                                   const std::string& b) {
  std::vector<AxisGroup> groups;
  for (const AxisGroup& ga : axis_groups(summary, a)) {
    for (const AxisGroup& gb : axis_groups(summary, b)) {
      AxisGroup g{ga.value, gb.value, 0, 0, 0.0};
      std::vector<double> drifts;
      for (const SummaryRow& row : summary.rows) {
        if (axis_value(row, a) != ga.value || axis_value(row, b) != gb.value)
          continue;
        ++g.tasks;
        g.passed += row.passed ? 1 : 0;
        if (row.have_metrics)
          drifts.push_back(row.drift_max_m);
      }
      g.median_max_m = median(drifts);
      groups.push_back(g);
    }
  }
  return groups;
}

SweepSummary summarize_sweep(const SweepPaths& paths) {
  SweepSummary s;
  s.manifest = read_sweep_manifest(paths);
  for (const SweepTask& task : s.manifest.tasks) {
    SummaryRow row;
    row.task = task;
    if (std::optional<TaskResult> r = read_task_result(paths.result(task.id));
        r && r->hash == task.hash)
      row.result = *r;
    row.result.id = task.id;
    const bool completed =
        row.result.status == TaskStatus::kPassed || row.result.status == TaskStatus::kFailed;
    if (completed) {
      try {
        const Json m = Json::parse(file_text_or_empty(paths.run_dir(task.id) / "metrics.json"));
        row.have_metrics = true;
        row.passed = m.at("passed").get<bool>();
        row.end_reason = m.at("end_reason").get<std::string>();
        const Json& d = m.at("lateral_drift_m");
        row.drift_max_m = d.at("max").get<double>();
        row.drift_rms_m = d.at("rms").get<double>();
        row.drift_final_m = d.at("final").get<double>();
        row.key_images = m.at("key_images").get<int>();
        row.collisions = m.at("collisions").get<int>();
        row.lost_frames = m.at("lost_frames").get<int>();
        row.run_wall_time_s = m.at("wall_time_s").get<double>();
        row.run_cpu_time_s = m.at("cpu_time_s").get<double>();
        row.failures = m.at("failures").get<std::vector<std::string>>();
      } catch (const nlohmann::json::exception&) {
        // A completed run without readable metrics did not complete after all.
        row.have_metrics = false;
        row.passed = false;
        row.result.status = TaskStatus::kError;
        row.result.stderr_tail += "\n(metrics.json of the run is missing or unreadable)";
      }
      // The run's own verdict and its exit code agree; if not, the metrics decide.
      if (row.have_metrics)
        row.result.status = row.passed ? TaskStatus::kPassed : TaskStatus::kFailed;
    }
    if (!row.have_metrics)
      row.end_reason = to_string(row.result.status);
    std::error_code ec;
    row.have_trajectory_plot = fs::is_regular_file(paths.run_dir(task.id) / "trajectory.png", ec);
    switch (row.result.status) {
      case TaskStatus::kPassed:
        ++s.passed;
        break;
      case TaskStatus::kFailed:
        ++s.failed;
        break;
      case TaskStatus::kCrashed:
        ++s.crashed;
        break;
      case TaskStatus::kTimeout:
        ++s.timeout;
        break;
      case TaskStatus::kError:
        ++s.error;
        break;
      case TaskStatus::kPending:
        ++s.pending;
        break;
    }
    s.rows.push_back(std::move(row));
  }
  const int n = static_cast<int>(s.rows.size());
  s.success_rate = n > 0 ? static_cast<double>(s.passed) / n : 0.0;
  s.interval = wilson_interval(s.passed, n);
  s.pass_holds =
      s.manifest.min_success_rate ? s.success_rate >= *s.manifest.min_success_rate : s.passed == n;
  if (s.crashed + s.timeout + s.error + s.pending > 0)
    s.exit_code = 3;
  else
    s.exit_code = s.pass_holds ? 0 : 1;
  return s;
}

std::string summary_csv(const SweepSummary& s) {
  std::ostringstream out;
  out << "id,scenario,seed";
  for (const std::string& p : s.manifest.set_paths)
    out << "," << internal::csv_text(p);
  for (const std::string& a : s.manifest.axes) {
    if (a != "seed")
      out << "," << internal::csv_text(a);
  }
  out << ",status,passed,end_reason,drift_max_m,drift_rms_m,drift_final_m,key_images,collisions,"
         "lost_frames,wall_time_s,cpu_time_s,run_wall_time_s,exit_code,signal\n";
  for (const SummaryRow& r : s.rows) {
    out << internal::csv_text(r.task.id) << "," << internal::csv_text(r.task.scenario) << ","
        << r.task.seed;
    for (const std::string& p : s.manifest.set_paths)
      out << "," << internal::csv_text(axis_value(r, p));
    for (const std::string& a : s.manifest.axes) {
      if (a != "seed")
        out << "," << internal::csv_text(axis_value(r, a));
    }
    out << "," << to_string(r.result.status) << "," << (r.passed ? "true" : "false") << ","
        << internal::csv_text(r.end_reason) << ",";
    if (r.have_metrics) {
      out << internal::csv_number(r.drift_max_m) << "," << internal::csv_number(r.drift_rms_m)
          << "," << internal::csv_number(r.drift_final_m) << "," << r.key_images << ","
          << r.collisions << "," << r.lost_frames << ",";
    } else {
      out << ",,,,,,";
    }
    const bool ran = r.result.status != TaskStatus::kPending;
    out << (ran ? internal::csv_number(r.result.wall_time_s) : "") << ","
        << (ran ? internal::csv_number(r.result.cpu_time_s) : "") << ","
        << (r.have_metrics ? internal::csv_number(r.run_wall_time_s) : "") << ","
        << (ran && r.result.exit_code >= 0 ? std::to_string(r.result.exit_code) : "") << ","
        << (r.result.signal != 0 ? std::to_string(r.result.signal) : "") << "\n";
  }
  return out.str();
}

std::string summary_json(const SweepSummary& s) {
  Json j;
  j["name"] = s.manifest.name;
  j["tasks"] = s.rows.size();
  j["counts"] = Json{{"passed", s.passed},   {"failed", s.failed}, {"crashed", s.crashed},
                     {"timeout", s.timeout}, {"error", s.error},   {"pending", s.pending}};
  j["success_rate"] = s.success_rate;
  j["success_rate_95"] = Json::array({s.interval.low, s.interval.high});
  j["min_success_rate"] =
      s.manifest.min_success_rate ? Json(*s.manifest.min_success_rate) : Json(nullptr);
  j["pass"] = s.pass_holds;
  j["exit_code"] = s.exit_code;
  Json axes = Json::object();
  for (const std::string& axis : report_axes(s)) {
    Json groups = Json::array();
    for (const AxisGroup& g : axis_groups(s, axis)) {
      groups.push_back(Json{{"value", g.value},
                            {"tasks", g.tasks},
                            {"passed", g.passed},
                            {"success_rate", g.tasks > 0 ? double(g.passed) / g.tasks : 0.0},
                            {"median_drift_max_m", number_or_null(g.median_max_m)}});
    }
    axes[axis] = groups;
  }
  j["by_axis"] = axes;
  Json rows = Json::array();
  for (const SummaryRow& r : s.rows) {
    Json overrides = Json::object();
    for (const auto& [p, v] : r.task.overrides)
      overrides[p] = v;
    Json row{
        {"id", r.task.id},           {"scenario", r.task.scenario},          {"seed", r.task.seed},
        {"overrides", overrides},    {"status", to_string(r.result.status)}, {"passed", r.passed},
        {"end_reason", r.end_reason}};
    if (r.have_metrics) {
      row["lateral_drift_m"] =
          Json{{"max", r.drift_max_m}, {"rms", r.drift_rms_m}, {"final", r.drift_final_m}};
      row["key_images"] = r.key_images;
      row["collisions"] = r.collisions;
      row["lost_frames"] = r.lost_frames;
      row["run_wall_time_s"] = r.run_wall_time_s;
      row["failures"] = r.failures;
    }
    if (r.result.status != TaskStatus::kPending) {
      row["wall_time_s"] = r.result.wall_time_s;
      row["cpu_time_s"] = r.result.cpu_time_s;
      row["exit_code"] = r.result.exit_code;
      row["signal"] = r.result.signal;
    }
    if (!r.have_metrics && !r.result.stderr_tail.empty())
      row["stderr_tail"] = r.result.stderr_tail;
    row["run_dir"] = "runs/" + r.task.id;
    rows.push_back(row);
  }
  j["rows"] = rows;
  return j.dump(2) + "\n";
}

void write_sweep_report(const SweepPaths& paths, const SweepSummary& summary) {
  write_file_atomically(paths.dir / "summary.csv", summary_csv(summary));
  write_file_atomically(paths.dir / "summary.json", summary_json(summary));
  write_file_atomically(paths.dir / "report.md", report_markdown(summary));
  write_file_atomically(paths.dir / "report.html", report_html(summary));
}

}  // namespace minav::engine
