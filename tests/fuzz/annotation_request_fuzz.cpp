// Fuzzes what the node reads from any process on the ROS graph: an annotation request (and the
// reply the monitor reads), as JSON text.
#include <nlohmann/json.hpp>

#include <anchorlab/pipeline/annotation_protocol.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json document =
      nlohmann::json::parse(anchorlab::fuzz::text(data, size), nullptr, false);
  if (document.is_discarded()) {
    return 0;  // not JSON: the node refuses it before parsing a request
  }
  anchorlab::fuzz::refusesOnlyClearly(
      [&] { anchorlab::pipeline::requestFromJson(document, "fuzz request"); });
  anchorlab::fuzz::refusesOnlyClearly(
      [&] { anchorlab::pipeline::replyFromJson(document, "fuzz reply"); });
  return 0;
}
