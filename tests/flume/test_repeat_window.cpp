// The implicit coupling scheme repeats a window (DESIGN.md section 2): the flume restores its
// window-start state (Flume::save_state / restore_state) and runs the window again with another
// guess of the caisson's motion. A window run, taken back, run with another motion, taken back
// and run with the first motion again must end where one uninterrupted run of it ends, to the
// last bit, and so must the windows after it (they continue from the dt history, the absorbers'
// filters and the last step's sources): F, u, v, p, the time, the budget totals and the panel
// pressures. Scenes: the coupled caisson (a generating side with active absorption, a damping
// zone, a porous crest, the caisson's walls as volume sources), the same with a radiating right
// side, and the piston wave maker.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "cosim/case.hpp"
#include "flume/flume.hpp"
#include "flume/run.hpp"

using namespace flume;

namespace {

const std::string kSrc = COSIM_SOURCE_DIR;

long differ(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return -1;
  long n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) n += a[k] != b[k];
  return n;
}

void expect_same(const Flume& a, const Flume& b, const std::string& what) {
  EXPECT_EQ(a.time(), b.time()) << what;
  EXPECT_EQ(a.last().dt, b.last().dt) << what;
  EXPECT_EQ(a.last().step, b.last().step) << what;
  EXPECT_EQ(differ(a.fields().F, b.fields().F), 0) << what << ": F";
  EXPECT_EQ(differ(a.fields().u, b.fields().u), 0) << what << ": u";
  EXPECT_EQ(differ(a.fields().v, b.fields().v), 0) << what << ": v";
  EXPECT_EQ(differ(a.fields().p, b.fields().p), 0) << what << ": p";
  EXPECT_EQ(a.inflow_total(), b.inflow_total()) << what;
  EXPECT_EQ(a.source_total(), b.source_total()) << what;
  EXPECT_EQ(a.overtopping_total(), b.overtopping_total()) << what;
  EXPECT_EQ(a.caisson_shift(), b.caisson_shift()) << what;
  EXPECT_EQ(a.recut_count(), b.recut_count()) << what;
  EXPECT_EQ(a.recut_total(), b.recut_total()) << what;
  std::vector<double> pa, pb;
  a.panel_pressures(pa), b.panel_pressures(pb);
  EXPECT_EQ(differ(pa, pb), 0) << what << ": panel pressures";
}

/// Windows of `window` s: `straight` runs each once with the motion of the window, `repeated`
/// runs each three times (that motion, another, that motion again), restoring in between. With
/// `travel` (m a window) the caisson's cells follow a displacement growing by it each window
/// (flume.caisson.recut; three times it in the other pass, so that pass re-cuts elsewhere).
void compare(const std::string& case_file, std::vector<std::string> sets, int windows, double window,
             double travel = 0) {
  const cosim::Case c = cosim::load_case(kSrc + "/" + case_file, sets);
  Config cfg = config_from_case(c);
  if (cfg.caisson.present) cfg.caisson.motion = "coupled";
  cfg.numerics.threads = 1;
  Flume straight(cfg), repeated(cfg);
  auto motion = [](int w, double scale) {
    const double s = std::sin(0.7 * w);
    return std::array<std::array<double, 3>, 2>{
        {{scale * 2e-3 * s, -scale * 3e-3 * s, scale * 1e-3 * s}, {scale * 0.2 * s, -scale * 0.3, scale * 0.1}}};
  };
  auto run_window = [&](Flume& fl, int w, double scale) {
    const auto m = motion(w, scale);
    fl.set_caisson_motion(m[0], m[1]);
    if (travel > 0) fl.follow_caisson({scale * travel * w, -0.2 * scale * travel * w, 0.0});
    const double t1 = (w + 1) * window;
    while (fl.time() < t1 - 1e-12) {
      fl.stop_at(t1);
      fl.step();
    }
  };
  for (int w = 0; w < windows; ++w) {
    run_window(straight, w, 1.0);
    repeated.save_state();
    for (double scale : {1.0, 3.0, 1.0}) {
      repeated.restore_state();
      run_window(repeated, w, scale);
    }
  }
  expect_same(straight, repeated, case_file);
  EXPECT_GT(straight.last().step, windows);  // more than one step a window: the dt history counts
  if (travel > 0) {
    EXPECT_GE(straight.recut_count(), 3) << "the windows re-cut the caisson";
  }
}

TEST(RepeatWindow, CoupledCaissonRepeatsToTheLastBit) {
  compare("cases/verification/coupled_caisson.toml", {}, 20, 0.004);
}

TEST(RepeatWindow, RadiatingSideRepeatsToTheLastBit) {
  compare("cases/verification/coupled_caisson.toml", {"flume.boundary.right=radiating"}, 20, 0.004);
}

// The caisson re-cut between windows (3.8 cells by the last window, 11 in the other pass, and a
// fifth of that downwards into the porous crest): a repeated window that re-cut it starts again
// from the cut it started with.
TEST(RepeatWindow, RecutCaissonRepeatsToTheLastBit) {
  compare("cases/verification/coupled_caisson.toml", {"flume.caisson.recut=true"}, 20, 0.004, 0.004);
}

TEST(RepeatWindow, PistonRepeatsToTheLastBit) { compare("cases/verification/piston.toml", {}, 5, 0.02); }

}  // namespace
