// Design formulas for the wave pressure on an upright breakwater (REFERENCES.md section 3), for
// the synthetic model-wave forcing of the DEM (model_wave.hpp). Per metre of breakwater; SI.
//
// Goda (1974, 2000), REFERENCES 3.1; h depth in front of the breakwater, d over the berm, h' from
// SWL to the caisson's base, hc the crest above SWL, B the width, H_D the design height, L the
// linear wavelength at depth h, beta the angle from the wall's normal, h_b the depth 5 H_1/3
// seaward, lambda_1..3 = 1 (a plain caisson):
//   eta* = 0.75 (1 + cos b) H_D
//   a1 = 0.6 + 0.5 [(4 pi h/L) / sinh(4 pi h/L)]^2,   a2 = min((h_b - d)/(3 h_b) (H_D/d)^2, 2d/H_D)
//   a3 = 1 - (h'/h) [1 - 1/cosh(2 pi h/L)]
//   p1 = 0.5 (1 + cos b)(a1 + a* cos^2 b) rho g H_D,  a* = a2 (Goda) or max(a2, aI) (Takahashi)
//   p2 = p1 / cosh(2 pi h/L),  p3 = a3 p1,  p4 = p1 (1 - hc/eta*) if eta* > hc else 0
//   pu = 0.5 (1 + cos b) a1 a3 rho g H_D
//   P = 0.5 (p1 + p3) h' + 0.5 (p1 + p4) hc*,  hc* = min(eta*, hc)
//   M_P = (1/6)(2 p1 + p3) h'^2 + 0.5 (p1 + p4) h' hc* + (1/6)(p1 + 2 p4) hc*^2   (about the heel)
//   U = 0.5 pu B,  M_U = (2/3) U B (about the heel)
// Takahashi, Tanimoto & Shimosako (1994) impulsive coefficient aI, REFERENCES 3.2 (BM the berm
// in front of the caisson):
//   d11 = 0.93 (BM/L - 0.12) + 0.36 (0.4 - d/h),  d22 = -0.36 (BM/L - 0.12) + 0.93 (0.4 - d/h)
//   d1 = 20 d11 (d11 <= 0) or 15 d11,  d2 = 4.9 d22 (d22 <= 0) or 3 d22
//   aI1 = cos d2 / cosh d1 (d22 <= 0) or 1 / (cosh d1 cosh^(1/2) d2);  aI0 = H/d (H <= 2d) or 2
//   aI = aI0 aI1
// Sainflou (1928), REFERENCES 3.4: the standing wave's pressure on a vertical wall in depth d_w,
// parametric in a particle line's still level y0 (-d_w <= y0 <= 0), k = 2 pi / L at depth d_w:
//   crest:  y = y0 + H s/S + pi H (H/L) s c / S^2,   p = rho g [-y0 - H sinh(k y0) / (S C)]
//   trough: the same with -H for H;  s = sinh(k (d_w + y0)), c = cosh(k (d_w + y0)), S = sinh k d_w,
//   C = cosh k d_w. The total (hydrostatic included) force integrates p over the wetted wall.
#pragma once

namespace dem {

struct GodaInput {
  double H_D = 0, T = 0;                            // m, s: design height, period
  double h = 0, d = 0, h_prime = 0, hc = 0, B = 0;  // m
  double h_b = 0;                                   // m: depth 5 H_1/3 seaward (0: h)
  double beta = 0;                                  // rad
  double BM = 0;                                    // m: berm in front of the caisson (Takahashi)
  bool takahashi = false;                           // p1 with max(a2, aI)
  double rho = 1000, g = 9.81;                      // kg/m^3, m/s^2
};

struct GodaResult {
  double L, eta_star, alpha1, alpha2, alpha3, alphaI;
  double p1, p2, p3, p4, pu;  // Pa
  double hc_star;             // m
  double P, M_P, U, M_U;      // N/m and N m/m about the heel (the base's shoreward corner)
};

GodaResult goda(const GodaInput& in);

/// Sainflou's crest or trough pressure on a vertical wall of still-water depth d_w: the total
/// force (N/m) over the wetted wall, and its moment about the wall's foot (N m/m), by the
/// trapezoidal rule over `points` equal steps of y0; and the pressure at the foot (Pa).
struct SainflouResult {
  double L, force, moment, foot_pressure, top;  // top: the wetted wall's top, y above SWL
};
SainflouResult sainflou(double H, double T, double d_w, bool crest, double rho, double g, int points = 2000);

}  // namespace dem
