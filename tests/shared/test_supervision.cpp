// A run's processes (DESIGN.md section 2, faults): when one side dies, the coupler stops the other,
// both files stay readable, and the coupler exits 1 naming the side; SIGTERM and Ctrl-C stop both
// with every file flushed and exit 143 and 130.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include "../common/scratch.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cosim/h5.hpp"

namespace fs = std::filesystem;
extern char** environ;

namespace {

// A small scene that runs until it is stopped: a still tank (flume) and a block resting on a wall (DEM).
const char* kEndless = R"([run]
end_time = 1.0e6

[output]
flush_interval = 0.2

[flume.grid]
x = [[0.0, 0.5, 0.02]]
y = [[0.0, 0.3, 0.02]]

[flume.time]
dt_max = 0.001

[flume.initial]
level = 0.15

[flume.output]
fields_interval = 0.05

[dem]
dt = 2e-5

[dem.output]
series_interval = 0.001
snapshot_interval = 0.05

[[dem.wall]]
points = [-1.0, 0.0, 1.0, 0.0]

[[dem.body]]
role = "caisson"
shape = "rectangle"
x0 = 0.0
y0 = 0.0
width = 0.1
height = 0.1
mass = 10.0
)";

struct Coupled {
  pid_t pid = -1;
  fs::path dir;
};

Coupled start(const std::string& name) {
  Coupled c;
  c.dir = cosim::test::scratch_dir("cosim_supervision_" + name);
  fs::remove_all(c.dir);
  fs::create_directories(c.dir);
  std::ofstream(c.dir / "endless.toml") << kEndless;
  std::string exe = std::string(COSIM_BIN_DIR) + "/coupler";
  std::string case_file = (c.dir / "endless.toml").string(), out = (c.dir / "run").string();
  std::vector<std::string> args{exe, "run", case_file, "--out", out, "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn(&c.pid, exe.c_str(), nullptr, nullptr, argv.data(), environ);
  return c;
}

/// Children of `parent` with the given executable name (from /proc).
pid_t child_named(pid_t parent, const std::string& name) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    std::ifstream stat(e.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    auto open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::string comm = line.substr(open + 1, close - open - 1);
    std::istringstream rest(line.substr(close + 2));
    char state;
    pid_t ppid;
    rest >> state >> ppid;
    if (ppid == parent && comm == name) return static_cast<pid_t>(std::stol(e.path().filename().string()));
  }
  return -1;
}

int wait_exit(pid_t pid, double timeout_s) {
  auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

/// Both files open and hold rows; run.h5 links them.
void expect_readable(const fs::path& run) {
  std::vector<std::uint64_t> shape;
  auto ft = cosim::h5::read((run / "flume.h5").string(), "/diagnostics/time", &shape);
  EXPECT_GT(ft.size(), 0u) << "the flume kept nothing";
  auto dt = cosim::h5::read((run / "dem.h5").string(), "/caisson/time", &shape);
  EXPECT_GT(dt.size(), 0u) << "the DEM kept nothing";
  auto linked = cosim::h5::read((run / "run.h5").string(), "/caisson/time", &shape);
  EXPECT_EQ(linked.size(), dt.size());
  std::string cmd = "/usr/bin/python3 -c \"import h5py,sys; [h5py.File(p,'r') for p in sys.argv[1:]]\" " +
                    (run / "flume.h5").string() + " " + (run / "dem.h5").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

/// Rows of a series in a file being written (0 while it cannot be read: not flushed yet, or a
/// flush in progress).
std::size_t rows(const fs::path& file, const std::string& dataset) {
  try {
    std::vector<std::uint64_t> shape;
    return cosim::h5::read(file.string(), dataset, &shape).size();
  } catch (const std::exception&) {
    return 0;
  }
}

/// Wait until both children run and both files hold flushed rows.
void wait_for_children(const Coupled& c) {
  auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < until) {
    if (child_named(c.pid, "flume") > 0 && child_named(c.pid, "dem") > 0 &&
        rows(c.dir / "run" / "flume.h5", "/diagnostics/time") > 0 &&
        rows(c.dir / "run" / "dem.h5", "/caisson/time") > 0)
      return;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ADD_FAILURE() << "the children did not start writing within 60 s";
}

}  // namespace

TEST(Supervision, ADeadSideStopsTheOther) {
  Coupled c = start("dead");
  wait_for_children(c);
  pid_t dem = child_named(c.pid, "dem"), flume = child_named(c.pid, "flume");
  ASSERT_GT(dem, 0);
  ASSERT_GT(flume, 0);
  kill(dem, SIGKILL);
  EXPECT_EQ(wait_exit(c.pid, 30), 1) << "the coupler should report a failed run";
  EXPECT_NE(kill(flume, 0), 0) << "the flume outlived the run";
  expect_readable(c.dir / "run");
}

TEST(Supervision, SigtermStopsBothAndFlushes) {
  Coupled c = start("term");
  wait_for_children(c);
  pid_t flume = child_named(c.pid, "flume");
  ASSERT_GT(flume, 0);
  kill(c.pid, SIGTERM);
  // Well inside the coupler's 10 s grace before SIGKILL: both solvers stop on SIGTERM themselves.
  EXPECT_EQ(wait_exit(c.pid, 8), 143);
  EXPECT_NE(kill(flume, 0), 0) << "the flume outlived the run";
  expect_readable(c.dir / "run");
}

TEST(Supervision, CtrlCStopsBothAndFlushes) {
  Coupled c = start("int");
  wait_for_children(c);
  kill(c.pid, SIGINT);
  EXPECT_EQ(wait_exit(c.pid, 8), 130);
  expect_readable(c.dir / "run");
}
