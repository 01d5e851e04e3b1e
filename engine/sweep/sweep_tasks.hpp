#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/sweep/sweep_spec.hpp"

namespace minav::engine {

/// One task of a sweep: a scenario with the sweep's overrides and a seed, resolved.
struct SweepTask {
  int index = 0;
  std::string id;  ///< Stable, readable, unique: "room__repeat.lighting=0.3__seed=2".
  std::filesystem::path scenario_file;
  std::string scenario;  ///< The scenario's name.
  std::uint64_t seed = 0;
  /// The overrides of the task as (key path, value text): `set`, then the grid's axes, then
  /// `seed` when the sweep gives seeds.
  std::vector<std::pair<std::string, std::string>> overrides;
  std::string resolved_yaml;  ///< The scenario as it runs (resolved_scenario_yaml).
  std::string hash;           ///< content_hash(resolved_yaml).
  bool operator==(const SweepTask&) const = default;
};

/// A prepared sweep: what the report needs of the file, and its tasks.
struct SweepManifest {
  std::string name;
  std::string description;
  std::string sweep_file;              ///< As given.
  std::vector<std::string> set_paths;  ///< Key paths of `set`.
  std::vector<std::string> axes;       ///< Key paths of the grid's axes, then "seed" if seeds.
  std::optional<double> min_success_rate;
  double task_timeout_s = 3600.0;
  std::vector<SweepTask> tasks;
  bool operator==(const SweepManifest&) const = default;
};

/// A 64-bit FNV-1a hash of `text` as 16 hexadecimal digits (change detection, not security).
[[nodiscard]] std::string content_hash(std::string_view text);

/// The id of a task from its scenario's name and its (key path, value) pairs: the parts joined
/// by "__", characters outside [A-Za-z0-9._=+-] as '_'; an id that had to change that way or is
/// longer than 100 characters is cut and ends in "__" and the hash of the full text, so that ids
/// stay distinct.
[[nodiscard]] std::string task_id(const std::string& scenario,
                                  const std::vector<std::pair<std::string, std::string>>& parts);

/// Expands a sweep into its tasks: scenarios x grid (first axis slowest) x seeds, each scenario
/// loaded with its overrides and checked as a run would check it (its world file exists). Throws
/// minav::InputError on the first task that does not load, naming the sweep's line of the value
/// at fault where it is one of the sweep's, and the task.
[[nodiscard]] SweepManifest expand_sweep(const SweepSpec& spec);

/// The files of a sweep folder.
struct SweepPaths {
  std::filesystem::path dir;
  [[nodiscard]] std::filesystem::path manifest() const { return dir / "sweep.json"; }
  [[nodiscard]] std::filesystem::path task_file(const std::string& id) const {
    return dir / "tasks" / (id + ".yaml");
  }
  [[nodiscard]] std::filesystem::path run_dir(const std::string& id) const {
    return dir / "runs" / id;
  }
  [[nodiscard]] std::filesystem::path result(const std::string& id) const {
    return dir / "results" / (id + ".json");
  }
  [[nodiscard]] std::filesystem::path log(const std::string& id) const {
    return dir / "logs" / (id + ".log");
  }
};

/// The whole content of a file, or "" when it cannot be read (a result not written yet).
[[nodiscard]] std::string file_text_or_empty(const std::filesystem::path& file);

/// Writes `text` to `file` atomically: a temporary name in the same folder, then a rename, so
/// that a reader (or a task on another node) sees the old file or the whole new one. Throws
/// minav::InputError naming the file.
void write_file_atomically(const std::filesystem::path& file, std::string_view text);

/// Writes sweep.json and tasks/<id>.yaml (only those whose content changed).
void write_sweep_manifest(const SweepPaths& paths, const SweepManifest& manifest);

/// Reads sweep.json of a prepared sweep folder (and each task's resolved scenario). Throws
/// minav::InputError naming the file when it is missing or not a manifest.
[[nodiscard]] SweepManifest read_sweep_manifest(const SweepPaths& paths);

}  // namespace minav::engine
