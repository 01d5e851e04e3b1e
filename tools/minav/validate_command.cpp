// minav validate SCENARIO.yaml [--set key.path=value ...]: loads a scenario as `minav run` does
// and prints the resolved scenario (every value a run would use) as YAML on stdout.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "engine/scenario/placement_checks.hpp"
#include "engine/scenario/runner.hpp"
#include "engine/scenario/scenario_io.hpp"
#include "engine/world/world.hpp"
#include "tools/minav/command.hpp"

namespace minav::cli {
namespace {

// With --check-files: the world as a run reads it, in metres, on stderr, and warnings where the
// scenario and the mesh do not fit together (a wrong up axis or scale shows that way). A start
// pose or kidnap the world has no room for is an error, as in a run.
void report_world(const engine::Scenario& scenario) {
  const world::World w =
      world::load_world(scenario.world.file.string(), engine::world_options(scenario));
  const Eigen::Vector3d lo = w.bounds_min;
  const Eigen::Vector3d hi = w.bounds_max;
  const char* lights = !scenario.lights.empty() ? "from the scenario"
                       : w.default_lighting     ? "the default ceiling lighting"
                                                : "from the file";
  std::fprintf(stderr,
               "minav validate: world %s: %zu triangles, %zu materials; bounds x [%.3f, %.3f], "
               "y [%.3f, %.3f], z [%.3f, %.3f] m (up axis %s, scale %g); %zu lights %s\n",
               scenario.world.file.string().c_str(), w.triangle_count(), w.materials.size(), lo.x(),
               hi.x(), lo.y(), hi.y(), lo.z(), hi.z(), engine::to_string(scenario.world.up_axis),
               scenario.world.scale, w.lights.size(), lights);
  const double height = hi.z() - lo.z();
  if (height < 1.0 || height > 30.0) {
    std::fprintf(stderr,
                 "minav validate: warning: the world is %.3f m tall (expected the height of an "
                 "indoor scene; are world.up_axis and world.scale right?)\n",
                 height);
  }
  const auto& points = scenario.teach.waypoints;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const engine::Point2& p = points[i];
    if (p.x < lo.x() || p.x > hi.x() || p.y < lo.y() || p.y > hi.y()) {
      std::fprintf(stderr,
                   "minav validate: warning: teach.waypoints %zu (%.3f, %.3f) lies outside the "
                   "world's bounds (are world.up_axis and world.scale right?)\n",
                   i, p.x, p.y);
      break;
    }
  }
  // The poses the run puts the robot at, as a run checks them before it starts (after the
  // warnings, which often say why a pose does not fit).
  engine::check_placements(scenario, *engine::make_placement_checker(scenario, w));
}

}  // namespace

Command add_validate_command(CLI::App& root) {
  CLI::App* app = root.add_subcommand(
      "validate", "Load and check a scenario file (strict) and print the resolved scenario");
  struct Options {
    std::string scenario;
    std::vector<std::string> sets;
    bool check_files = false;
    bool fields = false;
  };
  auto options = std::make_shared<Options>();
  app->add_option("scenario", options->scenario, "scenario file (YAML)");
  app->add_option("--set", options->sets, "override a field: key.path=value (repeatable)")
      ->take_all();
  app->add_flag("--check-files", options->check_files,
                "also load the world a run needs, report its bounds in metres (stderr) and check "
                "that the start poses and kidnaps put the robot on its floor, clear of walls");
  app->add_flag("--fields", options->fields,
                "print the reference of every scenario field (Markdown table) and exit");

  auto run = [options]() -> int {
    if (options->fields) {
      const std::string table = engine::scenario_fields_markdown();
      std::fwrite(table.data(), 1, table.size(), stdout);
      return kExitOk;
    }
    if (options->scenario.empty()) {
      throw InputError("minav validate: expected a scenario file (or --fields)");
    }
    std::vector<engine::ScenarioOverride> overrides;
    for (const std::string& text : options->sets)
      overrides.push_back(engine::parse_override(text));
    const engine::Scenario scenario = engine::load_scenario(options->scenario, overrides);
    if (options->check_files) {
      engine::check_scenario_files(scenario);
      report_world(scenario);
    }
    const std::string text = engine::resolved_scenario_yaml(scenario);
    std::fwrite(text.data(), 1, text.size(), stdout);
    return kExitOk;
  };
  return Command{app, run};
}

}  // namespace minav::cli
