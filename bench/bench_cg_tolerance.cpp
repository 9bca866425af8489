// Time points per second of the c.g.-tolerance history (docs/physics.md §4, "Run
// cost"): the linear history (closed-form trim) and the nonlinear p1/p2 history (the
// seed's method on nonlinear and induced tables), side by side, each over every point of
// a 600-point powered trajectory, with the default five-orientation Gamma family (/5) and
// with one orientation (/1).
//
// Counters: items_per_second is time points per second; x_seed is that rate over the
// seed's 7 time points per second. BM_NonlinearRebuildPerPoint is the naive baseline (the
// tables and interpolants rebuilt at every point); its ratio to BM_NonlinearP1P2History
// is what building them once buys.
//
//   ./build/release/bench/bench_cg_tolerance --benchmark_counters_tabular=true
//
// Measured 2026-12-13 (shared 2-core machine; its speed drifts by up to 40% between
// minutes, so the figures that matter are side by side in one command and instruction
// counts): linear history 1.1-1.5 M points/s with 5 orientations; nonlinear p1/p2 history
// with 5 orientations 93-123 k points/s over eight runs, each run right after one of the
// session's starting build (8f9ad6a) at --benchmark_min_time=3, which gave 62-95 k (pairs:
// 62.6/93.4, 94.5/123.4, 86.2/119.1, 93.9/121.7 k; 1.30-1.49x); 48.4 M
// instructions per history (callgrind), 85.9 M before. What changed: the nonlinear tables
// are searched in Mach once per flight condition and in angle once per shared axis; the
// history starts each point from the extrapolation of the two before (0.03% off at the
// median, against 1.4% for the previous point); the crossing is refined by Dekker's secant
// steps and stops when the next correction is within the tolerance (19,605 evaluations of
// p1/p2 for the 3000 solves of a history, 6.5 per solve; 28,765 before, 9.6 per solve).
//
// Re-measured 2026-12-17 (README, Performance): that commit (a157adf) rebuilt executes 44.96 M
// instructions per nonlinear history inside CgHistory::at (45.39 M in the benchmark loop; not
// the 48.4 M above), today's 45.10 M with the validity guards; run interleaved with today's in
// one command it gives 72-86 k points/s against 78-84 k. The 119-123 k are not reproducible on
// today's machine: the same instructions take about 1.5x the CPU time.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/cg_tolerance.hpp"
#include "core/units.hpp"

namespace rc = rollres::core;
using rollres::units::deg_to_rad;

namespace {

constexpr double kSeedPointsPerSecond = 7.0;

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

// A synthetic sounding rocket (Aerobee-150-like sizes) on a 60 s powered climb.
rc::Case bench_case(bool nonlinear) {
  rc::Case c;
  auto& v = c.vehicle;
  v.reference_diameter_m = 0.381;
  v.fins.count = 4;
  v.fins.cant_rad = deg_to_rad(0.5);
  const std::vector<double> tm{0.0, 52.0, 60.0};
  v.mass = {tm, {800, 350, 350}, {2500, 1400, 1400}, {20, 12, 12}, {4.2, 4.6, 4.6}};
  v.propulsion = {{0.0, 52.0}, {18000, 18000}, {8.6, 8.6}, 7.6};
  v.aero.mach = {0.2, 0.8, 1.2, 2.0, 3.0, 5.0};
  v.aero.c_n_alpha = {17.0, 18.0, 24.0, 20.0, 16.0, 13.0};
  v.aero.x_cp_m = {5.4, 5.5, 5.7, 5.6, 5.5, 5.4};
  v.aero.c_a = {0.35, 0.4, 0.6, 0.45, 0.35, 0.3};
  v.aero.c_mq = {-900, -950, -1100, -1000, -900, -800};
  v.aero.c_lp = {-22, -22, -24, -20, -18, -16};
  v.aero.c_l_delta = {6, 6, 7, 5.5, 4.5, 3.5};
  v.aero.c_npa = {0.2, 0.2, 0.3, 0.2, 0.2, 0.1};
  if (nonlinear) {
    auto& nl = v.nonlinear;
    nl.moment_reference_x_m = 0.0;
    const std::vector<double> angles = linspace(0.0, deg_to_rad(30.0), 31);
    auto fill = [&](rc::CoefficientTable& t, auto f) {
      t.angle_rad = angles;
      t.mach = v.aero.mach;
      for (double a : angles)
        for (std::size_t m = 0; m < t.mach.size(); ++m) t.values.push_back(f(a, m));
    };
    // Normal force with a cubic rise; moment about the nose at the linear x_cp plus a
    // softening term; induced roll changing sign at 6 deg; a small induced side moment.
    fill(nl.c_n, [&](double a, std::size_t m) { return v.aero.c_n_alpha[m] * a * (1 + 2 * a * a); });
    fill(nl.c_m, [&](double a, std::size_t m) {
      return -v.aero.c_n_alpha[m] * a * (1 + 2 * a * a) * v.aero.x_cp_m[m] / v.reference_diameter_m * (1 - 0.5 * a);
    });
    fill(nl.c_li, [&](double a, std::size_t) { return 0.02 * (a - deg_to_rad(6.0)); });
    fill(nl.c_nyi, [&](double a, std::size_t) { return 0.05 * a; });
  }
  c.asymmetries.c_m0 = 0.002;
  c.asymmetries.c_m0_angle_rad = 0.3;
  c.asymmetries.thrust_misalignment_rad = deg_to_rad(0.05);
  c.trajectory.time_s = linspace(0.0, 60.0, 600);
  for (double t : c.trajectory.time_s) {
    c.trajectory.altitude_m.push_back(100.0 + 9.0 * t * t + 200.0 * t);
    c.trajectory.velocity_m_s.push_back(30.0 + 20.0 * t);
  }
  return c;
}

// The API's default family for four fins: five orientations over the fin period; the
// validity guards (docs/physics.md §4: trim range, near-singular denominator, jumps) on or off.
rc::CgToleranceOptions family_options(int members = 5, bool guards = true) {
  rc::CgToleranceOptions o;
  for (int j = 0; j < members; ++j) o.gamma_family_rad.push_back(deg_to_rad(18.0 * j));
  o.validity_guards = guards;
  return o;
}

void report(benchmark::State& state, std::size_t points_per_iteration) {
  const auto n = static_cast<std::int64_t>(state.iterations() * points_per_iteration);
  state.SetItemsProcessed(n);
  state.counters["x_seed"] = benchmark::Counter(static_cast<double>(n) / kSeedPointsPerSecond, benchmark::Counter::kIsRate);
}

// state.range(0): orientations in the Gamma family; state.range(1): validity guards on (1) or off (0).
void BM_LinearHistory(benchmark::State& state) {
  const rc::Case c = bench_case(false);
  const rc::CgHistory h(c, rc::AeroModel::linear, family_options(static_cast<int>(state.range(0)), state.range(1) != 0));
  const std::vector<double>& t = c.trajectory.time_s;
  for (auto _ : state)
    for (double ti : t) benchmark::DoNotOptimize(h.at(ti));
  report(state, t.size());
}

void BM_NonlinearP1P2History(benchmark::State& state) {
  const rc::Case c = bench_case(true);
  const rc::CgHistory h(c, rc::AeroModel::nonlinear, family_options(static_cast<int>(state.range(0)), state.range(1) != 0));
  const std::vector<double>& t = c.trajectory.time_s;
  for (auto _ : state) {
    // As the c.g.-tolerance analysis runs its history: each point starts from the two before.
    std::vector<rc::CgTimePoint> hist;
    hist.reserve(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::size_t n = hist.size();
      hist.push_back(h.at(t[i], n > 0 ? &hist[n - 1] : nullptr, n > 1 ? &hist[n - 2] : nullptr));
      benchmark::DoNotOptimize(hist.back());
    }
  }
  report(state, t.size());
}

void BM_NonlinearRebuildPerPoint(benchmark::State& state) {
  const rc::Case c = bench_case(true);
  const std::vector<double>& t = c.trajectory.time_s;
  const rc::CgToleranceOptions o = family_options(static_cast<int>(state.range(0)));
  for (auto _ : state)
    for (double ti : t) {
      const rc::CgHistory h(c, rc::AeroModel::nonlinear, o);
      benchmark::DoNotOptimize(h.at(ti));
    }
  report(state, t.size());
}

}  // namespace

BENCHMARK(BM_LinearHistory)->Args({5, 1})->Args({5, 0})->Args({1, 1})->Args({1, 0})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NonlinearP1P2History)->Args({5, 1})->Args({5, 0})->Args({1, 1})->Args({1, 0})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NonlinearRebuildPerPoint)->Arg(5)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
