#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>
#include <vector>

namespace minav::engine::internal {

/// What a node is, for messages: "nothing", "'text'" (control characters as \xNN), "a list",
/// "a mapping".
[[nodiscard]] std::string describe_yaml_node(const YAML::Node& node);

/// "source:line:column" of a YAML mark (1-based).
[[nodiscard]] std::string at_mark(const std::string& source, const YAML::Mark& mark);

/// Every YAML document of `text`, as YAML::LoadAll gives them, but for a document that starts
/// with a ',': yaml-cpp 0.7's LoadAll never returns on one (its parser reports an empty document
/// there again and again without reading the ','). That throws YAML::ParserException at the ',',
/// like the other syntax errors, and so does a byte that is not UTF-8.
[[nodiscard]] std::vector<YAML::Node> load_yaml_documents(std::string_view text);

/// The one YAML document of `text` (a null node when it has none), for strict loaders. A NUL
/// byte, a byte that is not UTF-8, a syntax error, collections nested past yaml-cpp's limit and
/// text after the document (a second one, or text after a flow collection: YAML::Load would drop it
/// silently) throw minav::InputError naming `source:line:column`; `kind` names what the file should
/// hold ("a scenario", "a sweep") and `nesting` how deep its collections nest, for the messages.
[[nodiscard]] YAML::Node parse_yaml_document(std::string_view text, const std::string& source,
                                             const std::string& kind, int nesting);

/// Reads a text file of at most `max_bytes` for a strict loader; throws minav::InputError naming
/// the file when it is a folder, unreadable or too large (`expected` says what it should be).
[[nodiscard]] std::string read_text_file(const std::string& file, const std::string& expected,
                                         std::uintmax_t max_bytes);

}  // namespace minav::engine::internal
