// Wave makers (flume/waves/wavemaker.hpp, absorption.hpp), against published data and analytic results:
// - Biesel's transfer functions H/S of the piston and the bed-hinged flap against the table of
//   cases/verification/data/wavemaker_transfer_linear.csv (REFERENCES 2.2), against an independent
//   projection of the paddle's velocity profile on the propagating mode by quadrature, and their
//   shallow (kh, kh/2) and deep (2, 2 - 2/kh) limits;
// - the piston's stroke and velocity for a regular wave (the paper's wave) and their shallow-water limit;
// - active absorption: the reflection coefficient of the absorber in a closed loop with the linear
//   relation of a depth-uniform paddle velocity, U = (omega / Lambda)(b - a) (the projection checked
//   above), for kh = 0.5, 1, 2, with a far-field gauge and with the gauge at the paddle (the
//   evanescent modes' elevation added), against the filter's analytic response; the evanescent sum's
//   convergence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "flume/waves/absorption.hpp"
#include "flume/waves/dispersion.hpp"
#include "flume/waves/wavemaker.hpp"

using namespace flume::waves;

namespace {

constexpr double g = 9.81;

struct TransferRow {
  double kh, piston, flap;
};
std::vector<TransferRow> read_transfer_table() {
  const std::string path = std::string(COSIM_SOURCE_DIR) + "/cases/verification/data/wavemaker_transfer_linear.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<TransferRow> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || !std::isdigit(static_cast<unsigned char>(line[0]))) continue;  // comments, names
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    TransferRow r{};
    s >> r.kh >> r.piston >> r.flap;
    rows.push_back(r);
  }
  return rows;
}

// H/S = sinh(kh) int_0^h p(z) cosh(kz) dz / int_0^h cosh^2(kz) dz for the paddle's velocity profile
// p (1 for the piston, z/h for the flap): the far-field amplitude b of a paddle velocity U p(z),
// projected on the propagating mode, is b = U sinh(kh) int p cosh / (omega int cosh^2), and S = 2 U / omega.
// Composite Simpson, 2000 panels, h = 1.
double projected_ratio(double kh, bool flap) {
  const int n = 2000;
  double num = 0, den = 0;
  for (int i = 0; i <= n; ++i) {
    const double z = static_cast<double>(i) / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    const double c = std::cosh(kh * z);
    num += w * (flap ? z : 1.0) * c;
    den += w * c * c;
  }
  return std::sinh(kh) * num / den;
}

}  // namespace

// The table (6 decimals): within 6e-7 (the last printed digit's rounding) at all 13 kh in [0.1, 5].
// The quadrature of the projection: within 1e-10 (Simpson's error at 2000 panels, kh <= 5).
TEST(Wavemaker, TransferFunctionsMatchTheTableAndTheProjection) {
  const auto rows = read_transfer_table();
  ASSERT_EQ(rows.size(), 13u);
  for (const auto& r : rows) {
    EXPECT_NEAR(piston_height_to_stroke(r.kh), r.piston, 6e-7) << "kh " << r.kh;
    EXPECT_NEAR(flap_height_to_stroke(r.kh), r.flap, 6e-7) << "kh " << r.kh;
    EXPECT_NEAR(piston_height_to_stroke(r.kh), projected_ratio(r.kh, false), 1e-10) << "kh " << r.kh;
    EXPECT_NEAR(flap_height_to_stroke(r.kh), projected_ratio(r.kh, true), 1e-10) << "kh " << r.kh;
  }
  EXPECT_THROW(piston_height_to_stroke(0), std::invalid_argument);
  EXPECT_THROW(flap_height_to_stroke(-1), std::invalid_argument);
}

// Shallow water: piston H/S = kh (1 + O(kh^4)) (sinh^2 x = x^2 (1 + x^2/3 + ..) and sinh 2x + 2x =
// 4x (1 + x^2/3 + ..) share the second-order term), flap kh/2 (1 + O(kh^2)): the relative errors
// fall 16-fold (order 4, within 0.05) from kh = 0.1 to 0.05 for the piston, 100-fold (order 2) from
// kh = 1e-2 to 1e-3 for the flap, and are below 1e-5 at kh = 1e-3. Deep water: the piston tends to 2
// with errors ~ e^{-2kh} (2 to 1e-15 at kh = 20), the flap to 2 - 2/kh with errors ~ kh e^{-kh}
// (the +1 of kh sinh kh - cosh kh + 1): (2 - flap) kh is 2 within 10 e^{-20} at kh = 20; at kh = 400
// (sinh overflows past 710) both are finite and at their limits.
TEST(Wavemaker, ShallowAndDeepLimits) {
  const auto err_p = [](double x) { return std::abs(piston_height_to_stroke(x) / x - 1); };
  const auto err_f = [](double x) { return std::abs(flap_height_to_stroke(x) / (x / 2) - 1); };
  std::printf("shallow: piston %.3e %.3e at kh 0.1, 0.05; flap %.3e %.3e at kh 1e-2, 1e-3\n", err_p(0.1), err_p(0.05),
              err_f(1e-2), err_f(1e-3));
  EXPECT_NEAR(std::log2(err_p(0.1) / err_p(0.05)), 4.0, 0.05);
  EXPECT_NEAR(std::log10(err_f(1e-2) / err_f(1e-3)), 2.0, 0.05);
  EXPECT_LT(err_p(1e-3), 1e-5);
  EXPECT_LT(err_f(1e-3), 1e-5);
  EXPECT_NEAR(piston_height_to_stroke(20), 2.0, 1e-15);
  EXPECT_NEAR((2 - flap_height_to_stroke(20)) * 20, 2.0, 10 * std::exp(-20.0));
  EXPECT_NEAR(piston_height_to_stroke(400), 2.0, 1e-15);
  EXPECT_NEAR((2 - flap_height_to_stroke(400)) * 400, 2.0, 1e-9);
}

// The paper's wave (h = 0.7 m, H = 0.25 m, T = 2.0 s): the stroke is H over the piston's H/S at the
// linear kh (and stroke_for_height agrees), the paddle's velocity is the derivative of its
// displacement (central difference, 1e-8 m/s) and peaks at (H/2) omega / (H/S) at t = 0, the
// crest of the far-field wave. A long wave (T = 60 s, kh = 0.044): the velocity amplitude is the
// shallow-water (H/2) (g/h)^(1/2) within (kh)^2.
TEST(Wavemaker, PistonStrokeAndVelocity) {
  const PistonWavemaker paper({.height = 0.25, .period = 2.0, .depth = 0.7});
  const double kh = wavenumber(M_PI, 0.7) * 0.7, ratio = piston_height_to_stroke(kh);
  std::printf("paper's wave: kh %.4f, H/S %.4f, stroke %.4f m, peak paddle velocity %.4f m/s; flap stroke %.4f m\n", kh,
              ratio, paper.stroke(), paper.velocity(0), stroke_for_height(Paddle::flap, 0.25, 2.0, 0.7));
  EXPECT_NEAR(paper.height_to_stroke(), ratio, 1e-14);
  EXPECT_NEAR(paper.stroke(), 0.25 / ratio, 1e-14);
  EXPECT_NEAR(stroke_for_height(Paddle::piston, 0.25, 2.0, 0.7), paper.stroke(), 1e-14);
  EXPECT_NEAR(stroke_for_height(Paddle::flap, 0.25, 2.0, 0.7), 0.25 / flap_height_to_stroke(kh), 1e-14);
  EXPECT_NEAR(paper.velocity(0), 0.125 * M_PI / ratio, 1e-14);
  for (double t : {0.1, 0.77, 1.5}) {
    const double d = 1e-5;
    EXPECT_NEAR((paper.displacement(t + d) - paper.displacement(t - d)) / (2 * d), paper.velocity(t), 1e-8);
  }
  const PistonWavemaker longwave({.height = 0.02, .period = 60.0, .depth = 0.7});
  const double khl = longwave.wavenumber() * 0.7;
  EXPECT_NEAR(longwave.velocity(0) / (0.01 * std::sqrt(g / 0.7)), 1.0, khl * khl);
  EXPECT_THROW(stroke_for_height(Paddle::piston, 0.1, 0, 0.7), std::invalid_argument);
}

// ---- active absorption ---------------------------------------------------------------------------

namespace {

// The closed loop over 40 periods of dt = T/200: an incoming wave eta_I = cos(omega t) at the
// paddle, the outgoing eta_O, the paddle velocity U = absorber(e) and the linear relation
// U = q (eta_O - eta_I), q = omega / Lambda (single frequency, real factor: it holds in time). The
// measured elevation is e = eta_I + eta_O, plus the evanescent modes' chi dU/dt when the gauge is at
// the paddle, written for the single frequency as -chi omega^2 int U dt (trapezoidal rule on the
// actual, possibly uneven, steps): chi belongs to omega, and as a derivative it would make the
// loop's high frequencies grow. The coupling is implicit (U depends on eta_O at the same instant);
// peek() gives the absorber's affine response U = alpha + beta e to solve it. Returns the complex
// amplitude b of eta_O = Re(b e^{i omega t}) over the last 10 periods (exact projection on whole periods).
std::complex<double> closed_loop_reflection(ActiveAbsorber absorber, double omega, double h, double jitter = 0) {
  const double T = 2 * M_PI / omega, kh = wavenumber(omega, h) * h, q = omega / piston_height_to_stroke(kh);
  const double c = absorber.spec().gauge_at_paddle ? -evanescent_elevation_factor(omega, h) * omega * omega : 0.0;
  const int per = 200, periods = 40;
  const double dt0 = T / per;
  double t = 0, br = 0, bi = 0, u_old = 0, integral = 0;
  for (int n = 1; n <= per * periods; ++n) {
    // An uneven step (the flume's dt varies) that still lands on the grid every two steps.
    const double t_old = t;
    t = (n % 2 == 0) ? n * dt0 : t + dt0 * (1 + jitter);
    const double dt = t - t_old;
    const double eta_i = std::cos(omega * t);
    const double alpha = absorber.peek(dt, 0), beta = absorber.peek(dt, 1) - alpha;
    const double known = integral + 0.5 * dt * u_old;  // int U dt = known + (dt/2) U_n
    const double eta_o = (alpha + (beta + q) * eta_i + beta * c * known - beta * c * 0.5 * dt * q * eta_i) /
                         (q - beta - beta * c * 0.5 * dt * q);
    const double u = q * (eta_o - eta_i);
    integral = known + 0.5 * dt * u;
    const double e = eta_i + eta_o + c * integral;
    EXPECT_NEAR(absorber.correct(dt, e, 0), u, 1e-12 * q);
    u_old = u;
    if (n > per * (periods - 10) && n % 2 == 0) {
      br += 2 * eta_o * std::cos(omega * t) / (per * 10 / 2);
      bi -= 2 * eta_o * std::sin(omega * t) / (per * 10 / 2);
    }
  }
  return {br, bi};
}

}  // namespace

// The evanescent sum: 50 modes with the tail against 4000 modes within 1e-6 (relative) at kh = 0.5,
// 1, 2 (h = 0.7 m); it is negative (the near field lowers the elevation the paddle's acceleration
// would raise).
TEST(ActiveAbsorber, EvanescentSumConverges) {
  for (double kh : {0.5, 1.0, 2.0}) {
    const double omega = std::sqrt(g * (kh / 0.7) * std::tanh(kh));
    const double fine = evanescent_elevation_factor(omega, 0.7, g, 4000);
    const double coarse = evanescent_elevation_factor(omega, 0.7, g, 50);
    std::printf("kh %.1f: chi = %.8e s^2 (4000 modes), %.8e (50 and the tail)\n", kh, fine, coarse);
    EXPECT_NEAR(coarse / fine, 1.0, 1e-6);
    EXPECT_LT(fine, 0);
  }
}

// h = 0.7 m, kh = 0.5, 1, 2, a far-field gauge and a gauge at the paddle. The closed loop's
// reflection equals the analytic R of the filter's response (absorption.hpp) to 1e-3 (the
// trapezoidal rules' frequency warping at omega dt = 0.031 and the
// start-up transient are below it), also with a step that varies by +-30 % (2e-3). Figures (far
// field / gauge at the paddle): the shallow-water absorber reflects 1.9 / 2.0, 5.9 / 6.6, 9.5 / 16.8 %;
// the broadband filter made for the gauge 3.0 / 3.0, 2.8 / 4.1, 3.2 / 4.1 %, below the
// shallow-water absorber at kh = 1 and 2 (above it at kh = 0.5), at most
// 3.25 / 4.2 % over kh in [0.5, 2]; an absorber tuned to kh = 1 reflects nothing there (1e-3) with
// either gauge.
TEST(ActiveAbsorber, ReflectionCoefficientsForLinearWaves) {
  const double h = 0.7, omega1 = std::sqrt(g * (1 / h) * std::tanh(1.0));  // kh = 1
  for (bool at_paddle : {false, true}) {
    const ActiveAbsorber shallow({.depth = h, .kind = AbsorberKind::shallow_water, .gauge_at_paddle = at_paddle});
    const ActiveAbsorber broad({.depth = h, .kind = AbsorberKind::broadband, .gauge_at_paddle = at_paddle});
    const ActiveAbsorber tuned(
        {.depth = h, .kind = AbsorberKind::tuned, .design_period = 2 * M_PI / omega1, .gauge_at_paddle = at_paddle});
    std::vector<double> rs, rb;
    for (double kh : {0.5, 1.0, 2.0}) {
      const double omega = std::sqrt(g * (kh / h) * std::tanh(kh));
      for (const ActiveAbsorber* a : {&shallow, &broad, &tuned}) {
        const auto r_an = a->reflection(omega);
        EXPECT_NEAR(std::abs(closed_loop_reflection(*a, omega, h) - r_an), 0.0, 1e-3) << "kh " << kh;
        EXPECT_NEAR(std::abs(closed_loop_reflection(*a, omega, h, 0.3) - r_an), 0.0, 2e-3) << "kh " << kh;
      }
      const double Rs = std::abs(closed_loop_reflection(shallow, omega, h));
      const double Rb = std::abs(closed_loop_reflection(broad, omega, h));
      const double Rt = std::abs(closed_loop_reflection(tuned, omega, h));
      std::printf("%s, kh %.1f: |R| shallow water %.4f, broadband %.4f, tuned to kh 1 %.4f\n",
                  at_paddle ? "gauge at the paddle" : "far field", kh, Rs, Rb, Rt);
      rs.push_back(Rs);
      rb.push_back(Rb);
      if (kh == 1.0) {
        EXPECT_LT(Rt, 1e-3);
      }
    }
    // The shallow-water absorber: exact for small kh, worse as kh grows.
    EXPECT_LT(rs[0], rs[1]);
    EXPECT_LT(rs[1], rs[2]);
    EXPECT_GT(rs[1], 0.05);
    EXPECT_LT(rs[1], 0.07);
    EXPECT_LT(rb[1], (at_paddle ? 0.75 : 0.5) * rs[1]);
    EXPECT_LT(rb[2], (at_paddle ? 0.3 : 0.5) * rs[2]);
    double worst = 0;
    for (int i = 0; i <= 60; ++i) {
      const double kh = 0.5 + 1.5 * i / 60, omega = std::sqrt(g * (kh / h) * std::tanh(kh));
      worst = std::max(worst, std::abs(broad.reflection(omega)));
    }
    std::printf("%s: worst |R| of the broadband filter over kh in [0.5, 2]: %.4f\n",
                at_paddle ? "gauge at the paddle" : "far field", worst);
    EXPECT_LT(worst, at_paddle ? 0.042 : 0.0325);
  }
  // At the paddle, the boosted fit (the generating side's) against the gain-1 fit (the piston's):
  // 4.1 against 4.6 % at worst over kh in [0.5, 2], |G| / sqrt(g/h) at most 1.2 against 1 at any
  // frequency (the price: high-frequency noise amplified 1.2 times), both 1 at DC.
  {
    const ActiveAbsorber boosted({.depth = h, .kind = AbsorberKind::broadband, .boosted = true});
    const ActiveAbsorber unity({.depth = h, .kind = AbsorberKind::broadband, .boosted = false});
    const double K = std::sqrt(g / h);
    double worst_b = 0, worst_u = 0, peak_b = 0, peak_u = 0;
    for (int i = 0; i <= 60; ++i) {
      const double kh = 0.5 + 1.5 * i / 60, omega = std::sqrt(g * (kh / h) * std::tanh(kh));
      worst_b = std::max(worst_b, std::abs(boosted.reflection(omega)));
      worst_u = std::max(worst_u, std::abs(unity.reflection(omega)));
    }
    for (int i = 0; i <= 600; ++i) {  // omega sqrt(h/g) from 1e-2 to 1e4
      const double omega = K * std::pow(10.0, -2 + 6.0 * i / 600);
      peak_b = std::max(peak_b, std::abs(boosted.gain(omega)) / K);
      peak_u = std::max(peak_u, std::abs(unity.gain(omega)) / K);
    }
    std::printf("at the paddle: worst |R| boosted %.4f, gain 1 %.4f; largest |G| / sqrt(g/h) %.4f, %.4f\n", worst_b,
                worst_u, peak_b, peak_u);
    EXPECT_LT(worst_b, 0.042);
    EXPECT_LT(worst_u, 0.047);
    EXPECT_GT(worst_u, worst_b + 0.003);
    EXPECT_NEAR(peak_b, 1.2, 2e-3);
    EXPECT_NEAR(peak_u, 1.0, 1e-3);
    EXPECT_NEAR(std::abs(boosted.gain(1e-6 * K)) / K, 1.0, 1e-5);
  }
  // In shallow water the shallow-water and broadband absorbers tend to the exact sqrt(g/h) (kh = 0.05).
  const double om = std::sqrt(g * (0.05 / h) * std::tanh(0.05));
  EXPECT_LT(std::abs(ActiveAbsorber({.depth = h, .kind = AbsorberKind::shallow_water}).reflection(om)), 1e-3);
  EXPECT_LT(std::abs(ActiveAbsorber({.depth = h, .kind = AbsorberKind::broadband}).reflection(om)), 1e-2);
  EXPECT_THROW(ActiveAbsorber({.depth = 0}), std::invalid_argument);
  EXPECT_THROW(ActiveAbsorber({.depth = h, .kind = AbsorberKind::tuned}), std::invalid_argument);
}
