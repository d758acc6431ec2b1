// The re-cut caisson (Flume::follow_caisson, flume.caisson.recut): a caisson moved through the
// grid by more than half a cell is cut again by whole cells.
//
// Moved slowly through still water: a caisson 0.06 m above a porous bed layer in a closed tank
// (open top), water 0.3 m deep (so the water passes under it), carried 3 cells (0.06 m) to the
// right by a `series` motion (ramps of 1 s, 0.02 m/s for 2 s), then held. It must re-cut three times, and at rest
// afterwards its panel force must be the one of the same flume drawn at the shifted pose: hydrostatic, Fy the uplift
// less the air on the top (test flume_caisson: exact to round-off at rest), with the same cells and panels. Taken as
// the mean over 8-12 s (the tank's seiches average out) it is within 2e-3 of the front's hydrostatic force rho g h^2 /
// 2 (measured 8e-5 in Fx, 7e-4 in Fy: the re-cuts' net water, -7.6e-5 m^2, the difference between the water of the
// columns covered and filled while the move held the water behind the caisson higher, leaves the level 0.05 mm lower).
// The volume budget, with the re-cuts' own term, closes to round-off (1e-12 of the volume) over the whole run.
//
// A sinking shift into the porous layer and back: the cells the caisson covers are solid, and
// the porous cells it leaves are porous again (the apertures as drawn, exactly). A shift that
// would put it on cells of another size is refused and changes nothing.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cosim/errors.hpp"
#include "flume/flume.hpp"

using namespace flume;

namespace {

Config tank(double x0, double y0 = 0.1) {
  Config c;
  c.grid.x = {{0.0, 2.0, 0.02}};
  c.grid.y = {{0.0, 0.6, 0.02}};
  c.boundary = {BoundaryKind::NoSlip, BoundaryKind::NoSlip, BoundaryKind::NoSlip, BoundaryKind::Open};
  c.water_init.has_level = true;
  c.water_init.level = 0.3;
  PorousZone z;
  z.polygon = {{0.0, 0.0}, {2.0, 0.0}, {2.0, 0.1}, {0.0, 0.1}};
  c.porous = {z};
  c.caisson.present = true;
  c.caisson.polygon = {{x0, y0}, {x0 + 0.4, y0}, {x0 + 0.4, y0 + 0.4}, {x0, y0 + 0.4}};
  c.numerics.threads = 1;
  return c;
}

TEST(Recut, CaissonMovedThroughStillWaterKeepsTheHydrostaticForce) {
  Config cfg = tank(0.8, 0.16);
  cfg.caisson.motion = "series";
  cfg.caisson.recut = true;
  cfg.caisson.series_t = {0.0, 1.0, 3.0, 4.0};
  cfg.caisson.series_u = {0.0, 0.02, 0.02, 0.0};
  cfg.caisson.series_v = {0, 0, 0, 0};
  cfg.caisson.series_omega = {0, 0, 0, 0};
  Flume fl(cfg);
  const std::size_t n_panels = fl.caisson()->panels().size();
  const double V0 = fl.water_volume();
  double clipped = 0;
  int recuts = 0;
  // the force at rest: its mean over the last 4 s (the tank's seiches, about 0.9 s on either side of
  // the caisson, average out)
  const double t_end = 12.0, t_mean = 8.0;
  std::array<double, 3> F{0, 0, 0};
  std::vector<double> p;
  while (fl.time() < t_end - 1e-9) {
    fl.stop_at(fl.time() < t_mean ? t_mean : t_end);
    const int before = fl.recut_count();
    fl.step();
    clipped += fl.last().vof_clipped;
    if (fl.recut_count() != before) {
      ++recuts;
      const Recut& r = fl.last_recut();
      std::printf("t = %.4f s: re-cut by (%+d, %+d), water covered %.4g, filled %.4g, sources since %.4g m^2\n", r.t,
                  r.step[0], r.step[1], r.removed, r.added, r.sources);
    }
    if (fl.time() > t_mean + 1e-9) {
      fl.panel_pressures(p);
      const auto f = fl.caisson()->force(p);
      for (int k = 0; k < 3; ++k) F[k] += f[k] * fl.last().dt / (t_end - t_mean);
    }
  }
  EXPECT_EQ(recuts, 3);
  EXPECT_EQ(fl.caisson_shift()[0], 3);
  EXPECT_EQ(fl.caisson_shift()[1], 0);
  EXPECT_NEAR(fl.caisson_offset()[0], 0.06, 1e-15);
  EXPECT_EQ(fl.caisson()->panels().size(), n_panels);
  EXPECT_NEAR(fl.caisson()->panels().front().x, 0.86, 1e-12);
  const double resid = fl.water_volume() - V0 - fl.inflow_total() - fl.source_total() - fl.divergence_total() -
                       clipped - fl.recut_total();
  std::printf("budget: change %.6g = sources %.6g + divergence %.3g + clipped %.3g + re-cuts %.6g, residual %.2e\n",
              fl.water_volume() - V0, fl.source_total(), fl.divergence_total(), clipped, fl.recut_total(), resid / V0);
  EXPECT_LT(std::abs(resid), 1e-12 * V0);
  // the reference: the flume drawn at the shifted pose, at rest
  Config ref_cfg = tank(0.86, 0.16);
  Flume ref(ref_cfg);
  while (ref.time() < 0.5 - 1e-9) {
    ref.stop_at(0.5);
    ref.step();
  }
  ASSERT_EQ(ref.caisson()->panels().size(), n_panels);
  for (std::size_t k = 0; k < n_panels; ++k) {
    EXPECT_NEAR(fl.caisson()->panels()[k].x, ref.caisson()->panels()[k].x, 1e-12) << k;
    EXPECT_NEAR(fl.caisson()->panels()[k].y, ref.caisson()->panels()[k].y, 1e-12) << k;
    EXPECT_EQ(fl.caisson()->panels()[k].cell, ref.caisson()->panels()[k].cell) << k;
  }
  for (std::size_t k = 0; k < fl.apertures().Vc.size(); ++k)
    ASSERT_EQ(fl.apertures().Vc[k], ref.apertures().Vc[k]) << "cell " << k;
  std::vector<double> pr;
  ref.panel_pressures(pr);
  const auto Fr = ref.caisson()->force(pr);
  const double scale = 0.5 * cfg.water.rho * 9.81 * 0.3 * 0.3;
  std::printf(
      "force after the move: Fx %.6g, Fy %.6g N/m, M %.6g N m/m; drawn there: %.6g, %.6g, %.6g "
      "(differences %.2e, %.2e of rho g h^2 / 2)\n",
      F[0], F[1], F[2], Fr[0], Fr[1], Fr[2], (F[0] - Fr[0]) / scale, (F[1] - Fr[1]) / scale);
  EXPECT_NEAR(F[0], Fr[0], 2e-3 * scale);
  EXPECT_NEAR(F[1], Fr[1], 2e-3 * scale);
  EXPECT_NEAR(F[2], Fr[2], 2e-3 * scale * 0.4);
}

TEST(Recut, PorousCellsItLeavesArePorousAgain) {
  Config cfg = tank(0.8);
  cfg.caisson.motion = "coupled";
  cfg.caisson.recut = true;
  Flume fl(cfg);
  const Apertures drawn = fl.apertures();
  const double V0 = fl.water_volume();
  fl.recut(0, -2);  // into the layer: its lowest cells cover 0.4 m x 0.04 m of the pores
  EXPECT_EQ(fl.caisson_shift()[1], -2);
  long covered = 0;
  for (std::size_t k = 0; k < drawn.Vc.size(); ++k) covered += drawn.Vc[k] > 0 && fl.apertures().Vc[k] == 0;
  EXPECT_EQ(covered, 2 * 20);  // the pores under it, 20 columns by 2 rows
  EXPECT_NEAR(fl.water_volume() - V0, fl.recut_total(), 1e-15);
  fl.recut(0, 2);
  EXPECT_EQ(fl.caisson_shift()[0], 0);
  for (std::size_t k = 0; k < drawn.Vc.size(); ++k) ASSERT_EQ(fl.apertures().Vc[k], drawn.Vc[k]) << "cell " << k;
  for (std::size_t k = 0; k < drawn.Ax.size(); ++k) ASSERT_EQ(fl.apertures().Ax[k], drawn.Ax[k]) << "x-face " << k;
  for (std::size_t k = 0; k < drawn.Ay.size(); ++k) ASSERT_EQ(fl.apertures().Ay[k], drawn.Ay[k]) << "y-face " << k;
}

TEST(Recut, ShiftOutOfTheUniformCellsIsRefused) {
  Config cfg = tank(0.8);
  cfg.grid.x = {{0.0, 1.32, 0.02}, {1.32, 2.0, 0.04}};
  cfg.caisson.motion = "coupled";
  cfg.caisson.recut = true;
  Flume fl(cfg);
  fl.recut(4, 0);  // 0.88 to 1.28: still on 0.02 m cells, the back's cells beside it too
  try {
    fl.recut(2, 0);  // its back at 1.32: the cells behind it are 0.04 m
    FAIL() << "a shift out of the uniform cells was accepted";
  } catch (const cosim::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("re-cut by (+2, +0) cells"), std::string::npos) << e.what();
  }
  EXPECT_EQ(fl.caisson_shift()[0], 4);  // a refused re-cut changes nothing
}

}  // namespace
