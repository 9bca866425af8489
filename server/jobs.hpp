// The worker pool and the job queue, over a Store (store.hpp) that any number of processes
// may share. Workers run synchronous analyses first (a connection thread waits for them)
// and otherwise claim the next open shard of the oldest active job from the store, under a
// lease that a keeper thread renews. Each finished shard is written to the store before it
// counts; the process that writes a job's last shard (or any process's keeper, should that
// one die) combines and finishes it. A process that dies mid-shard loses only that shard's
// run: its lease expires and another worker takes it over.
//
// Thread safety: every public member may be called from any thread. The store is never
// called with the manager's mutex held (its event handler takes that mutex).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/dispatch.hpp"
#include "server/metrics.hpp"
#include "server/store.hpp"

namespace rollres::server {

struct JobOptions {
  // Analysis threads. Synchronous requests may use all of them; job shards workers -
  // sync_reserved at any time, so that a running sweep cannot starve synchronous requests,
  // and the reserved ones too while no synchronous request waits: one that arrives cancels
  // the newest such shard, whose lease goes back (it runs again from its start). With every
  // worker reserved no shard runs.
  // 0: one thread for synchronous requests and no shards (an API-only replica).
  std::size_t workers = 1;
  std::size_t sync_reserved = 0;
  std::size_t queue_limit = 64;    // queued (not started) jobs, over every process, before queue_full
  double job_wall_limit_s = 3600;  // per job: its running time summed over every process
  double retention_s = 0;          // finished jobs older than this are purged (0: kept for ever)
  // A shard whose run was lost this many times to a process that died while running it
  // (a crash, SIGKILL; a drain is a checkpoint, not a loss) fails its job instead of running
  // again: a job that kills servers cannot keep them in a crash loop. Counted per shard, so
  // that crashes caused by other work, landing on different shards, do not fail a job.
  // 0: always run again.
  int max_interruptions = 3;
  double lease_s = 10;             // a shard's lease, renewed every lease_s / 4 (at most 1 s)
  std::string replica = "local";   // this process's name (metrics, logs, lease owner prefix)
  // Label every /metrics series with replica="<replica>" (a shared store: replicas exist).
  bool label_metrics = false;
};

struct Submitted {
  JobRecord job;
  bool existing = false;  // the Idempotency-Key named an earlier job with the same request
};

class JobManager {
 public:
  JobManager(Store& store, Metrics& metrics, JobOptions options);
  ~JobManager();
  JobManager(const JobManager&) = delete;
  JobManager& operator=(const JobManager&) = delete;

  // Attaches to the store and starts the workers and the keeper.
  void start();

  // Accepts a planned request as a job. Throws api::ApiError: idempotency_conflict (the key
  // was used with another request), queue_full, not_ready (draining, or the store is
  // unavailable: StoreUnavailable).
  Submitted submit(const api::Plan& plan, const std::string& idempotency_key);
  // Cancels an active job, whichever process runs it: its running shards stop (within a
  // second), finished shards are kept and the result is marked partial. Waits up to `wait`
  // for the job to settle. Returns the job as it then is; nullopt if unknown.
  std::optional<JobRecord> cancel(const std::string& id, std::chrono::milliseconds wait);

  // Queues `task` for the next free worker, ahead of any job shard, and returns at once.
  // The task must not throw, and must return promptly once its caller gives up on it: the
  // caller owns the stop flag (server/routes_analyses.cpp sets WorkerCall::cancel at the
  // sync wall limit or the drain, and the analysis sees it as RunContext::cancel).
  // Thread-safe.
  void run_sync(std::function<void()> task);

  // Stop claiming new shards (SIGTERM); synchronous tasks still run; submit() answers 503.
  void begin_drain();
  // The drain: running shards may finish until shortly before `deadline`; the rest are
  // interrupted and checkpointed (their leases released, so that any process resumes them
  // at once without counting an interruption), and the threads stop. Returns false when a
  // computation ignored its cancel flag and its thread is still running: the caller must
  // then end the process (std::_Exit) rather than destroy the manager.
  bool drain(std::chrono::steady_clock::time_point deadline);
  // drain() with a deadline `grace` from now.
  void shutdown(std::chrono::milliseconds grace);

  // The store could be reached and written at its last use (readiness).
  bool store_ready() const { return store_.healthy(); }
  Gauges gauges() const;
  // Prometheus lines for the queue and the store (appended to /metrics).
  std::string metrics_text() const;
  // `text` (Prometheus exposition) with replica="<replica>" on every sample when the
  // store is shared; unchanged otherwise.
  std::string label_metrics(const std::string& text) const;
  std::atomic<long>& integrator_steps() { return metrics_.integrator_steps(); }
  std::atomic<long>& motion_runs() { return metrics_.motion_runs(); }
  const std::string& replica() const { return options_.replica; }

 private:
  struct Running;

  void worker_loop();
  void keeper_loop();
  void on_event(const StoreEvent& e);
  bool can_claim_locked() const;
  void yield_locked();
  void run_claimed(const std::shared_ptr<Running>& r, const JobRecord& job);
  void renew_leases();
  // Finishes `id` if it is complete, or stopped with nothing running.
  void settle(const std::string& id);
  void finalize(const JobRecord& job);
  // Calls `op` until it succeeds, retrying StoreUnavailable with backoff (0.1 s doubling to
  // 5 s); gives up (false) on a StoreError or once the drain abandons the work.
  template <class Op>
  bool with_retry(const char* what, Op op);
  void log_store_error(const char* what, const std::exception& e);

  Store& store_;
  Metrics& metrics_;
  JobOptions options_;
  StoreTuning tuning_;
  std::string owner_;  // replica/<random>: this process's leases
  std::size_t threads_wanted_ = 1, shard_capacity_ = 0;

  mutable std::mutex mutex_;
  std::condition_variable work_cv_;     // a sync task, a claim to try, or stop
  std::condition_variable settled_cv_;  // a shard returned, a job was stopped or finished
  std::condition_variable keeper_cv_;
  std::deque<std::function<void()>> sync_;
  std::size_t sync_running_ = 0;  // workers running a synchronous task
  std::vector<std::shared_ptr<Running>> running_;
  bool claim_hint_ = true;  // shards may be open: try a claim now
  bool claiming_ = false;   // one worker claims at a time
  std::chrono::steady_clock::time_point next_poll_{};
  std::chrono::milliseconds claim_backoff_{0};
  bool draining_ = false;
  bool stopping_ = false;
  std::atomic<bool> abandon_{false};  // the drain's deadline: retries give up
  std::vector<std::thread> threads_;
  std::thread keeper_;
  std::atomic<std::size_t> exited_{0};

  mutable std::mutex log_mutex_;
  std::chrono::steady_clock::time_point last_store_log_{};
  std::atomic<unsigned long long> leases_lost_{0}, reclaims_{0}, store_errors_{0}, finished_here_{0},
      yields_{0};
  mutable std::atomic<std::size_t> last_queued_{0};
};

// The job as the API shows it (docs/service.md, Jobs): the value, and its JSON text.
nlohmann::json job_value(const JobRecord& job);
std::string job_json(const JobRecord& job);
// 32 hex digits from 128 random bits.
std::string new_job_id();

}  // namespace rollres::server
