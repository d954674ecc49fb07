#include <optional>

#include <anchorlab/common/json_text.hpp>

namespace anchorlab {
namespace {

bool isScalar(const nlohmann::ordered_json& value) {
  return !value.is_object() && !value.is_array();
}

// One line for a value made of scalars and lists of scalars only; nothing for anything deeper.
std::optional<std::string> oneLine(const nlohmann::ordered_json& value) {
  if (isScalar(value)) {
    return value.dump();
  }
  std::string text = value.is_array() ? "[" : "{";
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (value.is_object() ? !(isScalar(*it) || (it->is_array() && oneLine(*it))) : !isScalar(*it)) {
      return std::nullopt;
    }
    text += first ? "" : ", ";
    first = false;
    if (value.is_object()) {
      text += nlohmann::ordered_json(it.key()).dump() + ": ";
    }
    text += *oneLine(*it);
  }
  return text + (value.is_array() ? "]" : "}");
}

void writeText(const nlohmann::ordered_json& value, std::size_t indent, std::size_t width,
               std::string& out) {
  const std::optional<std::string> line = oneLine(value);
  if (line && (isScalar(value) || indent + line->size() <= width)) {
    out += *line;
    return;
  }
  const std::string pad(indent + 2, ' ');
  out += value.is_array() ? "[\n" : "{\n";
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    out += first ? "" : ",\n";
    first = false;
    out += pad;
    if (value.is_object()) {
      out += nlohmann::ordered_json(it.key()).dump() + ": ";
    }
    writeText(*it, indent + 2, width, out);
  }
  out += "\n" + std::string(indent, ' ') + (value.is_array() ? "]" : "}");
}

}  // namespace

std::string compactJsonText(const nlohmann::ordered_json& value, std::size_t width) {
  std::string text;
  writeText(value, 0, width, text);
  return text;
}

void requireCounts(const nlohmann::json& value, const std::string& what) {
  if (value.is_array() || value.is_object()) {
    for (const nlohmann::json& item : value) {
      requireCounts(item, what);
    }
  } else if (value.is_number() && !value.is_number_unsigned()) {
    throw std::invalid_argument(what + ": expected a whole number ≥ 0, got " + value.dump());
  }
}

}  // namespace anchorlab
