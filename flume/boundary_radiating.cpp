// A radiating side (the right one, x = x_end): waves leave through it instead of reflecting. The
// side is a velocity boundary driven by the surface in its last column, as an absorbing piston
// (Schaffer & Klopman 2000; flume/waves/absorption.hpp), hydrostatic below the surface. Its gain:
// with a [flume.wave] period, the `tuned` filter K / (1 + a tau s), exact absorption of a linear
// wave of that period with the gauge at the paddle (the evanescent modes included); without one
// the shallow-water gain, the Sommerfeld condition u = sqrt(g / h) eta of a long wave, which at
// kh = 0.96 lets sqrt(g h) = 1.98 m/s against the wave's 1.74 m/s out (measured Kr 6.5 %, as the
// linear theory of that absorber says; tuned 0.7 %). eta is the surface at the end of the step,
// where the velocity acts (SurfaceAhead, boundary.hpp; read at the step's start, the lag of a step
// reflected 4.1 % tuned at kh 0.96 and 7.9 % at kh 2, now 0.7 and 1.3 %):
//
//   U(t) = (G * eta_R)(t),   eta_R = eta - mean(eta),   on the faces below the surface,
//   u = U h / (h + eta)      so that the volume flux out is U h: linear in eta, no net mass
//                            over a period (u eta would drain the flume by the wave's drift)
//
// mean(eta) a low-pass over ten periods of the design wave (the slow level is not a wave to let
// out). Pressure: Neumann (the velocity is given); below the surface the pressure stays the
// flume's own hydrostatic one. Needs an open top (a net flux at an instant).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "boundary.hpp"
#include "cosim/errors.hpp"
#include "flume.hpp"
#include "flume/waves/absorption.hpp"
#include "probes.hpp"

namespace flume {

namespace {

class Radiating final : public Boundary {
 public:
  Radiating(SideFaces f, const Config& cfg) : Boundary(f) {
    const Grid& g = *f.g;
    level_ = cfg.water_init.level;
    depth_ = level_ - bed_height(cfg, g.xf.back());
    if (!(depth_ > 0)) throw cosim::InputError("a radiating side needs water at it: the still level is below the bed");
    waves::AbsorberSpec a;
    a.depth = depth_;
    a.gravity = std::abs(cfg.gravity[1]);
    a.gauge_at_paddle = true;
    if (cfg.right_absorber_tuned && cfg.has_wave && cfg.wave.period > 0) {  // an irregular sea: its peak period
      a.kind = waves::AbsorberKind::tuned;
      a.design_period = cfg.wave.period;
      tuned_ = fmt::format("tuned to T = {:g} s", cfg.wave.period);
    } else {
      a.kind = waves::AbsorberKind::shallow_water;
      tuned_ = "the shallow-water gain sqrt(g / h)";
    }
    absorber_.emplace(a);
    gauge_x_ = g.xc.back();
    // the low-pass of the mean: ten periods of the flume's wave, or of a kh = 1 wave without one
    const double T = cfg.has_wave && cfg.wave.period > 0 ? cfg.wave.period
                                                         : 2 * M_PI / std::sqrt(a.gravity / depth_ * std::tanh(1.0));
    mean_time_ = 10 * T;
  }
  std::string_view kind() const override { return "radiating"; }
  bool has_net_flux() const override { return true; }
  void begin_step(const Flume& fl, double, double dt) override {
    // the surface at the end of the step, where the velocity set now acts (SurfaceAhead)
    eta_ = ahead_.next(surface_elevation(fl, gauge_x_, level_), dt);
    mean_ += std::min(1.0, dt / mean_time_) * (eta_ - mean_);
    // the absorber's convention is a paddle on the left: mirrored, +G eta_R moves out along +x
    U_ = -absorber_->correct(dt, eta_ - mean_, 0.0);
  }
  void normal_velocity(const Flume&, std::vector<double>& un) const override {
    const Grid& g = *faces_.g;
    const double surface = level_ + eta_;
    const double u = U_ * depth_ / std::max(depth_ + eta_, 0.1 * depth_);
    for (int m = 0; m < faces_.n; ++m) un[faces_.face(m)] = g.yf[std::size_t(m)] < surface ? u : 0.0;
  }
  std::vector<double> state() const override {
    const auto f = absorber_->filter_state();
    return {f[0], f[1], f[2], eta_, mean_, U_, ahead_.last, ahead_.dt_last};
  }
  void set_state(std::span<const double> s) override {
    absorber_->set_filter_state({s[0], s[1], s[2]});
    eta_ = s[3], mean_ = s[4], U_ = s[5];
    if (s.size() > 7) ahead_.last = s[6], ahead_.dt_last = s[7];  // (a checkpoint before 2026-12-18: none)
  }
  std::string describe() const override {
    return fmt::format("right: radiating (an absorbing boundary, {}) at depth {:.4g} m, the mean level over {:.3g} s",
                       tuned_, depth_, mean_time_);
  }

 private:
  std::optional<waves::ActiveAbsorber> absorber_;
  std::string tuned_;  // what the gain is matched to, for the start-up line
  double level_ = 0, depth_ = 0, gauge_x_ = 0, mean_time_ = 0;
  double eta_ = 0, mean_ = 0, U_ = 0;
  SurfaceAhead ahead_;  // the surface at the end of the step
};

}  // namespace

std::unique_ptr<Boundary> make_radiating(SideFaces f, const Config& cfg) {
  if (!cfg.water_init.has_level)
    throw cosim::InputError("a radiating side needs flume.initial.level (its still level)");
  return std::make_unique<Radiating>(f, cfg);
}

}  // namespace flume
