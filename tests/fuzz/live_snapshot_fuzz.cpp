// Fuzzes the live snapshot the monitor window reads from a node (pipeline::snapshotFromJson).
#include <nlohmann/json.hpp>

#include <anchorlab/pipeline/snapshot_json.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json document =
      nlohmann::json::parse(anchorlab::fuzz::text(data, size), nullptr, false);
  if (document.is_discarded()) {
    return 0;
  }
  anchorlab::fuzz::refusesOnlyClearly(
      [&] { anchorlab::pipeline::snapshotFromJson(document, "fuzz snapshot"); });
  return 0;
}
