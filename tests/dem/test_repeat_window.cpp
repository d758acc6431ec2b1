// The implicit coupling scheme repeats a window (DESIGN.md section 2): the DEM restores its
// window-start state (Simulation::save / restore) and runs the window again with new pressures.
// A window run, taken back, run with other pressures, taken back and run with the first ones
// again must end where one uninterrupted run of it ends, to the last bit: positions, velocities,
// contact springs (the next windows continue from them), time. Scenes: the coupled caisson on its
// rigid crest (panels, a rigid body on wall springs) and the incline (discs and a clump rolling and
// sliding: tangential springs that open and close, neighbour-list rebuilds).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "case_scene.hpp"
#include "cosim/case.hpp"
#include "simulation.hpp"

namespace dem {
namespace {

const std::string kSrc = COSIM_SOURCE_DIR;

void expect_same(const Simulation& a, const Simulation& b, const std::string& what) {
  EXPECT_EQ(a.time(), b.time()) << what;
  EXPECT_EQ(a.steps(), b.steps()) << what;
  const Particles &p = a.particles(), &q = b.particles();
  ASSERT_EQ(p.size(), q.size());
  long differ = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    differ += p.x[i] != q.x[i] || p.y[i] != q.y[i] || p.theta[i] != q.theta[i] || p.vx[i] != q.vx[i] ||
              p.vy[i] != q.vy[i] || p.omega[i] != q.omega[i];
  EXPECT_EQ(differ, 0) << what << ": particles that differ";
  const Bodies &u = a.bodies(), &v = b.bodies();
  for (std::size_t k = 0; k < u.size(); ++k) {
    EXPECT_EQ(u.x[k], v.x[k]) << what << " body " << k;
    EXPECT_EQ(u.y[k], v.y[k]) << what << " body " << k;
    EXPECT_EQ(u.theta[k], v.theta[k]) << what << " body " << k;
    EXPECT_EQ(u.vx[k], v.vx[k]) << what << " body " << k;
    EXPECT_EQ(u.vy[k], v.vy[k]) << what << " body " << k;
    EXPECT_EQ(u.omega[k], v.omega[k]) << what << " body " << k;
  }
  EXPECT_EQ(a.contacts().contacts, b.contacts().contacts) << what;
}

/// Windows of `steps` steps: `straight` runs them once, `repeated` runs every window three times
/// (the pressure of the window, another, the window's again), restoring in between.
void compare(const std::string& case_file, int windows, int steps) {
  const cosim::Case c = cosim::load_case(kSrc + "/" + case_file, {});
  CaseScene cs = scene_from_case(c);
  Simulation straight(cs.scene), repeated(cs.scene);
  if (cs.caisson >= 0 && !cs.panels.empty()) {
    straight.panel_load() = attach_panels(straight.bodies(), cs.caisson, cs.panels);
    repeated.panel_load() = attach_panels(repeated.bodies(), cs.caisson, cs.panels);
  }
  // a pressure on the panels that changes from window to window: still water and a wave on top
  auto set_pressure = [&](Simulation& s, int window, double scale) {
    std::vector<double>& p = s.panel_load().pressure;
    for (std::size_t i = 0; i < p.size(); ++i)
      p[i] = scale * (3000.0 + 400.0 * std::sin(0.3 * double(window) + 0.1 * double(i)));
  };
  Simulation::State saved;
  for (int w = 0; w < windows; ++w) {
    set_pressure(straight, w, 1.0);
    straight.advance(steps);
    repeated.save(saved);
    for (double scale : {1.0, 1.7, 1.0}) {
      repeated.restore(saved);
      set_pressure(repeated, w, scale);
      repeated.advance(steps);
    }
  }
  expect_same(straight, repeated, case_file);
  EXPECT_GT(straight.time(), 0.0);
}

TEST(RepeatWindow, CoupledCaissonRepeatsToTheLastBit) { compare("cases/verification/coupled_caisson.toml", 30, 50); }

TEST(RepeatWindow, InclineRepeatsToTheLastBit) { compare("cases/verification/incline.toml", 20, 200); }

}  // namespace
}  // namespace dem
