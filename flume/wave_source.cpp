#include "wave_source.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "boundary.hpp"
#include "flume/waves/wave_theory.hpp"

namespace flume {

WaveSource::WaveSource(const Grid& g, const Apertures& ap, const Config& cfg) : x_(cfg.wave.source_x) {
  const WaveMakerSpec& w = cfg.wave;
  theory_ = make_wave_theory(w, std::abs(cfg.gravity[1]));
  const int i = g.column_of(x_);
  const double bed = bed_height(cfg, g.xc[std::size_t(i)]);
  level_ = bed + w.depth;
  // Cells below the trough only: a source cell the trough uncovers would take its share out of the
  // air (the VOF's dilation term moves the cell's own phase) and put it in as water under the
  // crest, a net gain. What the cells below must then put in is set by the progressive mode, not
  // by the total flux: a line source q(z) drives the waves running away through its projection
  // on the mode's profile cosh(k z) (the eigenfunctions cosh(k z), cos(k_n z) of the linear
  // problem are orthogonal over the depth; the rest goes into the evanescent modes by the
  // source), so a wave of the theory's height needs
  //   s = int_0^h cosh^2(k z) dz / sum_j cosh^2(k z_j) dz_j
  // times the theory's velocity in each cell. Scaling the total flux instead (sinh(k h) /
  // sinh(k top)) left 0.94 of the wave with the cells stopping H below the still level in the
  // verification case (kh 0.96): its -8.2 %.
  const double cut = level_ - w.height, k = theory_->wavenumber();
  for (int j = 0; j < g.ny; ++j) {
    const int c = g.c(i, j);
    if (ap.Vc[std::size_t(c)] == 0 || g.yf[std::size_t(j) + 1] > cut + 1e-9) continue;
    cells_.push_back(c);
    z_.push_back(g.yc[std::size_t(j)] - bed);
    dz_.push_back(ap.Vc[std::size_t(c)] * g.dy[std::size_t(j)]);
  }
  if (cells_.empty()) throw std::invalid_argument("flume.wave.source_x: no open cell below the trough there");
  double projected = 0;
  for (std::size_t m = 0; m < z_.size(); ++m) projected += std::cosh(k * z_[m]) * std::cosh(k * z_[m]) * dz_[m];
  scale_ = (0.5 * w.depth + std::sinh(2 * k * w.depth) / (4 * k)) / projected;
  ramp_ = w.ramp_periods * theory_->period();
  u_.resize(z_.size());
  w_.resize(z_.size());
  // the mean of the flux below the still level over a period, taken out
  const int n = 64;
  const double T = theory_->period();
  double s = 0, h = 0;
  for (double d : dz_) h += d;
  for (int m = 0; m < n; ++m) {
    theory_->velocity_column(0.0, (m + 0.5) * T / n, z_, u_, w_);
    for (std::size_t k = 0; k < z_.size(); ++k) s += u_[k] * dz_[k];
  }
  mean_ = s / n / h;  // a velocity (m/s), taken from every cell
}

WaveSource::~WaveSource() = default;

void WaveSource::add(double t, std::vector<int>& cells, std::vector<double>& rates) const {
  const double r = ramp_ > 0 && t < ramp_ ? 0.5 * (1 - std::cos(M_PI * t / ramp_)) : 1.0;
  theory_->velocity_column(0.0, t, z_, u_, w_);
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    cells.push_back(cells_[k]);
    rates.push_back(2 * r * scale_ * (u_[k] - mean_) * dz_[k]);
  }
}

std::string WaveSource::describe() const {
  return fmt::format(
      "internal wave source at x = {:g} m: {} cells from the bed to H below the still level y = {:g} m (their flux "
      "scaled by {:.4f} onto the progressive mode), {} H {:g} m T {:g} s, L {:.4g} m; ramp {:.3g} s; the mean flux "
      "taken "
      "out: {:.3g} m/s",
      x_, cells_.size(), level_, scale_, theory_->name(), theory_->height(), theory_->period(), theory_->wavelength(),
      ramp_, mean_);
}

}  // namespace flume
