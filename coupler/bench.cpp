#include "bench.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "cosim/cli.hpp"
#include "cosim/errors.hpp"
#include "endpoint.hpp"
#include "scheme.hpp"
#include "segment.hpp"
#include "supervisor.hpp"

namespace coupler {

namespace {

constexpr std::uint32_t kMostPanels = 65536;  // the payload's values tell panel and window apart
constexpr double kWindow = 1.0;               // s: each window's size (the stand-ins have no physics)

struct Options {
  std::uint32_t panels = 512;
  long windows = 20000;
  std::string scheme = "parallel", layout = "coordinator";
  double heartbeat_timeout = 5.0;
  double flume_us = 0, dem_us = 0;  // work per window (a busy loop), to model a solver's window
  std::string fault;                // the DEM stand-in "fails", "dies", "hangs" or "corrupts" at window kFaultWindow
  std::string side, segment, samples;
};
constexpr std::uint64_t kFaultWindow = 100;

long warmup_of(long windows) { return std::max(200L, windows / 10); }
Scheme scheme_of(const Options& o) { return o.scheme == "serial" ? Scheme::Serial : Scheme::Parallel; }

/// The pressure the flume writes on panel i in window `seq`, and the velocity the DEM answers.
double pressure_of(std::uint64_t seq, std::size_t i) { return double(seq) * kMostPanels + double(i); }

/// The same panel rows on both sides, so that the handshake's hash agrees.
std::vector<double> stand_in_panels(std::uint32_t n) {
  std::vector<double> rows;
  for (std::uint32_t i = 0; i < n; ++i) rows.insert(rows.end(), {0.01 * i, 0.0, 0.0, 1.0, 0.01});
  return rows;
}

/// A solver's work in a window, modelled: the core kept busy for `us` microseconds.
void busy(double us) {
  const std::int64_t until = monotonic_ns() + static_cast<std::int64_t>(us * 1e3);
  while (monotonic_ns() < until) {}
}

/// The DEM's misbehaviour at kFaultWindow (for the fault checks of a layout).
void misbehave(const std::string& fault) {
  if (fault == "fails") throw cosim::RunError("stand-in fault: a reported error");
  if (fault == "dies") _exit(3);
  if (fault == "hangs")  // no heartbeat any more; a signal still stops it
    for (;;) {
      cosim::check_interrupt();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

int stand_in_dem(const Options& o, Endpoint& ep) {
  const std::uint64_t lag = o.scheme == "serial" ? 0 : 1;  // windows between the flume's write and our read
  while (auto w = ep.next_window()) {
    if (w->seq == kFaultWindow && !o.fault.empty()) misbehave(o.fault);
    const auto p = ep.pressure_in();
    const auto v = ep.velocity_out();
    const bool check = w->seq > lag;
    busy(o.dem_us);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (check && p[i] != pressure_of(w->seq - lag, i))
        throw cosim::RunError(fmt::format("stand-in dem: window {}: panel {} has pressure {}, expected {}", w->seq, i,
                                          p[i], pressure_of(w->seq - lag, i)));
      v[2 * i] = p[i] + 0.5, v[2 * i + 1] = -p[i];
    }
    if (w->seq == kFaultWindow && o.fault == "corrupts") v[0] += 1;  // the flume's check must see it
    ep.finish_window(0.0, 0.0, 1);
  }
  return ep.state() == RunState::Finished ? cosim::kExitOk : cosim::kExitRunFailed;
}

/// The flume's work in a window: check the velocities (the DEM's answer to the pressures of
/// window seq - lag), write this window's pressures.
void flume_window(Endpoint& ep, std::uint64_t seq, std::uint64_t lag) {
  const auto v = ep.velocity_in();
  const auto p = ep.pressure_out();
  const bool check = seq > lag;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (check && (v[2 * i] != pressure_of(seq - lag, i) + 0.5 || v[2 * i + 1] != -pressure_of(seq - lag, i)))
      throw cosim::RunError(fmt::format("stand-in flume: window {}: panel {} has velocity ({}, {}), expected ({}, {})",
                                        seq, i, v[2 * i], v[2 * i + 1], pressure_of(seq - lag, i) + 0.5,
                                        -pressure_of(seq - lag, i)));
    p[i] = pressure_of(seq, i);
  }
}

/// The in-solver layout, the flume's side: it opens each window itself (the same window_size
/// as the coordinator's), hands the DEM its window and waits for the DEM's answer; the buffer
/// swaps are the coordinator's. Returns false when the run stopped (a fault, a signal).
template <class Window>
bool lead_windows(const Options& o, Endpoint& ep, Window&& window) {
  Segment seg = Segment::attach(o.segment);
  Header& h = seg.header();
  SideBlock &me = h.side[0], &dem = h.side[1];
  const pid_t parent = getppid();
  auto keep_waiting = [&] {
    ep.heartbeat();
    if (cosim::interrupt_signal() || getppid() != parent) return false;
    return h.state.load() == static_cast<std::uint32_t>(RunState::Running);
  };
  while (h.state.load() == static_cast<std::uint32_t>(RunState::Ready)) {  // until the coupler says Running
    ep.heartbeat();
    if (cosim::interrupt_signal() || getppid() != parent) return false;
    usleep(200);
  }
  const bool serial = o.scheme == "serial";
  const double t_end = kWindow * double(o.windows + warmup_of(o.windows));
  double t = 0;
  while (t < t_end - 1e-9 * t_end) {
    if (h.state.load() != static_cast<std::uint32_t>(RunState::Running)) return false;
    const double dt = window_size(me.proposed_dt, h.max_window, t, t_end);
    h.window_start = t;
    h.window_end = t + dt;
    h.window_seq.fetch_add(1);
    me.go.post();
    if (!serial) dem.go.post();
    const auto w = ep.next_window();
    if (!w) return false;
    window(*w);
    while (me.done.try_wait()) {}  // our own finish_window's post: nobody else waits for it
    if (serial) {
      h.pressure_read.store(1 - h.pressure_read.load());
      dem.go.post();
    }
    if (!wait_on(dem.done, keep_waiting) || dem.error_code.load() != 0) return false;
    if (!serial) h.pressure_read.store(1 - h.pressure_read.load());
    h.velocity_read.store(1 - h.velocity_read.load());
    t = h.window_end;
  }
  h.state.store(static_cast<std::uint32_t>(RunState::Finished));
  dem.go.post();
  me.go.post();
  return !ep.next_window();  // the run is over for the flume's endpoint too
}

int stand_in_flume(const Options& o, Endpoint& ep) {
  const std::uint64_t lag = o.scheme == "serial" ? 1 : 2;  // the velocities answer window seq - lag
  std::vector<std::int64_t> starts;
  starts.reserve(std::size_t(o.windows + warmup_of(o.windows)) + 1);
  auto window = [&](const Endpoint::Window& w) {
    starts.push_back(monotonic_ns());
    busy(o.flume_us);
    flume_window(ep, w.seq, lag);
    ep.finish_window(kWindow, 0.0);
  };
  bool finished = false;
  if (o.layout == "in-solver") {
    finished = lead_windows(o, ep, window);
  } else {
    while (auto w = ep.next_window()) window(*w);
    finished = ep.state() == RunState::Finished;
  }
  if (!finished) return cosim::kExitRunFailed;
  std::ofstream out(o.samples, std::ios::binary);
  for (std::size_t k = 1; k < starts.size(); ++k) {
    const double us = double(starts[k] - starts[k - 1]) * 1e-3;
    out.write(reinterpret_cast<const char*>(&us), sizeof us);
  }
  if (!out) throw cosim::RunError("stand-in flume: cannot write " + o.samples);
  return cosim::kExitOk;
}

int stand_in(const Options& o) {
  // Ended with the coupler, as the real solvers are (cli_main does this for them).
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  const Side side = o.side == "flume" ? Side::Flume : Side::Dem;
  Endpoint ep(o.segment, side, 30.0);
  const std::vector<double> rows = stand_in_panels(o.panels);
  try {
    if (side == Side::Flume)
      ep.publish_panels(rows, kWindow);
    else
      (void)ep.wait_panels();
    if (const std::string m = ep.handshake(rows, {kWindow, 0, o.scheme == "serial" ? 1u : 0u}); !m.empty())
      throw cosim::RunError("coupling handshake: " + m);
    return side == Side::Flume ? stand_in_flume(o, ep) : stand_in_dem(o, ep);
  } catch (const cosim::Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    if (ep.state() != RunState::Failed) ep.fail(e.what());
    throw;
  }
}

std::vector<std::string> stand_in_args(const Options& o, const std::string& side, const std::string& segment,
                                       const std::string& samples) {
  std::vector<std::string> a{"stand-in",
                             "--side",
                             side,
                             "--segment",
                             segment,
                             "--panels",
                             std::to_string(o.panels),
                             "--windows",
                             std::to_string(o.windows),
                             "--scheme",
                             o.scheme,
                             "--layout",
                             o.layout,
                             "--samples",
                             samples,
                             "--flume-us",
                             std::to_string(o.flume_us),
                             "--dem-us",
                             std::to_string(o.dem_us)};
  if (!o.fault.empty() && side == "dem") a.insert(a.end(), {"--fault", o.fault});
  return a;
}

int bench(const Options& o) {
  remove_stale_segments();
  Segment seg = Segment::create(unique_segment_name(), o.panels);
  Header& h = seg.header();
  h.max_window = kWindow;
  h.mode = 0;
  h.scheme = o.scheme == "serial" ? 1 : 0;
  const std::filesystem::path samples =
      std::filesystem::temp_directory_path() / fmt::format("coupler-bench-{}.samples", getpid());
  struct RemoveSamples {
    std::filesystem::path p;
    ~RemoveSamples() { std::filesystem::remove(p); }
  } remove_samples{samples};
  setenv("COSIM_PARENT_PID", std::to_string(getpid()).c_str(), 1);
  const std::string exe = own_bin_dir() + "/coupler";
  std::vector<Child> children;
  children.push_back(spawn("flume", exe, stand_in_args(o, "flume", seg.name(), samples.string())));
  children.push_back(spawn("dem", exe, stand_in_args(o, "dem", seg.name(), samples.string())));
  auto alive = [&](Side s) { return still_running(children[static_cast<std::size_t>(s)]); };
  Coordinator coord(seg, scheme_of(o), kWindow, o.heartbeat_timeout, alive);
  try {
    coord.wait_ready(60.0);
    if (o.layout == "coordinator") {
      const double t_end = kWindow * double(o.windows + warmup_of(o.windows));
      for (double t = 0; t < t_end - 1e-9 * t_end;) t = coord.run_window(t, t_end).t_end;
      coord.finish();
    } else {  // in-solver: supervise off the data path until the flume's side closes the run
      while (h.state.load() != static_cast<std::uint32_t>(RunState::Finished)) {
        try {
          coord.check_sides();
        } catch (const PartnerFailed&) {
          if (h.state.load() == static_cast<std::uint32_t>(RunState::Finished))
            break;  // it ended after the last window
          throw;
        }
        if (int sig = cosim::interrupt_signal()) throw cosim::Interrupted{sig};
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    }
  } catch (...) {
    coord.abort();  // a side failed (PartnerFailed names it) or a signal came: stop both, then say so
    supervise(children);
    throw;
  }
  supervise(children);
  if (int sig = cosim::interrupt_signal()) throw cosim::Interrupted{sig};
  for (const Child& ch : children)
    if (!succeeded(ch.status))
      throw cosim::RunError(fmt::format("stand-in {} ended with {}", ch.name, describe_status(ch.status)));

  std::vector<double> us;
  {
    std::ifstream in(samples, std::ios::binary);
    for (double v; in.read(reinterpret_cast<char*>(&v), sizeof v);) us.push_back(v);
  }
  const auto drop = static_cast<std::size_t>(warmup_of(o.windows));
  if (us.size() <= drop)
    throw cosim::RunError(fmt::format("the flume's side timed {} windows, fewer than the {} dropped", us.size(), drop));
  us.erase(us.begin(), us.begin() + static_cast<std::ptrdiff_t>(drop));
  std::sort(us.begin(), us.end());
  auto q = [&](double f) {
    return us[std::min(us.size() - 1, static_cast<std::size_t>(f * double(us.size() - 1) + 0.5))];
  };
  std::printf("panels %u median_us %.2f p99_us %.2f\n", o.panels, q(0.5), q(0.99));
  return cosim::kExitOk;
}

}  // namespace

int bench_main(int argc, char** argv) {
  cosim::install_signal_handlers();
  return cosim::guarded_main("coupler", [&]() -> int {
    CLI::App app{"coupler bench: the round trip of one coupling window between stand-in solvers", "coupler"};
    app.require_subcommand(1, 1);
    Options o;
    auto common = [&](CLI::App* c) {
      c->add_option("--panels", o.panels, "Panels exchanged each way")
          ->check(CLI::Range(std::uint32_t(1), kMostPanels))
          ->capture_default_str();
      c->add_option("--windows", o.windows, "Windows timed (after a tenth more, at least 200, dropped)")
          ->check(CLI::Range(1L, 10000000L))
          ->capture_default_str();
      c->add_option("--scheme", o.scheme, "Coupling scheme")
          ->check(CLI::IsMember({"parallel", "serial"}))
          ->capture_default_str();
      c->add_option("--layout", o.layout, "Where the window logic runs")
          ->check(CLI::IsMember({"coordinator", "in-solver"}))
          ->capture_default_str();
      c->add_option("--flume-us", o.flume_us, "Work of the flume's side per window (us of a busy loop)")
          ->check(CLI::Range(0.0, 1e6))
          ->capture_default_str();
      c->add_option("--dem-us", o.dem_us, "Work of the DEM's side per window (us of a busy loop)")
          ->check(CLI::Range(0.0, 1e6))
          ->capture_default_str();
      c->add_option("--fault", o.fault, "The DEM stand-in fails, dies, hangs or corrupts a velocity at window 100")
          ->check(CLI::IsMember({"fails", "dies", "hangs", "corrupts"}));
    };
    auto* b = app.add_subcommand("bench", "Time the window round trip between two stand-in solvers");
    common(b);
    b->add_option("--heartbeat-timeout", o.heartbeat_timeout, "s without a heartbeat before a side is hung")
        ->check(CLI::Range(0.1, 3600.0))
        ->capture_default_str();
    auto* s = app.add_subcommand("stand-in", "One side of `coupler bench` (started by it)");
    s->group("");  // hidden
    common(s);
    s->add_option("--side", o.side)->check(CLI::IsMember({"flume", "dem"}))->required();
    s->add_option("--segment", o.segment)->required();
    s->add_option("--samples", o.samples)->required();
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      const int rc = app.exit(e);
      return rc == 0 ? cosim::kExitOk : cosim::kExitBadInput;
    }
    return s->parsed() ? stand_in(o) : bench(o);
  });
}

}  // namespace coupler
