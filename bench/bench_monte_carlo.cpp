// A 10,000-sample Monte Carlo (issue 15) on the Aerobee 150 example, linear aero, through the
// facade as the job workers run it: shards on one worker and on two (threads taking shards
// from a shared counter), against a plain loop of the same 10,000 motion runs called on core
// directly (the sampled cases built before the clock starts). MC(1) / plain is the per-sample
// overhead of the analysis (drawing, JSON shards, combine and statistics); MC(1) / MC(2) the
// parallel speed-up on this machine. Run it on a quiet machine (README, "Monte Carlo").
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include <vector>

#include "api/dispatch.hpp"
#include "bench/facade_workers.hpp"
#include "api/json_monte_carlo.hpp"
#include "core/monte_carlo.hpp"

namespace {

using json = nlohmann::json;
namespace mc = rollres::core::mc;


// A normal distribution, its parameters in `unit` ("_m", "_deg" or "").
json normal(double mean, double sigma, const std::string& unit = "") {
  return {{"distribution", "normal"}, {"mean" + unit, mean}, {"sigma" + unit, sigma}};
}

json request(long samples) {
  json c = json::parse(rollres::api::example("aerobee150"));
  c["options"] = {{"aero_model", "linear"},
                  {"samples", samples},
                  {"seed", 1},
                  {"dispersions",
                   {{"cg_offset", {{"y", normal(0.0, 0.004, "_m")}, {"z", normal(0.0, 0.004, "_m")}}},
                    {"thrust_misalignment", {{"magnitude", normal(0.0, 0.05, "_deg")}}},
                    {"mass_scale", normal(1.0, 0.01)},
                    {"c_lp_scale", normal(1.0, 0.05)}}}};
  return c;
}

// Args: samples, workers.
void BM_MonteCarlo(benchmark::State& state) {
  const long samples = state.range(0);
  const rollres::api::Plan p = rollres::api::plan("monte-carlo", request(samples).dump());
  const int workers = static_cast<int>(state.range(1));
  for (auto _ : state) rollres::bench::run_with_workers(p, workers);
  state.counters["workers"] = workers;
  state.counters["samples_per_s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsIterationInvariantRate);
}
// The figure (10,000 samples), and a 1,000-sample set for a quick look.
BENCHMARK(BM_MonteCarlo)->Args({10'000, 1})->Args({10'000, 2})->Args({1'000, 1})->Args({1'000, 2})
    ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// The same runs without the analysis: core::simulate_motion on each sampled case, in one loop.
// Arg: samples.
void BM_PlainMotionLoop(benchmark::State& state) {
  const long samples = state.range(0);
  const rollres::api::MonteCarloRequest r = rollres::api::read_monte_carlo_request(request(samples), nullptr);
  const std::vector<mc::Input> in = mc::inputs(r.dispersions, r.c.vehicle.fins.count);
  mc::UnitSampler sampler(r.sampling, r.seed, in.size());
  std::vector<rollres::core::Case> cases;
  for (long i = 0; i < samples; ++i)
    cases.push_back(mc::apply(r.c, r.dispersions, mc::sample_values(in, sampler, static_cast<std::uint64_t>(i))));
  for (auto _ : state)
    for (const auto& c : cases) benchmark::DoNotOptimize(rollres::core::simulate_motion(c, r.model, r.motion).peak_alpha_t);
  state.counters["samples_per_s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_PlainMotionLoop)->Arg(10'000)->Arg(1'000)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
