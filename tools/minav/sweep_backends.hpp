#pragma once

#include <string>
#include <vector>

#include "engine/sweep/sweep_spec.hpp"
#include "engine/sweep/sweep_tasks.hpp"
#include "tools/minav/sweep_supervisor.hpp"

namespace minav::cli {

/// What the local backend needs besides the tasks.
struct LocalSweepOptions {
  int jobs = 1;          ///< Worker processes at once.
  bool resume = false;   ///< Skip tasks that are complete (engine::task_is_complete).
  bool progress = true;  ///< A progress line on a terminal (one line per task elsewhere).
  TaskRunOptions run;
};

/// Runs the tasks of a prepared sweep folder on this machine, `jobs` at a time. Returns false
/// when a stop was requested (Ctrl-C) before every task ran.
bool run_local_sweep(const engine::SweepPaths& paths, const engine::SweepManifest& manifest,
                     const LocalSweepOptions& options);

/// What the Slurm backend needs.
struct SlurmSweepOptions {
  engine::SweepSlurmOptions slurm;  ///< From the sweep file, with the command line's on top.
  bool wait = false;                ///< Wait for the arrays to finish, then merge.
  std::string minav;                ///< The executable the array tasks run.
};

/// Submits a prepared sweep folder as Slurm job arrays (split at the cluster's MaxArraySize),
/// each array task running `minav sweep task DIR INDEX`. Returns the job ids. With `wait`,
/// returns after they left the queue. Throws minav::InputError when sbatch refuses.
std::vector<std::string> submit_slurm_sweep(const engine::SweepPaths& paths,
                                            const engine::SweepManifest& manifest,
                                            const SlurmSweepOptions& options);

/// The largest array index Slurm takes plus one (`scontrol show config`'s MaxArraySize), 1001
/// when it cannot be read.
[[nodiscard]] int slurm_max_array_size();

/// Splits `count` tasks into arrays of at most `max_size`: (first index, size) pairs.
[[nodiscard]] std::vector<std::pair<int, int>> array_chunks(int count, int max_size);

}  // namespace minav::cli
