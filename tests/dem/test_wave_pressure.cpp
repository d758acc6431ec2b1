// Goda's, Takahashi's and Sainflou's wave pressures (dem/wave_pressure.hpp) against the check
// values of REFERENCES.md section 3.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "wave_pressure.hpp"

namespace dem {
namespace {

// REFERENCES 3.3: Goda (2000) p. 140 as Sander-w/breakwater's test computes it (two independent
// implementations agree): H_1/3 5.796 m, H_D 8.050 m, h 10.1 m, d 5.6 m, h' 7.1 m, hc 3.4 m,
// BM 8 m, T 11.4 s, beta 15 deg, seabed 1/100 (h_b = h + 5 H_1/3 / 100), rho 1030, B 15 m.
// Expected: L 107.54 m, aI 0.3223 > a2 0.3175, p1 97,644.84, p3 87,211.93, p4 69,674.10,
// pu 65,739.31 Pa, P 940.7, U 493.0 kN/m. Bounds: the digits given (pressures 0.01 Pa + 1e-7).
TEST(WavePressure, GodaTakahashiWorkedCase) {
  GodaInput in;
  in.H_D = 8.050, in.T = 11.4, in.h = 10.1, in.d = 5.6, in.h_prime = 7.1, in.hc = 3.4, in.B = 15;
  in.h_b = 10.1 + 5 * 5.796 / 100, in.beta = 15 * std::numbers::pi / 180, in.BM = 8, in.rho = 1030, in.g = 9.81;
  in.takahashi = true;
  const GodaResult r = goda(in);
  std::printf("L %.4f aI %.5f a2 %.5f p1 %.3f p3 %.3f p4 %.3f pu %.3f P %.2f U %.2f\n", r.L, r.alphaI, r.alpha2, r.p1,
              r.p3, r.p4, r.pu, r.P, r.U);
  EXPECT_NEAR(r.L, 107.54, 0.005);
  EXPECT_NEAR(r.alphaI, 0.3223, 5e-5);
  EXPECT_NEAR(r.alpha2, 0.3175, 5e-5);
  EXPECT_NEAR(r.p1, 97644.84, 0.01 + 1e-7 * r.p1);
  EXPECT_NEAR(r.p3, 87211.93, 0.01 + 1e-7 * r.p3);
  EXPECT_NEAR(r.p4, 69674.10, 0.01 + 1e-7 * r.p4);
  EXPECT_NEAR(r.pu, 65739.31, 0.01 + 1e-7 * r.pu);
  EXPECT_NEAR(r.P, 940.7e3, 50);
  EXPECT_NEAR(r.U, 493.0e3, 50);
  // Goda's own p1 (a* = a2) is below Takahashi's here
  in.takahashi = false;
  EXPECT_LT(goda(in).p1, r.p1);
}

// REFERENCES 3.6 (plain Goda, the paper's geometry as SEED-NOTES reconstructs it): h 0.4 m,
// d 0.3 m, h' 0.3 m, hc 0.1 m, B 0.4 m, H_D 0.25 m, beta 0, T 2.0 s, rho 1000: L 3.695 m,
// p1 2,338 Pa, P 853 N/m, U 369 N/m; these come with h_b = h + 5 H_D / 30 on the 1:30 slope
// (H_D taken as H_1/3). SEED-NOTES' P = 838 N/m is h_b = h (the flat berm). Bounds: the digits given.
TEST(WavePressure, GodaForThePapersCaisson) {
  GodaInput in;
  in.H_D = 0.25, in.T = 2.0, in.h = 0.4, in.d = 0.3, in.h_prime = 0.3, in.hc = 0.1, in.B = 0.4;
  EXPECT_NEAR(goda(in).P, 838, 0.5);
  in.h_b = 0.4 + 5 * 0.25 / 30;
  const GodaResult r = goda(in);
  std::printf("L %.4f p1 %.2f P %.2f U %.2f eta* %.4f\n", r.L, r.p1, r.P, r.U, r.eta_star);
  EXPECT_NEAR(r.L, 3.695, 5e-4);
  EXPECT_NEAR(r.p1, 2338, 0.5);
  EXPECT_NEAR(r.P, 853, 0.5);
  EXPECT_NEAR(r.U, 369, 0.5);
  EXPECT_NEAR(r.eta_star, 0.375, 1e-12);  // > hc: the caisson is overtopped
}

// REFERENCES 3.4: the ACES example (USACE ACES, "Nonbreaking wave forces at vertical walls"):
// d 15 ft, H 8 ft, T 10 s, sea water rho 1.989 slug/ft^3, g 32.17 ft/s^2. Bottom pressures
// rho g (d +- H / cosh kd) = 1,425.32 / 494.26 psf (identical in ACES and REFERENCES'
// re-implementation); forces 17,724.17 (crest) and 2,323.04 lb/ft (trough) in ACES, 17,726.5 and
// 2,323.3 with a 91-point trapezoid (ACES moves its top point to the Miche-Rundgren crest).
// Bounds: 0.01 psf; 0.1 lb/ft against the 91-point values; 0.05 % against ACES converged.
TEST(WavePressure, SainflouAcesExample) {
  const double rho = 1.989, g = 32.17;
  const SainflouResult c91 = sainflou(8, 10, 15, true, rho, g, 90), t91 = sainflou(8, 10, 15, false, rho, g, 90);
  const SainflouResult c = sainflou(8, 10, 15, true, rho, g), t = sainflou(8, 10, 15, false, rho, g);
  std::printf("crest %.2f (91 points %.2f), trough %.2f (%.2f) lb/ft, foot %.2f / %.2f psf, top %.3f ft\n", c.force,
              c91.force, t.force, t91.force, c.foot_pressure, t.foot_pressure, c.top);
  EXPECT_NEAR(c.foot_pressure, 1425.32, 0.01);
  EXPECT_NEAR(t.foot_pressure, 494.26, 0.01);
  EXPECT_NEAR(c91.force, 17726.5, 0.1);
  EXPECT_NEAR(t91.force, 2323.3, 0.1);
  EXPECT_NEAR(c.force, 17724.17, 5e-4 * 17724.17);
  EXPECT_NEAR(t.force, 2323.04, 5e-4 * 2323.04);
  EXPECT_NEAR(c.top, 10.27, 0.005);  // the true Sainflou crest (REFERENCES 3.4): H + h0 above SWL
}

}  // namespace
}  // namespace dem
