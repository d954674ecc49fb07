#pragma once

// Helpers of the tests that talk to the embedded Prolog: temporary model files, and the one
// binding a goal gives a variable.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include <anchorlab/reasoning/prolog_engine.hpp>

namespace anchorlab::reasoning::test {

/// Writes `text` to a file called `name` in the temporary directory, unique to this process,
/// and returns its path.
inline std::string writeTempFile(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("anchorlab_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

/// The value (Prolog text) that the one solution of `goal` binds to `variable`; a test failure
/// and "" when there is not exactly one solution or it leaves `variable` unbound.
inline std::string bindingOf(const std::string& goal, const std::string& variable) {
  const std::vector<Bindings> rows = PrologEngine::instance().solutions(goal);
  EXPECT_EQ(rows.size(), 1u) << goal;
  if (rows.empty()) {
    return "";
  }
  for (const auto& [name, value] : rows.front()) {
    if (name == variable) {
      return value;
    }
  }
  ADD_FAILURE() << variable << " not bound by " << goal;
  return "";
}

/// bindingOf read as a number; NaN (and a test failure) when it is not one.
inline double numberOf(const std::string& goal, const std::string& variable) {
  const std::string value = bindingOf(goal, variable);
  try {
    return std::stod(value);
  } catch (const std::exception&) {
    ADD_FAILURE() << goal << ": " << variable << " = '" << value << "' is not a number";
    return NAN;
  }
}

}  // namespace anchorlab::reasoning::test
