#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace anchorlab {

/// How much of a JSON document from outside (a message off the ROS graph) is read at all.
struct JsonBounds {
  /// Longest text, bytes; a longer one is refused before it is parsed.
  std::size_t max_bytes = 64 * 1024;
  /// Deepest nesting of arrays and objects (a top-level object is depth 1).
  int max_depth = 8;
};

/// Parses `text` within `bounds`. Throws InputError naming `source` when the text is longer than
/// allowed, is not UTF-8, nests too deep, or is not JSON. The message never quotes the text's
/// bytes, so a hostile document cannot write control characters to a terminal.
nlohmann::json parseBoundedJson(const std::string& text, const JsonBounds& bounds,
                                const std::string& source);

/// `line` with every control character (C0, DEL, and line breaks) replaced by '?' and cut to
/// `max_bytes`, so a message built from outside text cannot steer a terminal or forge lines.
std::string printableLine(const std::string& line, std::size_t max_bytes = 400);

/// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or code points past
/// U+10FFFF).
bool isUtf8(const std::string& text);

}  // namespace anchorlab
