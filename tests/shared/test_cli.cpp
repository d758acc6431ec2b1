// The command-line contract (DESIGN.md section 1): bad input exits 2 with a message naming the
// file, line and key; --help and schema exit 0. Run against the coupler executable, which loads
// and checks the whole case before it starts anything.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {
struct Result {
  int code;
  std::string output;
};

Result run(const std::string& args) {
  std::string cmd = std::string(COSIM_BIN_DIR) + "/coupler " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string write_case(const std::string& name, const std::string& text) {
  fs::path dir = fs::temp_directory_path() / "cosim_test_cli";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}
}  // namespace

TEST(Cli, UnknownKeyExits2WithLineAndSuggestion) {
  auto f = write_case("unknown.toml", "[run]\nend_time = 1.0\n\n[coupling]\nschem = \"serial\"\n");
  Result r = run("run " + f);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown.toml:5: unknown key 'coupling.schem' (did you mean 'coupling.scheme'?)"),
            std::string::npos)
      << r.output;
}

TEST(Cli, OutOfRangeAndBadOverrideExit2) {
  auto f = write_case("range.toml", "[run]\nend_time = 1.0\n[coupling]\nmax_window = 0.0\n");
  Result r = run("run " + f);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("range.toml:4: coupling.max_window = 0.0: out of range, allowed > 0 s"), std::string::npos)
      << r.output;
  auto g = write_case("ok.toml", "[run]\nend_time = 1.0\n");
  Result s = run("run " + g + " --set run.end_time=soon");
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.output.find("--set run.end_time=soon: run.end_time = \"soon\": expected number"), std::string::npos)
      << s.output;
}

TEST(Cli, MalformedTomlExits2WithLineAndColumn) {
  auto f = write_case("broken.toml", "[run]\nend_time = 1.0\n[coupling\n");
  Result r = run("run " + f);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("broken.toml:3:"), std::string::npos) << r.output;
}

TEST(Cli, MissingFileAndArgumentsExit2) {
  EXPECT_EQ(run("run /nonexistent/case.toml").code, 2);
  EXPECT_EQ(run("run").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
}

TEST(Cli, HelpAndSchemaExit0) {
  Result h = run("--help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.output.find("run"), std::string::npos);
  EXPECT_NE(h.output.find("schema"), std::string::npos);
  Result s = run("schema");
  EXPECT_EQ(s.code, 0);
  EXPECT_NE(s.output.find("run.end_time"), std::string::npos);
  EXPECT_NE(s.output.find("coupling.scheme"), std::string::npos);
  EXPECT_EQ(run("--help-keys").code, 0);
}
