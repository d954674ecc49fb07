#include <anchorlab/common/bounded_json.hpp>
#include <anchorlab/common/error.hpp>

namespace anchorlab {

bool isUtf8(const std::string& text) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const auto lead = static_cast<unsigned char>(text[i]);
    std::size_t length = 0;
    std::uint32_t code = 0;
    std::uint32_t least = 0;
    if (lead < 0x80) {
      ++i;
      continue;
    } else if ((lead & 0xE0) == 0xC0) {
      length = 2, code = lead & 0x1F, least = 0x80;
    } else if ((lead & 0xF0) == 0xE0) {
      length = 3, code = lead & 0x0F, least = 0x800;
    } else if ((lead & 0xF8) == 0xF0) {
      length = 4, code = lead & 0x07, least = 0x10000;
    } else {
      return false;
    }
    if (i + length > n) {
      return false;
    }
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) {
        return false;
      }
      code = (code << 6) | (next & 0x3F);
    }
    if (code < least || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
      return false;
    }
    i += length;
  }
  return true;
}

std::string printableLine(const std::string& line, std::size_t max_bytes) {
  std::string out = line.substr(0, max_bytes);
  for (char& c : out) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7F) {
      c = '?';
    }
  }
  // A cut inside a multi-byte character leaves a broken tail of at most 3 bytes: drop it.
  for (int tail = 0; tail < 3 && !out.empty() && !isUtf8(out); ++tail) {
    out.pop_back();
  }
  return out;
}

nlohmann::json parseBoundedJson(const std::string& text, const JsonBounds& bounds,
                                const std::string& source) {
  if (text.size() > bounds.max_bytes) {
    throw InputError(source + ": " + std::to_string(text.size()) + " bytes, more than the " +
                     std::to_string(bounds.max_bytes) + " allowed");
  }
  if (!isUtf8(text)) {
    throw InputError(source + ": not UTF-8");
  }
  // nlohmann's parser is iterative, but what it builds is not: refuse depth while parsing,
  // before a deep document exists.
  const auto depth_guard = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
    if ((event == nlohmann::json::parse_event_t::object_start ||
         event == nlohmann::json::parse_event_t::array_start) &&
        depth >= bounds.max_depth) {
      throw InputError(source + ": nested deeper than " + std::to_string(bounds.max_depth) +
                       " levels");
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, depth_guard);
  } catch (const nlohmann::json::parse_error& e) {
    // Byte position only: nlohmann's own message quotes the text it read.
    throw InputError(source + ": not JSON (syntax error at byte " + std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::exception&) {
    throw InputError(source + ": not JSON (a number out of range)");
  }
}

}  // namespace anchorlab
