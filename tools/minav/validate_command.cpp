// minav validate SCENARIO.yaml [--set key.path=value ...]: loads a scenario as `minav run` does
// and prints the resolved scenario (every value a run would use) as YAML on stdout.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "engine/scenario/scenario_io.hpp"
#include "tools/minav/command.hpp"

namespace minav::cli {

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
                "also check that the files a run needs (the world) exist");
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
    if (options->check_files)
      engine::check_scenario_files(scenario);
    const std::string text = engine::resolved_scenario_yaml(scenario);
    std::fwrite(text.data(), 1, text.size(), stdout);
    return kExitOk;
  };
  return Command{app, run};
}

}  // namespace minav::cli
