// Child processes of a run: flume and dem, started from the coupler's own bin/ folder.
#pragma once
#include <sys/types.h>
#include <string>
#include <vector>

namespace coupler {

struct Child {
  std::string name;  // "flume", "dem"
  pid_t pid = -1;
  int status = 0;  // raw wait status once ended
  bool running = false;
};

/// Folder of the running executable (build/bin/), where flume and dem are looked up.
std::string own_bin_dir();

/// Start `exe` with `args`; stdout and stderr are inherited, so their log lines reach the user.
Child spawn(const std::string& name, const std::string& exe, const std::vector<std::string>& args);

/// Cores of their own for the solvers (coupling.pin_cores): the flume the first `flume_threads`
/// of this process's allowed CPUs, the DEM the next `dem_threads`. Empty sets, and `why_not`, when
/// there are too few CPUs, flume_threads is 0 (all cores) or COSIM_NO_PIN is set (a study running
/// jobs side by side).
struct CorePlan {
  std::vector<int> flume, dem;
  std::string why_not;
  bool pinned() const { return !flume.empty(); }
};
CorePlan plan_cores(int flume_threads, int dem_threads);

/// Whether the child still runs; an ended one is reaped at once (its status kept).
bool still_running(Child& c);

/// Wait until every child has ended. When one fails (non-zero exit or a signal), or when the
/// coupler gets SIGINT/SIGTERM, the others get SIGTERM, so that they flush their files and stop;
/// past `grace_s` seconds they get SIGKILL. Returns the index of the first child that failed, or -1.
int supervise(std::vector<Child>& children, double grace_s = 10.0);

/// "exit 0", "exit 2", "killed by signal 9" for a wait status.
std::string describe_status(int status);
bool succeeded(int status);

}  // namespace coupler
