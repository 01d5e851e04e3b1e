// The YAML reading that the strict loaders (scenarios, sweeps) share.
#include "engine/scenario/yaml_document.hpp"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "core/error.hpp"
#include "engine/scenario/scenario_schema.hpp"

namespace minav::engine::internal {

std::string describe_yaml_node(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar: {
      std::string text(1, '\'');
      text += printable(node.Scalar());
      text += '\'';
      return text;
    }
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

std::string at_mark(const std::string& source, const YAML::Mark& mark) {
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

YAML::Node parse_yaml_document(std::string_view text, const std::string& source,
                               const std::string& kind, int nesting) {
  // yaml-cpp reads text with NUL bytes as UTF-16 or UTF-32 and reports garbled keys.
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    const auto line =
        1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
    throw InputError(
        where_what(source + ":" + std::to_string(line), "a NUL byte (expected a UTF-8 text file)"));
  }
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(std::string(text));
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's message for it is "bad file".
    throw InputError(where_what(at_mark(source, e.mark),
                                "YAML collections nested more than " + std::to_string(e.depth()) +
                                    " deep (expected " + kind + ": its collections nest at most " +
                                    std::to_string(nesting) + " deep)"));
  } catch (const YAML::ParserException& e) {
    throw InputError(where_what(at_mark(source, e.mark), "YAML syntax error: " + e.msg));
  }
  // A bare "---" or "..." at the end starts an empty document, which is valid YAML.
  while (documents.size() > 1 && documents.back().IsNull())
    documents.pop_back();
  if (documents.size() > 1) {
    const std::string what = kind.substr(kind.find(' ') + 1);
    throw InputError(where_what(at_mark(source, documents[1].Mark()),
                                "text after the " + what + " (expected one YAML document)"));
  }
  return documents.empty() ? YAML::Node() : documents[0];
}

std::string read_text_file(const std::string& file, const std::string& expected,
                           std::uintmax_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(where_what(file, "is a directory (expected " + expected + ")"));
  if (const std::string why = unreadable_file_reason(file); !why.empty())
    throw InputError(where_what(file, why + " (expected " + expected + ")"));
  if (const std::uintmax_t size = std::filesystem::file_size(file, ec); !ec && size > max_bytes) {
    throw InputError(where_what(file, std::to_string(size) + " bytes (expected " + expected +
                                          " of at most " + std::to_string(max_bytes >> 20) +
                                          " MB)"));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(where_what(file, "cannot open the file (expected " + expected + ")"));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace minav::engine::internal
