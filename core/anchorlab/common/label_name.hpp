#pragma once

#include <string>

namespace anchorlab {

/// Whether `label` can name a class in every file that holds one (segment directories'
/// segments.csv, label stores' class labels): not empty, no blank, tab or carriage return at
/// either end, and no comma, quote or line break.
inline bool isPortableLabel(const std::string& label) {
  const char* const edges = " \t\r";
  return !label.empty() && label.find_first_not_of(edges) == 0 &&
         label.find_last_not_of(edges) == label.size() - 1 &&
         label.find_first_of(",\"\n\r") == std::string::npos;
}

}  // namespace anchorlab
