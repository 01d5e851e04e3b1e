#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <functional>
#include <string>

#include "core/error.hpp"

namespace minav::cli {

/// Exit codes of the minav CLI.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;    ///< The job ran but failed its thresholds.
inline constexpr int kExitBadInput = 2;  ///< Bad command line, file or value.

/// A subcommand: its CLI11 node and what to run when it was chosen. `run` returns the exit code;
/// it may throw minav::InputError for bad input (mapped to exit code 2).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// Throws minav::InputError naming `flag` when `value` is NaN or infinite (CLI11's range checks
/// let NaN through).
inline void require_finite(const char* flag, double value) {
  if (!std::isfinite(value)) {
    throw InputError(
        where_what(flag, "value " + std::to_string(value) + " is not a finite number"));
  }
}

// Each subcommand lives in its own file and registers itself on the root app.
Command add_drive_command(CLI::App& root);
Command add_render_command(CLI::App& root);
Command add_register_command(CLI::App& root);
Command add_map_command(CLI::App& root);
Command add_localize_command(CLI::App& root);
Command add_run_command(CLI::App& root);
Command add_validate_command(CLI::App& root);

}  // namespace minav::cli
