// Shared by the fuzz targets (tests/fuzz/*_fuzz.cpp). Each target is a libFuzzer entry point,
// LLVMFuzzerTestOneInput: it feeds the bytes to one reader of outside input and accepts the one
// way that reader is documented to refuse bad input, InputError. Anything else that escapes (any
// other exception, a crash, or what a sanitizer reports) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include <anchorlab/common/error.hpp>

namespace anchorlab::fuzz {

/// The input as text.
inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Splits a two-part input (a model and its sidecar) at the first kSeparator; the second part
/// is empty when there is none.
inline constexpr const char* kSeparator = "\n%%%%\n";
inline std::pair<std::string, std::string> twoParts(const std::string& input) {
  const std::size_t at = input.find(kSeparator);
  if (at == std::string::npos) {
    return {input, std::string()};
  }
  return {input.substr(0, at), input.substr(at + std::char_traits<char>::length(kSeparator))};
}

/// Runs `read`; a clear refusal (InputError with a message) is fine, an empty message is not.
template <typename Read>
void refusesOnlyClearly(Read read) {
  try {
    read();
  } catch (const InputError& refused) {
    if (std::string(refused.what()).empty()) {
      throw;  // a refusal must say what is wrong
    }
  }
}

}  // namespace anchorlab::fuzz
