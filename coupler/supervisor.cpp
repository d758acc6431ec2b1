#include "supervisor.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "cosim/cli.hpp"
#include "cosim/cpus.hpp"
#include "cosim/errors.hpp"

extern char** environ;

namespace coupler {

std::string own_bin_dir() {
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw cosim::RunError("cannot find the coupler's own folder (/proc/self/exe)");
  return exe.parent_path().string();
}

Child spawn(const std::string& name, const std::string& exe, const std::vector<std::string>& args) {
  if (access(exe.c_str(), X_OK) != 0)
    throw cosim::RunError(fmt::format("{} not found at {} (build it: cmake --build build)", name, exe));
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // Whoever started us may ignore SIGCHLD, which would make the children unwaitable.
  signal(SIGCHLD, SIG_DFL);
  // The children end with the coupler even if it is killed outright (cli_main reads this).
  setenv("COSIM_PARENT_PID", std::to_string(getpid()).c_str(), 1);
  Child c{name, -1, 0, false};
  if (int rc = posix_spawn(&c.pid, exe.c_str(), nullptr, nullptr, argv.data(), environ); rc != 0)
    throw cosim::RunError(fmt::format("cannot start {}: {}", exe, std::strerror(rc)));
  c.running = true;
  return c;
}

CorePlan plan_cores(int flume_threads, int dem_threads) {
  CorePlan p;
  if (std::getenv("COSIM_NO_PIN")) {
    p.why_not = "jobs side by side";
    return p;
  }
  if (flume_threads < 1) {
    p.why_not = "flume.solver.threads = 0";
    return p;
  }
  const std::vector<int> cpus = cosim::allowed_cpus();
  const std::size_t nf = std::size_t(flume_threads), nd = std::size_t(std::max(1, dem_threads));
  if (cpus.size() < nf + nd) {
    p.why_not = fmt::format("{} allowed CPU{}, the solvers' threads need {}", cpus.size(), cpus.size() == 1 ? "" : "s",
                            nf + nd);
    return p;
  }
  p.flume.assign(cpus.begin(), cpus.begin() + long(nf));
  p.dem.assign(cpus.begin() + long(nf), cpus.begin() + long(nf + nd));
  return p;
}

bool succeeded(int status) { return WIFEXITED(status) && WEXITSTATUS(status) == 0; }

std::string describe_status(int status) {
  if (WIFEXITED(status)) return fmt::format("exit {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return fmt::format("killed by signal {}", WTERMSIG(status));
  return "ended";
}

bool still_running(Child& c) {
  if (!c.running) return false;
  int status = 0;
  const pid_t r = waitpid(c.pid, &status, WNOHANG);
  if (r == 0) return true;
  c.running = false;
  c.status = r == c.pid ? status : 0x100;  // not our child any more (ECHILD): as "exit 1"
  return false;
}

int supervise(std::vector<Child>& children, double grace_s) {
  int first_failed = -1;
  bool stopping = false;
  std::chrono::steady_clock::time_point stop_time{};
  auto stop_all = [&](int sig) {
    for (auto& c : children)
      if (c.running) {
        kill(c.pid, sig);
        if (sig == SIGTERM) kill(c.pid, SIGCONT);  // a stopped (hung) child handles SIGTERM only when resumed
      }
  };
  for (;;) {
    bool any = false;
    for (std::size_t i = 0; i < children.size(); ++i) {
      auto& c = children[i];
      if (!c.running) continue;
      int status = 0;
      pid_t r = waitpid(c.pid, &status, WNOHANG);
      if (r < 0) {  // not our child any more (ECHILD): it has ended and cannot be waited for
        c.running = false;
        c.status = 0x100;  // as "exit 1"
        if (first_failed < 0) first_failed = static_cast<int>(i);
      } else if (r == c.pid) {
        c.running = false;
        c.status = status;
        if (!succeeded(status) && first_failed < 0) first_failed = static_cast<int>(i);
      } else {
        any = true;
      }
    }
    if (!any) break;
    if (!stopping && (first_failed >= 0 || cosim::interrupt_signal())) {
      stopping = true;
      stop_time = std::chrono::steady_clock::now();
      stop_all(SIGTERM);
    }
    if (stopping && std::chrono::duration<double>(std::chrono::steady_clock::now() - stop_time).count() > grace_s)
      stop_all(SIGKILL);
    // Children end rarely; a 20 ms poll costs nothing and keeps the supervisor off the cores.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return first_failed;
}

}  // namespace coupler
