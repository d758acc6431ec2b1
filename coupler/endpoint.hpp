// A solver's end of the coupling: the flume or the DEM attaches to the run's segment, publishes
// or reads the panels, then takes the windows the coordinator opens, one at a time.
//
// Lifecycle (checked at every call; a call in the wrong state names the missing step):
//   attached --publish_panels (flume) | wait_panels (dem)--> ready --next_window--> in window
//   --finish_window--> ready ... next_window returns nothing when the run is over.
#pragma once
#include <optional>
#include <span>
#include <string>

#include "segment.hpp"

namespace coupler {

class Endpoint {
 public:
  /// Attach as `side`. `timeout_s`: how long to wait for the coordinator before giving up.
  Endpoint(const std::string& segment_name, Side side, double timeout_s = 120.0);
  ~Endpoint();

  /// Flume: the panels (n x 5: x, y, nx, ny, length), its first stable step proposal and the
  /// panel pressures at the start (what the DEM's first window gets in the parallel scheme).
  void publish_panels(std::span<const double> panels, double proposed_dt,
                      std::span<const double> initial_pressure = {});
  /// DEM: wait until the flume has published its panels; returns them (n x 5).
  std::span<const double> wait_panels();
  /// The handshake (after publish_panels / wait_panels): this side's own panels (computed from its
  /// reading of the case) and coupling settings against the flume's published panels and the
  /// coordinator's settings. Empty when they agree; else one message naming both sides' values.
  struct Settings {
    double max_window;
    std::uint32_t mode, scheme;  // as in the Header
  };
  std::string handshake(std::span<const double> own_panels, const Settings& own) const;

  struct Window {
    double t0, t1;
    std::uint64_t seq;
    std::uint32_t iteration;  // implicit: 0 the window's first pass; above 0 a repeat (restore first)
  };
  /// Wait for the next window; nothing when the run finished or failed (see state()).
  std::optional<Window> next_window();

  std::span<const double> pressure_in();  // DEM: panel pressures of the last completed flume window
  std::span<double> pressure_out();       // flume: write this window's panel pressures here
  std::span<const double> velocity_in();  // flume: panel velocities (u, v per panel) from the DEM
  std::span<double> velocity_out();       // DEM: write this window's panel velocities here
  std::span<double> caisson_out();        // DEM: caisson x, y, theta at the window's end
  /// The caisson state beside velocity_in: the flume's caisson motion for the window (implicit:
  /// the coordinator's guess of the pass, which the DEM also reads for its added-mass force).
  std::span<const double> caisson_in();

  /// Close the window: the side's proposal for the next window (flume), its wall time, sub-steps,
  /// and the fluid's work rate on the caisson at the window's end as this side computes it (W/m:
  /// the flume's -sum p (w . n) L over its panels, the DEM's F . v).
  void finish_window(double proposed_dt, double seconds, std::uint32_t substeps = 0, double power = 0);
  /// Report a failure: the coordinator stops the run and names this side and the message.
  void fail(const std::string& message, int code = 1);
  /// The coordinator declares a side hung after its heartbeat timeout without a beat. Waits beat
  /// by themselves; a solver whose window can take longer than the timeout beats from its step loop.
  void heartbeat();
  RunState state() const;
  std::uint32_t panel_count() const { return panel_count_; }

 private:
  enum class Step { Attached, Ready, InWindow, Over };
  void require(Step s, const char* call) const;
  bool keep_waiting();

  Segment seg_;
  Side side_;
  SideBlock* me_;
  double timeout_s_;
  pid_t parent_;
  Step step_ = Step::Attached;
  std::uint32_t panel_count_ = 0;
};

}  // namespace coupler
