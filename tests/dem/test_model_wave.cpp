// cases/model_wave.toml: the paper's caisson on the rigid mound under the synthetic model wave
// (dem/model_wave.hpp), through the executable. The force on the caisson (/caisson/force) is the
// model's history written out from its definition here (Goda's P and U, Sainflou's trough, the
// impulse of the case's keys, the buoyancy), and the slide is the Coulomb block's under it,
// integrated here: m x'' = Fx - mu (W - Fy) while sliding (REFERENCES 4.1 without added mass).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "cosim/h5.hpp"
#include "coulomb_block.hpp"
#include "dem_cli.hpp"
#include "wave_pressure.hpp"

namespace {

using namespace dem_cli;
using std::numbers::pi;

// The case's numbers.
constexpr double kT = 2.0, kStart = 0.5, kRatio = 1.0, kImpulse = 0.05 * kT, kDt = 2e-5, kMu = 0.5;
constexpr double kMass = 280, kG = 9.81, kRho = 1000, kB = 0.4, kHp = 0.3, kX0 = 34.8, kY0 = 0.4;
constexpr int kWaves = 3;

struct Model {
  double P, U, pull, Fb, lever_push, lever_pull;
};

Model model() {
  dem::GodaInput in;
  in.H_D = 0.25, in.T = kT, in.h = 0.4, in.d = 0.3, in.h_prime = kHp, in.hc = 0.1, in.B = kB, in.BM = 0.4;
  in.h_b = 0.441667;
  const dem::GodaResult g = dem::goda(in);
  const dem::SainflouResult t = dem::sainflou(0.25, kT, kHp, false, kRho, kG);
  const double back = 0.5 * kRho * kG * kHp * kHp, pull = back - t.force;
  return {
      g.P, g.U, pull, kRho * kG * kB * kHp, kY0 + g.M_P / g.P - 0.6, kY0 + (back * kHp / 3 - t.moment) / pull - 0.6};
}

/// Fx, Fy, M of the model wave at time t (the sine exact; the DEM samples it at T/400).
void force(const Model& m, double t, double& Fx, double& Fy, double& M) {
  Fx = 0, Fy = m.Fb;
  double Fu = 0;
  const double s = t - kStart;
  const bool on = s >= 0 && s < kWaves * kT;
  const double tau = on ? std::fmod(s, kT) : 0.0, sn = std::sin(2 * pi * tau / kT);
  const bool push = tau <= 0.5 * kT;
  if (on && push) {
    const double tri = tau < kImpulse ? 1 - std::abs(2 * tau / kImpulse - 1) : 0.0;
    Fx = m.P * std::max(sn, 0.0) + kRatio * m.P * tri, Fu = m.U * std::max(sn, 0.0);
  } else if (on) {
    Fx = m.pull * sn;
  }
  Fy += Fu;
  M = -(push ? m.lever_push : m.lever_pull) * Fx + (kX0 + kB / 3 - 35.0) * Fu;
}

TEST(ModelWave, ForceIsTheModelsAndTheCaissonSlidesAsTheCoulombBlock) {
  const Result r = sh(kBin + "/dem run " + kSrc + "/cases/model_wave.toml --out " + kOut + "/mw/dem.h5");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("push P 853.2 N"), std::string::npos) << r.output;  // REFERENCES 3.6: 853 N/m
  const Model m = model();
  const auto t = cosim::h5::read(kOut + "/mw/dem.h5", "/caisson/time", nullptr);
  const auto f = cosim::h5::read(kOut + "/mw/dem.h5", "/caisson/force", nullptr);
  const auto p = cosim::h5::read(kOut + "/mw/dem.h5", "/caisson/position", nullptr);
  // the force of each row is the force of the step that ended at the row's time: at t - dt.
  // Measured: within 3.1e-5 P (the T/400 sampling of the sine, (pi/200)^2/8 = 3.1e-5); bound 5e-5 P.
  double worst = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    double Fx, Fy, M;
    force(m, t[k] - kDt, Fx, Fy, M);
    worst = std::max({worst, std::abs(f[3 * k] - Fx), std::abs(f[3 * k + 1] - Fy), std::abs(f[3 * k + 2] - M)});
  }
  std::printf("model wave: P %.2f N, U %.2f N, pull %.2f N, buoyancy %.2f N; force rows within %.2e P\n", m.P, m.U,
              m.pull, m.Fb, worst / m.P);
  EXPECT_LT(worst, 5e-5 * m.P);
  // The Coulomb block under the same history (the sine exact), 1e-6 s steps; it does not slide
  // back (the pull, 368 N, is below mu (W - Fb) = 785 N). Measured: DEM -6.9e-5 of it after three
  // waves (0.3177 m); bound 0.5 %.
  const double W = kMass * kG;
  auto Fx = [&](double s) {
    double fx, fy, M;
    force(m, s, fx, fy, M);
    return fx;
  };
  auto R = [&](double s) {
    double fx, fy, M;
    force(m, s, fx, fy, M);
    return kMu * (W - fy);
  };
  const double x = dem_test::coulomb_block(Fx, R, kMass, 0.0, t.back()).final_x;
  const double dem_slide = p[p.size() - 3];
  std::printf("slide after %d waves: DEM %.6f m, Coulomb block %.6f m: %+.2e (per wave %.4f m)\n", kWaves, dem_slide, x,
              dem_slide / x - 1, x / kWaves);
  EXPECT_GT(x, 0.2);
  EXPECT_NEAR(dem_slide, x, 5e-3 * x);
  // the caisson tilts and settles only elastically on the rigid mound (bounds 1e-6 m, 1e-5 rad)
  for (std::size_t k = 0; k < t.size(); ++k) {
    ASSERT_LT(std::abs(p[3 * k + 1]), 1e-6) << t[k];
    ASSERT_LT(std::abs(p[3 * k + 2]), 1e-5) << t[k];
  }
}

}  // namespace
