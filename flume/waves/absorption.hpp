// Active absorption at a velocity boundary (a piston-type wave maker at x = 0, the fluid in x > 0):
// the boundary velocity is corrected from the difference between the measured and the target
// elevation at the paddle, so that the waves coming back from the flume leave through it
// (Schaffer & Klopman 2000, "Review of multidirectional active wave absorption methods", J. Waterway,
// Port, Coastal, Ocean Eng. 126(2): 88-97).
//
//   eta_R(t) = eta_measured(t) - eta_target(t),   u_correction(t) = -(G * eta_R)(t)  (uniform over the depth),
//
// G a causal filter. Linear analysis: an incoming wave a e^{i omega t} at the paddle, the outgoing
// wave b e^{i omega t} it makes, and a depth-uniform velocity U e^{i omega t} projected on the
// propagating mode cosh(k z) (wavemaker.hpp) give
//   U = q (b - a),  q = omega / Lambda,  Lambda = piston H/S = 4 sinh^2 kh / (sinh 2kh + 2kh).
// The paddle's velocity also makes evanescent modes cos(kappa_n z) e^{-kappa_n x}, omega^2 =
// -g kappa_n tan(kappa_n h), whose elevation at the paddle adds E U to the measured elevation:
//   E = i omega chi,  chi = (1/g) sum_n [sin(kappa_n h) / kappa_n] / [h/2 + sin(2 kappa_n h) / (4 kappa_n)]
//                                   x cos(kappa_n h) / kappa_n
// (the projection of the uniform profile on mode n, times its surface elevation; Dean & Dalrymple
// 1991, s. 6.2), so eta_evanescent(t) = chi dU/dt. Summed over 400 modes with the tail
// sum_{n>M} -2 nu h / (pi n)^3 (nu = omega^2 h / g, the large-n form of the terms). With U = -G e,
// e = a + b + c E U (c = 1 for a gauge at the paddle, 0 for a far-field estimate of the elevation),
//   R = b / a = (q - G + c G E q) / (q + G + c G E q),  ideal G* = q / (1 - c E q).
// In shallow water G* -> sqrt(g / h), the shallow-water absorber. At kh = 0.5, 1, 2 that absorber
// reflects 1.9, 5.9, 9.5 % in the far field and 2.0, 6.6, 16.8 % with the gauge at the paddle.
// G* / sqrt(g/h) falls from 1 to 0.83 at kh = 2 (and lags by 0.25 rad at the paddle), and a causal
// filter cannot follow an arbitrary gain, so three choices are offered:
//   shallow_water:  G = sqrt(g / h);
//   tuned:          G(s) = K / (1 + a tau s), K and a matching G* (magnitude and lag) at the design
//                   frequency: exact absorption there, with the gauge at the paddle or not;
//   broadband:      G(s) = sqrt(g/h) (1 + b1 tau s + b2 tau^2 s^2) / (1 + a1 tau s + a2 tau^2 s^2),
//                   tau = sqrt(h / g), minimax fits of |R| over kh in [0.5, 2] (61 points) with a
//                   DC gain of 1, one for each gauge:
//                   far field (high-frequency gain b2 / a2 = 1: noise is not amplified beyond the
//                               shallow-water absorber): b1 = 1.16194, a1 = 1.32131,
//                               b2 = a2 = 0.55752: |R| <= 3.2 % on [0.5, 2] (3.0, 2.8, 3.2 % at
//                               kh = 0.5, 1, 2);
//                   at the paddle: b1 = 0.20816, a1 = 0.34348, a2 = 0.18434, b2 = 0.22121 (the
//                               high-frequency gain held at 1.2, the poles' damping
//                               a1 / (2 sqrt a2) at 0.40 or more, coefficients bounded by 2):
//                               |R| <= 4.1 % (3.0, 4.1, 4.1 %), and |G| at most 1.2 sqrt(g/h) at
//                               any frequency (`boosted`, the generating side's). The fit with
//                               the gain held at 1 (b1 = 0.35167, a1 = 0.49130, b2 = a2 = 0.27842;
//                               the piston's, whose loop is a step behind: with the boosted fit the
//                               air above its kh 3 waves ran away at 8 s, as it did when the
//                               piston answered the step's end) gives 4.6 % (3.2, 4.6, 4.6 %) in
//                               theory, but in the flume (the released hump of test
//                               flume_paddle_reflection, kh on a 0.05 grid) it reflects up to
//                               5.2 % (at kh 1.05), and this one 4.7 %: the high-frequency gain
//                               buys more than its theory says. Gains 1.1 / 1.15 gave 4.9 / 4.8 %;
//                               a fit to a plant identified from those runs (the gain scaled by
//                               1.036, a lead of 15 ms, half the evanescent term) did worse at
//                               low kh (5.6 % at 0.85).
//                   Either set used with the other gauge does worse (the far-field set at the
//                   paddle: 2.5, 1.0, 13.7 %).
// Filters are integrated in controllable canonical form (time in units of tau), e.g. for the biquad
//   x1' = x2,  x2' = (e - x1 - a1 x2) / a2,  y = K (c0 x1 + c1 x2 + D e),  D = b2/a2, c1 = b1 - a1 D, c0 = 1 - D,
// by the trapezoidal rule (Tustin) over each step dt given to the call, so the step may vary; the
// output is at the end of the step. A mean offset of eta_R gives a steady velocity (the DC gain is
// about sqrt(g/h) for all three): the flume's mass balance must not rely on it.
// Units: m, s. No allocation: the state is two numbers and the last error.
#pragma once
#include <array>

#include <complex>

namespace flume::waves {

enum class AbsorberKind { shallow_water, tuned, broadband };

struct AbsorberSpec {
  double depth = 0;                             // h (m) at the paddle
  AbsorberKind kind = AbsorberKind::broadband;  //
  double design_period = 0;                     // T_d (s), for `tuned`
  bool gauge_at_paddle = true;                  // the measured eta includes the evanescent modes (c = 1)
  /// broadband at the paddle: the fit with the high-frequency gain 1.2 (for a loop that answers the
  /// surface at the step's end, the generating side) instead of 1 (a loop a step behind, the piston)
  bool boosted = true;
  double gravity = 9.81;  // g (m/s^2)
};

/// chi (s^2) of the evanescent elevation at a piston, eta = chi dU/dt, for angular frequency omega on
/// depth h (see the top of this file).
double evanescent_elevation_factor(double omega, double h, double g = 9.81, int modes = 400);

class ActiveAbsorber {
 public:
  // The broadband filters (see the top of this file): far-field gauge, gauge at the paddle.
  static constexpr double kB1 = 1.16194, kA1 = 1.32131, kA2 = 0.55752, kB2 = kA2;
  static constexpr double kB1p = 0.20816, kA1p = 0.34348, kA2p = 0.18434, kB2p = 0.22121;
  static constexpr double kB1u = 0.35167, kA1u = 0.49130, kA2u = 0.27842, kB2u = kA2u;  // gain 1 at the paddle

  /// Throws std::invalid_argument for a non-positive depth or gravity, or a tuned absorber without
  /// a positive design period.
  explicit ActiveAbsorber(const AbsorberSpec& spec);

  /// Advances the filter by dt (s) to the new time and returns the velocity correction (m/s, +x into
  /// the flume, uniform over the depth) for the elevations measured and targeted there (m).
  double correct(double dt, double eta_measured, double eta_target);
  /// The correction `correct` would return for the error eta_R = eta_measured - eta_target, without
  /// advancing the state (it is affine in eta_R: a caller may solve an implicit coupling with it).
  double peek(double dt, double eta_error) const;
  void reset();
  /// The filter's state (x1, x2, e): what evolves, for a repeated coupling window and a checkpoint.
  std::array<double, 3> filter_state() const { return {x1_, x2_, e_}; }
  void set_filter_state(const std::array<double, 3>& s) { x1_ = s[0], x2_ = s[1], e_ = s[2]; }

  /// The filter's frequency response G(i omega) (m/s per m of eta_R), continuous time.
  std::complex<double> gain(double omega) const;
  /// G* = q / (1 - c E q), the ideal gain at angular frequency omega (rad/s) for this gauge.
  std::complex<double> ideal_gain(double omega) const;
  /// R = (q - G + c G E q) / (q + G + c G E q) of this filter at angular frequency omega.
  std::complex<double> reflection(double omega) const;

  const AbsorberSpec& spec() const { return spec_; }

 private:
  struct Next {
    double x1, x2, y;
  };
  Next advance(double dt, double e) const;
  AbsorberSpec spec_;
  double tau_ = 0;                            // sqrt(h / g) (s)
  double K_ = 0;                              // gain (m/s per m)
  double b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;  // the filter in tau s; a1 = a2 = 0 static
  double x1_ = 0, x2_ = 0, e_ = 0;
};

}  // namespace flume::waves
