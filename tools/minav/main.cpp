// The minav command-line interface: one subcommand per job (drive, render, register, ...).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <opencv2/core/utility.hpp>
#include <vector>

#include "core/error.hpp"
#include "tools/minav/command.hpp"

int main(int argc, char** argv) {
  // The run spreads its own work over the cores (mapping thread, paired registrations, the
  // renderer's threads); OpenCV's pool on top only spun its idle workers against them.
  cv::setNumThreads(1);
  using namespace minav::cli;
  CLI::App root{
      "minav: a closed-loop testbed for appearance-based navigation by mutual information"};
  root.require_subcommand(1);
  root.set_version_flag("--version", "minav 0.1.0");

  std::vector<Command> commands;
  commands.push_back(add_drive_command(root));
  commands.push_back(add_render_command(root));
  commands.push_back(add_register_command(root));
  commands.push_back(add_map_command(root));
  commands.push_back(add_localize_command(root));
  commands.push_back(add_run_command(root));
  commands.push_back(add_validate_command(root));

  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    root.exit(e);
    return kExitBadInput;
  }

  try {
    for (const Command& command : commands) {
      if (command.app->parsed())
        return command.run();
    }
  } catch (const minav::InputError& e) {
    std::fprintf(stderr, "minav: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "minav: internal error: %s\n", e.what());
    return 3;
  }
  return kExitBadInput;
}
