// Running the `dem` executable from a test as a user runs it: a shell command with its output
// and exit code, the verification cases with their check scripts, the layout check of dem.h5.
// Outputs go to a folder of this test process, removed when every test passed.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace dem_cli {

inline const std::string kSrc = COSIM_SOURCE_DIR, kBin = COSIM_BIN_DIR, kLayout = DEM_LAYOUT_CHECK;
inline const std::string kOut = std::filesystem::temp_directory_path() / ("dem_cases_" + std::to_string(getpid()));

/// Remove the outputs when every test passed (kept for inspection otherwise).
struct CleanUp : ::testing::Environment {
  void TearDown() override {
    if (::testing::UnitTest::GetInstance()->Passed()) std::filesystem::remove_all(kOut);
  }
};
inline const auto* const kCleanUp = ::testing::AddGlobalTestEnvironment(new CleanUp);

struct Result {
  int code;
  std::string output;
};

inline Result sh(const std::string& cmd) {
  std::filesystem::create_directories(kOut);
  const std::string log = kOut + "/last.log";
  const int st = std::system((cmd + " > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, ss.str()};
}

inline std::string dem_run(const std::string& c, const std::string& out, const std::string& sets = "") {
  return kBin + "/dem run " + kSrc + "/cases/verification/" + c + " --quiet --out " + kOut + "/" + out + " " + sets;
}

inline void check_layout(const std::string& file) {
  if (!std::filesystem::exists(kLayout)) GTEST_SKIP() << "layout checker not found: " << kLayout;
  const Result r = sh("/usr/bin/python3 " + kLayout + " " + kOut + "/" + file);
  EXPECT_EQ(r.code, 0) << r.output;
}

/// Run a case, then its check script on the result; returns the script's output.
inline std::string run_and_check(const std::string& c, const std::string& out, const std::string& script,
                                 const std::string& sets = "", const std::string& check = "--check") {
  Result r = sh(dem_run(c, out, sets));
  EXPECT_EQ(r.code, 0) << r.output;
  r = sh(kSrc + "/tools/" + script + " " + check + " " + kOut + "/" + out);
  std::printf("%s", r.output.c_str());
  EXPECT_EQ(r.code, 0) << r.output;
  return r.output;
}

}  // namespace dem_cli
