// The embedded store engine: one SQLite file (default <data-dir>/rollres.db) in WAL mode,
// used by one process at a time (serve.cpp holds the data directory's lock). Leases are
// therefore this process's own: they never expire while it lives, and every lease an
// earlier process left is void at attach() (that process is gone), so claiming it counts
// an interruption. Thread-safe: one connection, one mutex.
#pragma once

#include <functional>
#include <mutex>
#include <string>

#include "server/store.hpp"

struct sqlite3;

namespace rollres::server {

class SqliteStore final : public Store {
 public:
  // Opens or creates the file, checks it (PRAGMA quick_check) and migrates its schema. A
  // file that exists but holds no schema (a 0-byte file, say) is refused unless
  // `init_store`. Throws StoreError naming the path and the cause.
  SqliteStore(const std::string& path, bool init_store);
  ~SqliteStore() override;

  std::string describe() const override { return "sqlite:" + path_; }
  const std::string& path() const { return path_; }
  void set_event_handler(std::function<void(const StoreEvent&)> handler) override;
  void attach(const std::string& replica) override;

  std::pair<JobRecord, bool> insert_job(JobRecord job) override;
  std::optional<JobRecord> job(const std::string& id) override;
  std::optional<JobRecord> job_by_idempotency_key(const std::string& key) override;
  std::vector<JobRecord> list_jobs(std::size_t limit, std::int64_t before) override;
  std::size_t queued_jobs() override;
  bool request_stop(const std::string& id, const std::string& reason, const std::string& error) override;

  std::optional<ShardClaim> claim_shard(const std::string& replica, const StoreTuning& tuning) override;
  std::vector<LeaseStatus> renew(const std::string& replica, const std::vector<Lease>& leases,
                                 const StoreTuning& tuning) override;
  PutResult put_shard(const std::string& replica, const Lease& lease, const std::string& result,
                      std::int64_t work) override;
  void release(const std::string& replica, const Lease& lease) override;
  using Store::shards;
  std::vector<std::pair<std::size_t, std::string>> shards(const std::string& id, std::size_t first,
                                                          std::size_t count) override;

  std::vector<JobRecord> settle_candidates(const std::string& id) override;
  bool finish(const std::string& id, const std::string& state, const std::string& result, const std::string& error,
              bool partial, bool keep_shards = false) override;
  std::optional<std::string> result(const std::string& id) override;
  std::size_t purge_finished_before(const std::string& cutoff) override;
  void probe() override;

 private:
  void exec(const char* sql);
  void migrate(bool init_store);
  // body() between BEGIN IMMEDIATE and COMMIT; on any exception, ROLLBACK and rethrow.
  template <class Body>
  void transaction(Body body);
  // Runs `body` under the mutex, records the store's health and maps SQLite's errors to
  // StoreUnavailable (full, I/O, busy) or StoreError.
  template <class Body>
  auto guarded(bool write, Body body) -> decltype(body());
  void emit(const StoreEvent& e);

  std::string path_;
  sqlite3* db_ = nullptr;
  std::mutex mutex_;
  std::string owner_;  // the attached process's lease owner
  std::function<void(const StoreEvent&)> handler_;
};

}  // namespace rollres::server
