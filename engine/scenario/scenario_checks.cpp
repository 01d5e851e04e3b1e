// Cross-field checks of a loaded scenario (after every override), each located at the field
// concerned: in the file, or at the --set that gave its value.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "engine/scenario/polyline.hpp"
#include "engine/scenario/scenario_schema.hpp"

namespace minav::engine::internal {
namespace {

struct Validator {
  const Scenario& s;
  const std::map<std::string, std::string>& locations;
  const std::string& source;

  [[nodiscard]] std::string where(std::string path) const {
    while (true) {
      const auto it = locations.find(path);
      if (it != locations.end())
        return it->second;
      const auto dot = path.rfind('.');
      if (dot == std::string::npos)
        return source;
      path.resize(dot);
    }
  }
  void require(bool ok, const std::string& path, const std::string& what) const {
    if (!ok)
      throw InputError(where_what(where(path), path + ": " + what));
  }
  // A check between `path` and `other`: located at a --set of `other` when `path` comes from the
  // file, so that the message points at the input the user just changed.
  void require_pair(bool ok, const std::string& path, const std::string& other,
                    const std::string& what) const {
    if (ok)
      return;
    const std::string here = where(path);
    const std::string there = where(other);
    const bool here_set = here.rfind("--set ", 0) == 0;
    const bool there_set = there.rfind("--set ", 0) == 0;
    throw InputError(where_what(there_set && !here_set ? there : here, path + ": " + what));
  }
  void distinct_points(const std::vector<Point2>& points, const std::string& path) const {
    for (std::size_t i = 1; i < points.size(); ++i) {
      const double d = std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
      require(d > 1e-6, path,
              "waypoints " + std::to_string(i - 1) + " and " + std::to_string(i) +
                  " coincide (expected distinct consecutive waypoints)");
    }
  }
  // A fault's fields against its type (fault_field_rules), its region, and the overlaps of faults
  // of one type in time.
  void check_faults() const {
    const std::vector<FaultConfig>& faults = s.repeat.faults;
    for (std::size_t i = 0; i < faults.size(); ++i) {
      const FaultConfig& f = faults[i];
      const std::string item = "repeat.faults." + std::to_string(i);
      const std::vector<FaultFieldRule> rules = fault_field_rules(f.type);
      std::string takes = "type";
      std::string needs = "type";
      for (const FaultFieldRule& rule : rules) {
        takes += std::string(", ") + rule.key;
        if (rule.required)
          needs += std::string(", ") + rule.key;
      }
      const std::string name = to_string(f.type);
      // "an occlusion fault", "a blackout fault".
      const bool vowel = name.find_first_of("aeiou") == 0;
      const std::string kind = (vowel ? "an " : "a ") + name + " fault";
      for (const auto& [path, at] : locations) {
        if (path.rfind(item + ".", 0) != 0)
          continue;
        const std::string key = path.substr(item.size() + 1);
        if (key.find('.') != std::string::npos || fault_takes(f.type, key))
          continue;
        throw InputError(where_what(
            at, path + ": " + kind + " has no '" + key + "' (expected its fields: " + takes + ")"));
      }
      for (const FaultFieldRule& rule : rules) {
        if (rule.required && locations.count(item + "." + rule.key) == 0) {
          throw InputError(where_what(where(item), std::string("missing required key '") +
                                                       rule.key + "' in " + item + " (" + kind +
                                                       " requires " + needs + ")"));
        }
      }
      if (f.type == FaultType::kSlip) {
        const Point2& a = f.region[0];
        const Point2& b = f.region[1];
        require(a.x < b.x && a.y < b.y, item + ".region",
                "[[" + format_number(a.x) + ", " + format_number(a.y) + "], [" +
                    format_number(b.x) + ", " + format_number(b.y) +
                    "]] is not a rectangle from its lower to its upper corner (expected [[x0, "
                    "y0], [x1, y1]] with x0 < x1 and y0 < y1)");
      }
    }
    // Two timed faults of one type at once (two blackouts, two frame-drop rates, two torque
    // limits of one wheel) would leave what acts undefined.
    const auto timed = [](const FaultConfig& f) {
      return f.type != FaultType::kKidnap && f.type != FaultType::kSlip;
    };
    const auto interval = [](const FaultConfig& f) {
      std::string text = "[";
      text += format_number(f.start_s);
      text += ", ";
      text += format_number(f.start_s + f.duration_s);
      text += ") s";
      return text;
    };
    for (std::size_t i = 0; i < faults.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        const FaultConfig& a = faults[i];
        const FaultConfig& b = faults[j];
        if (!timed(a) || a.type != b.type)
          continue;
        if (a.type == FaultType::kWheelTorque && a.wheel != b.wheel)
          continue;
        const bool overlap =
            a.start_s < b.start_s + b.duration_s && b.start_s < a.start_s + a.duration_s;
        if (!overlap)
          continue;
        std::string what = interval(a);
        what += " overlaps repeat.faults.";
        what += std::to_string(j);
        what += " ";
        what += interval(b);
        what += " (expected ";
        what += to_string(a.type);
        what += a.type == FaultType::kWheelTorque ? " faults of one wheel" : " faults";
        what += " that do not overlap)";
        require(false, "repeat.faults." + std::to_string(i) + ".start_s", what);
      }
    }
  }
  void run() const {
    std::string extension = s.world.file.extension().string();
    for (char& c : extension)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    require(!(s.world.up_axis == WorldUpAxis::kZ && (extension == ".glb" || extension == ".gltf")),
            "world.up_axis",
            "a glTF file is y up by its specification (expected y, or no up_axis)");
    bool name_ok = !s.name.empty();
    for (char c : s.name) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-';
      name_ok = name_ok && ok;
    }
    // Appended rather than "'" + ... + "'": GCC 12 warns of a restrict overlap in the latter.
    std::string bad_name = "'";
    bad_name += printable(s.name);
    bad_name += "' is not a valid name (expected [A-Za-z0-9_-]+)";
    require(name_ok, "name", bad_name);
    require(s.camera.exposure.min <= s.camera.exposure.max, "camera.exposure.min",
            "is above camera.exposure.max (expected min <= max)");
    require(s.teach.waypoints.size() >= 2, "teach.waypoints", "expected at least 2 waypoints");
    distinct_points(s.teach.waypoints, "teach.waypoints");
    const double length = Polyline(s.teach.waypoints).length_m();
    char length_text[32];
    std::snprintf(length_text, sizeof length_text, "%.3f", length);
    require_pair(length > s.teach.goal_tolerance_m, "teach.waypoints", "teach.goal_tolerance_m",
                 std::string("the path is ") + length_text +
                     " m long (expected longer than teach.goal_tolerance_m = " +
                     format_number(s.teach.goal_tolerance_m) +
                     " m: the driver would stop at once)");
    require_pair(s.teach.min_lookahead_m <= s.teach.lookahead_m, "teach.min_lookahead_m",
                 "teach.lookahead_m",
                 "expected <= teach.lookahead_m (" + format_number(s.teach.lookahead_m) + ")");
    require_pair(s.teach.corner_speed_mps <= s.teach.speed_mps, "teach.corner_speed_mps",
                 "teach.speed_mps",
                 "expected <= teach.speed_mps (" + format_number(s.teach.speed_mps) + ")");
    require_pair(s.repeat.turn_speed_mps <= s.repeat.speed_mps, "repeat.turn_speed_mps",
                 "repeat.speed_mps",
                 "expected <= repeat.speed_mps (" + format_number(s.repeat.speed_mps) + ")");
    for (std::size_t i = 0; i < s.repeat.walkers.size(); ++i) {
      const std::string p = "repeat.walkers." + std::to_string(i) + ".waypoints";
      require(!s.repeat.walkers[i].waypoints.empty(), p, "expected at least 1 waypoint");
      distinct_points(s.repeat.walkers[i].waypoints, p);
    }
    check_faults();
    require_pair(
        s.pass.rms_lateral_drift_m <= s.pass.max_lateral_drift_m, "pass.rms_lateral_drift_m",
        "pass.max_lateral_drift_m",
        "expected <= pass.max_lateral_drift_m (" + format_number(s.pass.max_lateral_drift_m) + ")");
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
      const LightConfig& l = s.lights[i];
      const double n = std::hypot(l.direction[0], l.direction[1], l.direction[2]);
      require(l.type == LightType::kPoint || n > 1e-9, "lights." + std::to_string(i) + ".direction",
              "expected a non-zero direction for a spot light");
    }
  }
};

}  // namespace

void check_scenario_fields(const Scenario& scenario,
                           const std::map<std::string, std::string>& locations,
                           const std::string& source) {
  Validator{scenario, locations, source}.run();
}

}  // namespace minav::engine::internal
