// The window logic (DESIGN.md section 2), run by the coordinator in the coupler process.
//
// Each window [t_n, t_n+1]: t_n+1 = t_n + min(flume's proposed stable step, coupling.max_window,
// what is left of the run). Schemes:
//   parallel  both sides advance at once, each with the other's value from the window before;
//             then both buffer indices swap.
//   serial    the flume advances first; its pressures swap in; then the DEM advances with them.
// (implicit, iterating each window with Aitken relaxation, comes with the solvers' restore of
// their window-start state.)
#pragma once
#include <functional>
#include <string>

#include "cosim/errors.hpp"
#include "segment.hpp"

namespace coupler {

enum class Scheme { Parallel, Serial };

/// The next window's size from t0: min(the flume's proposal (max_window when it has none yet),
/// max_window, what is left of the run), without leaving a sliver of a window at the end.
double window_size(double proposal, double max_window, double t0, double t_end);

struct WindowReport {
  double t_end = 0, dt = 0;
  std::uint32_t substeps = 0, iterations = 1;
  double residual = 0;
  double flume_seconds = 0, dem_seconds = 0, exchange_seconds = 0;
  double flume_power = 0, dem_power = 0;  // W/m: the fluid's work rate on the caisson, each side's
};

/// A side failed: its own error message, or the coordinator's finding (dead, silent).
struct PartnerFailed : cosim::RunError {
  PartnerFailed(Side s, std::string m)
      : cosim::RunError(std::string(side_name(s)) + ": " + m), side(s), message(std::move(m)) {}
  Side side;
  std::string message;
};

class Coordinator {
 public:
  /// `alive(side)` tells whether that side's process still runs (the supervisor's waitpid).
  Coordinator(Segment& segment, Scheme scheme, double max_window, double heartbeat_timeout_s,
              std::function<bool(Side)> alive);

  /// Wait until both sides are attached and the flume published its panels; then Running.
  void wait_ready(double timeout_s);
  /// Open, run and close one window starting at t0; the run ends at t_end.
  WindowReport run_window(double t0, double t_end);
  /// The supervision of a side off the data path: throws PartnerFailed when a side reported an
  /// error, has ended, or has beaten no heartbeat for the timeout.
  void check_sides();
  /// The last window is done: solvers finalise and exit.
  void finish();
  /// Stop the run (a failure elsewhere, a signal): solvers flush and exit.
  void abort();

 private:
  void wait_done(Side s);
  void check_error(Side s);
  Segment& seg_;
  Scheme scheme_;
  double max_window_, timeout_s_;
  std::function<bool(Side)> alive_;
};

}  // namespace coupler
