// The job store: one SQLite file, <data-dir>/rollres.db, in WAL mode. Holds every job and
// each finished shard's result, written as the shard finishes, so that a restarted server
// resumes a job by redoing only its unfinished shards. Thread-safe (one connection, one
// mutex). Opening refuses a corrupt or unreadable store: it throws StoreError with a
// sentence rather than starting empty.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

struct sqlite3;

namespace rollres::server {

class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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
  std::string created_at, started_at, finished_at;  // RFC 3339 UTC; empty when not yet
  std::string error;              // problem+json text for a failed job
  bool partial = false;           // the stored result lacks some shards (cancelled)
  std::string idempotency_key;    // empty when none
  double run_s = 0.0;             // wall seconds spent running, over every process, as of
                                  // the last persisted shard (or the finish)
  int interruptions = 0;          // times a server stopped without a checkpoint while it ran
  bool checkpointed = false;      // the last server stopped it cleanly (SIGTERM drain)
};

class Store {
 public:
  // Opens or creates <data_dir>/rollres.db, checks it (PRAGMA quick_check) and creates the
  // tables. Throws StoreError naming the path and the cause.
  explicit Store(const std::string& data_dir);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  const std::string& path() const { return path_; }

  void insert_job(JobRecord& job);  // sets job.seq
  std::optional<JobRecord> job(const std::string& id);
  std::optional<JobRecord> job_by_idempotency_key(const std::string& key);
  // Newest first; jobs with seq < before (0: from the newest).
  std::vector<JobRecord> list_jobs(std::size_t limit, std::int64_t before);
  std::vector<JobRecord> unfinished_jobs();  // queued or running, oldest first

  void mark_running(const std::string& id, const std::string& started_at);
  // Persists one shard's result and updates the job's done count and run time, in one
  // transaction.
  void put_shard(const std::string& id, std::size_t index, const std::string& result, double run_s);
  // A clean stop (drain) of a job that is still unfinished: its run time so far, and a mark
  // that the next start is a resume, not a recovery from a crash.
  void checkpoint(const std::string& id, double run_s);
  // At start, for a job the store holds as running: clears the checkpoint mark, or, when
  // there is none (the last server died while the job ran), counts an interruption.
  // Returns the job's interruptions.
  int note_resume(const std::string& id);
  std::vector<std::pair<std::size_t, std::string>> shards(const std::string& id);
  void finish(const std::string& id, const std::string& state, const std::string& result, const std::string& error,
              bool partial, const std::string& finished_at, double run_s);
  std::optional<std::string> result(const std::string& id);
  // Deletes the finished jobs (succeeded, failed, cancelled) that finished before `cutoff`
  // (RFC 3339 UTC as utc_now writes it), with their shards and idempotency keys. Queued and
  // running jobs are never touched. Returns how many jobs went.
  std::size_t purge_finished_before(const std::string& cutoff);

 private:
  void exec(const char* sql);
  // body() between BEGIN IMMEDIATE and COMMIT; on any exception, ROLLBACK and rethrow.
  template <class Body>
  void transaction(Body body);
  std::string path_;
  sqlite3* db_ = nullptr;
  std::mutex mutex_;
};

// RFC 3339 UTC with milliseconds, e.g. 2026-01-02T03:04:05.678Z; the fixed width makes
// text order time order.
std::string utc_now();
// The same form, offset_s seconds from now (negative: in the past).
std::string utc_from_now(double offset_s);

}  // namespace rollres::server
