// Fuzzes loading a DDC program (reasoning::DdcFilter on a model file): the embedded
// SWI-Prolog reads it term by term, checks every clause and distribution, and samples the
// first belief with 8 particles. A bad program is refused with InputError naming the file and
// line; a clause that raises while the belief is sampled is std::runtime_error (the model's own
// error, as DdcFilter documents). Anything else is a finding.
//
// Only loading is fuzzed, not stepping: clause bodies are Prolog goals the user wrote, which the
// filter runs as given (a model is a program, trusted as one).
#include <stdexcept>

#include <anchorlab/reasoning/ddc_filter.hpp>

#include "fuzz_support.hpp"
#include "temp_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = anchorlab::fuzz::scratchFile("model.pl", anchorlab::fuzz::text(data, size));
  anchorlab::fuzz::refusesOnlyClearly([&] {
    anchorlab::reasoning::DdcFilter::Params params;
    params.particles = 8;
    try {
      const anchorlab::reasoning::DdcFilter filter(path, params);
    } catch (const anchorlab::InputError&) {
      throw;
    } catch (const std::runtime_error& raised) {
      if (std::string(raised.what()).empty()) {
        throw;
      }
    }
  });
  return 0;
}
