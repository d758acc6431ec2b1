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
    auto count = [&](double factor, double floor, int& run, int& span, double& first_change, double& first_t) {
      const bool grows = change >= factor * factor * change_[1] && change > floor * g_ * dt;
      if (!grows) {
        run = 0;
      } else if (run++ == 0) {
        first_change = change_[1], first_t = t_[1], span = 0;
      }
      span += 2 * (run == 1) + (run > 1);
    };
    count(kFactor, kFloor, run_, span_, first_change_, first_t_);
    count(kSlowFactor, kSlowFloor, slow_run_, slow_span_, slow_first_change_, slow_first_t_);
    if (slow_run_ == 0)
      slow_changes_.clear();
    else if (slow_changes_.size() < 4096)
      slow_changes_.push_back(change);
  }
  change_[1] = change_[0], t_[1] = t_[0];
  change_[0] = change, t_[0] = t_end;
  last_change_ = change;
  if (windows_ > 0 && run_ >= windows_) return describe(t_end);
  if (windows_ > 0 && slow_run_ >= kSlowRun * windows_ && slow_growth_is_steady())
    return describe(t_end, slow_first_change_, slow_first_t_, slow_span_, slow_run_);
  return std::nullopt;
}

bool GrowthWatch::slow_growth_is_steady() const {
  // log growth over the second half of the run against the first: 1 for an exponential, below
  // 0.4 for a power of the time (t^2 from its third window: 0.37)
  const std::size_t n = slow_changes_.size();
  if (n < 4 || !(slow_first_change_ > 0)) return false;
  const double first = slow_first_change_, mid = slow_changes_[n / 2 - 1], last = slow_changes_.back();
  return std::log(last / mid) >= kSteady * std::log(mid / first);
}

std::string GrowthWatch::describe(double t_end) const {
  return run_ >= 2 || slow_run_ < run_ ? describe(t_end, first_change_, first_t_, span_, run_)
                                       : describe(t_end, slow_first_change_, slow_first_t_, slow_span_, slow_run_);
}

std::string GrowthWatch::describe(double t_end, double first_change, double first_t, int span, int run) const {
  const double rate = first_change > 0 ? std::pow(last_change_ / first_change, 1.0 / std::max(1, span)) : INFINITY;
  return fmt::format(
      "the change of the caisson's velocity between windows grew from {:.3g} m/s (t = {:.6g} s) to {:.3g} m/s (t = "
      "{:.6g} s), x{:.3g} a window, in {} windows in a row",
      first_change, first_t, last_change_, t_end, rate, run);
}

}  // namespace coupler
