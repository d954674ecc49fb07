// Fuzzes the percept sequence reader (pipeline::readPerceptSequence): JSON Lines.
#include <sstream>

#include <anchorlab/pipeline/percept_sequence.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  anchorlab::fuzz::refusesOnlyClearly([&] {
    std::istringstream in(anchorlab::fuzz::text(data, size));
    anchorlab::pipeline::readPerceptSequence(in, "fuzz.jsonl");
  });
  return 0;
}
