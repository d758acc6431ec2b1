// `coupler run CASE --out RUN/`.
//
// The coupling windows (DESIGN.md section 2) are not built yet. Until they are, a run starts the
// parts of the case that exist, the flume (caisson held fixed) and the DEM (no fluid forces), as
// two supervised processes side by side on the two cores, and says so; run.h5 links their files.
#include "run.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cosim/case.hpp"
#include "cosim/errors.hpp"
#include "cosim/h5.hpp"
#include "segment.hpp"
#include "supervisor.hpp"

#include <sys/wait.h>

namespace coupler {

int run_case(const cosim::RunOptions& o) {
  const cosim::Case c = cosim::load_case(o.case_file, o.overrides);
  const std::filesystem::path run_dir = o.out;
  std::filesystem::create_directories(run_dir);
  {
    std::ofstream keep(run_dir / "case.toml");
    keep << c.text_after_overrides();
  }
  const bool has_flume = c.has("flume"), has_dem = c.has("dem");
  if (!has_flume && !has_dem) c.fail("run", "the case has neither a [flume] nor a [dem] section: nothing to run");
  cosim::log_line("coupler", o.quiet,
                  "coupling windows are not built yet: running the flume (caisson fixed) and the DEM (no fluid "
                  "forces) side by side, uncoupled");

  remove_stale_segments();  // left in /dev/shm by runs that were killed outright
  const std::string bin = own_bin_dir();
  setenv("COSIM_PROGRESS", "plain", 1);  // two solvers, one terminal: plain log lines from each
  auto args_for = [&](const std::string& out) {
    std::vector<std::string> a{"run", o.case_file, "--out", out};
    for (const auto& s : o.overrides) a.insert(a.end(), {"--set", s});
    if (o.quiet) a.push_back("--quiet");
    return a;
  };
  std::vector<Child> children;
  if (has_flume) children.push_back(spawn("flume", bin + "/flume", args_for((run_dir / "flume.h5").string())));
  if (has_dem) children.push_back(spawn("dem", bin + "/dem", args_for((run_dir / "dem.h5").string())));
  int failed = supervise(children);

  std::vector<std::pair<std::string, std::pair<std::string, std::string>>> links;
  auto link_if = [&](const std::string& file, const std::string& name, const std::string& object) {
    try {
      if (std::filesystem::exists(run_dir / file) && cosim::h5::exists((run_dir / file).string(), object))
        links.push_back({name, {file, object}});
    } catch (const std::exception&) {
      // A side killed while creating its file leaves nothing to link; the run's error says why.
    }
  };
  link_if("flume.h5", "flume", "/");
  link_if("dem.h5", "dem", "/");
  link_if("flume.h5", "interface", "/interface");
  link_if("dem.h5", "caisson", "/caisson");
  cosim::h5::write_links((run_dir / "run.h5").string(), c.text_after_overrides(), links);

  if (int sig = cosim::interrupt_signal()) throw cosim::Interrupted{sig};
  if (failed >= 0 && WIFEXITED(children[static_cast<std::size_t>(failed)].status) &&
      WEXITSTATUS(children[static_cast<std::size_t>(failed)].status) == cosim::kExitBadInput)
    throw cosim::InputError(fmt::format("{} refused the case (see its message above); the other side was stopped",
                                        children[static_cast<std::size_t>(failed)].name));
  if (failed >= 0)
    throw cosim::RunError(fmt::format("{} failed ({}); the other side was stopped; files in {} keep what was written",
                                      children[static_cast<std::size_t>(failed)].name,
                                      describe_status(children[static_cast<std::size_t>(failed)].status),
                                      run_dir.string()));
  cosim::log_line("coupler", o.quiet, fmt::format("done: {}", (run_dir / "run.h5").string()));
  return cosim::kExitOk;
}

}  // namespace coupler
