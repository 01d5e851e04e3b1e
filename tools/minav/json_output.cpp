#include "tools/minav/json_output.hpp"

#include <cstdio>
#include <string>

namespace minav::cli {

void print_json(const nlohmann::ordered_json& object) {
  const std::string text = object.dump(2);
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

}  // namespace minav::cli
