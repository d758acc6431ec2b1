#include "scheme.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "cosim/errors.hpp"

namespace coupler {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

double window_size(double proposal, double max_window, double t0, double t_end) {
  const double left = t_end - t0;
  double dt = std::min({proposal > 0 ? proposal : max_window, max_window, left});
  if (left - dt < 1e-9 * std::max(1.0, t_end)) return left;
  // Less than half a window would be left after this one: share the rest in two equal windows.
  // A sliver window makes the caisson's velocity step (the DEM's, a window old) over a tiny dt: a
  // spike of the panel pressures (measured: 217 N/m against 14 in a 0.17 ms last window).
  if (left < 1.5 * dt) return 0.5 * left;
  return dt;
}

Coordinator::Coordinator(Segment& segment, Scheme scheme, double max_window, double heartbeat_timeout_s,
                         std::function<bool(Side)> alive)
    : seg_(segment),
      scheme_(scheme),
      max_window_(max_window),
      timeout_s_(heartbeat_timeout_s),
      alive_(std::move(alive)) {}

void Coordinator::check_error(Side s) {
  const SideBlock& b = seg_.header().side[static_cast<int>(s)];
  if (b.error_code.load() != 0) {
    char msg[sizeof b.error_message + 1] = {};
    std::memcpy(msg, b.error_message, sizeof b.error_message);  // bounded: never trust a terminator
    throw PartnerFailed{s, msg};
  }
}

void Coordinator::wait_ready(double timeout_s) {
  Header& h = seg_.header();
  auto start = std::chrono::steady_clock::now();
  while (!(h.side[0].attached.load() && h.side[1].attached.load() &&
           h.state.load() == static_cast<std::uint32_t>(RunState::Ready))) {
    for (Side s : {Side::Flume, Side::Dem}) {
      check_error(s);
      if (!alive_(s)) throw PartnerFailed{s, "ended before the first window"};
    }
    if (int sig = cosim::interrupt_signal()) throw cosim::Interrupted{sig};
    if (seconds_since(start) > timeout_s) {
      // The flume is late until it has attached and published its panels; then the DEM is.
      const bool flume_ready =
          h.side[0].attached.load() && h.state.load() == static_cast<std::uint32_t>(RunState::Ready);
      const Side late = flume_ready ? Side::Dem : Side::Flume;
      throw PartnerFailed{late, fmt::format("not ready after {} s", timeout_s)};
    }
    usleep(2000);
  }
  // the residual's lever for omega: the half-diagonal of the panels' box
  const std::size_t n = seg_.panel_count();  // checked against the capacity
  const auto P = seg_.panels();
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (std::size_t i = 0; i < n; ++i)
    x0 = std::min(x0, P[5 * i]), x1 = std::max(x1, P[5 * i]), y0 = std::min(y0, P[5 * i + 1]),
    y1 = std::max(y1, P[5 * i + 1]);
  L_ = n > 0 ? 0.5 * std::hypot(x1 - x0, y1 - y0) : 0.0;
  aitken_.emplace(it_.relaxation, L_);
  if (scheme_ != Scheme::Implicit && h.mode == 0) watch_.emplace(it_.growth_windows, L_, it_.gravity);
  h.state.store(static_cast<std::uint32_t>(RunState::Running));
}

void Coordinator::wait_done(Side s) {
  SideBlock& b = seg_.header().side[static_cast<int>(s)];
  bool ok = wait_on(b.done, [&] {
    if (cosim::interrupt_signal()) return false;
    if (b.error_code.load() != 0) return false;
    if (!alive_(s)) return false;
    double silent = (monotonic_ns() - b.heartbeat_ns.load()) * 1e-9;
    return silent < timeout_s_;
  });
  check_error(s);
  if (!ok) {
    if (int sig = cosim::interrupt_signal()) throw cosim::Interrupted{sig};
    if (!alive_(s)) throw PartnerFailed{s, "the process ended in the middle of a window"};
    throw PartnerFailed{s, fmt::format("no heartbeat for {} s (hung?)", timeout_s_)};
  }
}

double Coordinator::open_window(double t0, double t_end) {
  Header& h = seg_.header();
  const double dt = window_size(h.side[0].proposed_dt, max_window_, t0, t_end);
  h.window_start = t0;
  h.window_end = t0 + dt;
  h.window_seq.fetch_add(1);
  return dt;
}

WindowReport Coordinator::run_window(double t0, double t_end) {
  if (scheme_ == Scheme::Implicit) return run_implicit(t0, t_end);
  auto start = std::chrono::steady_clock::now();
  Header& h = seg_.header();
  SideBlock& flume = h.side[0];
  SideBlock& dem = h.side[1];
  open_window(t0, t_end);
  if (scheme_ == Scheme::Parallel) {
    flume.go.post();
    dem.go.post();
    wait_done(Side::Flume);
    wait_done(Side::Dem);
    h.pressure_read.store(1 - h.pressure_read.load());
    h.velocity_read.store(1 - h.velocity_read.load());
  } else {
    flume.go.post();
    wait_done(Side::Flume);
    h.pressure_read.store(1 - h.pressure_read.load());
    dem.go.post();
    wait_done(Side::Dem);
    h.velocity_read.store(1 - h.velocity_read.load());
  }
  WindowReport r;
  r.t_end = h.window_end;
  r.dt = h.window_end - h.window_start;  // what both sides stepped over (and a replay steps again)
  r.substeps = dem.substeps;
  r.flume_seconds = flume.window_seconds;
  r.dem_seconds = dem.window_seconds;
  r.flume_power = flume.power;
  r.dem_power = dem.power;
  double total = seconds_since(start);
  double busy =
      scheme_ == Scheme::Parallel ? std::max(r.flume_seconds, r.dem_seconds) : r.flume_seconds + r.dem_seconds;
  r.exchange_seconds = std::max(0.0, total - busy);
  last_t_end_ = r.t_end;
  if (watch_) {  // the DEM's velocity at this window's end, swapped in for the flume
    const auto k = seg_.caisson(h.velocity_read.load());
    if (auto finding = watch_->feed(r.t_end, r.dt, {k[3], k[4], k[5]})) throw CouplingUnstable(*finding);
  }
  return r;
}

void Coordinator::check_sides() {
  // Errors first, of both sides: a side that stops because its partner failed may end before the
  // coordinator looks, and the partner's message is the cause.
  for (Side s : {Side::Flume, Side::Dem}) check_error(s);
  for (Side s : {Side::Flume, Side::Dem})
    if (!alive_(s)) {
      for (Side e : {Side::Flume, Side::Dem}) check_error(e);  // one may have failed just before it ended
      throw PartnerFailed{s, "the process ended in the middle of a window"};
    }
  for (Side s : {Side::Flume, Side::Dem}) {
    const double silent = (monotonic_ns() - seg_.header().side[static_cast<int>(s)].heartbeat_ns.load()) * 1e-9;
    if (silent > timeout_s_) throw PartnerFailed{s, fmt::format("no heartbeat for {} s (hung?)", timeout_s_)};
  }
}

// One window of the implicit scheme (scheme.hpp, relaxation.hpp): passes flume -> DEM with the
// guess of the caisson's velocity at the window's end, until the DEM's answer agrees with it.
WindowReport Coordinator::run_implicit(double t0, double t_end) {
  const auto start = std::chrono::steady_clock::now();
  Header& h = seg_.header();
  SideBlock& flume = h.side[0];
  SideBlock& dem = h.side[1];
  const double dt = open_window(t0, t_end);
  const std::span<double> guess = seg_.caisson(h.velocity_read.load());    // what the flume reads
  const std::span<double> got = seg_.caisson(1 - h.velocity_read.load());  // what the DEM writes
  // The first guess: the last window's velocity carried on with its mean acceleration.
  Motion x{}, y{};
  for (int i = 0; i < 3; ++i) x[i] = accepted_[i] + accel_[i] * dt;
  aitken_->new_window();
  const double tolerance = it_.tolerance * it_.gravity * dt;
  WindowReport r;
  for (std::uint32_t k = 0;; ++k) {
    for (int i = 0; i < 3; ++i) {
      guess[i] = got[i];  // the position: the DEM's last (the flume's small-displacement check)
      guess[3 + i] = x[i];
      guess[6 + i] = (x[i] - accepted_[i]) / dt;  // the window's mean acceleration to the guess
    }
    h.iteration.store(k);
    flume.go.post();
    wait_done(Side::Flume);
    h.pressure_read.store(1 - h.pressure_read.load());
    dem.go.post();
    wait_done(Side::Dem);
    r.flume_seconds += flume.window_seconds;
    r.dem_seconds += dem.window_seconds;
    y = {got[3], got[4], got[5]};
    const Motion res{y[0] - x[0], y[1] - x[1], y[2] - x[2]};
    r.residual = h.mode == 1 ? 0.0 : motion_norm(res, L_);  // one-way: the flume ignores the guess
    r.iterations = k + 1;
    if (r.residual <= tolerance) break;
    if (int(k) + 1 >= it_.max_iterations) {
      r.converged = false;
      break;
    }
    x = aitken_->update(x, res);
  }
  for (int i = 0; i < 3; ++i) accel_[i] = (y[i] - accepted_[i]) / dt;
  accepted_ = y;
  r.t_end = h.window_end;
  r.dt = h.window_end - h.window_start;
  r.substeps = dem.substeps;
  r.flume_power = flume.power;
  r.dem_power = dem.power;
  r.exchange_seconds = std::max(0.0, seconds_since(start) - r.flume_seconds - r.dem_seconds);
  last_t_end_ = r.t_end;
  return r;
}

std::string Coordinator::growth_so_far() const {
  return watch_ && (watch_->run() >= 2 || watch_->slow_run() >= 8) ? watch_->describe(last_t_end_) : std::string();
}

void Coordinator::finish() {
  Header& h = seg_.header();
  h.state.store(static_cast<std::uint32_t>(RunState::Finished));
  h.side[0].go.post();
  h.side[1].go.post();
}

void Coordinator::abort() {
  Header& h = seg_.header();
  h.state.store(static_cast<std::uint32_t>(RunState::Failed));
  h.side[0].go.post();
  h.side[1].go.post();
}

}  // namespace coupler
