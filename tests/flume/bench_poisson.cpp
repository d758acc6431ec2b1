// Cost of the pressure solve on the paper's grid size (953 x 60 cells, one thread: the flume's
// thread count beside the DEM in a coupled run): one fused red-black sweep of the smoother in
// double and in single precision (ns per cell, counter "ns_per_cell"), and the whole MG-CG solve
// to the paper's case's tolerance 1e-8 with the V-cycle in single precision (mg-cg) and in double
// (mg-cg-double), on water under air and on the same water with forty air pockets
// (tests/flume/poisson_scenes.hpp; counters "iterations" and "ms_per_iteration").
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "flume/parallel.hpp"
#include "flume/poisson.hpp"
#include "flume/smoother.hpp"
#include "poisson_scenes.hpp"

using namespace flume;

namespace {

constexpr int kNx = 953, kNy = 60;

Stencil scene(int which) {
  return which == 0 ? test::water_under_air(kNx, kNy, true) : test::bubbly_water(kNx, kNy, 40, 1);
}

template <class T>
void Sweep(benchmark::State& state) {
  const Stencil A = scene(int(state.range(0)));
  BasicStencil<T> At;
  At.resize(kNx, kNy);
  const std::size_t N = std::size_t(kNx) * kNy;
  std::vector<T> inv(N), r(N), z(N, T(0));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (std::size_t c = 0; c < N; ++c) {
    At.d[c] = T(A.d[c]), At.e[c] = T(A.e[c]), At.n[c] = T(A.n[c]);
    inv[c] = A.d[c] > 0 ? T(1.0 / A.d[c]) : T(0);
    r[c] = T(U(rng));
  }
  int first = 0;
  for (auto _ : state) {
    gs_sweep(At, inv.data(), r.data(), z.data(), first);
    first = 1 - first;
    benchmark::DoNotOptimize(z.data());
  }
  state.counters["ns_per_cell"] = benchmark::Counter(double(state.iterations()) * double(N),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void Solve(benchmark::State& state) {
  const Stencil A = scene(int(state.range(1)));
  PoissonSolver solver(state.range(0) == 0 ? "mg-cg" : "mg-cg-double");
  const int N = kNx * kNy;
  std::vector<double> b0(N);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  for (auto& x : b0) x = U(rng);
  int iterations = 0;
  double seconds = 0;
  for (auto _ : state) {
    std::vector<double> b = b0, p(N, 0.0);
    const SolveStats st = solver.solve(A, b, p, 1e-8, 1000);
    iterations = st.iterations, seconds += st.seconds;
    benchmark::DoNotOptimize(p.data());
  }
  state.SetLabel(std::string(state.range(0) == 0 ? "mg-cg" : "mg-cg-double") +
                 (state.range(1) == 0 ? ", water under air" : ", forty air pockets"));
  state.counters["iterations"] = iterations;
  state.counters["ms_per_iteration"] = 1e3 * seconds / double(state.iterations()) / std::max(1, iterations);
}

}  // namespace

BENCHMARK(Sweep<double>)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(Sweep<float>)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(Solve)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Args({1, 1})->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  set_thread_count(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
