// Strict loading of scenario files: defaults -> file -> --set overrides, then cross-field checks.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>
#include <system_error>

#include "core/error.hpp"
#include "engine/scenario/scenario_io.hpp"
#include "engine/scenario/scenario_schema.hpp"
#include "engine/scenario/yaml_document.hpp"

namespace minav::engine {
namespace internal {
namespace {

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {
  using Item = T;
};

template <class T>
inline constexpr bool kIsMappingList = false;
template <class T>
inline constexpr bool kIsMappingList<std::vector<T>> = kIsMapping<T>;

/// Where values come from: a file (locations from YAML marks) or one --set override.
struct ReadContext {
  std::string source;  // "scenarios/room.yaml" or "--set repeat.speed_mps"
  bool is_override = false;
  std::filesystem::path base_dir;
  std::map<std::string, std::string>* locations = nullptr;

  [[nodiscard]] std::string where(const YAML::Node& node) const {
    if (is_override)
      return source;
    const YAML::Mark mark = node.Mark();
    if (mark.is_null())
      return source;
    return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }
};

[[noreturn]] void fail(const ReadContext& ctx, const YAML::Node& node, const std::string& path,
                       const std::string& what) {
  // An override's source already names its key path ("--set repeat.speed_mps").
  const bool named = path.empty() || (ctx.is_override && ctx.source == "--set " + path);
  throw InputError(where_what(ctx.where(node), named ? what : path + ": " + what));
}

std::string describe_node(const YAML::Node& node) {
  return describe_yaml_node(node);
}

std::string section_name(const std::string& path) {
  return path.empty() ? "the top level" : path;
}

double read_number(const YAML::Node& node, const std::string& path, const ReadContext& ctx) {
  if (!node.IsScalar())
    fail(ctx, node, path, "expected a number, got " + describe_node(node));
  const std::string& text = node.Scalar();
  if (node.Tag() == "!")
    fail(ctx, node, path, "expected a number, got the quoted string '" + printable(text) + "'");
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    fail(ctx, node, path, "expected a number, got '" + printable(text) + "'");
  }
  return value;
}

template <class Int>
Int read_integer(const YAML::Node& node, const std::string& path, const ReadContext& ctx,
                 const char* expected) {
  if (!node.IsScalar() || node.Tag() == "!") {
    fail(ctx, node, path, std::string("expected ") + expected + ", got " + describe_node(node));
  }
  const std::string& text = node.Scalar();
  Int value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range)
    fail(ctx, node, path, "'" + printable(text) + "' is too large");
  if (ec != std::errc() || end != text.data() + text.size()) {
    fail(ctx, node, path, std::string("expected ") + expected + ", got '" + printable(text) + "'");
  }
  return value;
}

void check_range(double value, const std::string& shown, const Spec& spec, const YAML::Node& node,
                 const std::string& path, const ReadContext& ctx) {
  const bool above_min = spec.min_open ? value > spec.min : value >= spec.min;
  const bool below_max = spec.max_open ? value < spec.max : value <= spec.max;
  if (!above_min || !below_max) {
    fail(ctx, node, path, shown + " is out of range (expected " + range_text(spec) + ")");
  }
}

void read_leaf(const YAML::Node& node, double& out, const Spec& spec, const std::string& path,
               const ReadContext& ctx) {
  const double value = read_number(node, path, ctx);
  check_range(value, node.Scalar(), spec, node, path, ctx);
  out = value;
}

void read_leaf(const YAML::Node& node, int& out, const Spec& spec, const std::string& path,
               const ReadContext& ctx) {
  const int value = read_integer<int>(node, path, ctx, "an integer");
  check_range(value, node.Scalar(), spec, node, path, ctx);
  out = value;
}

void read_leaf(const YAML::Node& node, std::uint64_t& out, const Spec&, const std::string& path,
               const ReadContext& ctx) {
  out = read_integer<std::uint64_t>(node, path, ctx, "a non-negative integer");
}

void read_leaf(const YAML::Node& node, bool& out, const Spec&, const std::string& path,
               const ReadContext& ctx) {
  if (node.IsScalar() && node.Tag() != "!") {
    const std::string& t = node.Scalar();
    if (t == "true" || t == "True" || t == "TRUE") {
      out = true;
      return;
    }
    if (t == "false" || t == "False" || t == "FALSE") {
      out = false;
      return;
    }
  }
  fail(ctx, node, path, "expected true or false, got " + describe_node(node));
}

void read_leaf(const YAML::Node& node, std::string& out, const Spec&, const std::string& path,
               const ReadContext& ctx) {
  if (!node.IsScalar())
    fail(ctx, node, path, "expected a string, got " + describe_node(node));
  out = node.Scalar();
}

void read_leaf(const YAML::Node& node, std::filesystem::path& out, const Spec&,
               const std::string& path, const ReadContext& ctx) {
  if (!node.IsScalar() || node.Scalar().empty()) {
    fail(ctx, node, path, "expected a file path, got " + describe_node(node));
  }
  out = std::filesystem::absolute(ctx.base_dir / node.Scalar()).lexically_normal();
}

// A coordinate of a point or vector of the world: an indoor testbed's worlds span metres to
// kilometres, and beyond this bound finite values overflow the driver's and the scoring's sums.
double read_coordinate(const YAML::Node& node, const std::string& path, const ReadContext& ctx) {
  const double value = read_number(node, path, ctx);
  if (std::abs(value) > kMaxCoordinateM) {
    fail(ctx, node, path,
         node.Scalar() + " is out of range (expected >= -" + format_number(kMaxCoordinateM) +
             " and <= " + format_number(kMaxCoordinateM) + ")");
  }
  return value;
}

void read_leaf(const YAML::Node& node, Point2& out, const Spec&, const std::string& path,
               const ReadContext& ctx) {
  if (!node.IsSequence() || node.size() != 2) {
    fail(ctx, node, path, "expected a point [x, y] of 2 numbers, got " + describe_node(node));
  }
  out.x = read_coordinate(node[0], path + ".x", ctx);
  out.y = read_coordinate(node[1], path + ".y", ctx);
}

void read_leaf(const YAML::Node& node, std::array<double, 3>& out, const Spec&,
               const std::string& path, const ReadContext& ctx) {
  if (!node.IsSequence() || node.size() != 3) {
    fail(ctx, node, path, "expected [x, y, z] of 3 numbers, got " + describe_node(node));
  }
  for (std::size_t i = 0; i < 3; ++i) {
    out[i] = read_coordinate(node[i], path + "." + std::to_string(i), ctx);
  }
}

// A value named by one of `names` (to_string of each); false when the node names none.
template <class E>
bool read_named(const YAML::Node& node, E& out, std::initializer_list<E> names) {
  if (!node.IsScalar())
    return false;
  for (const E value : names) {
    if (node.Scalar() == to_string(value)) {
      out = value;
      return true;
    }
  }
  return false;
}

void read_leaf(const YAML::Node& node, LightType& out, const Spec&, const std::string& path,
               const ReadContext& ctx) {
  if (read_named(node, out, {LightType::kPoint, LightType::kSpot}))
    return;
  if (node.IsScalar() && node.Scalar() == "directional")
    fail(ctx, node, path, "the renderer draws no directional lights (expected point or spot)");
  fail(ctx, node, path, "expected one of point, spot, got " + describe_node(node));
}

void read_leaf(const YAML::Node& node, ExposureMode& out, const Spec&, const std::string& path,
               const ReadContext& ctx) {
  if (!read_named(node, out, {ExposureMode::kAuto, ExposureMode::kFixed}))
    fail(ctx, node, path, "expected one of auto, fixed, got " + describe_node(node));
}

void read_leaf(const YAML::Node& node, NavigationPreset& out, const Spec&, const std::string& path,
               const ReadContext& ctx) {
  if (!read_named(node, out, {NavigationPreset::kNone, NavigationPreset::kPaper}))
    fail(ctx, node, path, "expected one of none, paper, got " + describe_node(node));
}

// navigation.preset: paper puts the paper's values in every navigation field the file and the
// overrides do not give.
void apply_navigation_preset(NavigationConfig& n, const std::map<std::string, std::string>& given) {
  if (n.preset != NavigationPreset::kPaper)
    return;
  const NavigationConfig paper = paper_navigation();
  const auto fill = [&](const char* key, auto& value, const auto& paper_value) {
    if (given.count(std::string("navigation.") + key) == 0)
      value = paper_value;
  };
  fill("bins", n.bins, paper.bins);
  fill("levels", n.levels, paper.levels);
  fill("epsilon", n.epsilon, paper.epsilon);
  fill("lambda", n.lambda, paper.lambda);
  fill("h1", n.h1, paper.h1);
  fill("h2", n.h2, paper.h2);
  fill("switch_iterations", n.switch_iterations, paper.switch_iterations);
  fill("odometry", n.odometry, paper.odometry);
}

void read_leaf(const YAML::Node& node, FaultType& out, const Spec&, const std::string& path,
               const ReadContext& ctx) {
  if (read_named(
          node, out,
          {FaultType::kBlackout, FaultType::kFrameDrop, FaultType::kOcclusion,
           FaultType::kLightsOff, FaultType::kKidnap, FaultType::kSlip, FaultType::kWheelTorque}))
    return;
  std::string names;
  for (const FaultType type : kFaultTypes)
    names += (names.empty() ? "" : ", ") + std::string(to_string(type));
  fail(ctx, node, path, "expected one of " + names + ", got " + describe_node(node));
}

void read_leaf(const YAML::Node& node, WheelSide& out, const Spec&, const std::string& path,
               const ReadContext& ctx) {
  if (!read_named(node, out, {WheelSide::kLeft, WheelSide::kRight}))
    fail(ctx, node, path, "expected one of left, right, got " + describe_node(node));
}

// camera.motion_blur: true and false switch it on (strength 1) and off; a number is the strength.
void read_leaf(const YAML::Node& node, MotionBlurConfig& out, const Spec&, const std::string& path,
               const ReadContext& ctx) {
  constexpr double kMaxStrength = 10.0;
  if (node.IsScalar() && node.Tag() != "!") {
    const std::string& t = node.Scalar();
    if (t == "true" || t == "True" || t == "TRUE") {
      out.strength = 1.0;
      return;
    }
    if (t == "false" || t == "False" || t == "FALSE") {
      out.strength = 0.0;
      return;
    }
  }
  if (!node.IsScalar() || node.Tag() == "!")
    fail(ctx, node, path, "expected true, false or a number, got " + describe_node(node));
  double value = 0.0;
  const std::string& text = node.Scalar();
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    fail(ctx, node, path, "expected true, false or a number, got '" + printable(text) + "'");
  check_range(value, text, Spec{}.non_negative().at_most(kMaxStrength), node, path, ctx);
  out.strength = value;
}

// A rectangle of the floor as its two corners [[x0, y0], [x1, y1]].
void read_leaf(const YAML::Node& node, std::array<Point2, 2>& out, const Spec& spec,
               const std::string& path, const ReadContext& ctx) {
  if (!node.IsSequence() || node.size() != 2) {
    fail(ctx, node, path, "expected two corners [[x0, y0], [x1, y1]], got " + describe_node(node));
  }
  for (std::size_t i = 0; i < 2; ++i)
    read_leaf(node[i], out[i], spec, path + "." + std::to_string(i), ctx);
}

void read_leaf(const YAML::Node& node, WorldUpAxis& out, const Spec&, const std::string& path,
               const ReadContext& ctx) {
  if (!read_named(node, out, {WorldUpAxis::kY, WorldUpAxis::kZ}))
    fail(ctx, node, path, "expected one of y, z, got " + describe_node(node));
}

template <class T>
void read_value(const YAML::Node& node, T& out, const Spec& spec, const std::string& path,
                const ReadContext& ctx);

template <class T>
void read_struct(const YAML::Node& node, T& out, const std::string& path, const ReadContext& ctx);

template <class T>
void read_list(const YAML::Node& node, std::vector<T>& out, const Spec& spec,
               const std::string& path, const ReadContext& ctx) {
  if (!node.IsSequence())
    fail(ctx, node, path, "expected a list, got " + describe_node(node));
  if (static_cast<int>(node.size()) < spec.min_items) {
    fail(ctx, node, path,
         "expected at least " + std::to_string(spec.min_items) + " items, got " +
             std::to_string(node.size()));
  }
  std::vector<T> items(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item_path = path + "." + std::to_string(i);
    // Where each item of a list of mappings is, for the checks of a whole item.
    if constexpr (kIsMapping<T>) {
      if (ctx.locations != nullptr)
        (*ctx.locations)[item_path] = ctx.where(node[i]);
    }
    read_value(node[i], items[i], Spec{}, item_path, ctx);
  }
  out = std::move(items);
}

template <class T>
void read_value(const YAML::Node& node, T& out, const Spec& spec, const std::string& path,
                const ReadContext& ctx) {
  if constexpr (kIsMapping<T>) {
    read_struct(node, out, path, ctx);
  } else if constexpr (IsVector<T>::value) {
    read_list(node, out, spec, path, ctx);
  } else {
    read_leaf(node, out, spec, path, ctx);
  }
}

/// Collects the key names of a struct (for "expected one of").
struct KeyCollector {
  std::vector<std::string> names;
  template <class M>
  void field(const char* name, const M&, const Spec&) {
    names.emplace_back(name);
  }
  [[nodiscard]] bool has(const std::string& name) const {
    return std::find(names.begin(), names.end(), name) != names.end();
  }
  [[nodiscard]] std::string joined() const {
    std::string text;
    for (const std::string& n : names)
      text += (text.empty() ? "" : ", ") + n;
    return text;
  }
};

struct Entry {
  std::string name;
  YAML::Node key;
  YAML::Node value;
};

/// Reads the fields of one mapping that the file names; complains about required ones it lacks.
struct FieldReader {
  const std::vector<Entry>& entries;
  const YAML::Node& map_node;
  const std::string& path;
  const ReadContext& ctx;

  template <class M>
  void field(const char* name, M& member, const Spec& spec) {
    for (const Entry& e : entries) {
      if (e.name != name)
        continue;
      const std::string field_path = join_path(path, name);
      if (ctx.locations != nullptr)
        (*ctx.locations)[field_path] = ctx.where(e.key);
      read_value(e.value, member, spec, field_path, ctx);
      return;
    }
    if (spec.required) {
      throw InputError(where_what(ctx.where(map_node), std::string("missing required key '") +
                                                           name + "' in " + section_name(path)));
    }
  }
};

/// Reads a scalar into the one field named `name` of a struct (a mapping's shorthand).
struct ShorthandReader {
  const char* name;
  const YAML::Node& node;
  const std::string& path;
  const ReadContext& ctx;
  template <class M>
  void field(const char* key, M& member, const Spec& spec) {
    if (std::string_view(key) == name)
      read_value(node, member, spec, join_path(path, key), ctx);
  }
};

template <class T>
void read_struct(const YAML::Node& node, T& out, const std::string& path, const ReadContext& ctx) {
  if constexpr (requires { Schema<T>::kShorthand; }) {
    if (node.IsScalar()) {
      out = T{};
      ShorthandReader reader{Schema<T>::kShorthand, node, path, ctx};
      Schema<T>::describe(reader, out);
      return;
    }
  }
  if (!node.IsMap()) {
    fail(ctx, node, path.empty() ? "scenario" : path,
         "expected a mapping, got " + describe_node(node));
  }
  KeyCollector known;
  Schema<T>::describe(known, out);
  std::vector<Entry> entries;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar())
      fail(ctx, key, path, "expected a key name, got " + describe_node(key));
    const std::string& name = key.Scalar();
    if (!known.has(name)) {
      throw InputError(
          where_what(ctx.where(key), "unknown key '" + name + "' in " + section_name(path) +
                                         " (expected one of: " + known.joined() + ")"));
    }
    for (const Entry& e : entries) {
      if (e.name == name) {
        throw InputError(where_what(ctx.where(key), "duplicate key '" + name + "' in " +
                                                        section_name(path) + " (first at " +
                                                        ctx.where(e.key) + ")"));
      }
    }
    entries.push_back({name, key, it->second});
  }
  FieldReader reader{entries, node, path, ctx};
  Schema<T>::describe(reader, out);
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(path);
  while (std::getline(in, part, '.'))
    parts.push_back(part);
  if (!path.empty() && path.back() == '.')
    parts.emplace_back();
  return parts;
}

/// Applies one override: walks the key path through the schema and reads the value at its end.
struct OverrideApplier {
  const std::vector<std::string>& parts;
  std::size_t index;
  const YAML::Node& value;
  const ReadContext& ctx;
  bool found = false;

  [[nodiscard]] std::string path_to(std::size_t end) const {
    std::string p;
    for (std::size_t i = 0; i <= end; ++i)
      p = join_path(p, parts[i]);
    return p;
  }

  template <class M>
  void field(const char* name, M& member, const Spec& spec) {
    if (found || parts[index] != name)
      return;
    found = true;
    descend(member, spec, index);
  }

  template <class M>
  void descend(M& member, const Spec& spec, std::size_t at) const {
    const std::string here = path_to(at);
    if (at + 1 == parts.size()) {
      // The value replaces everything under its path: the locations of what it replaces go,
      // and the value's own keys and items record theirs.
      if (ctx.locations != nullptr) {
        for (auto it = ctx.locations->begin(); it != ctx.locations->end();) {
          it = it->first.rfind(here + ".", 0) == 0 ? ctx.locations->erase(it) : std::next(it);
        }
      }
      read_value(value, member, spec, here, ctx);
      if (ctx.locations != nullptr)
        (*ctx.locations)[here] = ctx.source;
      return;
    }
    if constexpr (kIsMapping<M>) {
      OverrideApplier sub{parts, at + 1, value, ctx};
      Schema<M>::describe(sub, member);
      if (!sub.found) {
        KeyCollector known;
        Schema<M>::describe(known, member);
        throw InputError(where_what(ctx.source, "unknown key '" + parts[at + 1] + "' in " + here +
                                                    " (expected one of: " + known.joined() + ")"));
      }
    } else if constexpr (kIsMappingList<M>) {
      const std::string& item = parts[at + 1];
      std::size_t i = 0;
      const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), i);
      if (ec != std::errc() || end != item.data() + item.size() || i >= member.size()) {
        throw InputError(where_what(ctx.source, "'" + item + "' is not an item of " + here +
                                                    " (it has " + std::to_string(member.size()) +
                                                    " items)"));
      }
      descend(member[i], Spec{}, at + 1);
    } else if constexpr (IsVector<M>::value) {
      throw InputError(
          where_what(ctx.source, "'" + here + "' is a list of values: set it whole (--set " + here +
                                     "=[...]), not its part '" + parts[at + 1] + "'"));
    } else {
      throw InputError(where_what(
          ctx.source,
          "'" + here + "' is a value, not a mapping; cannot set '" + parts[at + 1] + "' in it"));
    }
  }
};

bool starts_with_path(const std::string& path, const std::string& prefix) {
  return path == prefix || path.rfind(prefix + ".", 0) == 0;
}

// `repeat.start=taught`: the taught start, whatever the file gives (a sweep over start offsets
// about the taught path).
bool is_taught_start(const ScenarioOverride& o) {
  return o.path == "repeat.start" && o.value == "taught";
}

void apply_override(Scenario& scenario, const ScenarioOverride& o,
                    std::map<std::string, std::string>& locations) {
  if (is_taught_start(o)) {
    for (auto it = locations.begin(); it != locations.end();) {
      it = starts_with_path(it->first, "repeat.start") ? locations.erase(it) : std::next(it);
    }
    return;
  }
  ReadContext ctx{o.source.empty() ? "--set " + o.path : o.source, true,
                  o.base_dir.empty() ? std::filesystem::current_path() : o.base_dir, &locations};
  const std::vector<std::string> parts = split_path(o.path);
  for (const std::string& p : parts) {
    if (p.empty())
      throw InputError(where_what(ctx.source, "empty component in the key path"));
  }
  std::vector<YAML::Node> documents;
  try {
    documents = load_yaml_documents(o.value);
  } catch (const YAML::ParserException& e) {
    throw InputError(where_what(ctx.source, "cannot read '" + o.value + "' as YAML: " + e.msg));
  }
  if (documents.size() > 1) {
    throw InputError(where_what(ctx.source, "cannot read '" + o.value +
                                                "' as one YAML value: text follows it at column " +
                                                std::to_string(documents[1].Mark().column + 1)));
  }
  const YAML::Node value = documents.empty() ? YAML::Node() : documents[0];
  OverrideApplier root{parts, 0, value, ctx};
  Schema<Scenario>::describe(root, scenario);
  if (!root.found) {
    KeyCollector known;
    Schema<Scenario>::describe(known, scenario);
    throw InputError(
        where_what(ctx.source, "unknown key '" + parts[0] +
                                   "' in the top level (expected one of: " + known.joined() + ")"));
  }
}

}  // namespace
}  // namespace internal

ScenarioOverride parse_override(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError(where_what("--set " + std::string(text), "expected key.path=value"));
  }
  return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1)), {}, {}};
}

Scenario parse_scenario(std::string_view yaml_text, const std::string& source,
                        const std::filesystem::path& base_dir,
                        const std::vector<ScenarioOverride>& overrides) {
  using namespace internal;
  std::map<std::string, std::string> locations;
  const ReadContext ctx{source, false, base_dir, &locations};
  const YAML::Node root = parse_yaml_document(yaml_text, source, "a scenario", 6);
  Scenario scenario;
  read_struct(root, scenario, "", ctx);

  for (const ScenarioOverride& o : overrides)
    apply_override(scenario, o, locations);

  // The default start is the taught start; derive it from the final waypoints, then let
  // overrides of single start fields (repeat.start.y=0.05) apply on top of it.
  const bool start_given = locations.count("repeat.start") > 0;
  if (!start_given && scenario.teach.waypoints.size() >= 2) {
    scenario.repeat.start = teach_start_pose(scenario.teach);
    for (const ScenarioOverride& o : overrides) {
      if (is_taught_start(o))
        scenario.repeat.start = teach_start_pose(scenario.teach);
      else if (starts_with_path(o.path, "repeat.start"))
        apply_override(scenario, o, locations);
    }
  }
  apply_navigation_preset(scenario.navigation, locations);
  check_scenario_fields(scenario, locations, source);
  if (const auto it = locations.find("world"); it != locations.end())
    scenario.world_source.text = it->second;
  scenario.sources.where = std::move(locations);
  scenario.sources.file = source;
  return scenario;
}

Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<ScenarioOverride>& overrides) {
  // A scenario is a few kilobytes; the bound keeps a wrong file (an image, a log) from being read
  // whole into memory.
  constexpr std::uintmax_t kMaxScenarioBytes = std::uintmax_t{64} << 20;
  const std::string text =
      internal::read_text_file(file.string(), "a scenario YAML file", kMaxScenarioBytes);
  return parse_scenario(text, file.string(), file.parent_path(), overrides);
}

void check_scenario_files(const Scenario& scenario) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(scenario.world.file, ec)) {
    const bool exists = std::filesystem::exists(scenario.world.file, ec);
    const std::string& where = scenario.world_source.text;
    throw InputError(where_what(where.empty() ? "scenario '" + scenario.name + "'" : where,
                                "world: " + scenario.world.file.string() +
                                    (exists ? " is not a regular file" : " does not exist") +
                                    " (expected a mesh file)"));
  }
}

}  // namespace minav::engine
