// The resolved-scenario writer and the field reference, from the same schema as the loader.
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "core/error.hpp"
#include "engine/scenario/scenario_io.hpp"
#include "engine/scenario/scenario_schema.hpp"

namespace minav::engine {
namespace internal {

std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned char>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

std::string format_number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string range_text(const Spec& spec) {
  std::string text;
  if (std::isfinite(spec.min))
    text += (spec.min_open ? "> " : ">= ") + format_number(spec.min);
  if (std::isfinite(spec.max)) {
    text += (text.empty() ? "" : " and ") + std::string(spec.max_open ? "< " : "<= ") +
            format_number(spec.max);
  }
  return text;
}

namespace {

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {
  using Item = T;
};

void write_value(YAML::Emitter& out, double v) {
  out << format_number(v);
}
void write_value(YAML::Emitter& out, int v) {
  out << v;
}
void write_value(YAML::Emitter& out, std::uint64_t v) {
  out << v;
}
void write_value(YAML::Emitter& out, bool v) {
  out << (v ? "true" : "false");
}
void write_value(YAML::Emitter& out, const std::string& v) {
  out << YAML::DoubleQuoted << v;
}
void write_value(YAML::Emitter& out, const std::filesystem::path& v) {
  out << YAML::DoubleQuoted << v.string();
}
void write_value(YAML::Emitter& out, LightType v) {
  out << to_string(v);
}
void write_value(YAML::Emitter& out, WorldUpAxis v) {
  out << to_string(v);
}
void write_value(YAML::Emitter& out, ExposureMode v) {
  out << to_string(v);
}
void write_value(YAML::Emitter& out, NavigationPreset v) {
  out << to_string(v);
}
void write_value(YAML::Emitter& out, FaultType v) {
  out << to_string(v);
}
void write_value(YAML::Emitter& out, WheelSide v) {
  out << to_string(v);
}
void write_value(YAML::Emitter& out, const MotionBlurConfig& v) {
  out << format_number(v.strength);
}
void write_value(YAML::Emitter& out, const Point2& p) {
  out << YAML::Flow << YAML::BeginSeq << format_number(p.x) << format_number(p.y) << YAML::EndSeq;
}
void write_value(YAML::Emitter& out, const std::array<Point2, 2>& corners) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const Point2& p : corners)
    write_value(out, p);
  out << YAML::EndSeq;
}
void write_value(YAML::Emitter& out, const std::array<double, 3>& a) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double v : a)
    out << format_number(v);
  out << YAML::EndSeq;
}

template <class T>
void write_any(YAML::Emitter& out, const T& value);

struct FieldWriter {
  YAML::Emitter& out;
  const FaultConfig* fault = nullptr;  // a fault writes only the fields of its type
  template <class M>
  void field(const char* name, const M& member, const Spec&) {
    if (fault != nullptr && !fault_takes(fault->type, name))
      return;
    out << YAML::Key << name << YAML::Value;
    write_any(out, member);
  }
};

template <class T>
void write_any(YAML::Emitter& out, const T& value) {
  if constexpr (std::is_same_v<T, WorldFileConfig>) {
    // A world file read as it is stays a path, as most scenarios write it.
    if (value == WorldFileConfig{value.file, WorldUpAxis::kY, 1.0, false}) {
      write_value(out, value.file);
      return;
    }
  }
  if constexpr (kIsMapping<T>) {
    // Small mappings (a pose, a world file) on one line; the others as blocks.
    if constexpr (std::is_same_v<T, Pose2Config> || std::is_same_v<T, WorldFileConfig> ||
                  std::is_same_v<T, ExposureConfig>)
      out << YAML::Flow;
    out << YAML::BeginMap;
    FieldWriter writer{out};
    if constexpr (std::is_same_v<T, FaultConfig>)
      writer.fault = &value;
    Schema<T>::describe(writer, value);
    out << YAML::EndMap;
  } else if constexpr (IsVector<T>::value) {
    using Item = typename IsVector<T>::Item;
    if (value.empty() || std::is_same_v<Item, Point2>)
      out << YAML::Flow;
    out << YAML::BeginSeq;
    for (const Item& item : value)
      write_any(out, item);
    out << YAML::EndSeq;
  } else {
    write_value(out, value);
  }
}

std::string type_name(double) {
  return "number";
}
std::string type_name(int) {
  return "integer";
}
std::string type_name(std::uint64_t) {
  return "integer >= 0";
}
std::string type_name(bool) {
  return "bool";
}
std::string type_name(const std::string&) {
  return "string";
}
std::string type_name(const std::filesystem::path&) {
  return "path";
}
std::string type_name(LightType) {
  return "point | spot";
}
std::string type_name(WorldUpAxis) {
  return "y | z";
}
std::string type_name(ExposureMode) {
  return "auto | fixed";
}
std::string type_name(NavigationPreset) {
  return "none | paper";
}
std::string type_name(FaultType) {
  std::string names;
  for (const FaultType type : kFaultTypes)
    names += (names.empty() ? "" : " | ") + std::string(to_string(type));
  return names;
}
std::string type_name(WheelSide) {
  return "left | right";
}
std::string type_name(const MotionBlurConfig&) {
  return "bool or number, >= 0 and <= 10";
}
std::string type_name(const std::array<Point2, 2>&) {
  return "[[x0, y0], [x1, y1]]";
}
std::string type_name(const std::array<double, 3>&) {
  return "[x, y, z]";
}

std::string default_text(double v) {
  return format_number(v);
}
std::string default_text(int v) {
  return std::to_string(v);
}
std::string default_text(std::uint64_t v) {
  return std::to_string(v);
}
std::string default_text(bool v) {
  return v ? "true" : "false";
}
std::string default_text(const std::string& v) {
  return v.empty() ? "\"\"" : v;
}
std::string default_text(const std::filesystem::path& v) {
  return v.string();
}
std::string default_text(LightType v) {
  return to_string(v);
}
std::string default_text(WorldUpAxis v) {
  return to_string(v);
}
std::string default_text(ExposureMode v) {
  return to_string(v);
}
std::string default_text(NavigationPreset v) {
  return to_string(v);
}
std::string default_text(FaultType v) {
  return to_string(v);
}
std::string default_text(WheelSide v) {
  return to_string(v);
}
std::string default_text(const MotionBlurConfig& v) {
  return v.strength == 0.0 ? "false" : format_number(v.strength);
}
std::string default_text(const std::array<Point2, 2>& c) {
  return "[[" + format_number(c[0].x) + ", " + format_number(c[0].y) + "], [" +
         format_number(c[1].x) + ", " + format_number(c[1].y) + "]]";
}
std::string default_text(const std::array<double, 3>& a) {
  return "[" + format_number(a[0]) + ", " + format_number(a[1]) + ", " + format_number(a[2]) + "]";
}

/// Lists every field with its type, default and meaning.
struct DocCollector {
  std::vector<ScenarioFieldDoc>& rows;
  std::string prefix;

  template <class M>
  void field(const char* name, const M& member, const Spec& spec) {
    const std::string path = join_path(prefix, name);
    const std::string range = range_text(spec);
    std::string type;
    std::string def = spec.required ? "required" : "";
    if constexpr (std::is_same_v<M, WorldFileConfig>) {
      type = "path or mapping";
      if (def.empty())
        def = "-";
    } else if constexpr (std::is_same_v<M, ExposureConfig>) {
      type = "auto | fixed or mapping";
      if (def.empty())
        def = "-";
    } else if constexpr (kIsMapping<M>) {
      type = "mapping";
      if (def.empty())
        def = "-";
    } else if constexpr (IsVector<M>::value) {
      using Item = typename IsVector<M>::Item;
      if constexpr (std::is_same_v<Item, Point2>) {
        type = "list of [x, y]";
      } else {
        type = "list of mappings";
      }
      if (spec.min_items > 0)
        type += ", >= " + std::to_string(spec.min_items) + " items";
      if (def.empty())
        def = "[]";
    } else {
      type = type_name(member);
      if (def.empty())
        def = default_text(member);
    }
    if (!range.empty())
      type += ", " + range;
    rows.push_back({path, type, def, spec.doc});
    if constexpr (kIsMapping<M>) {
      DocCollector sub{rows, path};
      Schema<M>::describe(sub, member);
    } else if constexpr (IsVector<M>::value) {
      using Item = typename IsVector<M>::Item;
      if constexpr (kIsMapping<Item>) {
        const Item item{};
        DocCollector sub{rows, path + "[]"};
        Schema<Item>::describe(sub, item);
      }
    }
  }
};

}  // namespace
}  // namespace internal

std::string resolved_scenario_yaml(const Scenario& scenario) {
  YAML::Emitter out;
  out << YAML::Comment("Resolved scenario: every value this run used (defaults, file, --set).");
  out << YAML::Newline;
  internal::write_any(out, scenario);
  if (!out.good())
    throw std::logic_error("YAML emitter failed: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

void write_resolved_scenario(const std::filesystem::path& file, const Scenario& scenario) {
  const std::string text = resolved_scenario_yaml(scenario);
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out)
    throw InputError(where_what(file.string(), "cannot write the resolved scenario"));
}

std::vector<ScenarioFieldDoc> scenario_fields() {
  std::vector<ScenarioFieldDoc> rows;
  const Scenario defaults;
  internal::DocCollector collector{rows, ""};
  internal::Schema<Scenario>::describe(collector, defaults);
  const std::string fault_prefix = "repeat.faults[].";
  for (ScenarioFieldDoc& row : rows) {
    if (row.path == "repeat.start")
      row.default_value = "taught start";
    if (row.path.rfind("repeat.start.", 0) == 0)
      row.default_value = "required in start";
    // A fault's field: the types that take it, and those that require it.
    if (row.path.rfind(fault_prefix, 0) == 0 && row.path != fault_prefix + "type") {
      const std::string key = row.path.substr(fault_prefix.size());
      std::string takes;
      std::string requires_it;
      for (const FaultType type : internal::kFaultTypes) {
        for (const internal::FaultFieldRule& rule : internal::fault_field_rules(type)) {
          if (key != rule.key)
            continue;
          takes += (takes.empty() ? "" : ", ") + std::string(to_string(type));
          if (rule.required)
            requires_it += (requires_it.empty() ? "" : ", ") + std::string(to_string(type));
        }
      }
      if (!requires_it.empty()) {
        row.default_value = requires_it == takes
                                ? "required"
                                : "required by " + requires_it + "; else " + row.default_value;
      }
      row.meaning = takes + ": " + row.meaning;
    }
  }
  return rows;
}

std::string scenario_fields_markdown() {
  std::ostringstream out;
  out << "| field | type | default | meaning |\n|---|---|---|---|\n";
  // A '|' inside a cell would end it.
  auto cell = [](const std::string& text) {
    std::string escaped;
    for (char c : text) {
      if (c == '|')
        escaped += '\\';
      escaped += c;
    }
    return escaped;
  };
  for (const ScenarioFieldDoc& row : scenario_fields()) {
    out << "| `" << row.path << "` | " << cell(row.type) << " | " << cell(row.default_value)
        << " | " << cell(row.meaning) << " |\n";
  }
  return out.str();
}

}  // namespace minav::engine
