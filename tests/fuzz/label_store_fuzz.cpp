// Fuzzes opening a label store file (SQLite bytes from anywhere) and reading everything in it:
// match labels, class labels and their patches as training segments.
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/class_labels.hpp>

#include "fuzz_support.hpp"
#include "temp_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = anchorlab::fuzz::scratchFile("fuzzed.sqlite", anchorlab::fuzz::text(data, size));
  anchorlab::fuzz::refusesOnlyClearly([&] {
    const anchorlab::learning::LabelStore store = anchorlab::learning::LabelStore::open(path);
    store.rows();
    store.pairs();
    store.decisionCount();
    anchorlab::pipeline::segmentsOfStore(store);
  });
  return 0;
}
