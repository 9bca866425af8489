// A 50-magnitude by 12-orientation linear contour over a 1000-point trajectory (issue 6),
// run through the facade as the job workers run it: shards on one worker, and on two
// workers (threads taking shards from a shared counter). The ratio of the two is the
// parallel speed-up on this machine.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include <vector>

#include "api/dispatch.hpp"
#include "bench/facade_workers.hpp"

namespace {

using json = nlohmann::json;

rollres::api::Plan contour_plan() {
  json c = json::parse(rollres::api::example("aerobee150"));
  std::vector<double> family;
  for (int j = 0; j < 12; ++j) family.push_back(90.0 * j / 12.0);
  // 1000 time points over the powered flight, from the first to the last table time.
  std::vector<double> times;
  for (int i = 0; i < 1000; ++i) times.push_back(2.0 + 52.0 * i / 999.0);
  c["options"] = {{"aero_model", "linear"},
                  {"sweep", {{"parameter", "c_m0"}, {"from", 0.0}, {"to", 0.005}, {"count", 50}}},
                  {"cg_tolerance", {{"gamma_family_deg", family}, {"times_s", times}}}};
  return rollres::api::plan("contours", c.dump());
}

void BM_Contour50x12x1000(benchmark::State& state) {
  const rollres::api::Plan p = contour_plan();
  const int workers = static_cast<int>(state.range(0));
  for (auto _ : state) rollres::bench::run_with_workers(p, workers);
  state.counters["workers"] = workers;
  state.counters["magnitudes"] = static_cast<double>(p.shards);
}
BENCHMARK(BM_Contour50x12x1000)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
