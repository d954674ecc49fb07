// Fuzzes CSV import into a label store (LabelStore::importCsv): all or nothing, so a refused
// file must also leave the store empty.
#include <filesystem>
#include <stdexcept>

#include <anchorlab/learning/label_store.hpp>

#include "fuzz_support.hpp"
#include "temp_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string csv = anchorlab::fuzz::scratchFile("import.csv", anchorlab::fuzz::text(data, size));
  const std::string store_path = anchorlab::fuzz::scratchFile("store.sqlite", "");
  anchorlab::learning::LabelStore store = anchorlab::learning::LabelStore::open(store_path);
  try {
    const std::size_t added = store.importCsv(csv);
    if (store.decisionCount() != added) {
      throw std::logic_error("importCsv: the count it returned is not what the store holds");
    }
    store.rows();
  } catch (const anchorlab::InputError&) {
    if (store.decisionCount() != 0) {
      throw std::logic_error("importCsv refused the file but kept some of its decisions");
    }
  }
  return 0;
}
