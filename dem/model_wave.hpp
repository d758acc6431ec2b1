// Synthetic model-wave forcing of the caisson, for sliding studies without a flume, in the shape
// of the Takayama et al. (2004) model wave (SEED-NOTES.md, "Earlier models"): every wave of period
// T gives the same force history, a shoreward push then a seaward pull,
//   push, 0 <= tau <= T/2:  Fx = P sin(2 pi tau/T) + r P tri(tau / (f T)),  Fy = U sin(2 pi tau/T)
//   pull, T/2 <= tau <= T:  Fx = F_t sin(2 pi tau/T)   (< 0),                Fy = 0
// tau the time since the wave's start, tri the unit triangle rising from 0 at tau = 0 to 1 at
// f T / 2 and back to 0 at f T. P, U: Goda's horizontal force and uplift (wave_pressure.hpp; with
// Takahashi's aI when the case says so); F_t: Sainflou's trough, the front face's total pressure
// less the still water's behind the caisson, over the depth h' of its base. Buoyancy
// rho g B h' is applied all the time. f (impulse_duration) and r (impulse_ratio) are case keys:
// the published constants of the impulse are not at hand (REFERENCES.md 5), so ours are chosen
// and documented as such, never taken as the model's. Moments about the centre of gravity:
// P at M_P / P above the base, F_t at its own resultant's height, U at B/3 from the front face
// (Goda's triangular uplift), the buoyancy at the caisson's centre line. Waves come from -x.
// Units: N, N m per metre, times dem.thickness. Stability: none of its own (a force).
#pragma once
#include <string>

#include "model.hpp"
#include "wave_pressure.hpp"

namespace dem {

struct ModelWave {
  double height = 0, period = 0;   // m, s: the design wave H_D and its period
  double start = 0;                // s: the first push begins
  long waves = 0;                  // 0: until the run's end
  double impulse_duration = 0.05;  // fraction of T
  double impulse_ratio = 1.0;      // impulse peak over the push's sine peak P
  bool takahashi = false;          // p1 with Takahashi's impulsive coefficient
  double beta = 0, h_b = 0;        // rad; m (0: h)
};

/// The caisson in its place (a rectangle, waves from -x) on the mound in still water.
struct Breakwater {
  double swl, seabed, crest_level, crest_x0;  // m: still-water level y, bed under the mound, crest y, x
  double x0, y0, B, height;                   // m: the caisson rectangle
  double xg, yg;                              // m: its centre of gravity
  double rho = 1000, g = 9.81;
};

struct ModelWaveForces {
  GodaInput input;
  GodaResult goda;
  SainflouResult trough;
  double pull = 0;      // N/m: F_t magnitude (seaward)
  double arm_push = 0;  // m above the base
  double arm_pull = 0;  // m above the base
  double buoyancy = 0;  // N/m
  std::string problem;  // not empty: why the formulas do not apply (a message)
};

ModelWaveForces model_wave_forces(const ModelWave& w, const Breakwater& b);

/// The history (per metre times `thickness`) from t = start to `end`: a piecewise-linear table
/// sampled at T/400 and at the impulse's corners, and the buoyancy as the constant part.
void model_wave_history(const ModelWave& w, const Breakwater& b, const ModelWaveForces& f, double thickness, double end,
                        ForceHistory& h);

}  // namespace dem
