// The scheme and relaxation layers (coupler/scheme.hpp, relaxation.hpp) with stand-in partners:
// two forked processes that model a caisson of mass m under a constant force F0 with a fluid of
// added mass M_a, the one degree of freedom that makes a lagged exchange unstable:
//
//   flume:  its panel force F = F0 - M_a a, a the acceleration of the caisson motion it is given
//   DEM:    v_end = v_start + dt F / m, and the window's mean acceleration (v_end - v_start) / dt
//
// The monolithic (exact) solution has a = F0 / (m + M_a) in every window. Explicitly (serial: the
// flume with the DEM's acceleration of the window before) the error is multiplied by -M_a / m
// every window: with M_a / m = 4 it runs away and the coordinator's watch must stop the run
// naming the growth (x4 a window). Implicitly the passes converge (Aitken: the secant step of this
// linear map, three passes a window) to the exact solution, with both partners restoring their
// window-start state on every repeat.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "endpoint.hpp"
#include "scheme.hpp"

using namespace coupler;

namespace {

constexpr double kMass = 10.0, kAddedMass = 40.0, kForce = -50.0, kWindow = 0.01;

/// Exit codes: 0 fine; 30 + k a check failed.
int stand_in_flume(const std::string& name) {
  try {
    Endpoint ep(name, Side::Flume, 10.0);
    std::vector<double> panels{4.0, 0.3, -1.0, 0.0, 0.4, 4.2, 0.1, 0.0, -1.0, 0.4};  // two panels
    ep.publish_panels(panels, kWindow);
    std::uint64_t last_seq = 0;
    while (auto w = ep.next_window()) {
      if (w->iteration > 0 && w->seq != last_seq) return 31;  // a repeat is of the window before
      last_seq = w->seq;
      const auto k = ep.caisson_in();
      const double F = kForce - kAddedMass * k[7];
      for (double& p : ep.pressure_out()) p = F;
      ep.finish_window(kWindow, 0.0);
    }
    return ep.state() == RunState::Finished ? 0 : 32;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stand-in flume: %s\n", e.what());
    return 33;
  }
}

int stand_in_dem(const std::string& name) {
  try {
    Endpoint ep(name, Side::Dem, 10.0);
    ep.wait_panels();
    double v = 0, v_start = 0;  // the state, and the window-start state it restores
    while (auto w = ep.next_window()) {
      if (w->iteration == 0)
        v_start = v;
      else
        v = v_start;
      const double dt = w->t1 - w->t0, F = ep.pressure_in()[0];
      v += dt * F / kMass;
      const auto out = ep.caisson_out();
      for (double& x : out) x = 0.0;
      out[4] = v, out[7] = (v - v_start) / dt;
      ep.finish_window(0.0, 0.0, 1);
    }
    return ep.state() == RunState::Finished ? 0 : 42;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stand-in dem: %s\n", e.what());
    return 43;
  }
}

struct Partners {
  pid_t pid[2];
  explicit Partners(const std::string& name) {
    pid[0] = fork();
    if (pid[0] == 0) _exit(stand_in_flume(name));
    pid[1] = fork();
    if (pid[1] == 0) _exit(stand_in_dem(name));
  }
  /// Both exit codes once they have ended (-1: killed).
  std::array<int, 2> wait() {
    std::array<int, 2> code{};
    for (int i = 0; i < 2; ++i) {
      int st = 0;
      waitpid(pid[i], &st, 0);
      code[i] = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    }
    return code;
  }
  bool alive(Side s) { return waitpid(pid[static_cast<int>(s)], nullptr, WNOHANG) == 0; }
};

Segment segment_for(Scheme scheme) {
  Segment seg = Segment::create(unique_segment_name(), 16);
  seg.header().scheme = scheme == Scheme::Implicit ? 2 : scheme == Scheme::Serial ? 1 : 0;
  return seg;
}

/// A segment, the two stand-ins and the coordinator of `scheme`, ready for the first window.
struct Coupled {
  Segment seg;
  Partners run;
  Coordinator c;
  Coupled(Scheme scheme, const Iteration& it)
      : seg(segment_for(scheme)),
        run(seg.name()),
        c(seg, scheme, kWindow, 5.0, [this](Side s) { return run.alive(s); }) {
    c.set_iteration(it);
    c.wait_ready(10.0);
  }
};

TEST(Implicit, PassesConvergeToTheMonolithicSolution) {
  Iteration it;
  it.tolerance = 1e-9;
  Coupled k(Scheme::Implicit, it);
  Segment& seg = k.seg;
  Coordinator& c = k.c;
  Partners& run = k.run;
  double t = 0;
  int most = 0, total = 0;
  const int windows = 50;
  for (int n = 0; n < windows; ++n) {
    const WindowReport r = c.run_window(t, 1.0);
    EXPECT_TRUE(r.converged) << "window " << n;
    EXPECT_LE(r.residual, 1e-9 * 9.81 * kWindow) << "window " << n;
    most = std::max(most, int(r.iterations)), total += int(r.iterations);
    t = r.t_end;
  }
  // the DEM's velocity after the last window, against the exact v = t F0 / (m + M_a)
  const double v = seg.caisson(1 - seg.header().velocity_read.load())[4], exact = t * kForce / (kMass + kAddedMass);
  c.finish();
  const auto code = run.wait();
  EXPECT_EQ(code[0], 0) << "the flume saw a repeat of another window";
  EXPECT_EQ(code[1], 0);
  std::printf("implicit, M_a / m = %.0f: %d passes over %d windows (at most %d); v %.12g, exact %.12g m/s\n",
              kAddedMass / kMass, total, windows, most, v, exact);
  // Aitken's secant step is exact for this linear map: 3 passes (guess, relaxed, secant), a
  // fourth when the round-off of the third is above the tolerance; bound 6.
  EXPECT_LE(most, 6);
  EXPECT_NEAR(v, exact, 1e-8 * std::abs(exact));
}

// coupling.max_iterations reached: the window is accepted as it is (not converged, its passes and
// residual recorded) and the run goes on. In the first window the residual of a guess x is
// r(x) = -0.05 - 5 x m/s (the DEM answers -0.05 - (M_a / m) x): the guess at rest leaves -0.05, the
// relaxed one x = 0.5 x -0.05 leaves 0.075 m/s, and there the passes stop.
TEST(Implicit, AWindowAtMaxIterationsIsAcceptedUnconverged) {
  Iteration it;
  it.tolerance = 1e-9;
  it.max_iterations = 2;
  Coupled k(Scheme::Implicit, it);
  Coordinator& c = k.c;
  Partners& run = k.run;
  const WindowReport r = c.run_window(0.0, 1.0);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 2u);
  EXPECT_NEAR(r.residual, 0.075, 1e-12);
  const WindowReport next = c.run_window(r.t_end, 1.0);
  EXPECT_EQ(next.iterations, 2u);
  c.finish();
  const auto code = run.wait();
  EXPECT_EQ(code[0], 0);
  EXPECT_EQ(code[1], 0);
}

TEST(Implicit, TheExplicitRunawayIsStoppedWithTheGrowth) {
  Iteration it;
  it.growth_windows = 6;
  Coupled k(Scheme::Serial, it);
  Coordinator& c = k.c;
  Partners& run = k.run;
  double t = 0;
  int n = 0;
  std::string finding;
  try {
    for (; n < 100; ++n) t = c.run_window(t, 1.0).t_end;
  } catch (const CouplingUnstable& e) {
    finding = e.what();
  }
  c.abort();
  run.wait();
  std::printf("serial, M_a / m = %.0f: stopped after %d windows (t = %.3g s): %s\n", kAddedMass / kMass, n + 1, t,
              finding.c_str());
  ASSERT_FALSE(finding.empty()) << "the runaway was not stopped";
  // the error is multiplied by -4 every window: the changes 5, 15, 65, 255, ..., 65535 x dt m/s of
  // windows 1 to 8 grow x3.87 a window on average from the first (tending to 4); the watch compares
  // each with the one two windows before, so the 6th growth in a row is that of window 8
  EXPECT_EQ(n + 1, 8);
  EXPECT_NE(finding.find("x3.87 a window, in 6 windows in a row"), std::string::npos) << finding;
}

}  // namespace
