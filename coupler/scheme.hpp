// The window logic (DESIGN.md section 2), run by the coordinator in the coupler process.
//
// Each window [t_n, t_n+1]: t_n+1 = t_n + min(flume's proposed stable step, coupling.max_window,
// what is left of the run). Schemes:
//   parallel  both sides advance at once, each with the other's value from the window before;
//             then both buffer indices swap.
//   serial    the flume advances first; its pressures swap in; then the DEM advances with them.
//   implicit  passes over the window, each as serial (Gauss-Seidel) with the flume's caisson motion
//             the coordinator's guess; the guess is Aitken-relaxed on the residual (the DEM's
//             velocity at the window's end minus the guess, relaxation.hpp) until it is below
//             coupling.tolerance x |g| x window; before a repeated pass both sides restore their
//             window-start state (Header::iteration > 0).
// The explicit schemes watch the caisson's velocity for the added-mass instability
// (GrowthWatch) and stop the run with a finding (CouplingUnstable) that says what to change.
#pragma once
#include <functional>
#include <optional>
#include <string>

#include "cosim/errors.hpp"
#include "relaxation.hpp"
#include "segment.hpp"

namespace coupler {

enum class Scheme { Parallel, Serial, Implicit };

/// The next window's size from t0: min(the flume's proposal (max_window when it has none yet),
/// max_window, what is left of the run), without leaving a sliver at the end: when less than half
/// that window would be left after it, the rest is shared in two equal windows.
double window_size(double proposal, double max_window, double t0, double t_end);

struct WindowReport {
  double t_end = 0, dt = 0;
  std::uint32_t substeps = 0, iterations = 1;
  double residual = 0;
  double flume_seconds = 0, dem_seconds = 0, exchange_seconds = 0;
  double flume_power = 0, dem_power = 0;  // W/m: the fluid's work rate on the caisson, each side's
  bool converged = true;                  // implicit: the residual fell below the tolerance
};

/// The coupling keys of the iteration and of the instability watch.
struct Iteration {
  double tolerance = 1e-3;  // coupling.tolerance: of |g| x window (residual in m/s)
  int max_iterations = 50;  // coupling.max_iterations
  double relaxation = 0.5;  // coupling.relaxation: the first window's first update
  int growth_windows = 0;   // coupling.growth_windows (explicit schemes; 0: no watch)
  double gravity = 9.81;    // |g| (m/s^2)
};

/// The explicit exchange became unstable (GrowthWatch): the coordinator's finding, not a side's.
struct CouplingUnstable : cosim::RunError {
  using cosim::RunError::RunError;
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

  /// The implicit scheme's tolerance and passes, the explicit schemes' watch (before wait_ready).
  void set_iteration(const Iteration& it) { it_ = it; }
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
  /// What the instability watch has seen when a side fails: growth over a few windows explains a
  /// runaway that a side stopped first (empty when there was none).
  std::string growth_so_far() const;
  /// What the coordinator carries from window to window (the implicit scheme's accepted velocity,
  /// acceleration and Aitken factor, the watch's history, the window count) and the exchanged
  /// values in the segment (both buffers of each, and which one is read), to or from a checkpoint
  /// (coupler/checkpoint.cpp). Reading: after wait_ready, before the first window.
  void checkpoint(cosim::Archive& a);

 private:
  double open_window(double t0, double t_end);
  WindowReport run_implicit(double t0, double t_end);
  void wait_done(Side s);
  void check_error(Side s);
  Segment& seg_;
  Scheme scheme_;
  double max_window_, timeout_s_;
  std::function<bool(Side)> alive_;
  Iteration it_;
  double L_ = 0;       // the panels' half-diagonal (m): the residual's lever for omega
  Motion accepted_{};  // implicit: the caisson's velocity at the end of the last accepted window
  Motion accel_{};     // and its mean acceleration over that window
  std::optional<Aitken> aitken_;
  std::optional<GrowthWatch> watch_;
  double last_t_end_ = 0;
};

}  // namespace coupler
