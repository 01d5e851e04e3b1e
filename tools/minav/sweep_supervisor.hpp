#pragma once

#include <atomic>
#include <string>

#include "engine/sweep/sweep_report.hpp"

namespace minav::cli {

/// How the supervisor runs a task.
struct TaskRunOptions {
  std::string minav;       ///< The executable that runs each task (`minav run ...`).
  bool plots = true;       ///< Draw each run's plots.
  double timeout_s = 0.0;  ///< Wall-clock limit of one task; 0: none.
};

/// Set by the SIGINT and SIGTERM handlers of a sweep: the supervisors stop their runs.
[[nodiscard]] bool stop_requested();
/// Installs those handlers (the sweep's process only).
void install_stop_handlers();

/// Runs one task of a sweep as a child process `minav run TASK.yaml --out runs/<id>` in a
/// process group of its own, its stdout and stderr in logs/<id>.log, kills the group when it
/// runs past the timeout, and writes results/<id>.json atomically. When a stop is requested it
/// ends the run and writes no result (the task stays pending). Returns what it wrote, or a
/// pending result when stopped.
engine::TaskResult supervise_task(const engine::SweepPaths& paths, const engine::SweepTask& task,
                                  const TaskRunOptions& options);

/// The path of the running executable (/proc/self/exe), for running tasks with the same build.
[[nodiscard]] std::string this_executable();

}  // namespace minav::cli
