// The job store interface: every job, its shards' leases and results, one engine behind it
// (store_sqlite: one file, one process; store_postgres: any number of replicas). The store
// is the only shared state of the job queue, so any process attached to it can accept,
// run, cancel and serve any job.
//
// Shard protocol (docs/service.md, Jobs):
//   claim_shard  takes the next open shard of the oldest active job under a lease (an
//                owner, an expiry, and a token that counts the shard's claims). An expired
//                lease (its holder died) is reclaimed and counted as an interruption.
//   renew        keeps a running shard's lease and reports its job's stop request.
//   put_shard    writes the result once, only while the writer's token is the shard's
//                current one: a holder whose lease was taken over cannot overwrite it.
//   release      gives the lease back without a result (a cancellation or a drain).
//   finish       records the final state once; the settle candidates are the jobs that
//                are complete, or stopped with no live lease.
// Thread-safe. Errors throw StoreError; StoreUnavailable (a 503 to clients) when the store
// cannot be reached or written for now (connection lost, disk full), and retrying may heal.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "api/errors.hpp"

namespace rollres::server {

// A store failure: a bug or a broken store (a 500).
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The store cannot be reached or written for now: clients get a 503 with Retry-After; the
// job queue retries. what() is the cause, for the log; the client sees a generic sentence.
class StoreUnavailable : public api::ApiError {
 public:
  explicit StoreUnavailable(const std::string& cause)
      : api::ApiError(api::ErrorCode::not_ready, "the job store is unavailable; retry shortly"), cause_(cause) {}
  const std::string& cause() const { return cause_; }

 private:
  std::string cause_;
};

struct JobRecord {
  std::int64_t seq = 0;           // insertion order; the list cursor
  std::string id;                 // 32 hex digits (128 random bits)
  std::string analysis;
  std::string request;            // canonical request (api::Plan::canonical_request)
  std::string request_sha256;
  std::size_t shards = 1;
  std::string state = "queued";   // queued | running | succeeded | failed | cancelled
  std::size_t done = 0;           // shards finished
  std::string work_unit;          // api::Plan::work_unit: "runs", "samples"; empty: shards only
  std::optional<std::int64_t> work_total;  // api::Plan::work_total
  std::int64_t work_done = 0;     // summed over the finished shards (put_shard's `work`)
  std::string created_at, started_at, finished_at;  // RFC 3339 UTC; empty when not yet
  std::string error;              // problem+json text for a failed job (or a stop's cause)
  bool partial = false;           // the stored result lacks some shards
  std::string idempotency_key;    // empty when none
  double run_s = 0.0;             // wall seconds during which some process ran one of its
                                  // shards, summed over every process (live while running)
  int interruptions = 0;          // shard runs lost to a process that died while running them
  std::string stop;               // requested stop: "" | cancelled | failed | time_limit | interrupted
};

// A shard under lease.
struct Lease {
  std::string job_id;
  std::size_t index = 0;
  std::int64_t token = 0;  // the shard's claim count when this lease was granted
};

struct ShardClaim {
  JobRecord job;
  Lease lease;
  bool reclaimed = false;  // taken over from a holder whose lease expired
};

// What a renewal learned about one lease.
struct LeaseStatus {
  Lease lease;
  bool held = false;  // false: expired and taken over (or the shard is gone): stop, drop it
  std::string stop;   // the job's stop request, "" when none
  double run_s = 0;   // the job's running time after this renewal
};

struct PutResult {
  bool written = false;   // false: the lease was no longer the writer's; nothing changed
  bool complete = false;  // every shard of the job has its result now
};

// Something another process (or thread) did that a job manager should react to.
struct StoreEvent {
  enum Kind { work, stop } kind = work;  // work: shards to claim; stop: job_id was stopped
  std::string job_id;
};

// Running time is summed from ticks (claims, renewals, results): a gap between two ticks
// longer than this is time when nothing ran (every holder had died), and is not counted.
constexpr double kRunGapMax_s = 5.0;

struct StoreTuning {
  double lease_s = 10;   // a lease lives this long without renewal
  int max_interruptions = 3;  // a shard whose runs were lost this many times fails its job
                              // (0: never)
};

class Store {
 public:
  virtual ~Store() = default;

  // "sqlite:/path/rollres.db" or "postgresql://user@host:port/db" (no password), for logs.
  virtual std::string describe() const = 0;
  // Other processes may use it (replicas): its reachability is checked every second.
  virtual bool shared() const { return false; }
  // The events of this store (from any process) go to `handler`, on a store thread; set
  // before start, once. The handler must not call back into the store.
  virtual void set_event_handler(std::function<void(const StoreEvent&)> handler) = 0;
  // Registers this process: leases it may still hold from an earlier life under the same
  // replica name are void (SQLite: all others are, the file being this process's alone).
  virtual void attach(const std::string& replica) = 0;

  // ---- jobs ----
  // Inserts `job` (sets seq) and its shards; when its idempotency key is already taken,
  // inserts nothing and returns the earlier job with true.
  virtual std::pair<JobRecord, bool> insert_job(JobRecord job) = 0;
  virtual std::optional<JobRecord> job(const std::string& id) = 0;
  virtual std::optional<JobRecord> job_by_idempotency_key(const std::string& key) = 0;
  // Newest first; jobs with seq < before (0: from the newest). A listing shows no request, so
  // the records' `request` is left empty (a request is up to --max-body-bytes).
  virtual std::vector<JobRecord> list_jobs(std::size_t limit, std::int64_t before) = 0;
  virtual std::size_t queued_jobs() = 0;  // accepted and not started, in every process
  // Sets a stop request on an unfinished job that has none; true when set. Other
  // processes running its shards hear of it (StoreEvent::stop, and renew()).
  virtual bool request_stop(const std::string& id, const std::string& reason, const std::string& error) = 0;

  // ---- shards ----
  virtual std::optional<ShardClaim> claim_shard(const std::string& replica, const StoreTuning& tuning) = 0;
  virtual std::vector<LeaseStatus> renew(const std::string& replica, const std::vector<Lease>& leases,
                                         const StoreTuning& tuning) = 0;
  // Writes the result and releases the lease, if `lease` is still the shard's current one
  // and held by `replica`; the job's work_done grows by `work` (a shard computed again after
  // damage takes its work back off).
  virtual PutResult put_shard(const std::string& replica, const Lease& lease, const std::string& result,
                              std::int64_t work) = 0;
  // Gives the lease back (no interruption is counted); others may claim the shard at once.
  virtual void release(const std::string& replica, const Lease& lease) = 0;
  // The finished shards' results, by index; a damaged one is left out (and logged), so
  // that it is computed again. A page of them: the first `count` finished shards whose
  // index is at least `first` (a damaged one among them is left out of the page).
  virtual std::vector<std::pair<std::size_t, std::string>> shards(const std::string& id, std::size_t first,
                                                                  std::size_t count) = 0;
  std::vector<std::pair<std::size_t, std::string>> shards(const std::string& id) {
    return shards(id, 0, std::numeric_limits<std::size_t>::max());
  }

  // ---- settling ----
  // Unfinished jobs that are complete, or stopped with no live lease: ready to finish
  // (only job `id` when it is not empty).
  virtual std::vector<JobRecord> settle_candidates(const std::string& id) = 0;
  // Records the final state of an unfinished job; false when it was already finished.
  // A job with a result drops its shard rows, unless keep_shards (an analysis whose CSV is
  // made from them, api::csv_from_shards): they then go with the job when it is purged.
  virtual bool finish(const std::string& id, const std::string& state, const std::string& result,
                      const std::string& error, bool partial, bool keep_shards = false) = 0;
  // The stored result, checked against its SHA-256; throws api::ApiError(store_damaged)
  // (and logs why) when it does not match.
  virtual std::optional<std::string> result(const std::string& id) = 0;
  // Deletes the jobs finished before `cutoff` (RFC 3339 UTC), with their shards and
  // idempotency keys; one process at a time. Returns how many went.
  virtual std::size_t purge_finished_before(const std::string& cutoff) = 0;

  // ---- health ----
  // A small write, to learn whether the store can be written again after a failure.
  virtual void probe() = 0;
  // Whether the last operation reached the store and, for a write, succeeded.
  bool healthy() const { return healthy_.load(); }

 protected:
  // Records the outcome of an operation; a change is logged ("unavailable", "available again").
  void note(bool ok);
  // Stored results are checked on read against the SHA-256 written with them (issue 14), by
  // one check for every engine. A job's result: its text when it matches; otherwise the log
  // says why and this throws api::ApiError(store_damaged).
  std::string verified_result(const std::string& job_id, std::string text, const std::string& sha256) const;
  // A shard's result: true when it matches; otherwise the log says it is computed again (the
  // engine then opens the shard again).
  bool verified_shard(const std::string& job_id, std::int64_t index, const std::string& text,
                      const std::string& sha256) const;

 private:
  std::atomic<bool> healthy_{true};
};

// A count or an index as SQL's 64-bit integer (both engines); past its range, the largest.
inline std::int64_t sql_integer(std::size_t n) {
  return n > static_cast<std::size_t>(std::numeric_limits<std::int64_t>::max()) ? std::numeric_limits<std::int64_t>::max()
                                                                                 : static_cast<std::int64_t>(n);
}

struct StoreOptions {
  std::string spec;          // "" (sqlite under data_dir), "sqlite:PATH" or "postgresql://..."
  std::string data_dir;      // for the default sqlite store
  bool init_store = false;   // accept an existing store file without a schema (and create one)
  std::size_t connections = 8;  // PostgreSQL connection pool size
};

// Opens the store named by `options`, migrating its schema. Throws StoreError with a
// sentence naming the store on a bad spec, an unreadable store or a failed migration.
std::unique_ptr<Store> open_store(const StoreOptions& options);
// True when the spec names a PostgreSQL store.
bool is_postgres_spec(const std::string& spec);

// The problem+json of a job failed because its shard `index` was running each of the
// `times` times a process died (--job-max-interruptions); the engines store it.
std::string interrupted_problem(const std::string& job_id, std::size_t index, long times);

// RFC 3339 UTC with milliseconds, e.g. 2026-01-02T03:04:05.678Z; the fixed width makes
// text order time order.
std::string utc_now();
// The same form, offset_s seconds from now (negative: in the past).
std::string utc_from_now(double offset_s);

}  // namespace rollres::server
