// The aerodynamic estimate per Mach point (issue 22: under 1 ms per Mach point): the
// Aerobee 150 example's geometry subsonic, in the transonic blend and supersonic (the tip
// Mach-cone quadrature), and the nonlinear tables (14 angles) per Mach point.
//   ./build/release/bench/bench_aero_estimate
#include <benchmark/benchmark.h>

#include "core/barrowman.hpp"

namespace {

rollres::core::AeroGeometry aerobee150() {
  rollres::core::AeroGeometry g;
  g.reference_diameter_m = 0.381;
  g.length_m = 7.7;
  g.nose = {rollres::core::NoseCone::Shape::ogive, 1.143, 0.0, 0.0};
  rollres::core::TrapezoidalFins f;
  f.count = 4;
  f.root_chord_m = 0.9906;
  f.tip_chord_m = 0.6858;
  f.span_m = 0.4064;
  f.sweep_m = 0.3048;
  f.root_le_x_m = 6.7056;
  g.fin_sets = {f};
  return g;
}

void BM_EstimatePerMachPoint(benchmark::State& state) {
  const auto g = aerobee150();
  const double mach = static_cast<double>(state.range(0)) / 10.0;
  for (auto _ : state) benchmark::DoNotOptimize(rollres::core::estimate_aero(g, mach, 4.3));
}
BENCHMARK(BM_EstimatePerMachPoint)->Arg(5)->Arg(11)->Arg(20)->Unit(benchmark::kMicrosecond);

void BM_NonlinearTablesPerMachPoint(benchmark::State& state) {
  const auto g = aerobee150();
  const std::vector<double> mach = {0.5, 2.0}, angles = rollres::core::default_nonlinear_angles_rad();
  for (auto _ : state) benchmark::DoNotOptimize(rollres::core::estimate_nonlinear(g, mach, angles));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(mach.size()));
}
BENCHMARK(BM_NonlinearTablesPerMachPoint)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
