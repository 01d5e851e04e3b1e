// The YAML reading that the strict loaders (scenarios, sweeps) share.
#include "engine/scenario/yaml_document.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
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

namespace {

// Notes where each document starts; the events themselves are not needed.
class DocumentStarts : public YAML::EventHandler {
 public:
  YAML::Mark start;
  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// Where the first byte of `text` that is not part of a UTF-8 character is (RFC 3629: no
// overlong forms, no surrogates, nothing past U+10FFFF), or npos.
std::size_t first_non_utf8(std::string_view text) {
  constexpr std::uint32_t kSmallest[] = {0, 0x80, 0x800, 0x10000};  // by continuation bytes
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    if (lead < 0x80) {
      ++i;
      continue;
    }
    std::size_t more = 0;
    std::uint32_t code = 0;
    if ((lead & 0xE0) == 0xC0) {
      more = 1;
      code = lead & 0x1Fu;
    } else if ((lead & 0xF0) == 0xE0) {
      more = 2;
      code = lead & 0x0Fu;
    } else if ((lead & 0xF8) == 0xF0) {
      more = 3;
      code = lead & 0x07u;
    } else {
      return i;
    }
    if (text.size() - i <= more)
      return i;
    for (std::size_t k = 1; k <= more; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80)
        return i;
      code = (code << 6) | (next & 0x3Fu);
    }
    if (code < kSmallest[more] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
      return i;
    i += more + 1;
  }
  return std::string_view::npos;
}

// The mark (0-based line and column, in bytes) of position `at` of `text`.
YAML::Mark mark_at(std::string_view text, std::size_t at) {
  const std::string_view before = text.substr(0, at);
  const std::size_t newline = before.rfind('\n');
  YAML::Mark mark;
  mark.pos = static_cast<int>(at);
  mark.line = static_cast<int>(std::count(before.begin(), before.end(), '\n'));
  mark.column = static_cast<int>(newline == std::string_view::npos ? at : at - newline - 1);
  return mark;
}

std::string non_utf8_what(char byte) {
  char text[80];
  std::snprintf(text, sizeof text, "byte 0x%02x is not UTF-8 (expected a UTF-8 text file)",
                static_cast<unsigned char>(byte));
  return text;
}

}  // namespace

std::vector<YAML::Node> load_yaml_documents(std::string_view text) {
  if (const std::size_t bad = first_non_utf8(text); bad != std::string_view::npos)
    throw YAML::ParserException(mark_at(text, bad), non_utf8_what(text[bad]));
  const std::string owned(text);
  // A first pass with yaml-cpp's parser alone: a document that starts where the one before it
  // started is the parser not moving on (the ',' LoadAll would loop on forever).
  std::istringstream in(owned);
  YAML::Parser parser(in);
  DocumentStarts starts;
  std::optional<std::size_t> previous;
  while (parser.HandleNextDocument(starts)) {
    if (previous == static_cast<std::size_t>(starts.start.pos)) {
      const std::size_t at = *previous;
      const std::string what =
          at < owned.size() && owned[at] == ','
              ? "unexpected ',' (a comma separates the items of a [list] or a {mapping})"
              : "the parser cannot read on from here";
      throw YAML::ParserException(starts.start, what);
    }
    previous = static_cast<std::size_t>(starts.start.pos);
  }
  return YAML::LoadAll(owned);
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
  // yaml-cpp passes other bytes that are not UTF-8 through, and its emitter writes U+FFFD in their
  // place: a resolved scenario would not read back the same.
  if (const std::size_t bad = first_non_utf8(text); bad != std::string_view::npos)
    throw InputError(where_what(at_mark(source, mark_at(text, bad)), non_utf8_what(text[bad])));
  std::vector<YAML::Node> documents;
  try {
    documents = load_yaml_documents(text);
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
