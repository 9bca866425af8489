// A 10,000-sample Monte Carlo (issue 15) on the Aerobee 150 example, linear aero, through the
// facade as the job workers run it: shards on one worker and on two (threads taking shards
// from a shared counter), against a plain loop of the same 10,000 motion runs called on core
// directly (the sampled cases built before the clock starts). MC(1) / plain is the per-sample
// overhead of the analysis (drawing, JSON shards, combine and statistics); MC(1) / MC(2) the
// parallel speed-up on this machine. Run it on a quiet machine (README, "Monte Carlo").
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

#include "api/dispatch.hpp"
#include "bench/facade_workers.hpp"
#include "api/json_monte_carlo.hpp"
#include "core/monte_carlo.hpp"
#include "tests/support/aerobee_monte_carlo_case.hpp"

namespace {

using json = nlohmann::json;
namespace mc = rollres::core::mc;

using rollres::testing::aerobee_monte_carlo_request;

// Args: samples, workers.
void BM_MonteCarlo(benchmark::State& state) {
  const long samples = state.range(0);
  const rollres::api::Plan p = rollres::api::plan("monte-carlo", aerobee_monte_carlo_request(samples).dump());
  const int workers = static_cast<int>(state.range(1));
  for (auto _ : state) rollres::bench::run_with_workers(p, workers);
  state.counters["workers"] = workers;
  state.counters["samples_per_s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsIterationInvariantRate);
}
// The figure (10,000 samples), and a 1,000-sample set for a quick look.
BENCHMARK(BM_MonteCarlo)->Args({10'000, 1})->Args({10'000, 2})->Args({1'000, 1})->Args({1'000, 2})
    ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// The first `samples` sampled cases of the request, as the analysis draws them.
std::vector<rollres::core::Case> sampled_cases(const rollres::api::MonteCarloRequest& r, long samples) {
  const std::vector<mc::Input> in = mc::inputs(r.dispersions, r.c.vehicle.fins.count);
  mc::UnitSampler sampler(r.sampling, r.seed, in.size());
  std::vector<rollres::core::Case> cases;
  for (long i = 0; i < samples; ++i)
    cases.push_back(mc::apply(r.c, r.dispersions, mc::sample_values(in, sampler, static_cast<std::uint64_t>(i))));
  return cases;
}

// The same runs without the analysis: core::simulate_motion on each sampled case, in one loop.
// Arg: samples.
void BM_PlainMotionLoop(benchmark::State& state) {
  const long samples = state.range(0);
  const rollres::api::MonteCarloRequest r = rollres::api::read_monte_carlo_request(aerobee_monte_carlo_request(samples), nullptr);
  const std::vector<rollres::core::Case> cases = sampled_cases(r, samples);
  for (auto _ : state)
    for (const auto& c : cases) benchmark::DoNotOptimize(rollres::core::simulate_motion(c, r.model, r.motion).peak_alpha_t);
  state.counters["samples_per_s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_PlainMotionLoop)->Arg(10'000)->Arg(1'000)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

namespace {

// --single=N: the motion runs of the first N samples and nothing else (for callgrind), with
// the work of the last one: steps, right-hand-side evaluations, segments, output rows, and
// the process's CPU time per run.
int single(long n) {
  const rollres::api::MonteCarloRequest r = rollres::api::read_monte_carlo_request(aerobee_monte_carlo_request(n), nullptr);
  const std::vector<rollres::core::Case> cases = sampled_cases(r, n);
  const std::clock_t c0 = std::clock();
  rollres::core::MotionResult last;
  long steps = 0, rhs = 0;
  for (const auto& c : cases) {
    last = rollres::core::simulate_motion(c, r.model, r.motion);
    steps += last.steps;
    rhs += last.rhs_evaluations;
  }
  const double cpu_ms = 1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC;
  std::printf("%ld runs: %.2f ms CPU per run, %.1f steps and %.1f rhs evaluations per run; last run: %ld steps, %ld rhs, "
              "%d segments, %zu rows, %s, %s, peak alpha_T %.9g rad at %.9g s, near resonance %.9g s\n",
              n, cpu_ms / double(n), double(steps) / double(n), double(rhs) / double(n), last.steps, last.rhs_evaluations,
              last.segments, last.samples.size(), rollres::core::to_string(last.status),
              rollres::core::to_string(last.lock_in.verdict), last.peak_alpha_t, last.peak_alpha_t_time_s,
              last.lock_in.time_near_resonance_s);
  return 0;
}

// --mc=N: the Monte Carlo analysis of N samples on one worker, as BM_MonteCarlo runs it (for
// callgrind: its count minus that of --single=N is the analysis's own per-sample work).
int analysis(long n) {
  const rollres::api::Plan p = rollres::api::plan("monte-carlo", aerobee_monte_carlo_request(n).dump());
  const std::clock_t c0 = std::clock();
  rollres::bench::run_with_workers(p, 1);
  std::printf("%ld samples in %zu shards: %.2f ms CPU per sample\n", n, p.shards,
              1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC / double(n));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--single=", 9) == 0) return single(std::max(1L, std::atol(argv[i] + 9)));
    if (std::strncmp(argv[i], "--mc=", 5) == 0) return analysis(std::max(1L, std::atol(argv[i] + 5)));
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
