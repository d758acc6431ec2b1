// A piston wave maker on the left side: a full-height vertical wall moving back and forth,
//
//   X(t) = r(t) (S / 2) sin(omega t),   U(t) = dX/dt  (m/s) on every face of the side,
//
// S the stroke (full excursion), omega = 2 pi / T, r(t) the ramp of the generating side
// (boundary_wavemaker.cpp). Small-displacement form (the wall stays on the grid's first face,
// as the caisson's walls will, seed eq. (39)): the wall's velocity is the boundary velocity, and
// the flux it pushes in is the net flux of the side (so the water budget counts it). What enters
// is what is beside the wall (the boundary cell's F). Neumann pressure. Far from the paddle
// (beyond 2-3 depths, the evanescent modes gone) linear theory gives a progressive wave of
// height H = S 4 sinh^2(kh) / (sinh 2kh + 2kh) (Biesel 1951; REFERENCES.md 2.2).
#include <fmt/format.h>

#include <cmath>

#include "boundary.hpp"
#include "cosim/errors.hpp"
#include "flume.hpp"
#include "flume/waves/dispersion.hpp"
#include "flume/waves/wavemaker.hpp"

namespace flume {

namespace {

class Piston final : public Boundary {
 public:
  Piston(SideFaces f, const Config& cfg) : Boundary(f), spec_(cfg.wave) {
    const double g = std::abs(cfg.gravity[1]);
    omega_ = 2 * M_PI / spec_.period;
    kh_ = waves::wavenumber(omega_, spec_.depth, g) * spec_.depth;
    stroke_ = spec_.stroke > 0 ? spec_.stroke : spec_.height / waves::piston_height_to_stroke(kh_);
    ramp_ = spec_.ramp_periods * spec_.period;
  }
  std::string_view kind() const override { return "piston"; }
  bool has_net_flux() const override { return true; }
  void begin_step(const Flume&, double t, double dt) override {
    const double t1 = t + dt;
    // U = d/dt [r X0 sin(wt)] = r' X0 sin(wt) + r X0 w cos(wt)
    const double X0 = 0.5 * stroke_;
    double r = 1, dr = 0;
    if (ramp_ > 0 && t1 < ramp_) {
      r = 0.5 * (1 - std::cos(M_PI * t1 / ramp_));
      dr = 0.5 * M_PI / ramp_ * std::sin(M_PI * t1 / ramp_);
    }
    U_ = dr * X0 * std::sin(omega_ * t1) + r * X0 * omega_ * std::cos(omega_ * t1);
  }
  void normal_velocity(const Flume&, std::vector<double>& un) const override {
    for (int m = 0; m < faces_.n; ++m) un[faces_.face(m)] = U_;
  }
  // the position is r X0 sin(wt) at any t: only the velocity of the last step evolves
  std::vector<double> state() const override { return {U_}; }
  void set_state(std::span<const double> s) override { U_ = s[0]; }
  std::string describe() const override {
    return fmt::format(
        "left: piston, stroke {:.4g} m, T {:.4g} s, depth {:.4g} m: kh {:.3f}, Biesel H/S {:.4f}, "
        "far-field H {:.4g} m (H/h {:.3f}); ramp {:.3g} s",
        stroke_, spec_.period, spec_.depth, kh_, waves::piston_height_to_stroke(kh_),
        stroke_ * waves::piston_height_to_stroke(kh_), stroke_ * waves::piston_height_to_stroke(kh_) / spec_.depth,
        ramp_);
  }

 private:
  WaveMakerSpec spec_;
  double omega_ = 0, kh_ = 0, stroke_ = 0, ramp_ = 0, U_ = 0;
};

}  // namespace

std::unique_ptr<Boundary> make_piston(SideFaces f, const Config& cfg) {
  if (!cfg.has_wave) throw cosim::InputError("a piston needs a [flume.wave] table (period, depth, stroke or height)");
  return std::make_unique<Piston>(f, cfg);
}

}  // namespace flume
