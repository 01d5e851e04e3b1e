#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scenario/scenario.hpp"

namespace minav::engine {

/// One command-line override `--set key.path=value`: a dotted key path (list items by index,
/// e.g. `repeat.walkers.0.speed_mps`) and a YAML value (`0.1`, `true`, `[[0, 0], [1, 0]]`).
struct ScenarioOverride {
  std::string path;
  std::string value;
  /// Where the override was given, for messages (e.g. "sweeps/s.yaml:7:3"); empty: `--set
  /// key.path`.
  std::string source;
  /// Where relative paths in the value start; empty: the working directory.
  std::filesystem::path base_dir;
  bool operator==(const ScenarioOverride&) const = default;
};

/// Splits "key.path=value" at the first '='. Throws minav::InputError naming `--set TEXT` when
/// there is no '=' or the key path is empty.
[[nodiscard]] ScenarioOverride parse_override(std::string_view text);

/// Loads a scenario: defaults, then the file, then the overrides in order. Strict: an unknown
/// key, a duplicate key, a wrong type, a missing required field or an out-of-range value throws
/// minav::InputError naming `file:line:column`, the key path and what was expected; errors of an
/// override name `--set key.path` instead. Relative paths in the file are relative to the file's
/// folder, relative paths in overrides to the working directory; both come out absolute. The
/// world file is not opened (see check_scenario_files).
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& file,
                                     const std::vector<ScenarioOverride>& overrides = {});

/// Like load_scenario, from text: `source` names the text in messages (usually the file path)
/// and `base_dir` is where relative paths start.
[[nodiscard]] Scenario parse_scenario(std::string_view yaml_text, const std::string& source,
                                      const std::filesystem::path& base_dir,
                                      const std::vector<ScenarioOverride>& overrides = {});

/// Checks what a run needs from the file system (the world file exists and is a regular file).
/// Throws minav::InputError naming the scenario and the missing file. Called when a run starts,
/// not when parsing, so that scenarios can be validated before their world exists.
void check_scenario_files(const Scenario& scenario);

/// The resolved scenario as YAML: every field with the value used, paths absolute, numbers with
/// the shortest text that reads back to the same double. parse_scenario of it gives an equal
/// Scenario.
[[nodiscard]] std::string resolved_scenario_yaml(const Scenario& scenario);

/// Writes resolved_scenario_yaml to a file (e.g. RUN_DIR/scenario.resolved.yaml). Throws
/// minav::InputError naming the file when it cannot be written.
void write_resolved_scenario(const std::filesystem::path& file, const Scenario& scenario);

/// One row of the field reference: dotted path (`[]` for list items), type with its range,
/// default value and meaning.
struct ScenarioFieldDoc {
  std::string path;
  std::string type;
  std::string default_value;
  std::string meaning;
};

/// Every field a scenario file can hold, in file order, from the same description the loader
/// uses (so the reference cannot drift from the code).
[[nodiscard]] std::vector<ScenarioFieldDoc> scenario_fields();

/// scenario_fields() as a Markdown table (field | type | default | meaning).
[[nodiscard]] std::string scenario_fields_markdown();

}  // namespace minav::engine
