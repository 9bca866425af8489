// The shared store engine: PostgreSQL through libpq, for any number of replicas
// (`rollres serve` and `rollres worker` processes). Leases are real: a lease expires
// lease_s after its last renewal on the database's clock, and any replica then reclaims
// the shard (SELECT ... FOR UPDATE SKIP LOCKED), counting an interruption. Events travel
// by LISTEN/NOTIFY (channels rollres_work and rollres_stop). Schema migrations are
// versioned (table rollres_schema) and run at open under an advisory lock, so replicas
// starting together migrate once; the retention purge takes another advisory lock, so one
// replica purges at a time.
//
// Thread-safe: a pool of connections, one per concurrent operation, and one listener
// connection on its own thread. A lost connection is dropped (with every idle one, which
// a database restart has closed too) and the operation throws StoreUnavailable; the next
// operation connects afresh, so the store heals by itself when the database returns.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/store.hpp"

struct pg_conn;

namespace rollres::server {

class PostgresStore final : public Store {
 public:
  // Connects (to fail early with a sentence) and migrates. Throws StoreError naming the
  // database (without its password).
  PostgresStore(const std::string& uri, std::size_t pool_size);
  ~PostgresStore() override;

  std::string describe() const override { return described_; }
  bool shared() const override { return true; }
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

  class Session;  // one pooled connection in use (store_postgres.cpp)

 private:
  pg_conn* connect();
  pg_conn* acquire();
  void give_back(pg_conn* c, bool broken);
  // Runs body(session) on a pooled connection; maps failures to StoreUnavailable or
  // StoreError and records the store's health (`write`: a success proves it writable).
  template <class Body>
  auto with_session(bool write, Body body) -> decltype(body(std::declval<Session&>()));
  void migrate();
  void listen_loop();
  void emit(const StoreEvent& e);

  std::string uri_, described_;
  std::size_t pool_size_;
  std::mutex pool_mutex_;
  std::condition_variable pool_cv_;
  std::vector<pg_conn*> idle_;
  std::size_t open_ = 0;

  std::mutex handler_mutex_;
  std::function<void(const StoreEvent&)> handler_;
  std::string replica_, owner_;
  std::thread listener_;
  std::atomic<bool> stop_{false};
};

}  // namespace rollres::server
