// The relaxation layer of the coupling (STYLE.md 6): what the implicit scheme does between two
// passes over a window, and what the explicit schemes watch for between two windows.
//
// The unknown of a window is the caisson's rigid velocity at its end, x = (u, v, omega). A pass
// is the fixed-point map H: the flume runs the window with the guess x (its walls move at x, its
// panel pressures carry the window's mean acceleration (x - x_0) / dt), then the DEM runs it with
// those pressures and ends at H(x). The residual r = H(x) - x is measured in the norm
//
//   |r| = sqrt(r_u^2 + r_v^2 + (L r_omega)^2)   (m/s),   L the panels' half-diagonal (m)
//
// (the velocity of a corner of the caisson). The water's added mass M_a makes H steep, dH/dx ~
// -M_a / m: plain iteration diverges for M_a > m, as the explicit exchange does. Aitken's
// dynamic relaxation (Irons & Tuck 1969; Kuttler & Wall 2008, Comput. Mech. 43:61, eq. 44)
//
//   x_{k+1} = x_k + w_k r_k,   w_k = -w_{k-1} r_{k-1} . (r_k - r_{k-1}) / |r_k - r_{k-1}|^2
//
// is the secant step of the scalar problem: for a linear H it converges in two or three passes,
// whatever the ratio. The first update of a window takes the last window's factor (the added
// mass changes slowly), the first window the case's coupling.relaxation.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace cosim {
class Archive;
}

namespace coupler {

using Motion = std::array<double, 3>;  // u, v (m/s), omega (rad/s)

/// |a| in the norm above (m/s).
double motion_norm(const Motion& a, double L);

class Aitken {
 public:
  Aitken(double initial_relaxation, double L) : omega_(initial_relaxation), L_(L) {}
  /// A new window: forget the last residual, keep the factor (bounded to [0.01, 1]).
  void new_window();
  /// The next guess from the guess x and its residual r.
  Motion update(const Motion& x, const Motion& r);
  double factor() const { return omega_; }
  /// The factor and the last residual, to or from a checkpoint (coupler/checkpoint.cpp).
  void checkpoint(cosim::Archive& a);

 private:
  double dot(const Motion& a, const Motion& b) const;
  double omega_, L_;
  Motion last_r_{};
  bool have_last_ = false;
};

/// The explicit schemes' instability: the change of the caisson's velocity from one window to the
/// next, d_n = |u_n - u_{n-1}| in the norm above, growing by kFactor or more a window, measured
/// over two windows (d_n >= kFactor^2 d_{n-2}: the parallel scheme's lag of two windows makes the
/// changes grow in pairs, x2.5 then x1.05 measured), in `windows` windows in a row. The added-mass
/// instability grows so from the first windows (x1.5 a window in parallel, x(M_a / m) in serial);
/// a flow changes d smoothly. Changes below kFloor x |g| dt are not counted: a change of the
/// caisson's acceleration below 0.1 % of g between windows harms nothing, and the packed mound's
/// stones make that much (measured: 7e-7 to 7.6e-6 m/s a 2 ms window as the first waves came, the
/// caisson sliding smoothly at 0.7 mm/s: a false alarm at 1e-6 |g| dt).
///
/// A slower growth is watched too: by kSlowFactor (1.05) or more a window, again over two
/// windows, in kSlowRun x `windows` windows in a row (24 by default), counted once the change
/// exceeds kSlowFloor x |g| dt (a caisson whose acceleration changes by a tenth of g from one
/// window to the next). Measured: the serial scheme without sideways added mass under the paper's
/// breaking crest ran away at x1.07 a window, its flume force from 1.4e4 to 1.3e11 N/m in 0.05 s,
/// unseen by the x1.3 watch until the run failed on its own. A physical push does not grow at a
/// steady rate for 50 ms: the onset of sliding, an acceleration rising linearly from zero,
/// grows by (k + 2) / k over two windows, below 1.05^2 from the 20th window on; and the growth
/// must be steady, as an instability's is: over the second half of the run at least kSteady
/// (0.7) of the first half's, in logarithms (an acceleration growing as t^2, which can pass the
/// x1.05 test for 40 windows, gives about 0.4).
class GrowthWatch {
 public:
  static constexpr double kFactor = 1.3, kFloor = 1e-3;
  static constexpr double kSlowFactor = 1.05, kSlowFloor = 0.1, kSteady = 0.7;
  static constexpr int kSlowRun = 4;
  GrowthWatch(int windows, double L, double gravity) : windows_(windows), L_(L), g_(gravity) {}
  /// Feed the velocity at a window's end; returns the finding once the growth has lasted
  /// `windows` windows (nothing while it has not, or when the check is off: windows = 0).
  std::optional<std::string> feed(double t_end, double dt, const Motion& velocity);
  /// Windows of growth in a row so far, and the finding so far (for a side's failure message).
  int run() const { return run_; }
  int slow_run() const { return slow_run_; }
  std::string describe(double t_end) const;
  /// What it has seen, to or from a checkpoint (coupler/checkpoint.cpp): a continued run takes
  /// the same decision at the same window.
  void checkpoint(cosim::Archive& a);

 private:
  int windows_;
  double L_, g_;
  Motion last_{};
  double change_[2] = {0, 0}, t_[2] = {0, 0};  // d and the window's end, one and two windows back
  double first_change_ = 0, first_t_ = 0, last_change_ = 0;
  int fed_ = 0, run_ = 0, span_ = 0;
  // the slow watch, the same way
  double slow_first_change_ = 0, slow_first_t_ = 0;
  int slow_run_ = 0, slow_span_ = 0;
  std::vector<double> slow_changes_;  // the changes of the slow run so far
  bool slow_growth_is_steady() const;
  std::string describe(double t_end, double first_change, double first_t, int span, int run) const;
};

}  // namespace coupler
