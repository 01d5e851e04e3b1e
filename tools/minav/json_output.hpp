#pragma once

#include <nlohmann/json.hpp>

namespace minav::cli {

/// Prints one JSON object on stdout, followed by a newline (what every subcommand reports).
void print_json(const nlohmann::ordered_json& object);

}  // namespace minav::cli
