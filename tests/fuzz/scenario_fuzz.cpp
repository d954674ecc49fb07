// Fuzzes the scenario reader (sim::readScenario): JSON of a scenario file.
#include <sstream>

#include <anchorlab/sim/scenario.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  anchorlab::fuzz::refusesOnlyClearly([&] {
    std::istringstream in(anchorlab::fuzz::text(data, size));
    anchorlab::sim::readScenario(in, "fuzz.json");
  });
  return 0;
}
