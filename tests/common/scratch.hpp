// A test program's scratch folder in the temporary directory, NAME_PID, removed at the end of the
// program when every test passed (kept for inspection when one failed).
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

namespace cosim::test {

namespace detail {
inline std::set<std::filesystem::path>& scratch_dirs() {
  static std::set<std::filesystem::path> dirs;
  return dirs;
}
struct RemoveScratch : ::testing::Environment {
  void TearDown() override {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    std::error_code ec;
    for (const auto& d : scratch_dirs()) std::filesystem::remove_all(d, ec);
  }
};
inline const auto* const kRemoveScratch = ::testing::AddGlobalTestEnvironment(new RemoveScratch);
}  // namespace detail

/// temp/NAME_PID (not created), removed with the others when the program's tests all passed.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  detail::scratch_dirs().insert(d);
  return d;
}

}  // namespace cosim::test
