#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace minav::engine {

/// One override of a sweep (`set:` or one value of a `grid:` axis): a scenario key path as for
/// `--set`, its value as YAML text, and where the value stands in the sweep file.
struct SweepOverride {
  std::string path;
  std::string value;
  std::string where;  ///< "file:line:column" of the value.
  bool operator==(const SweepOverride&) const = default;
};

/// One axis of a sweep's grid: a key path and the values it takes, in file order.
struct SweepAxis {
  std::string path;
  std::vector<SweepOverride> values;
  bool operator==(const SweepAxis&) const = default;
};

/// Options of the Slurm backend a sweep file may give (the command line takes precedence).
struct SweepSlurmOptions {
  std::string partition;                ///< sbatch --partition; empty: the cluster's default.
  std::string time_limit;               ///< sbatch --time per task (e.g. "00:30:00"); empty: none.
  int cpus_per_task = 2;                ///< sbatch --cpus-per-task (a run uses two threads).
  int max_parallel = 0;                 ///< The array's %M: tasks at once; 0: no limit.
  std::vector<std::string> extra_args;  ///< More sbatch options, passed as they are.
  bool operator==(const SweepSlurmOptions&) const = default;
};

/// A sweep file: which scenarios to run, with which seeds and overrides (a fixed set and a
/// cartesian grid), and the sweep's own verdict.
struct SweepSpec {
  std::string name;                              ///< Required; [A-Za-z0-9_-]+, names the folder.
  std::string description;                       ///< Free text.
  std::filesystem::path file;                    ///< The sweep file as given.
  std::vector<std::filesystem::path> scenarios;  ///< Absolute, globs expanded, in file order.
  std::vector<std::uint64_t> seeds;              ///< Empty: each scenario's own seed.
  std::vector<SweepOverride> set;                ///< Overrides for every task, in file order.
  std::vector<SweepAxis> grid;                   ///< Axes in file order.
  std::optional<double> min_success_rate;        ///< pass.min_success_rate, in [0, 1].
  double task_timeout_s = 3600.0;                ///< Wall-clock limit of one task.
  SweepSlurmOptions slurm;
  bool operator==(const SweepSpec&) const = default;
};

/// Loads a sweep file strictly: an unknown key, a duplicate key, a wrong type, a missing field,
/// a pattern that matches no file or a key path given twice throws minav::InputError naming
/// `file:line:column`, the key path and what was expected. Scenario paths and globs are relative
/// to the sweep file's folder. The scenarios themselves are not loaded (see expand_sweep).
[[nodiscard]] SweepSpec load_sweep(const std::filesystem::path& file);

/// The same from text; `source` names it in messages and `base_dir` is where paths start.
[[nodiscard]] SweepSpec parse_sweep(const std::string& text, const std::string& source,
                                    const std::filesystem::path& base_dir);

}  // namespace minav::engine
