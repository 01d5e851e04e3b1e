// Strict loading of sweep files.
#include "engine/sweep/sweep_spec.hpp"

#include <glob.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <system_error>

#include "core/error.hpp"
#include "engine/scenario/scenario_schema.hpp"
#include "engine/scenario/yaml_document.hpp"

namespace minav::engine {
namespace {

namespace fs = std::filesystem;
using internal::printable;

struct Reader {
  std::string source;
  fs::path base_dir;

  [[nodiscard]] std::string where(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    return mark.is_null() ? source : internal::at_mark(source, mark);
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& path,
                         const std::string& what) const {
    throw InputError(where_what(where(node), path.empty() ? what : path + ": " + what));
  }

  static std::string describe(const YAML::Node& node) { return internal::describe_yaml_node(node); }

  // The entries of a mapping in file order, refusing unknown and duplicate keys.
  std::vector<std::pair<YAML::Node, YAML::Node>> entries(
      const YAML::Node& node, const std::string& path,
      const std::vector<std::string>& known) const {
    if (!node.IsMap())
      fail(node, path, "expected a mapping, got " + describe(node));
    std::vector<std::pair<YAML::Node, YAML::Node>> out;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar())
        fail(key, path, "expected a key name, got " + describe(key));
      const std::string& name = key.Scalar();
      if (!known.empty() && std::find(known.begin(), known.end(), name) == known.end()) {
        std::string names;
        for (const std::string& k : known)
          names += (names.empty() ? "" : ", ") + k;
        throw InputError(where_what(where(key), "unknown key '" + printable(name) + "' in " +
                                                    (path.empty() ? "the top level" : path) +
                                                    " (expected one of: " + names + ")"));
      }
      for (const auto& [k, v] : out) {
        if (k.Scalar() == name) {
          throw InputError(where_what(where(key), "duplicate key '" + printable(name) + "' in " +
                                                      (path.empty() ? "the top level" : path) +
                                                      " (first at " + where(k) + ")"));
        }
      }
      out.emplace_back(key, it->second);
    }
    return out;
  }

  std::string text(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar())
      fail(node, path, "expected a text, got " + describe(node));
    return node.Scalar();
  }

  double number(const YAML::Node& node, const std::string& path, double lo, double hi) const {
    const std::string what = "expected a number in [" + number_text(lo) + ", " + number_text(hi) +
                             "], got " + describe(node);
    if (!node.IsScalar())
      fail(node, path, what);
    double v = 0.0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, path, what);
    }
    if (!std::isfinite(v) || v < lo || v > hi)
      fail(node, path, what);
    return v;
  }

  std::uint64_t whole(const YAML::Node& node, const std::string& path, std::uint64_t lo,
                      std::uint64_t hi) const {
    const std::string what = "expected a whole number in [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "], got " + describe(node);
    if (!node.IsScalar())
      fail(node, path, what);
    const std::string& s = node.Scalar();
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || v < lo || v > hi)
      fail(node, path, what);
    return v;
  }

  // A value of `set` or `grid` as the YAML text of one --set value.
  static std::string value_text(const YAML::Node& node) {
    if (node.IsScalar())
      return node.Scalar();
    YAML::Emitter out;
    out.SetMapFormat(YAML::Flow);
    out.SetSeqFormat(YAML::Flow);
    out << node;
    return out.c_str();
  }

  // A key path of set or grid: dotted names, no empty part.
  std::string key_path(const YAML::Node& key, const std::string& section) const {
    const std::string& p = key.Scalar();
    if (p.empty() || p.front() == '.' || p.back() == '.' || p.find("..") != std::string::npos ||
        p.find_first_of(" =\t") != std::string::npos) {
      fail(key, section,
           "'" + printable(p) + "' is not a key path (expected dotted names, e.g. camera.width)");
    }
    return p;
  }

  std::vector<fs::path> scenario_files(const YAML::Node& node) const {
    if (!node.IsSequence() || node.size() == 0)
      fail(node, "scenarios",
           "expected a non-empty list of scenario files or globs, got " + describe(node));
    std::vector<fs::path> files;
    std::set<fs::path> seen;
    for (const YAML::Node& item : node) {
      const std::string pattern = text(item, "scenarios");
      if (pattern.empty())
        fail(item, "scenarios", "an empty path (expected a scenario file or a glob)");
      const fs::path full =
          fs::path(pattern).is_absolute() ? fs::path(pattern) : base_dir / pattern;
      std::vector<fs::path> matched;
      if (pattern.find_first_of("*?[") != std::string::npos) {
        glob_t g{};
        const int rc = glob(full.c_str(), GLOB_ERR, nullptr, &g);
        if (rc == 0) {
          for (std::size_t i = 0; i < g.gl_pathc; ++i)
            matched.emplace_back(g.gl_pathv[i]);
        }
        globfree(&g);
        if (matched.empty())
          fail(item, "scenarios",
               "'" + printable(pattern) + "' matches no file (looked in " +
                   full.parent_path().string() + ")");
      } else {
        if (const std::string why = unreadable_file_reason(full); !why.empty())
          fail(item, "scenarios", full.string() + ": " + why + " (expected a scenario file)");
        matched.push_back(full);
      }
      for (const fs::path& m : matched) {
        std::error_code ec;
        fs::path canonical = fs::weakly_canonical(m, ec);
        if (ec)
          canonical = m.lexically_normal();
        if (seen.insert(canonical).second)
          files.push_back(canonical);
      }
    }
    return files;
  }
};

bool valid_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

}  // namespace

SweepSpec parse_sweep(const std::string& text, const std::string& source,
                      const fs::path& base_dir) {
  const Reader r{source, base_dir};
  const YAML::Node root = internal::parse_yaml_document(text, source, "a sweep", 3);
  if (!root.IsMap())
    r.fail(root, "",
           "expected a sweep (a mapping with name and scenarios), got " + Reader::describe(root));
  SweepSpec spec;
  spec.file = source;
  bool have_name = false;
  bool have_scenarios = false;
  std::vector<std::pair<std::string, std::string>> paths;  // key path, where: set and grid
  const auto note_path = [&](const YAML::Node& key, const std::string& path) {
    for (const auto& [p, w] : paths) {
      if (p == path)
        r.fail(key, "",
               "key path '" + path + "' is given twice (first at " + w +
                   "; expected each key path in set or grid once)");
    }
    paths.emplace_back(path, r.where(key));
  };
  for (const auto& [key, value] : r.entries(root, "",
                                            {"name", "description", "scenarios", "seeds", "set",
                                             "grid", "pass", "task_timeout_s", "slurm"})) {
    const std::string& k = key.Scalar();
    if (k == "name") {
      spec.name = r.text(value, "name");
      if (!valid_name(spec.name))
        r.fail(value, "name",
               "'" + printable(spec.name) + "' is not a name (expected [A-Za-z0-9_-]+)");
      have_name = true;
    } else if (k == "description") {
      spec.description = r.text(value, "description");
    } else if (k == "scenarios") {
      spec.scenarios = r.scenario_files(value);
      have_scenarios = true;
    } else if (k == "seeds") {
      if (!value.IsSequence() || value.size() == 0)
        r.fail(value, "seeds",
               "expected a non-empty list of whole numbers, got " + Reader::describe(value));
      for (const YAML::Node& item : value) {
        const std::uint64_t seed = r.whole(item, "seeds", 0, UINT64_MAX);
        if (std::find(spec.seeds.begin(), spec.seeds.end(), seed) != spec.seeds.end())
          r.fail(item, "seeds", "seed " + std::to_string(seed) + " is given twice");
        spec.seeds.push_back(seed);
      }
    } else if (k == "set") {
      for (const auto& [sk, sv] : r.entries(value, "set", {})) {
        const std::string path = r.key_path(sk, "set");
        note_path(sk, path);
        spec.set.push_back({path, Reader::value_text(sv), r.where(sv)});
      }
    } else if (k == "grid") {
      for (const auto& [gk, gv] : r.entries(value, "grid", {})) {
        const std::string path = r.key_path(gk, "grid");
        note_path(gk, path);
        if (!gv.IsSequence() || gv.size() == 0)
          r.fail(gv, "grid." + path,
                 "expected a non-empty list of values, got " + Reader::describe(gv));
        SweepAxis axis{path, {}};
        for (const YAML::Node& item : gv) {
          SweepOverride o{path, Reader::value_text(item), r.where(item)};
          for (const SweepOverride& earlier : axis.values) {
            if (earlier.value == o.value)
              r.fail(item, "grid." + path,
                     "value '" + printable(o.value) + "' is given twice (first at " +
                         earlier.where + ")");
          }
          axis.values.push_back(o);
        }
        spec.grid.push_back(std::move(axis));
      }
    } else if (k == "pass") {
      for (const auto& [pk, pv] : r.entries(value, "pass", {"min_success_rate"}))
        spec.min_success_rate = r.number(pv, "pass." + pk.Scalar(), 0.0, 1.0);
    } else if (k == "task_timeout_s") {
      spec.task_timeout_s = r.number(value, "task_timeout_s", 1.0, 7.0 * 86400.0);
    } else if (k == "slurm") {
      for (const auto& [sk, sv] :
           r.entries(value, "slurm",
                     {"partition", "time_limit", "cpus_per_task", "max_parallel", "extra_args"})) {
        const std::string& s = sk.Scalar();
        const std::string path = "slurm." + s;
        if (s == "partition") {
          spec.slurm.partition = r.text(sv, path);
        } else if (s == "time_limit") {
          spec.slurm.time_limit = r.text(sv, path);
        } else if (s == "cpus_per_task") {
          spec.slurm.cpus_per_task = static_cast<int>(r.whole(sv, path, 1, 1024));
        } else if (s == "max_parallel") {
          spec.slurm.max_parallel = static_cast<int>(r.whole(sv, path, 0, 1000000));
        } else {
          if (!sv.IsSequence())
            r.fail(sv, path, "expected a list of sbatch options, got " + Reader::describe(sv));
          for (const YAML::Node& item : sv)
            spec.slurm.extra_args.push_back(r.text(item, path));
        }
      }
    }
  }
  if (!have_name)
    r.fail(root, "", "missing required key 'name' in the top level");
  if (!have_scenarios)
    r.fail(root, "", "missing required key 'scenarios' in the top level");
  if (!spec.seeds.empty()) {
    for (const auto& [p, w] : paths) {
      if (p == "seed")
        throw InputError(where_what(w, "seed: given in set or grid and as seeds (expected one)"));
    }
  }
  return spec;
}

SweepSpec load_sweep(const fs::path& file) {
  const std::string text =
      internal::read_text_file(file.string(), "a sweep YAML file", std::uintmax_t{16} << 20);
  fs::path dir = file.parent_path();
  std::error_code ec;
  dir = fs::absolute(dir.empty() ? fs::path(".") : dir, ec);
  return parse_sweep(text, file.string(), dir);
}

}  // namespace minav::engine
