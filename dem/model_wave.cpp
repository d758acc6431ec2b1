#include "model_wave.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace dem {

ModelWaveForces model_wave_forces(const ModelWave& w, const Breakwater& b) {
  ModelWaveForces f;
  GodaInput& in = f.input;
  in.H_D = w.height, in.T = w.period, in.beta = w.beta, in.h_b = w.h_b, in.takahashi = w.takahashi;
  in.h = b.swl - b.seabed, in.d = b.swl - b.crest_level, in.h_prime = b.swl - b.y0;
  in.hc = b.y0 + b.height - b.swl, in.B = b.B, in.BM = b.x0 - b.crest_x0, in.rho = b.rho, in.g = b.g;
  if (!(in.d > 0))
    f.problem = "the still-water level is not above the mound's crest";
  else if (!(in.h_prime > 0))
    f.problem = "the still-water level is not above the caisson's base";
  else if (in.hc < 0)
    f.problem = "the caisson's top is below the still-water level";
  else if (in.BM < 0)
    f.problem = "the caisson's front face is seaward of the crest's edge (dem.mound.crest_x0)";
  if (!f.problem.empty()) return f;
  f.goda = goda(in);
  f.arm_push = f.goda.M_P / f.goda.P;
  f.trough = sainflou(w.height, w.period, in.h_prime, false, b.rho, b.g);
  const double back = 0.5 * b.rho * b.g * in.h_prime * in.h_prime;  // still water behind, at h'/3
  f.pull = back - f.trough.force;
  f.arm_pull = (back * in.h_prime / 3 - f.trough.moment) / f.pull;
  f.buoyancy = b.rho * b.g * b.B * in.h_prime;
  if (!(f.pull > 0)) f.problem = "Sainflou's trough gives no seaward force for this wave";
  return f;
}

void model_wave_history(const ModelWave& w, const Breakwater& b, const ModelWaveForces& f, double thickness, double end,
                        ForceHistory& h) {
  const double T = w.period, tI = w.impulse_duration * T, P = f.goda.P, U = f.goda.U;
  const double lever_push = b.y0 + f.arm_push - b.yg, lever_pull = b.y0 + f.arm_pull - b.yg;
  const double x_uplift = b.x0 + b.B / 3 - b.xg;
  h.fy += f.buoyancy * thickness;
  h.moment += (b.x0 + 0.5 * b.B - b.xg) * f.buoyancy * thickness;
  // the phases of one wave: T/400 and the impulse's corners
  std::vector<double> tau;
  constexpr int kSamples = 400;
  for (int k = 0; k <= kSamples; ++k) tau.push_back(T * k / kSamples);
  if (tI > 0) tau.push_back(0.5 * tI), tau.push_back(tI);
  std::sort(tau.begin(), tau.end());
  tau.erase(std::unique(tau.begin(), tau.end(), [&](double a, double c) { return std::abs(a - c) < 1e-12 * T; }),
            tau.end());
  const long n = w.waves > 0 ? w.waves : std::max(0L, static_cast<long>(std::ceil((end - w.start) / T)));
  for (long j = 0; j < n; ++j)
    for (std::size_t k = (j ? 1 : 0); k < tau.size(); ++k) {
      const double s = tau[k], sn = std::sin(2 * std::numbers::pi * s / T);
      const bool push = s <= 0.5 * T;
      double Fx, Fy = 0;
      if (push) {
        const double tri = tI > 0 && s < tI ? 1 - std::abs(2 * s / tI - 1) : 0.0;
        Fx = P * std::max(sn, 0.0) + w.impulse_ratio * P * tri, Fy = U * std::max(sn, 0.0);
      } else {
        Fx = f.pull * std::min(sn, 0.0);
      }
      const double M = -(push ? lever_push : lever_pull) * Fx + x_uplift * Fy;
      h.t.push_back(w.start + j * T + s);
      h.hx.push_back(Fx * thickness), h.hy.push_back(Fy * thickness), h.hm.push_back(M * thickness);
    }
}

}  // namespace dem
