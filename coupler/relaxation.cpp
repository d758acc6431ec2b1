#include "relaxation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace coupler {

double motion_norm(const Motion& a, double L) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + L * L * a[2] * a[2]); }

double Aitken::dot(const Motion& a, const Motion& b) const { return a[0] * b[0] + a[1] * b[1] + L_ * L_ * a[2] * b[2]; }

void Aitken::new_window() {
  have_last_ = false;
  omega_ = std::clamp(std::abs(omega_), 0.01, 1.0);
}

Motion Aitken::update(const Motion& x, const Motion& r) {
  if (have_last_) {
    const Motion dr{r[0] - last_r_[0], r[1] - last_r_[1], r[2] - last_r_[2]};
    const double dd = dot(dr, dr);
    // two equal residuals: the map is flat along them; keep the factor
    if (dd > 0) omega_ = -omega_ * dot(last_r_, dr) / dd;
  }
  last_r_ = r;
  have_last_ = true;
  return {x[0] + omega_ * r[0], x[1] + omega_ * r[1], x[2] + omega_ * r[2]};
}

std::optional<std::string> GrowthWatch::feed(double t_end, double dt, const Motion& velocity) {
  const Motion d{velocity[0] - last_[0], velocity[1] - last_[1], velocity[2] - last_[2]};
  const double change = motion_norm(d, L_);
  last_ = velocity;
  if (fed_++ >= 2) {  // d_{n-2} is known from the third window on
    const bool grows = change >= kFactor * kFactor * change_[1] && change > kFloor * g_ * dt;
    if (!grows) {
      run_ = 0;
    } else if (run_++ == 0) {
      first_change_ = change_[1], first_t_ = t_[1], span_ = 0;
    }
    span_ += 2 * (run_ == 1) + (run_ > 1);
  }
  change_[1] = change_[0], t_[1] = t_[0];
  change_[0] = change, t_[0] = t_end;
  last_change_ = change;
  if (windows_ > 0 && run_ >= windows_) return describe(t_end);
  return std::nullopt;
}

std::string GrowthWatch::describe(double t_end) const {
  const double rate = first_change_ > 0 ? std::pow(last_change_ / first_change_, 1.0 / std::max(1, span_)) : INFINITY;
  return fmt::format(
      "the change of the caisson's velocity between windows grew from {:.3g} m/s (t = {:.6g} s) to {:.3g} m/s (t = "
      "{:.6g} s), x{:.3g} a window, in {} windows in a row",
      first_change_, first_t_, last_change_, t_end, rate, run_);
}

}  // namespace coupler
