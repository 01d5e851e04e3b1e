#include "core/error.hpp"

namespace minav {

std::string where_what(const std::string& where, const std::string& what) {
  return where.empty() ? what : where + ": " + what;
}

}  // namespace minav
