#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/sweep/sweep_tasks.hpp"

namespace minav::engine {

/// How a task ended, as its supervisor saw it. `passed` and `failed` are runs that completed
/// (exit 0 or 1 of `minav run`); the others did not.
enum class TaskStatus {
  kPassed,
  kFailed,
  kCrashed,  ///< Killed by a signal, or exit 3 (an internal error).
  kTimeout,  ///< Still running at the sweep's task_timeout_s; killed.
  kError,    ///< Exit 2 or another code: the run refused its input or its folder.
  kPending,  ///< No result yet (not run, still running, or its supervisor was killed).
};
[[nodiscard]] const char* to_string(TaskStatus status);
/// The status named `text`; kPending for an unknown name.
[[nodiscard]] TaskStatus task_status_from(const std::string& text);

/// results/<id>.json: what the supervisor of one task recorded.
struct TaskResult {
  std::string id;
  TaskStatus status = TaskStatus::kPending;
  int exit_code = -1;        ///< The run's exit code; -1 when a signal ended it.
  int signal = 0;            ///< The signal that ended it, 0 when none.
  double wall_time_s = 0.0;  ///< From starting the run to its end, plots included.
  double cpu_time_s = 0.0;   ///< CPU time of the run's processes (children's rusage).
  std::string hash;          ///< The task's content hash when it ran.
  std::string stderr_tail;   ///< The last lines the run wrote on stderr.
  bool operator==(const TaskResult&) const = default;
};
[[nodiscard]] std::string task_result_json(const TaskResult& result);
/// Reads a result file; nullopt when it is missing or not a result (a half-written file cannot
/// be seen: results are written atomically).
[[nodiscard]] std::optional<TaskResult> read_task_result(const std::filesystem::path& file);

/// Whether a task's earlier result can stand for this run of the sweep (--resume): a result that
/// completed (passed or failed) for the same content hash, with the run's metrics.json and a
/// scenario.resolved.yaml of that hash in its folder.
[[nodiscard]] bool task_is_complete(const SweepPaths& paths, const SweepTask& task);

/// One row of summary.csv: the task, how it ended, and what its metrics.json says.
struct SummaryRow {
  SweepTask task;
  TaskResult result;
  bool have_metrics = false;
  bool passed = false;
  std::string end_reason;
  double drift_max_m = 0.0;
  double drift_rms_m = 0.0;
  double drift_final_m = 0.0;
  int key_images = 0;
  int collisions = 0;
  int lost_frames = 0;
  double run_wall_time_s = 0.0;  ///< metrics.json's wall_time_s (the plots excepted).
  double run_cpu_time_s = 0.0;   ///< metrics.json's cpu_time_s.
  std::vector<std::string> failures;
  bool have_trajectory_plot = false;  ///< runs/<id>/trajectory.png exists.
};

/// A 95 % Wilson score interval of a success rate k / n ({0, 1} when n is 0).
struct Interval {
  double low = 0.0;
  double high = 1.0;
};
[[nodiscard]] Interval wilson_interval(int successes, int trials, double z = 1.959963984540054);

/// The merged results of a sweep folder.
struct SweepSummary {
  SweepManifest manifest;
  std::vector<SummaryRow> rows;
  int passed = 0, failed = 0, crashed = 0, timeout = 0, error = 0, pending = 0;
  double success_rate = 0.0;  ///< passed / tasks (0 when there are none).
  Interval interval;
  bool pass_holds = false;  ///< min_success_rate met, or every task passed when there is none.
  /// The sweep's exit code: 3 when a task did not complete (crashed, timed out, refused, or has
  /// no result), else 1 when a task failed without a rule or the rule fails, else 0.
  int exit_code = 0;
};

/// The axes a report breaks the results down by: "scenario", then the grid's (and "seed" when
/// the sweep gives seeds).
[[nodiscard]] std::vector<std::string> report_axes(const SweepSummary& summary);
/// A row's value on one of report_axes.
[[nodiscard]] std::string axis_value(const SummaryRow& row, const std::string& axis);

/// The tasks that have one value on an axis (or one pair of values on two).
struct AxisGroup {
  std::string value;  ///< "a" or, for a pair, "a" and `second`.
  std::string second;
  int tasks = 0;
  int passed = 0;
  double median_max_m = 0.0;  ///< Median max drift of the runs that have metrics; NaN: none.
};
/// The groups of `axis`, values in the order they first appear.
[[nodiscard]] std::vector<AxisGroup> axis_groups(const SweepSummary& summary,
                                                 const std::string& axis);
/// The groups of a pair of axes, every pair of values (row-major by `a`'s values).
[[nodiscard]] std::vector<AxisGroup> pair_groups(const SweepSummary& summary, const std::string& a,
                                                 const std::string& b);

/// Reads the manifest, every task's result and metrics.json.
[[nodiscard]] SweepSummary summarize_sweep(const SweepPaths& paths);

/// Writes summary.csv, summary.json, report.md and report.html in the sweep folder, each
/// atomically.
void write_sweep_report(const SweepPaths& paths, const SweepSummary& summary);

/// The report's parts, for tests and for the README.
[[nodiscard]] std::string summary_csv(const SweepSummary& summary);
[[nodiscard]] std::string summary_json(const SweepSummary& summary);
[[nodiscard]] std::string report_markdown(const SweepSummary& summary);
[[nodiscard]] std::string report_html(const SweepSummary& summary);

}  // namespace minav::engine
