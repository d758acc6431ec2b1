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
//
// Active absorption (flume.wave.absorption, as the generating side's): the surface in the first
// column against what the paddle's own motion makes there, in linear theory the progressive wave
// in phase with the velocity and the evanescent modes' elevation at the paddle, chi dU/dt
// (flume/waves/absorption.hpp),
//   eta_target(t) = r(t) (H / 2) cos(omega t - k x_g) + chi dU_p/dt,
// drives a depth-uniform correction of the wall's velocity, U = U_p - (G * eta_R)(t), so that
// waves coming back from the flume leave through the paddle instead of building up between it
// and a reflecting structure. eta_R less its mean over ten periods (the slow level is not a wave).
#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>

#include "boundary.hpp"
#include "cosim/errors.hpp"
#include "flume.hpp"
#include "flume/waves/absorption.hpp"
#include "flume/waves/dispersion.hpp"
#include "flume/waves/wavemaker.hpp"
#include "probes.hpp"

namespace flume {

namespace {

class Piston final : public Boundary {
 public:
  Piston(SideFaces f, const Config& cfg) : Boundary(f), spec_(cfg.wave) {
    const double g = std::abs(cfg.gravity[1]);
    omega_ = 2 * M_PI / spec_.period;
    kh_ = waves::wavenumber(omega_, spec_.depth, g) * spec_.depth;
    const double transfer = waves::piston_height_to_stroke(kh_);  // Biesel's H / S
    stroke_ = spec_.stroke > 0 ? spec_.stroke : spec_.height / transfer;
    height_ = stroke_ * transfer;
    ramp_ = spec_.ramp_periods * spec_.period;
    absorber_ = make_paddle_absorber(spec_, g, false);  // a step behind: the gain-1 fit
    if (absorber_) {
      level_ = cfg.water_init.level;
      gauge_x_ = f.g->xc.front();
      k_ = kh_ / spec_.depth;
      chi_ = waves::evanescent_elevation_factor(omega_, spec_.depth, g);
    }
  }
  std::string_view kind() const override { return "piston"; }
  bool has_net_flux() const override { return true; }
  void begin_step(const Flume& fl, double t, double dt) override {
    const double t1 = t + dt;
    // U = d/dt [r X0 sin(wt)] = r' X0 sin(wt) + r X0 w cos(wt)
    const double X0 = 0.5 * stroke_;
    double r = 1, dr = 0;
    if (ramp_ > 0 && t1 < ramp_) {
      r = 0.5 * (1 - std::cos(M_PI * t1 / ramp_));
      dr = 0.5 * M_PI / ramp_ * std::sin(M_PI * t1 / ramp_);
    }
    U_ = dr * X0 * std::sin(omega_ * t1) + r * X0 * omega_ * std::cos(omega_ * t1);
    if (absorber_) {
      // the surface at the start of the step against what the paddle's motion makes there then
      double r0 = 1;
      if (ramp_ > 0 && t < ramp_) r0 = 0.5 * (1 - std::cos(M_PI * t / ramp_));
      const double target = r0 * (0.5 * height_ * std::cos(omega_ * t - k_ * (gauge_x_ - faces_.g->xf.front())) -
                                  chi_ * X0 * omega_ * omega_ * std::sin(omega_ * t));
      const double measured = surface_elevation(fl, gauge_x_, level_);
      mean_error_ += std::min(1.0, dt / (10 * spec_.period)) * (measured - target - mean_error_);
      correction_ = absorber_->correct(dt, measured - mean_error_, target);
    }
    U_ += correction_;
  }
  void normal_velocity(const Flume&, std::vector<double>& un) const override {
    for (int m = 0; m < faces_.n; ++m) un[faces_.face(m)] = U_;
  }
  // the position is r X0 sin(wt) at any t (plus the absorber's correction, not tracked: the
  // small-displacement form): the velocity of the last step and the absorber's state evolve
  std::vector<double> state() const override {
    if (!absorber_) return {U_};
    const auto f = absorber_->filter_state();
    return {U_, f[0], f[1], f[2], mean_error_, correction_};
  }
  void set_state(std::span<const double> s) override {
    U_ = s[0];
    if (absorber_ && s.size() >= 6) {
      absorber_->set_filter_state({s[1], s[2], s[3]});
      mean_error_ = s[4], correction_ = s[5];
    }
  }
  std::string describe() const override {
    return fmt::format(
        "left: piston, stroke {:.4g} m, T {:.4g} s, depth {:.4g} m: kh {:.3f}, Biesel H/S {:.4f}, "
        "far-field H {:.4g} m (H/h {:.3f}); ramp {:.3g} s; active absorption {}",
        stroke_, spec_.period, spec_.depth, kh_, height_ / stroke_, height_, height_ / spec_.depth, ramp_,
        absorber_ ? spec_.absorption : std::string("none"));
  }

 private:
  WaveMakerSpec spec_;
  double omega_ = 0, kh_ = 0, stroke_ = 0, height_ = 0, ramp_ = 0, U_ = 0;  // height_: Biesel's far-field H
  std::optional<waves::ActiveAbsorber> absorber_;                           // active absorption (flume.wave.absorption)
  double level_ = 0, gauge_x_ = 0, k_ = 0, chi_ = 0, mean_error_ = 0, correction_ = 0;
};

}  // namespace

std::unique_ptr<Boundary> make_piston(SideFaces f, const Config& cfg) {
  if (!cfg.has_wave) throw cosim::InputError("a piston needs a [flume.wave] table (period, depth, stroke or height)");
  return std::make_unique<Piston>(f, cfg);
}

}  // namespace flume
