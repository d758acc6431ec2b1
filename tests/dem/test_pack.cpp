// `dem pack` on a scaled-down mound (tests/dem/pack_small.toml: 0.05 m high, crest 0.2 m, 1:3
// slopes, about 70 stones kept of 145 deposited) and a run started from its file.
//   - no stone's centre above the profile by more than the largest stone (d_max 0.0191 m);
//   - at rest: the kinetic energy per free stone from /restart/velocity and the stones' exact
//     superquadric areas (A = 4ab G(1+1/n)^2 / G(1+2/n), REFERENCES 6.4) below
//     dem.pack.rest_energy (1e-5) x m50 g D50;
//   - the 2-D area porosity in the range 2-D packings of stones reach (0.15-0.30; a single-layer
//     mound's trimmed surface adds to the 0.15-0.25 of a large one), and within 0.05 of an
//     independent estimate: 1 - (areas of the stones whose centre lies in the trapezoid) / its area;
//   - `dem run` from the file (springs and fixed flags restored) stays at rest: every stone
//     moves less than 2 % of D50 over 0.1 s (measured: 0.035 mm = 0.23 %).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cosim/h5.hpp"
#include "dem_cli.hpp"

namespace {

using namespace dem_cli;

const std::string kCase = kSrc + "/tests/dem/pack_small.toml";
constexpr double kD50 = 0.0153, kDmax = 0.0191, kRho = 2650, kG = 9.81;
// the profile of pack_small.toml
constexpr double kBase = 0.0, kCrest = 0.05, kCx0 = 0.1, kCx1 = 0.3, kSlope = 3.0;

double profile(double x) {
  const double toe0 = kCx0 - kSlope * (kCrest - kBase), toe1 = kCx1 + kSlope * (kCrest - kBase);
  if (x <= toe0 || x >= toe1) return kBase;
  if (x < kCx0) return kBase + (x - toe0) / kSlope;
  if (x <= kCx1) return kCrest;
  return kBase + (toe1 - x) / kSlope;
}

double sq_area(double a, double b, double n) {
  const double g1 = std::tgamma(1 + 1 / n);
  return 4 * a * b * g1 * g1 / std::tgamma(1 + 2 / n);
}

std::vector<double> read(const std::string& file, const std::string& set, std::vector<std::uint64_t>* dims = nullptr) {
  return cosim::h5::read(kOut + "/" + file, set, dims);
}

TEST(Pack, SmallMoundIsInsideItsProfileAtRestAndPorous) {
  const Result r = sh(kBin + "/dem pack " + kCase + " --quiet --out " + kOut + "/pack.h5");
  ASSERT_EQ(r.code, 0) << r.output;
  check_layout("pack.h5");
  std::vector<std::uint64_t> dims;
  const std::vector<double> shape = read("pack.h5", "/particles/shape");
  const std::vector<double> state = read("pack.h5", "/particles/state", &dims);
  const std::vector<double> vel = read("pack.h5", "/restart/velocity"), flags = read("pack.h5", "/restart/flags");
  const std::size_t n = shape.size() / 3, last = (dims[0] - 1) * n * 3;
  ASSERT_GT(n, 40u);
  double ke = 0, above = -1, inside_area = 0;
  long free = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = state[last + 3 * i], y = state[last + 3 * i + 1];
    const double a = shape[3 * i], b = shape[3 * i + 1], e = shape[3 * i + 2], A = sq_area(a, b, e);
    above = std::max(above, y - profile(x));
    if (y >= kBase && y <= profile(x)) inside_area += A;
    if (static_cast<int>(flags[i]) & 1) continue;
    ++free;
    const double m = kRho * A, J = kRho * 4.0 / 3.0 * std::tgamma(1 + 1 / e) * std::tgamma(1 + 3 / e) /
                                   std::tgamma(1 + 4 / e) * (a * b * b * b + a * a * a * b);
    ke += 0.5 * m * (vel[3 * i] * vel[3 * i] + vel[3 * i + 1] * vel[3 * i + 1]) +
          0.5 * J * vel[3 * i + 2] * vel[3 * i + 2];
  }
  EXPECT_LT(above, kDmax) << "a stone's centre lies above the profile by more than d_max";
  const double threshold = 1e-5 * kRho * std::numbers::pi * kD50 * kD50 / 4 * kG * kD50;
  ASSERT_GT(free, 0);
  EXPECT_LT(ke / double(free), threshold) << "not at rest";
  const double porosity = read("pack.h5", "/pack/porosity")[0];
  const double trapezoid = (kCx1 - kCx0 + kSlope * (kCrest - kBase)) * (kCrest - kBase);
  const double estimate = 1 - inside_area / trapezoid;
  std::printf(
      "stones %zu (%ld free), highest centre %.4g m above the profile, KE per free stone %.3g J (threshold %.3g), "
      "porosity %.3f (centre estimate %.3f)\n",
      n, free, above, ke / double(free), threshold, porosity, estimate);
  EXPECT_GT(porosity, 0.15);
  EXPECT_LT(porosity, 0.30);
  EXPECT_NEAR(porosity, estimate, 0.05);

  // a run from the pack stays at rest
  const Result run = sh(kBin + "/dem run " + kCase + " --quiet --set dem.particles.file=" + kOut + "/pack.h5 --out " +
                        kOut + "/run.h5");
  ASSERT_EQ(run.code, 0) << run.output;
  std::vector<std::uint64_t> rd;
  const std::vector<double> rs = read("run.h5", "/particles/state", &rd);
  ASSERT_EQ(rd[1], n);
  const std::size_t end = (rd[0] - 1) * n * 3;
  double moved = 0;
  for (std::size_t i = 0; i < n; ++i)
    moved = std::max(moved, std::hypot(rs[end + 3 * i] - rs[3 * i], rs[end + 3 * i + 1] - rs[3 * i + 1]));
  std::printf("run from the pack: largest displacement over 0.1 s %.3g m = %.2f %% of D50\n", moved,
              100 * moved / kD50);
  EXPECT_LT(moved, 0.02 * kD50);
}

// The caisson of pack_small_caisson.toml (0.1 m x 0.1 m, 17.5 kg per metre) set on the trimmed
// mound and settled with it under its weight and still water at y = 0.12 m (the pressure on its
// panels where it is, each step), damped, then 0.1 s without damping:
//   - at rest by the pack's criterion: no point of the caisson faster than 1e-4 m/s over the last
//     0.05 s (/pack/caisson_speed);
//   - the still-water force on the panels at the settled pose is Archimedes' rho_w g A, A the area
//     of the tilted rectangle below the level (clipped exactly here): within 1e-3 (the panel cut at
//     the waterline is the midpoint rule on a kinked pressure; measured 2e-4);
//   - `dem run` from the file (springs restored, the caisson-stone ones too) with gravity and the
//     same still water (dem.panels.still_water) keeps the caisson still over 1 s: it moves less
//     than 1e-5 m and turns less than 2e-5 rad, and no speed above the rest criterion's 1e-4 m/s
//     (measured 1.2e-6 m, 2.5e-6 rad, 3.1e-5 m/s; with the caisson-stone springs at zero 7.6e-6 m,
//     9.7e-5 rad, 3.3e-4 m/s). /caisson/position counts from the settled pose.
TEST(Pack, CaissonSettlesOnThePackAndRunsStartFromItsPose) {
  const std::string c = kSrc + "/tests/dem/pack_small_caisson.toml";
  const Result r = sh(kBin + "/dem pack " + c + " --out " + kOut + "/packc.h5");
  ASSERT_EQ(r.code, 0) << r.output;
  check_layout("packc.h5");
  const std::string file = kOut + "/packc.h5";
  const double speed = read("packc.h5", "/pack/caisson_speed")[0];
  EXPECT_EQ(r.output.find("NOT at rest"), std::string::npos) << r.output;
  EXPECT_LT(speed, 1e-4);
  const std::vector<double> bodies = read("packc.h5", "/restart/bodies");
  ASSERT_EQ(bodies.size(), 6u);
  // the caisson's outline (its centre of gravity is the rectangle's centre) below the level
  constexpr double kLevel = 0.12, kHalf = 0.05;
  const double cx = bodies[0], cy = bodies[1], ct = std::cos(bodies[2]), st = std::sin(bodies[2]);
  std::vector<std::array<double, 2>> box, wet;
  for (const auto& [u, v] : {std::array{-kHalf, kHalf}, {-kHalf, -kHalf}, {kHalf, -kHalf}, {kHalf, kHalf}})
    box.push_back({cx + ct * u - st * v, cy + st * u + ct * v});
  for (std::size_t i = 0; i < box.size(); ++i) {
    const auto& a = box[i];
    const auto& b = box[(i + 1) % box.size()];
    if (a[1] <= kLevel) wet.push_back(a);
    if ((a[1] <= kLevel) != (b[1] <= kLevel))
      wet.push_back({a[0] + (kLevel - a[1]) / (b[1] - a[1]) * (b[0] - a[0]), kLevel});
  }
  double area = 0;
  for (std::size_t i = 0; i < wet.size(); ++i)
    area += 0.5 * (wet[i][0] * wet[(i + 1) % wet.size()][1] - wet[(i + 1) % wet.size()][0] * wet[i][1]);
  const std::vector<double> f = read("packc.h5", "/caisson/force");
  const double fy = f[f.size() - 2], archimedes = 1000 * kG * area;
  std::printf("caisson at rest: fastest point %.3g m/s; still-water force Fy %.4f N, rho g A %.4f N (tilt %.3g mrad)\n",
              speed, fy, archimedes, 1e3 * bodies[2]);
  EXPECT_NEAR(fy, archimedes, 1e-3 * archimedes);

  const Result run = sh(kBin + "/dem run " + c + " --set dem.particles.file=" + file +
                        " --set dem.panels.still_water=true --set run.end_time=1 --out " + kOut + "/runc.h5");
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("the caisson starts from its settled pose"), std::string::npos) << run.output;
  const std::vector<double> pos = read("runc.h5", "/caisson/position"), vel = read("runc.h5", "/caisson/velocity");
  double moved = 0, turned = 0, fastest = 0;
  for (std::size_t k = 0; k + 2 < pos.size(); k += 3) {
    moved = std::max(moved, std::hypot(pos[k], pos[k + 1])), turned = std::max(turned, std::abs(pos[k + 2]));
    fastest = std::max(fastest, std::hypot(vel[k], vel[k + 1]));
  }
  std::printf(
      "run from the pack, still water: caisson moved %.3g m, turned %.3g rad, speed %.3g m/s at most over 1 s\n", moved,
      turned, fastest);
  EXPECT_LT(moved, 1e-5);
  EXPECT_LT(turned, 2e-5);
  EXPECT_LT(fastest, 1e-4);
}

// The paper's case runs on its committed pack (cases/takayama2004_mound.h5, from `dem pack
// cases/takayama2004.toml`): the pack holds the caisson at rest (its fastest point below the
// criterion's 1e-4 m/s) and drawn where the case draws it (the flume's centre of gravity (35, 0.6)
// m, /pack/caisson_pose); a coupled run of 10 ms starts the DEM from the settled pose
// (/caisson/position 0 at t = 0) and the flume reports the settled offset of the file, to the
// 0.01 mm / 0.01 mrad of its log; a flume caisson drawn 1 cm off is refused, naming the file.
TEST(Pack, PaperCaseRunsCoupledFromItsCommittedPack) {
  const std::string pack = kSrc + "/cases/takayama2004_mound.h5";
  const std::vector<double> pose = cosim::h5::read(pack, "/pack/caisson_pose", nullptr);
  ASSERT_EQ(pose.size(), 6u);
  EXPECT_NEAR(pose[0], 35.0, 1e-12);
  EXPECT_NEAR(pose[1], 0.6, 1e-12);
  EXPECT_LT(cosim::h5::read(pack, "/pack/caisson_speed", nullptr)[0], 1e-4);
  const std::string paper = kSrc + "/cases/takayama2004.toml";
  const Result r = sh(kBin + "/coupler run " + paper +
                      " --set run.end_time=0.01 --set flume.output.fields_interval=0.01 --out " + kOut + "/paper");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("the caisson starts from its settled pose"), std::string::npos) << r.output;
  const std::string offset =
      fmt::format("{:+.3g} mm, {:+.3g} mm, {:+.3g} mrad from the drawn pose", 1e3 * (pose[3] - pose[0]),
                  1e3 * (pose[4] - pose[1]), 1e3 * (pose[5] - pose[2]));
  EXPECT_NE(r.output.find(offset), std::string::npos) << offset << "\n" << r.output;
  const std::vector<double> pos = cosim::h5::read(kOut + "/paper/dem.h5", "/caisson/position", nullptr);
  ASSERT_GE(pos.size(), 3u);
  EXPECT_EQ(pos[0], 0.0);
  EXPECT_EQ(pos[1], 0.0);
  EXPECT_EQ(pos[2], 0.0);

  const Result off = sh(kBin + "/coupler run " + paper +
                        " --set run.end_time=0.01 --set flume.caisson.cog=[35.01,0.6] --out " + kOut + "/paper_off");
  EXPECT_EQ(off.code, 2) << off.output;
  EXPECT_NE(off.output.find("takayama2004_mound.h5: its caisson was drawn with the centre of gravity at (35, 0.6) m"),
            std::string::npos)
      << off.output;
}

}  // namespace
