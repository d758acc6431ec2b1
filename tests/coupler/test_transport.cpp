// The coupling's transport and window logic with stand-in partners: two forked processes that
// attach to the segment as flume and DEM and exchange values that say which window made them,
// so each scheme's lag is checked exactly. Faults: a side that reports an error, dies, or hangs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "cosim/errors.hpp"
#include "endpoint.hpp"
#include "scheme.hpp"

using namespace coupler;

namespace {

constexpr int kPanels = 8;

/// The fake flume: pressure[i] = 1000 seq + i; checks the velocity it gets against the scheme.
int fake_flume(const std::string& name, Scheme scheme) {
  try {
    Endpoint ep(name, Side::Flume, 10.0);
    std::vector<double> panels(kPanels * 5, 0.0);
    for (int i = 0; i < kPanels; ++i) panels[5 * i] = 34.8 + 0.02 * i, panels[5 * i + 4] = 0.02;
    ep.publish_panels(panels, 0.01);
    while (auto w = ep.next_window()) {
      auto v = ep.velocity_in();
      double expect = w->seq >= 2 ? (scheme == Scheme::Parallel ? 1000.0 * double(w->seq - 2) + 0.5
                                                                : 1000.0 * double(w->seq - 1) + 0.5)
                                  : 0.0;
      if (w->seq >= 2 && v[0] != expect) return 10;
      auto p = ep.pressure_out();
      for (int i = 0; i < kPanels; ++i) p[i] = 1000.0 * double(w->seq) + i;
      ep.finish_window(0.01, 0.0);
    }
    return ep.state() == RunState::Finished ? 0 : 11;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fake flume: %s\n", e.what());
    return 12;
  }
}

/// The fake DEM: velocity = pressure seen + 0.5; checks the pressure lag. `misbehave` at window 7:
/// 1 reports an error, 2 dies, 3 hangs.
int fake_dem(const std::string& name, Scheme scheme, int misbehave) {
  try {
    Endpoint ep(name, Side::Dem, 10.0);
    auto panels = ep.wait_panels();
    if (panels.size() != kPanels * 5 || panels[5] != 34.82) return 20;
    while (auto w = ep.next_window()) {
      if (w->seq == 7 && misbehave == 1) {
        ep.fail("contact overlap above 50 % of a diameter");
        return 1;
      }
      if (w->seq == 7 && misbehave == 2) _exit(3);
      if (w->seq == 7 && misbehave == 3) std::this_thread::sleep_for(std::chrono::seconds(30));
      auto p = ep.pressure_in();
      double expect = scheme == Scheme::Parallel ? 1000.0 * double(w->seq - 1) : 1000.0 * double(w->seq);
      if (w->seq >= 2 && p[3] != expect + 3) return 21;
      auto v = ep.velocity_out();
      for (int i = 0; i < kPanels; ++i) v[2 * i] = p[0] + 0.5, v[2 * i + 1] = 0.0;
      ep.finish_window(0.0, 0.0, 50);
    }
    return ep.state() == RunState::Finished ? 0 : 22;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fake dem: %s\n", e.what());
    return 23;
  }
}

struct Run {
  pid_t pid[2];
  int status[2] = {-1, -1};
  bool alive(Side s) {
    int i = static_cast<int>(s);
    if (status[i] != -1) return false;
    int st = 0;
    if (waitpid(pid[i], &st, WNOHANG) == pid[i]) {
      status[i] = st;
      return false;
    }
    return true;
  }
  /// Wait up to `wait_s` for both to end by themselves, then kill what is left.
  void reap(double wait_s = 5.0) {
    auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
    while ((alive(Side::Flume) || alive(Side::Dem)) && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    for (int i = 0; i < 2; ++i)
      if (status[i] == -1) {
        kill(pid[i], SIGKILL);
        waitpid(pid[i], &status[i], 0);
      }
  }
};

Run start(const std::string& name, Scheme scheme, int misbehave) {
  Run r{};
  r.pid[0] = fork();
  if (r.pid[0] == 0) _exit(fake_flume(name, scheme));
  r.pid[1] = fork();
  if (r.pid[1] == 0) _exit(fake_dem(name, scheme, misbehave));
  return r;
}

void exchange(Scheme scheme) {
  Segment seg = Segment::create(unique_segment_name(), 64);
  Run run = start(seg.name(), scheme, 0);
  Coordinator c(seg, scheme, 0.02, 5.0, [&](Side s) { return run.alive(s); });
  c.wait_ready(10.0);
  const int windows = 400;
  double t = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (int n = 0; n < windows; ++n) {
    WindowReport r = c.run_window(t, 4.0);
    EXPECT_NEAR(r.dt, 0.01, 1e-12);  // the flume's proposal, below max_window
    EXPECT_EQ(r.substeps, 50u);
    t = r.t_end;
  }
  double per_window = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / windows;
  c.finish();
  run.reap();
  std::printf("400 windows: end time - 4 s = %.1e s\n", t - 4.0);
  EXPECT_NEAR(t, 4.0, 1e-12);  // measured: 4 s exactly (400 windows of 0.01 s summed would be 4e-14 short)
  ASSERT_TRUE(WIFEXITED(run.status[0])) << "the flume did not stop after finish()";
  ASSERT_TRUE(WIFEXITED(run.status[1])) << "the DEM did not stop after finish()";
  EXPECT_EQ(WEXITSTATUS(run.status[0]), 0) << "the flume saw a wrong velocity lag";
  EXPECT_EQ(WEXITSTATUS(run.status[1]), 0) << "the DEM saw a wrong pressure lag";
  std::printf("%s: %.1f us per window (exchange only, two processes, %u cores)\n",
              scheme == Scheme::Parallel ? "parallel" : "serial", per_window * 1e6,
              std::thread::hardware_concurrency());
}

Side fault(int misbehave, double timeout_s, std::string* message, double* detected_after_s = nullptr) {
  Segment seg = Segment::create(unique_segment_name(), 64);
  Run run = start(seg.name(), Scheme::Parallel, misbehave);
  Coordinator c(seg, Scheme::Parallel, 0.02, timeout_s, [&](Side s) { return run.alive(s); });
  c.wait_ready(10.0);
  double t = 0;
  auto t0 = std::chrono::steady_clock::now();
  try {
    for (int n = 0; n < 100; ++n) t = c.run_window(t, 1.0).t_end;
  } catch (const PartnerFailed& f) {
    if (detected_after_s)
      *detected_after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    *message = f.message;
    c.abort();
    auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (run.alive(Side::Flume) && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    // The healthy side stops by itself once the run is aborted (exit 11: not Finished).
    EXPECT_FALSE(run.alive(Side::Flume)) << "the flume did not stop after abort()";
    run.reap(0.5);
    return f.side;
  }
  run.reap();
  ADD_FAILURE() << "no failure was detected";
  return Side::Flume;
}

}  // namespace

TEST(Transport, SegmentIsOwnerOnlyAndRemovedWithItsOwner) {
  std::string name = unique_segment_name();
  {
    Segment seg = Segment::create(name, 16);
    struct stat st {};
    ASSERT_EQ(stat(("/dev/shm/" + name).c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    EXPECT_EQ(seg.header().magic, kMagic);
    EXPECT_EQ(seg.capacity(), 16u);
  }
  struct stat st {};
  EXPECT_NE(stat(("/dev/shm/" + name).c_str(), &st), 0) << "the segment outlived its run";
}

TEST(Transport, AttachChecksTheHeaderBeforeTrustingIt) {
  Segment seg = Segment::create(unique_segment_name(), 16);
  seg.header().magic = 42;
  EXPECT_THROW(Segment::attach(seg.name()), cosim::RunError);
  seg.header().magic = kMagic;
  seg.header().version = kProtocolVersion + 1;
  EXPECT_THROW(Segment::attach(seg.name()), cosim::RunError);
  seg.header().version = kProtocolVersion;
  seg.header().capacity = 1u << 20;  // claims more than the segment holds
  EXPECT_THROW(Segment::attach(seg.name()), cosim::RunError);
  seg.header().capacity = 16;
  Segment ok = Segment::attach(seg.name());
  seg.header().panel_count = 17;  // more than the capacity
  EXPECT_THROW(ok.panel_count(), cosim::RunError);
}

TEST(Transport, LifecycleIsChecked) {
  Segment seg = Segment::create(unique_segment_name(), 16);
  Endpoint dem(seg.name(), Side::Dem);
  try {
    dem.pressure_in();
    FAIL();
  } catch (const cosim::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("pressure_in called while attached (inside a window expected)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Endpoint(seg.name(), Side::Dem), cosim::RunError);                        // a second DEM
  EXPECT_THROW(dem.publish_panels(std::vector<double>(5, 0.0), 0.01), cosim::RunError);  // only the flume
}

TEST(Transport, ParallelSchemeUsesTheOtherSidesLastValue) { exchange(Scheme::Parallel); }
TEST(Transport, SerialSchemeGivesTheDemThisWindowsPressure) { exchange(Scheme::Serial); }

TEST(Transport, ASideReportingAnErrorStopsTheRun) {
  std::string msg;
  EXPECT_EQ(fault(1, 5.0, &msg), Side::Dem);
  EXPECT_EQ(msg, "contact overlap above 50 % of a diameter");
}

TEST(Transport, ADeadSideIsNoticed) {
  std::string msg;
  EXPECT_EQ(fault(2, 5.0, &msg), Side::Dem);
  EXPECT_NE(msg.find("ended"), std::string::npos) << msg;
}

TEST(Transport, AHungSideIsNoticedByItsHeartbeat) {
  std::string msg;
  double after = 0;
  EXPECT_EQ(fault(3, 0.5, &msg, &after), Side::Dem);
  EXPECT_NE(msg.find("no heartbeat for 0.5 s"), std::string::npos) << msg;
  std::printf("heartbeat timeout 0.5 s noticed after %.2f s\n", after);
  // measured 0.50 s; bound 2 s: wall-clock time on a machine shared with builds
  EXPECT_LT(after, 2.0) << "a 0.5 s heartbeat timeout should be noticed within about 0.5 s";
}

TEST(Transport, SegmentsOfKilledRunsAreRemoved) {
  pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // a pid that is surely gone now
  std::string name = "cosim-" + std::to_string(child) + "-00000000deadbeef";
  int fd = shm_open(name.c_str(), O_CREAT | O_RDWR, 0600);
  ASSERT_GE(fd, 0);
  close(fd);
  EXPECT_GE(remove_stale_segments(), 1);
  struct stat st {};
  EXPECT_NE(stat(("/dev/shm/" + name).c_str(), &st), 0);
}

// Windows tile the run to its end exactly and none is a sliver: at most max_window, and at least
// half of it (the flume's proposal permitting) up to the last, so the caisson's velocity never
// steps over a tiny dt (a 0.17 ms last window after 1 ms ones spiked the panel force 15-fold).
TEST(Transport, WindowsTileTheRunWithoutASliver) {
  for (const double t_end : {3.0, 3.00017, 3.0009, 0.0004, 1.0 + 1e-12}) {
    double t = 0;
    std::vector<double> w;
    while (t < t_end) {
      const double dt = window_size(0.002, 0.001, t, t_end);
      ASSERT_GT(dt, 0);
      w.push_back(dt);
      t += dt;
    }
    EXPECT_NEAR(t, t_end, 1e-12 * t_end);
    for (std::size_t k = 0; k < w.size(); ++k) {
      EXPECT_LE(w[k], 0.001 + 1e-9 * t_end);  // a remainder below 1e-9 of the run joins the last window
      if (t_end > 0.001) {
        EXPECT_GE(w[k], 0.0005 - 1e-12) << "window " << k << " of the run to " << t_end;
      }
    }
  }
}
