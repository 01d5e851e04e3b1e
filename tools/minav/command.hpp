#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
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
    throw InputError(where_what(flag, "value " + number_text(value) + " is not a finite number"));
  }
}

/// A CLI11 check for the value of a file or folder option (--out): CLI11 takes the next
/// argument as the value even when it is another option (`--out --quiet` would name a folder
/// "--quiet"); a value that starts with "--" is refused.
inline CLI::Validator not_an_option() {
  return CLI::Validator(
      [](std::string& input) -> std::string {
        if (input.rfind("--", 0) == 0)
          return "expected a path, got the option '" + input + "' (is the value missing?)";
        if (input.empty())
          return "expected a path, got an empty value";
        return "";
      },
      "PATH");
}

/// A CLI11 check for a seed: a whole decimal number in [0, 2^64 - 1]. CLI11 reads "-1" and
/// numbers past the range as the largest seed.
inline CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& input) -> std::string {
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(input.data(), input.data() + input.size(), v);
        if (ec != std::errc() || end != input.data() + input.size())
          return "expected a whole number in [0, 18446744073709551615], got '" + input + "'";
        return "";
      },
      "SEED");
}

/// A CLI11 check that a number lies in an interval, its ends excluded or included as
/// `open_low` and `open_high` say (CLI::Range includes both, and prints 1e-9 as 0.000000); the
/// message names the value and the interval.
inline CLI::Validator interval_check(double lo, double hi, bool open_low, bool open_high) {
  const std::string interval =
      (open_low ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + (open_high ? ")" : "]");
  return CLI::Validator(
      [=](std::string& input) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(input, v))
          return "Value " + input + " is not a number";
        const bool above = open_low ? v > lo : v >= lo;
        const bool below = open_high ? v < hi : v <= hi;
        if (!(above && below))
          return "Value " + input + " not in " + interval;
        return {};
      },
      "FLOAT in " + interval);
}

/// A number strictly between lo and hi.
inline CLI::Validator open_interval(double lo, double hi) {
  return interval_check(lo, hi, true, true);
}

/// A number above lo and at most hi.
inline CLI::Validator above_up_to(double lo, double hi) {
  return interval_check(lo, hi, true, false);
}

// Each subcommand lives in its own file and registers itself on the root app.
Command add_drive_command(CLI::App& root);
Command add_render_command(CLI::App& root);
Command add_register_command(CLI::App& root);
Command add_map_command(CLI::App& root);
Command add_localize_command(CLI::App& root);
Command add_run_command(CLI::App& root);
Command add_validate_command(CLI::App& root);
Command add_sweep_command(CLI::App& root);

}  // namespace minav::cli
