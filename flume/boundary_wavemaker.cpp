// A generating side (the left one, x = x_0): the velocity and the surface of a steady wave theory
// (flume/waves/), a Dirichlet condition on the velocity and so Neumann on the pressure.
//
//   u(x_0, z, t) = r(t) [ u_w(0, z, t) - Q / h ]   on the faces below the surface,  z = y - y_bed
//   eta_0(t)     = r(t) eta_w(0, t),               r(t) = (1 - cos(pi t / t_r)) / 2 for t < t_r, else 1
//
// t_r = `ramp_periods` T: the wave grows from rest, so the flume does not start with a jump.
// Q = (1/T) int_0^T int_0^{h + eta_w} u_w dz dt (m^2/s) is the volume flux the theory carries over
// a period (Stokes' drift above the trough; 0.03 m^2/s for the paper's wave with no Eulerian
// current): it is removed as a uniform return current, so that no net water enters a closed
// flume over a period (the paper's wave would otherwise raise its level 29 mm in 40 s). The
// theories that can be given the mean mass-transport velocity (stream function, Stokes V) are
// built with it zero, so their Q is already ~0 and the correction only removes quadrature error.
//
// A face the surface crosses gets the water's velocity, and its inflow water fraction is the part
// of the face below eta_0 at mid-step (the VOF takes the water from eta_0(t), not from the
// boundary cell); faces above the surface are at rest (air). The tangential velocity w is not
// imposed: there are no v-faces on the side, and the viscous term sees no shear there.
//
// Active absorption (`absorption`, default broadband): the surface measured in the first column
// against the target there, eta_R = eta - eta_target, drives a depth-uniform correction
// u_c = -(G * eta_R)(t) added to the wet faces, so that waves coming back from the flume (the
// caisson's reflection) leave instead of re-reflecting (Schaffer & Klopman 2000; the filters G and
// their reflection, 3-5 % over kh 0.5-2, in flume/waves/absorption.hpp). The correction is the
// side's velocity at the end of the step, so eta and the target are those there: eta extrapolated
// on its low-passed slope (SurfaceAhead, boundary.hpp; answering the surface read at the step's
// start lagged a step and reflected up to 8.4 %, now at most 5.3 %, measured). The mean of eta_R (the
// set-down under the wave train, Longuet-Higgins & Stewart 1962) is removed by a low-pass over
// ten periods first: absorbing it would pump water in and lift the flume's level.
//
// Non-periodic input:
// - a solitary wave (`solitary`: Grimshaw 1971, third order; `solitary-boussinesq`: first order;
//   flume/waves/solitary.hpp) starts with its crest outside the flume, at x_c = -4.5 / kappa
//   (kappa = sqrt(3 H / (4 h^3)), or Grimshaw's alpha / h), so that eta(0, 0) = 5e-4 H, and runs in:
//   no ramp and no return current (it carries its volume, 2 H / kappa to first order, into the
//   flume: the water budget shows it), no set-down in the absorber's target, and no low-pass of
//   eta_R (the level at the paddle returns to still water behind the wave);
// - an irregular sea (`jonswap`, `bretschneider-mitsuyasu`: a random-phase sum of Airy components,
//   flume/waves/irregular.hpp; `series`: a recorded t, eta at x = 0, flume/waves/time_series.hpp,
//   its mean level dropped): the ramp and the absorber's low-pass use the peak period Tp, the
//   set-down term is off (a sea has no single wave train), and the return current is the mean
//   flux over the sea's repeat period T_R. Below the trough the Airy components carry no mean
//   flux; above it the extrapolated profiles do, at second order (sum a_i^2 omega_i / (2 tanh k_i h),
//   Stokes' drift of each component): the column integral of every component is closed-form,
//   a_i omega_i sinh(k_i (h + eta)) / (k_i sinh k_i h) cos theta_i, so the mean is a sum over
//   the components at each of M instants over T_R (M = 16 times the highest harmonic of 1 / T_R,
//   capped at 2^16: exact for the interactions of the components up to that order).
// Units: m, s, m/s.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "boundary.hpp"
#include "cosim/errors.hpp"
#include "flume.hpp"
#include "flume/waves/absorption.hpp"
#include "flume/waves/airy.hpp"
#include "flume/waves/cnoidal.hpp"
#include "flume/waves/irregular.hpp"
#include "flume/waves/solitary.hpp"
#include "flume/waves/stokes2.hpp"
#include "flume/waves/stokes5.hpp"
#include "flume/waves/stream_function.hpp"
#include "flume/waves/time_series.hpp"
#include "probes.hpp"

namespace flume {

namespace {

/// What kind of input a theory is: a steady periodic wave, a solitary wave, or a linear sea.
enum class InputKind { periodic, solitary, sea };

InputKind input_kind(const std::string& theory) {
  if (theory == "solitary" || theory == "solitary-boussinesq") return InputKind::solitary;
  if (theory == "jonswap" || theory == "bretschneider-mitsuyasu" || theory == "series") return InputKind::sea;
  return InputKind::periodic;
}

/// Distance (in units of the decay length) from the crest at which a solitary wave starts: sech^2(4.5) = 4.9e-4.
constexpr double kSolitaryStart = 4.5;

/// The decay rate of a solitary wave's sech^2 (1/m): Boussinesq's kappa = sqrt(3 H / (4 h^3)), or
/// Grimshaw's alpha / h (solitary.hpp).
double solitary_decay(const WaveMakerSpec& w) {
  const double eps = w.height / w.depth;
  return w.theory == "solitary" ? std::sqrt(0.75 * eps) * (1 - 0.625 * eps + 71.0 / 128 * eps * eps) / w.depth
                                : std::sqrt(3 * w.height / (4 * w.depth * w.depth * w.depth));
}

std::unique_ptr<waves::WaveTheory> make_theory(const WaveMakerSpec& w, double g) {
  if (w.theory == "solitary" || w.theory == "solitary-boussinesq") {
    const waves::SolitaryWaveSpec spec{w.height, w.depth, -kSolitaryStart / solitary_decay(w), g};
    if (w.theory == "solitary") return std::make_unique<waves::GrimshawSolitaryWave>(spec);
    return std::make_unique<waves::BoussinesqSolitaryWave>(spec);
  }
  if (w.theory == "jonswap" || w.theory == "bretschneider-mitsuyasu") {
    waves::RandomSeaOptions o;
    o.seed = std::uint64_t(w.seed);
    o.gravity = g;
    o.components = w.components;
    std::unique_ptr<waves::Spectrum> spectrum;
    if (w.theory == "jonswap")
      spectrum = std::make_unique<waves::JonswapSpectrum>(waves::JonswapSpec{w.height, w.period, w.gamma});
    else
      spectrum = std::make_unique<waves::BretschneiderMitsuyasuSpectrum>(
          waves::BretschneiderMitsuyasuSpec{w.height, w.period});
    if (w.repeat_period > 0) {
      // the band [f_lo, f_hi] holds N bins of 1 / T_R: N from the default band, f_hi from N
      const double fp = spectrum->peak_frequency();
      o.components = std::max(1, int(std::ceil((o.high_frequency - o.low_frequency) * fp * w.repeat_period)));
      o.high_frequency = o.low_frequency + o.components / (w.repeat_period * fp);
    }
    return std::make_unique<waves::RandomSea>(*spectrum, w.depth, o);
  }
  if (w.theory == "series") {
    waves::ElevationRecord r{w.series_t0, w.series_dt, w.series_eta, w.file};
    waves::RecordedSeaOptions o;
    o.gravity = g;
    o.min_amplitude = 1e-9;  // the transform's round-off (~1e-17 m) is not a wave: those bins cost a step
    return std::make_unique<waves::RecordedSea>(r, w.depth, o);
  }
  const waves::PeriodicWaveSpec spec{w.height, w.period, 0.0, w.depth, g};
  if (w.theory == "airy") return std::make_unique<waves::AiryWave>(spec);
  if (w.theory == "stokes2") return std::make_unique<waves::StokesSecondOrderWave>(spec);
  if (w.theory == "stokes5")
    return std::make_unique<waves::StokesFifthOrderWave>(
        spec, waves::StokesFifthOptions{waves::CurrentDefinition::mass_transport, 0.0});
  if (w.theory == "cnoidal") return std::make_unique<waves::CnoidalWave>(spec);
  waves::StreamFunctionOptions o;
  o.modes = w.modes;
  o.current_definition = waves::CurrentDefinition::mass_transport;
  return std::make_unique<waves::StreamFunctionWave>(spec, o);
}

class WaveMaker final : public Boundary {
 public:
  WaveMaker(SideFaces f, const Config& cfg) : Boundary(f), spec_(cfg.wave), kind_(input_kind(cfg.wave.theory)) {
    const double g = std::abs(cfg.gravity[1]);
    try {
      theory_ = make_theory(spec_, g);
    } catch (const std::exception& e) {
      throw cosim::InputError(fmt::format("flume.wave: {}", e.what()));
    }
    const Grid& grid = *f.g;
    bed_ = bed_height(cfg, grid.xf.front());
    level_ = bed_ + spec_.depth;
    if (kind_ == InputKind::sea) {
      sea_ = static_cast<const waves::LinearSea*>(theory_.get());
      eta_offset_ = sea_->mean_level();  // a record's mean level is not a wave: dropped
      const auto* random = dynamic_cast<const waves::RandomSea*>(theory_.get());
      repeat_ = random ? 1 / random->frequency_step()
                       : static_cast<const waves::RecordedSea*>(theory_.get())->record_period();
    }
    // the time scale of the ramp and of the absorber's low-pass: the period, the peak period of a
    // sea; none for a solitary wave (it starts outside the flume, at rest, and is not ramped)
    time_scale_ = kind_ == InputKind::solitary ? 0.0 : theory_->period();
    ramp_ = spec_.ramp_periods * time_scale_;
    flux_ = kind_ == InputKind::periodic ? mean_flux() : kind_ == InputKind::sea ? sea_mean_flux() : 0.0;
    z_.resize(std::size_t(f.n));
    uw_.resize(z_.size());
    ww_.resize(z_.size());
    for (int m = 0; m < f.n; ++m) z_[std::size_t(m)] = f.along(m) - bed_;
    x0_ = grid.xf.front();
    gauge_x_ = grid.xc.front();
    if (kind_ == InputKind::periodic) {
      const double k = theory_->wavenumber(), H = spec_.height, h = spec_.depth;
      set_down_ = -k * H * H / (8 * std::sinh(2 * k * h));
    }
    absorber_ = make_paddle_absorber(spec_, g, true);
    ahead_.smoothing = lead_smoothing(spec_.depth, g);
  }

  std::string_view kind() const override { return "generating"; }
  bool has_net_flux() const override { return true; }

  double still_level() const { return level_; }

  void begin_step(const Flume& fl, double t, double dt) override {
    const double t1 = t + dt, th = t + 0.5 * dt;
    t_end_ = t1;
    r_end_ = ramp(t1);
    eta_end_ = r_end_ * (theory_->elevation(0.0, t1) - eta_offset_);
    eta_mid_ = ramp(th) * (theory_->elevation(0.0, th) - eta_offset_);
    theory_->velocity_column(0.0, t1, z_, uw_, ww_);
    if (absorber_) {
      // what came back: the surface in the first column against the target there, both at the end
      // of the step, where the correction acts (SurfaceAhead, boundary.hpp)
      const double measured = ahead_.next(surface_elevation(fl, gauge_x_, level_), dt);
      // the target holds the set-down of the wave train, -k H^2 / (8 sinh 2kh) at full height
      // (Longuet-Higgins & Stewart 1962), growing with the energy (r^2); what mean is left in
      // eta_R (the flume's slow level changes) is not a wave to absorb: a low-pass over ten periods
      // takes it out (the filter's DC gain would otherwise pump water in or out)
      const double r = r_end_;
      const double target = r * (theory_->elevation(gauge_x_ - x0_, t1) - eta_offset_) + r * r * set_down_;
      if (time_scale_ > 0) mean_error_ += std::min(1.0, dt / (10 * time_scale_)) * (measured - target - mean_error_);
      correction_ = absorber_->correct(dt, measured - mean_error_, target);
    }
  }

  void normal_velocity(const Flume&, std::vector<double>& un) const override {
    const Grid& g = *faces_.g;
    const double surface = level_ + eta_end_;
    for (int m = 0; m < faces_.n; ++m) {
      // wet if the face reaches below the surface; its centre's velocity (z clamped to the surface)
      const bool wet = g.yf[std::size_t(m)] < surface;
      un[faces_.face(m)] = wet ? r_end_ * (uw_[std::size_t(m)] - flux_ / spec_.depth) + correction_ : 0.0;
    }
    // faces whose centre is above the surface but below the crest line: the theory's velocity at
    // the centre is an extrapolation; take the surface's instead
    for (int m = 0; m < faces_.n; ++m)
      if (g.yf[std::size_t(m)] < surface && g.yc[std::size_t(m)] > surface) {
        const waves::Velocity v = theory_->velocity(0.0, surface - bed_, t_end());
        un[faces_.face(m)] = r_end_ * (v.u - flux_ / spec_.depth) + correction_;
      }
  }

  void inflow_fraction(const Flume&, std::span<double> F_in) const override {
    const Grid& g = *faces_.g;
    const double surface = level_ + eta_mid_;
    for (int m = 0; m < faces_.n; ++m)
      F_in[std::size_t(m)] = std::clamp((surface - g.yf[std::size_t(m)]) / g.dy[std::size_t(m)], 0.0, 1.0);
  }

  // t_end, r_end, eta_end, eta_mid, correction, mean_error, uw, ww (faces each), the absorber's
  // filter (x1, x2, e) and its surface ahead (last, dt_last, slope)
  std::vector<double> state() const override {
    std::vector<double> s{t_end_, r_end_, eta_end_, eta_mid_, correction_, mean_error_};
    s.insert(s.end(), uw_.begin(), uw_.end());
    s.insert(s.end(), ww_.begin(), ww_.end());
    if (absorber_) {
      const auto f = absorber_->filter_state();
      s.insert(s.end(), {f[0], f[1], f[2], ahead_.last, ahead_.dt_last, ahead_.slope});
    }
    return s;
  }
  void set_state(std::span<const double> s) override {
    t_end_ = s[0], r_end_ = s[1], eta_end_ = s[2], eta_mid_ = s[3], correction_ = s[4], mean_error_ = s[5];
    std::size_t k = 6;
    for (double& u : uw_) u = s[k++];
    for (double& w : ww_) w = s[k++];
    if (!absorber_) return;
    absorber_->set_filter_state({s[k], s[k + 1], s[k + 2]});
    if (s.size() >= k + 6) {  // (a checkpoint before 2026-12-18 has no lead's state)
      ahead_.last = s[k + 3], ahead_.dt_last = s[k + 4], ahead_.slope = s[k + 5];
    }
  }

  std::string describe() const override {
    if (kind_ != InputKind::periodic) return describe_non_periodic();
    const waves::Validity v = theory_->validity();
    const double L = theory_->wavelength(), h = spec_.depth, H = spec_.height;
    const Grid& g = *faces_.g;
    double dy_surface = g.dy.front();
    for (int m = 0; m < faces_.n; ++m)
      if (g.yf[std::size_t(m)] <= level_ && level_ < g.yf[std::size_t(m) + 1]) dy_surface = g.dy[std::size_t(m)];
    return fmt::format(
        "left: generating, {} H {:.4g} m T {:.4g} s at depth {:.4g} m (still level y = {:.4g} m): L {:.4g} m, kh "
        "{:.3f}, H/L {:.4f}, H/h {:.3f}, Ursell {:.3g}, {}; {:.0f} cells per wavelength (dx {:.3g} m), {:.1f} per "
        "wave height (dy {:.3g} m); ramp {:.3g} s; return current {:.4g} m/s (the theory's mean flux {:.4g} "
        "m^2/s)",
        theory_->name(), H, spec_.period, h, level_, L, theory_->wavenumber() * h, H / L, H / h, v.ursell, v.summary(),
        L / g.dx.front(), g.dx.front(), H / dy_surface, dy_surface, ramp_, -flux_ / h, flux_);
  }

 private:
  double ramp(double t) const { return ramp_ > 0 && t < ramp_ ? 0.5 * (1 - std::cos(M_PI * t / ramp_)) : 1.0; }
  double t_end() const { return t_end_; }

  double surface_dy() const {
    const Grid& g = *faces_.g;
    double dy = g.dy.front();
    for (int m = 0; m < faces_.n; ++m)
      if (g.yf[std::size_t(m)] <= level_ && level_ < g.yf[std::size_t(m) + 1]) dy = g.dy[std::size_t(m)];
    return dy;
  }

  std::string describe_non_periodic() const {
    const waves::Validity v = theory_->validity();
    const double h = spec_.depth, H = spec_.height, dx = faces_.g->dx.front(), dy = surface_dy();
    if (kind_ == InputKind::solitary) {
      const double decay = solitary_decay(spec_);
      return fmt::format(
          "left: generating, {} H {:.4g} m at depth {:.4g} m (still level y = {:.4g} m): H/h {:.3f}, c {:.5g} m/s "
          "(sqrt(g (h + H)) {:.5g}), 1/kappa {:.4g} m, volume {:.4g} m^2; crest at x = {:.4g} m at t = 0 (eta(0, 0) "
          "= {:.2g} H), at x = 0 at t = {:.4g} s; {}; {:.1f} cells per 1/kappa (dx {:.3g} m), {:.1f} per wave height "
          "(dy {:.3g} m), {:.1f} per depth; no ramp, no return current",
          theory_->name(), H, h, level_, H / h, theory_->phase_speed(), std::sqrt(theory_->gravity() * (h + H)),
          1 / decay, solitary_volume(), crest_start(), theory_->elevation(0.0, 0.0) / H,
          -crest_start() / theory_->phase_speed(), v.summary(), 1 / (decay * dx), dx, H / dy, dy, h / dy);
    }
    const double Tp = theory_->period(), L = theory_->wavelength();
    const auto& f = sea_->frequencies();
    return fmt::format(
        "left: generating, {} Hs {:.4g} m (4 sqrt(m0) of the components {:.4g} m), Tp {:.4g} s at depth {:.4g} m "
        "(still level y = {:.4g} m): {} components {:.4g}-{:.4g} Hz, repeats after {:.5g} s; peak L {:.4g} m, kh "
        "{:.3f}; {}; {:.0f} cells per peak wavelength (dx {:.3g} m), {:.1f} per Hs (dy {:.3g} m); ramp {:.3g} s; "
        "return current {:.4g} m/s (mean flux over the repeat period {:.4g} m^2/s; second order sum a^2 omega / (2 "
        "tanh kh) {:.4g}){}",
        theory_->name(), H, 4 * std::sqrt(sea_->synthesised_variance()), Tp, h, level_, f.size(), f.front(), f.back(),
        repeat_, L, theory_->wavenumber() * h, v.summary(), L / dx, dx, H / dy, dy, ramp_, -flux_ / h, flux_,
        sea_stokes_flux(),
        eta_offset_ != 0 ? fmt::format("; the record's mean level {:.4g} m dropped", eta_offset_) : std::string());
  }

  /// The solitary wave's crest at t = 0 (m, outside the flume).
  double crest_start() const { return -kSolitaryStart / solitary_decay(spec_); }

  /// int eta dx over the whole wave at t = 0 (m^2), by the midpoint rule over +-40 decay lengths.
  double solitary_volume() const {
    const double xc = crest_start(), half = 40 * std::abs(xc) / kSolitaryStart;
    constexpr int n = 20000;
    double v = 0;
    for (int i = 0; i < n; ++i) v += theory_->elevation(xc - half + (i + 0.5) * 2 * half / n, 0.0);
    return v * 2 * half / n;
  }

  /// Second-order mean flux of a linear sea, sum a_i^2 omega_i / (2 tanh k_i h) (m^2/s): for the log.
  double sea_stokes_flux() const {
    const auto &f = sea_->frequencies(), &a = sea_->amplitudes(), &k = sea_->wavenumbers();
    double q = 0;
    for (std::size_t i = 0; i < f.size(); ++i) q += 0.5 * a[i] * a[i] * 2 * M_PI * f[i] / std::tanh(k[i] * spec_.depth);
    return q;
  }

  /// Q = (1/T_R) int_0^T_R int_0^{h + eta} u dz dt of a linear sea at x = 0: each component's column
  /// integral in closed form, the midpoint rule over the repeat period (see the top of the file).
  double sea_mean_flux() const {
    const auto &f = sea_->frequencies(), &a = sea_->amplitudes(), &k = sea_->wavenumbers(), &phi = sea_->phases();
    const double h = spec_.depth;
    const std::size_t n = f.size();
    const long harmonic = long(std::llround(f.back() * repeat_));
    const long M = std::min<long>(1L << 16, std::max<long>(256, 16 * harmonic));
    if (double(M) * double(n) > 2e8) return sea_stokes_flux();  // a long record: its second-order flux
    std::vector<double> c(n);
    double q = 0;
    for (long m = 0; m < M; ++m) {
      const double t = (double(m) + 0.5) * repeat_ / double(M);
      double eta = 0;
      for (std::size_t i = 0; i < n; ++i) {
        c[i] = std::cos(-2 * M_PI * f[i] * t + phi[i]);
        eta += a[i] * c[i];
      }
      double col = 0;
      for (std::size_t i = 0; i < n; ++i) {
        // sinh(k (h + eta)) / sinh(k h) = e^{k eta} (1 - e^{-2 k (h + eta)}) / (1 - e^{-2 k h})
        const double d = h + eta;
        const double ratio = std::exp(k[i] * eta) * -std::expm1(-2 * k[i] * d) / -std::expm1(-2 * k[i] * h);
        col += a[i] * 2 * M_PI * f[i] / k[i] * ratio * c[i];
      }
      q += col / double(M);
    }
    return q;
  }

  /// Q = (1/T) int_0^T int_0^{h + eta} u dz dt by the midpoint rule in t and Gauss-Legendre in z.
  double mean_flux() const {
    constexpr int kT = 256;
    static constexpr double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                     0.9061798459386640};
    static constexpr double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                     0.2369268850561891};
    const double T = theory_->period();
    double q = 0;
    for (int n = 0; n < kT; ++n) {
      const double t = (n + 0.5) * T / kT;
      const double d = spec_.depth + theory_->elevation(0.0, t);
      constexpr int kPanels = 16;
      double col = 0;
      for (int p = 0; p < kPanels; ++p)
        for (int k = 0; k < 5; ++k) {
          const double z = d * (p + 0.5 + 0.5 * xg[k]) / kPanels;
          col += wg[k] * 0.5 * d / kPanels * theory_->velocity(0.0, z, t).u;
        }
      q += col / kT;
    }
    return q;
  }

  WaveMakerSpec spec_;
  InputKind kind_;
  std::unique_ptr<waves::WaveTheory> theory_;
  const waves::LinearSea* sea_ = nullptr;  // theory_ as a linear sea (kind sea)
  double repeat_ = 0;                      // a sea's repeat period (s)
  double eta_offset_ = 0;                  // a record's mean level, dropped (m)
  double time_scale_ = 0;                  // period, peak period, or 0 (solitary): ramp and low-pass
  double bed_ = 0, level_ = 0, ramp_ = 0, flux_ = 0;
  double r_end_ = 0, eta_end_ = 0, eta_mid_ = 0, t_end_ = 0;
  std::vector<double> z_, uw_, ww_;
  std::optional<waves::ActiveAbsorber> absorber_;  // active absorption (flume/waves/absorption.hpp)
  double x0_ = 0, gauge_x_ = 0, correction_ = 0, mean_error_ = 0, set_down_ = 0;
  SurfaceAhead ahead_;  // the first column's surface at the end of the step
};

}  // namespace

std::optional<waves::ActiveAbsorber> make_paddle_absorber(const WaveMakerSpec& w, double g, bool step_end) {
  if (w.absorption == "none") return std::nullopt;
  waves::AbsorberSpec a;
  a.depth = w.depth;
  a.gravity = g;
  a.gauge_at_paddle = true;
  a.boosted = step_end;
  a.kind = w.absorption == "shallow-water" ? waves::AbsorberKind::shallow_water : waves::AbsorberKind::broadband;
  return waves::ActiveAbsorber(a);
}

std::unique_ptr<waves::WaveTheory> make_wave_theory(const WaveMakerSpec& w, double g) { return make_theory(w, g); }

std::unique_ptr<Boundary> make_wavemaker(SideFaces f, const Config& cfg) {
  if (!cfg.has_wave)
    throw cosim::InputError("a generating side needs a [flume.wave] table (theory, height, depth, period or file)");
  return std::make_unique<WaveMaker>(f, cfg);
}

}  // namespace flume
