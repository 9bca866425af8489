// A memo of envelope evaluations (api/analysis_envelope.cpp), shared by the shards of every
// envelope job in this process. Each evaluation is a pure function of its key (the canonical
// request's SHA-256 and the design values), so the memo never changes an answer: a shard
// that finds an evaluation here, or waits for a thread computing it, gets the same bits it
// would compute itself. It only saves the work of replaying the grid and the earlier
// bisection stages that a stage's shard needs (after a restart, or on another replica, the
// shard computes them again). Bounded (oldest entries dropped first).
//
// Thread-safety: every member may be called from any thread; one mutex guards the table and
// computations run outside it. This and the registry are the api layer's only state.
#pragma once

#include <atomic>
#include <cstddef>
#include <deque>
#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <string>

#include <nlohmann/json.hpp>

namespace rollres::api::envelope {

class EvaluationMemo {
 public:
  static constexpr std::size_t kCapacity = 4096;
  static EvaluationMemo& instance();

  // The evaluation under `key`: kept from before, awaited from another thread computing it,
  // or computed here. A result computed here is kept when keep(result) says so (a run cut
  // short by cancellation is not); a waiter whose computing thread did not keep its result
  // computes its own. Exceptions from compute reach the caller and every waiter.
  nlohmann::json get(const std::string& key, const std::function<nlohmann::json()>& compute,
                     const std::function<bool(const nlohmann::json&)>& keep);

  std::size_t size() const;
  void clear();
  long computed() const { return computed_.load(); }
  long reused() const { return reused_.load(); }

 private:
  struct Entry {
    nlohmann::json value;
    bool kept = false;
  };
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_future<Entry>> table_;
  std::deque<std::string> order_;  // insertion order, for eviction
  std::atomic<long> computed_{0}, reused_{0};
};

}  // namespace rollres::api::envelope
