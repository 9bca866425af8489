// Issue 21's benchmark: a 1-D payload-mass envelope of the Aerobee 150 example with
// no_lock_in, to a 1% bisection tolerance, run through the facade as the job workers run it
// (threads taking shards from a shared counter, the evaluation memo cleared first so that
// every run is computed), against a plain loop of the same motion runs (the values the
// envelope evaluated, each case built by the same change and run by POST /v1/motion).
// Counters: runs and runs per second; the ratio of the two benchmarks' runs/s is the
// envelope's overhead (or its parallel gain on two workers).
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <vector>

#include "api/dispatch.hpp"
#include "api/envelope_memo.hpp"
#include "api/json_envelope.hpp"
#include "bench/facade_workers.hpp"

namespace {

using json = nlohmann::json;
namespace api = rollres::api;

// The payload at the nose cone's block (1.143 m), from 0 to 150 kg more than the example
// carries; the tolerance is 1% of the range.
json envelope_request() {
  json c = json::parse(api::example("aerobee150"));
  c["design"] = {{"variable", "payload_mass_kg"}, {"from", 0.0}, {"to", 150.0}, {"station_m", 1.143}, {"tolerance", 1.5}};
  c["criterion"] = {{"kind", "no_lock_in"}};
  return c;
}

json run_envelope(const api::Plan& p, int workers) {
  api::envelope::EvaluationMemo::instance().clear();
  const api::Reply r = api::combine(p, rollres::bench::run_shards_with_workers(p, workers), api::Format::json);
  if (r.status != 200) throw std::runtime_error("envelope: " + r.body.substr(0, 300));
  return json::parse(r.body);
}

void BM_EnvelopePayloadAerobee150(benchmark::State& state) {
  const api::Plan p = api::plan("envelope", envelope_request().dump());
  const int workers = static_cast<int>(state.range(0));
  json result;
  for (auto _ : state) result = run_envelope(p, workers);
  const double runs = result.at("runs").get<double>();
  state.counters["workers"] = workers;
  state.counters["runs"] = runs;
  state.counters["runs_per_s"] = benchmark::Counter(runs * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(result.at("status").get<std::string>() + ": " + result.at("message").get<std::string>().substr(0, 160));
}
BENCHMARK(BM_EnvelopePayloadAerobee150)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The same motion runs in a plain loop on one thread: each value of the envelope's curve set
// by the same change, the case run by /v1/motion with the check's options.
void BM_PlainLoopOfTheSameMotionRuns(benchmark::State& state) {
  const json request = envelope_request();
  const api::Plan p = api::plan("envelope", request.dump());
  const json result = run_envelope(p, 1);
  const json canonical = json::parse(p.canonical_request);
  const api::envelope::Variable v = api::envelope::variable(canonical.at("design").at(0));
  std::vector<std::string> bodies;
  for (const json& pt : result.at("curve")) {
    json c = json::parse(api::example("aerobee150"));
    api::envelope::apply(c, v, pt.at("value").get<double>());
    bodies.push_back(c.dump());
  }
  for (auto _ : state)
    for (const std::string& b : bodies) {
      const api::Reply r = api::run("motion", b, api::Format::json);
      if (r.status != 200) throw std::runtime_error("motion: " + r.body.substr(0, 300));
      benchmark::DoNotOptimize(r.body.data());
    }
  const double runs = static_cast<double>(bodies.size());
  state.counters["runs"] = runs;
  state.counters["runs_per_s"] = benchmark::Counter(runs * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlainLoopOfTheSameMotionRuns)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
