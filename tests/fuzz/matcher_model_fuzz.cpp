// Fuzzes a matcher model: OpenCV FileStorage text and its JSON sidecar, split at
// fuzz::kSeparator.
#include <anchorlab/anchoring/matcher_io.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Not a structured binding: C++17 lambdas cannot capture one.
  const std::pair<std::string, std::string> parts =
      anchorlab::fuzz::twoParts(anchorlab::fuzz::text(data, size));
  anchorlab::fuzz::refusesOnlyClearly(
      [&] { anchorlab::anchoring::loadMatcherFromText(parts.first, parts.second, "fuzz.yml"); });
  return 0;
}
