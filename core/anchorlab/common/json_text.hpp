#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace anchorlab {

/// Throws std::invalid_argument naming `what` unless every number in `value` (recursively) is
/// a whole number ≥ 0 that fits `std::size_t`. Call before nlohmann's get<std::size_t>, whose
/// conversion of a float out of range is undefined behaviour (found by fuzzing a sidecar).
void requireCounts(const nlohmann::json& value, const std::string& what);

/// `value` as JSON text laid out for people, like the shipped scenario files: a list of scalars
/// (numbers, strings, booleans, nulls), or an object of scalars and such lists, is written on
/// one line when that line, with its indent, is at most `width` characters; anything else has
/// one member per line, indented by two spaces per level. Keys keep their order; no final
/// newline. The text parses back to `value`.
std::string compactJsonText(const nlohmann::ordered_json& value, std::size_t width = 100);

}  // namespace anchorlab
