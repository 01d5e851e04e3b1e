// A sweep's tasks: expansion, ids, and the manifest of a sweep folder.
#include "engine/sweep/sweep_tasks.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <system_error>

#include "core/error.hpp"
#include "engine/scenario/scenario_io.hpp"

namespace minav::engine {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

bool id_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '=' || c == '+' || c == '-';
}

// The names the ids give the axes: their key paths, or, when an id would be longer than
// `max_length` with them, the shortest ends of the paths that tell the axes apart
// ("lateral_m" for repeat.start_offset.lateral_m).
std::vector<std::string> axis_names(const std::vector<std::string>& paths, std::size_t longest_id,
                                    std::size_t max_length) {
  if (longest_id <= max_length)
    return paths;
  std::vector<std::string> names;
  for (const std::string& path : paths) {
    std::string name = path;
    for (std::size_t dot = path.rfind('.'); dot != std::string::npos;
         dot = dot == 0 ? std::string::npos : path.rfind('.', dot - 1)) {
      const std::string suffix = path.substr(dot + 1);
      const bool unique = std::count_if(paths.begin(), paths.end(), [&](const std::string& p) {
                            return p == suffix || p.ends_with("." + suffix);
                          }) == 1;
      if (unique) {
        name = suffix;
        break;
      }
    }
    names.push_back(name);
  }
  return names;
}

}  // namespace

std::string file_text_or_empty(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    return {};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string content_hash(std::string_view text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::string task_id(const std::string& scenario,
                    const std::vector<std::pair<std::string, std::string>>& parts) {
  std::string full = scenario;
  for (const auto& [path, value] : parts)
    full += "__" + path + "=" + value;
  std::string id;
  bool changed = false;
  for (const char c : full) {
    const bool ok = id_char(c);
    changed = changed || !ok;
    id += ok ? c : '_';
  }
  constexpr std::size_t kMaxLength = 100;
  if (changed || id.size() > kMaxLength) {
    const std::string hash = content_hash(full).substr(0, 8);
    if (id.size() > kMaxLength - 10)
      id.resize(kMaxLength - 10);
    id += "__" + hash;
  }
  return id;
}

SweepManifest expand_sweep(const SweepSpec& spec) {
  SweepManifest manifest;
  manifest.name = spec.name;
  manifest.description = spec.description;
  manifest.sweep_file = spec.file.string();
  for (const SweepOverride& o : spec.set)
    manifest.set_paths.push_back(o.path);
  for (const SweepAxis& axis : spec.grid)
    manifest.axes.push_back(axis.path);
  if (!spec.seeds.empty())
    manifest.axes.emplace_back("seed");
  manifest.min_success_rate = spec.min_success_rate;
  manifest.task_timeout_s = spec.task_timeout_s;

  std::error_code ec;
  fs::path base = spec.file.parent_path();
  base = fs::absolute(base.empty() ? fs::path(".") : base, ec);
  const auto as_override = [&](const SweepOverride& o) {
    return ScenarioOverride{o.path, o.value, o.where, base};
  };
  // The grid's combinations, first axis slowest.
  std::size_t combinations = 1;
  for (const SweepAxis& axis : spec.grid)
    combinations *= axis.values.size();
  constexpr std::size_t kMaxTasks = 1000000;
  const std::size_t seeds = std::max<std::size_t>(1, spec.seeds.size());
  if (combinations * seeds * spec.scenarios.size() > kMaxTasks) {
    throw InputError(where_what(spec.file.string(), "the sweep has more than " +
                                                        std::to_string(kMaxTasks) +
                                                        " tasks (expected a smaller grid)"));
  }
  std::vector<std::vector<std::pair<std::string, std::string>>> id_parts_of;
  std::map<std::string, fs::path> names;
  for (const fs::path& file : spec.scenarios) {
    for (std::size_t c = 0; c < combinations; ++c) {
      std::vector<ScenarioOverride> overrides;
      std::vector<std::pair<std::string, std::string>> shown;
      std::vector<std::pair<std::string, std::string>> id_parts;
      for (const SweepOverride& o : spec.set) {
        overrides.push_back(as_override(o));
        shown.emplace_back(o.path, o.value);
      }
      std::size_t rest = c;
      std::vector<std::size_t> picks(spec.grid.size());
      for (std::size_t a = spec.grid.size(); a-- > 0;) {
        picks[a] = rest % spec.grid[a].values.size();
        rest /= spec.grid[a].values.size();
      }
      for (std::size_t a = 0; a < spec.grid.size(); ++a) {
        const SweepOverride& o = spec.grid[a].values[picks[a]];
        overrides.push_back(as_override(o));
        shown.emplace_back(o.path, o.value);
        id_parts.emplace_back(o.path, o.value);
      }
      for (std::size_t s = 0; s < seeds; ++s) {
        std::vector<ScenarioOverride> task_overrides = overrides;
        std::vector<std::pair<std::string, std::string>> task_shown = shown;
        std::vector<std::pair<std::string, std::string>> task_parts = id_parts;
        if (!spec.seeds.empty()) {
          const std::string seed = std::to_string(spec.seeds[s]);
          task_overrides.push_back({"seed", seed, spec.file.string() + " (seeds)", base});
          task_shown.emplace_back("seed", seed);
          task_parts.emplace_back("seed", seed);
        }
        std::string described = file.string();
        for (const auto& [p, v] : task_shown)
          described += ", " + p + "=" + v;
        Scenario scenario;
        try {
          scenario = load_scenario(file, task_overrides);
          check_scenario_files(scenario);
        } catch (const InputError& e) {
          throw InputError(std::string(e.what()) + " (in the sweep's task " + described + ")");
        }
        if (const auto it = names.find(scenario.name); it != names.end() && it->second != file) {
          throw InputError(where_what(
              file.string(), "the scenario's name '" + scenario.name + "' is also that of " +
                                 it->second.string() +
                                 " (expected scenarios of distinct names in a sweep: task ids "
                                 "start with the name)"));
        }
        names.emplace(scenario.name, file);
        SweepTask task;
        task.index = static_cast<int>(manifest.tasks.size());
        id_parts_of.push_back(task_parts);
        task.scenario_file = file;
        task.scenario = scenario.name;
        task.seed = scenario.seed;
        task.overrides = task_shown;
        task.resolved_yaml = resolved_scenario_yaml(scenario);
        task.hash = content_hash(task.resolved_yaml);
        manifest.tasks.push_back(std::move(task));
      }
    }
  }
  // Ids: the key paths when every id fits, their shortest distinct ends otherwise.
  constexpr std::size_t kReadableLength = 100;
  std::size_t longest = 0;
  for (std::size_t t = 0; t < manifest.tasks.size(); ++t) {
    std::size_t length = manifest.tasks[t].scenario.size();
    for (const auto& [path, value] : id_parts_of[t])
      length += 3 + path.size() + value.size();
    longest = std::max(longest, length);
  }
  const std::vector<std::string> shown_names = axis_names(manifest.axes, longest, kReadableLength);
  std::set<std::string> ids;
  for (std::size_t t = 0; t < manifest.tasks.size(); ++t) {
    std::vector<std::pair<std::string, std::string>> parts = id_parts_of[t];
    for (std::size_t a = 0; a < parts.size() && a < shown_names.size(); ++a)
      parts[a].first = shown_names[a];
    SweepTask& task = manifest.tasks[t];
    task.id = task_id(task.scenario, parts);
    if (!ids.insert(task.id).second)
      throw InputError(where_what(
          spec.file.string(), "two tasks have the id '" + task.id + "' (expected distinct tasks)"));
  }
  return manifest;
}

void write_file_atomically(const fs::path& file, std::string_view text) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  std::string name = ".";
  name += file.filename().string();
  name += ".tmp";
  name += std::to_string(getpid());
  const fs::path temporary = file.parent_path() / name;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      const int why = errno;
      fs::remove(temporary, ec);
      throw InputError(where_what(
          file.string(),
          std::string("cannot write (") + (why != 0 ? std::strerror(why) : "error") + ")"));
    }
  }
  fs::rename(temporary, file, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw InputError(where_what(file.string(), "cannot write (" + ec.message() + ")"));
  }
}

void write_sweep_manifest(const SweepPaths& paths, const SweepManifest& manifest) {
  Json j;
  j["name"] = manifest.name;
  j["description"] = manifest.description;
  j["sweep_file"] = manifest.sweep_file;
  j["set"] = manifest.set_paths;
  j["axes"] = manifest.axes;
  j["min_success_rate"] =
      manifest.min_success_rate ? Json(*manifest.min_success_rate) : Json(nullptr);
  j["task_timeout_s"] = manifest.task_timeout_s;
  Json tasks = Json::array();
  for (const SweepTask& t : manifest.tasks) {
    Json overrides = Json::array();
    for (const auto& [p, v] : t.overrides)
      overrides.push_back(Json::array({p, v}));
    tasks.push_back(Json{{"index", t.index},
                         {"id", t.id},
                         {"scenario", t.scenario},
                         {"scenario_file", t.scenario_file.string()},
                         {"seed", t.seed},
                         {"overrides", overrides},
                         {"hash", t.hash}});
    const fs::path file = paths.task_file(t.id);
    if (file_text_or_empty(file) != t.resolved_yaml)
      write_file_atomically(file, t.resolved_yaml);
  }
  j["tasks"] = tasks;
  write_file_atomically(paths.manifest(), j.dump(2) + "\n");
}

SweepManifest read_sweep_manifest(const SweepPaths& paths) {
  const fs::path file = paths.manifest();
  const std::string where = file.string();
  if (const std::string why = unreadable_file_reason(file); !why.empty())
    throw InputError(where_what(where, why + " (expected the manifest of a sweep folder, made "
                                             "by minav sweep)"));
  SweepManifest m;
  try {
    const Json j = Json::parse(file_text_or_empty(file));
    m.name = j.at("name").get<std::string>();
    m.description = j.at("description").get<std::string>();
    m.sweep_file = j.at("sweep_file").get<std::string>();
    m.set_paths = j.at("set").get<std::vector<std::string>>();
    m.axes = j.at("axes").get<std::vector<std::string>>();
    if (!j.at("min_success_rate").is_null())
      m.min_success_rate = j.at("min_success_rate").get<double>();
    m.task_timeout_s = j.at("task_timeout_s").get<double>();
    for (const Json& t : j.at("tasks")) {
      SweepTask task;
      task.index = t.at("index").get<int>();
      task.id = t.at("id").get<std::string>();
      task.scenario = t.at("scenario").get<std::string>();
      task.scenario_file = t.at("scenario_file").get<std::string>();
      task.seed = t.at("seed").get<std::uint64_t>();
      for (const Json& o : t.at("overrides"))
        task.overrides.emplace_back(o.at(0).get<std::string>(), o.at(1).get<std::string>());
      task.hash = t.at("hash").get<std::string>();
      if (task.index != static_cast<int>(m.tasks.size()) || task.id.empty() ||
          task.id.find_first_of("/\\") != std::string::npos || task.id[0] == '.')
        throw InputError(where_what(
            where, "task " + std::to_string(m.tasks.size()) + " has a wrong index or id"));
      task.resolved_yaml = file_text_or_empty(paths.task_file(task.id));
      m.tasks.push_back(std::move(task));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where_what(where, std::string("not a sweep manifest (") + e.what() + ")"));
  }
  return m;
}

}  // namespace minav::engine
