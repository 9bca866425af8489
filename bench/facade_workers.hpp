// Runs a planned request as the job workers run it: `workers` threads take shard indices from
// a shared counter, then the results are combined (the benchmarks of sharded analyses).
#pragma once

#include <benchmark/benchmark.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "api/dispatch.hpp"

namespace rollres::bench {

// Every shard's result, computed by `workers` threads.
inline std::vector<std::string> run_shards_with_workers(const api::Plan& p, int workers) {
  std::vector<std::string> results(p.shards);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < p.shards;) results[i] = api::run_shard(p, i, {});
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  return results;
}

inline void run_with_workers(const api::Plan& p, int workers) {
  benchmark::DoNotOptimize(api::combine(p, run_shards_with_workers(p, workers), api::Format::json));
}

}  // namespace rollres::bench
