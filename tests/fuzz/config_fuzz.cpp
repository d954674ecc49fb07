// Fuzzes the configuration: YAML laid over the defaults, then read by every stage, as
// `--config FILE` is.
#include <anchorlab/config/config.hpp>
#include <anchorlab/config/stage_params.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  anchorlab::fuzz::refusesOnlyClearly([&] {
    const anchorlab::config::Config config =
        anchorlab::config::Config::withOverrideText(anchorlab::fuzz::text(data, size), "fuzz.yaml");
    anchorlab::config::readStageParams(config);
  });
  return 0;
}
