// End to end: the paper's case, briefly, through the coupler; the output files follow the layout
// of DESIGN.md section 4 (checked by check_layout.py: root attributes, datasets and shapes, each
// series against its time, no NaN, the case attribute parses as TOML).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "cosim/h5.hpp"

namespace fs = std::filesystem;

TEST(Layout, PaperCaseOutputsFollowTheLayout) {
  fs::path run = fs::temp_directory_path() / ("cosim_layout_" + std::to_string(getpid()));
  fs::remove_all(run);
  std::string cmd = std::string(COSIM_BIN_DIR) + "/coupler run " + COSIM_SOURCE_DIR +
                    "/cases/takayama2004.toml --out " + run.string() +
                    " --set run.end_time=0.3 --set flume.output.fields_interval=0.1 --quiet";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  // The case text after overrides is in every file (checked first: it needs no checker).
  const std::string text = cosim::h5::read_attribute((run / "flume.h5").string(), "/", "case");
  EXPECT_NE(text.find("end_time = 0.3"), std::string::npos);
  EXPECT_EQ(text, cosim::h5::read_attribute((run / "dem.h5").string(), "/", "case"));
  EXPECT_EQ(text, cosim::h5::read_attribute((run / "run.h5").string(), "/", "case"));
  // The checker lives beside the project's checkout when it is there; the same checks of our own
  // otherwise would only duplicate it, so the test needs it.
  std::string checker = std::string(COSIM_SOURCE_DIR) + "/../shared/tools/check_layout.py";
  if (!fs::exists(checker)) GTEST_SKIP() << "check_layout.py not found beside the checkout";
  std::string check =
      "/usr/bin/python3 " + checker + " " + (run / "flume.h5").string() + " " + (run / "dem.h5").string();
  EXPECT_EQ(std::system(check.c_str()), 0) << check;
  if (!::testing::Test::HasFailure()) fs::remove_all(run);  // kept for a look when a check failed
}
