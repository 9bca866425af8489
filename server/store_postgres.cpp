#include "server/store_postgres.hpp"

#include <libpq-fe.h>
#include <poll.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <cstdlib>
#include <optional>

#include "api/sha256.hpp"
#include "server/log.hpp"

namespace rollres::server {
namespace {

// Advisory lock keys (pg_advisory_*): one per purpose, within rollres's own range.
constexpr long long kMigrateLock = 0x726f6c6c72657301LL;  // "rollres" 01
constexpr long long kPurgeLock = 0x726f6c6c72657302LL;

// Versioned migrations: entry k takes the schema from version k to k + 1.
const char* const kMigrations[] = {
    R"sql(
CREATE TABLE jobs (
  seq BIGSERIAL PRIMARY KEY,
  id TEXT NOT NULL UNIQUE,
  analysis TEXT NOT NULL,
  request TEXT NOT NULL,
  request_sha256 TEXT NOT NULL,
  shards INTEGER NOT NULL,
  state TEXT NOT NULL,
  done INTEGER NOT NULL DEFAULT 0,
  created_at TEXT NOT NULL,
  started_at TEXT,
  finished_at TEXT,
  error TEXT,
  result TEXT,
  result_sha256 TEXT,
  partial BOOLEAN NOT NULL DEFAULT false,
  idempotency_key TEXT UNIQUE,
  run_s DOUBLE PRECISION NOT NULL DEFAULT 0,
  run_tick_at DOUBLE PRECISION,
  interruptions INTEGER NOT NULL DEFAULT 0,
  stop TEXT
);
CREATE INDEX jobs_active ON jobs (seq) WHERE state IN ('queued', 'running');
CREATE INDEX jobs_finished ON jobs (finished_at) WHERE state IN ('succeeded', 'failed', 'cancelled');
CREATE TABLE shards (
  job_id TEXT NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
  idx INTEGER NOT NULL,
  result TEXT,
  result_sha256 TEXT,
  lease_owner TEXT,
  lease_token BIGINT NOT NULL DEFAULT 0,
  lease_expires DOUBLE PRECISION,
  interruptions INTEGER NOT NULL DEFAULT 0,
  PRIMARY KEY (job_id, idx)
);
CREATE INDEX shards_open ON shards (job_id, idx) WHERE result IS NULL;
CREATE TABLE replicas (name TEXT PRIMARY KEY, seen_at DOUBLE PRECISION NOT NULL);
)sql",
    // 2: work progress (docs/service.md, Jobs).
    R"sql(
ALTER TABLE jobs ADD COLUMN work_unit TEXT;
ALTER TABLE jobs ADD COLUMN work_total BIGINT;
ALTER TABLE jobs ADD COLUMN work_done BIGINT NOT NULL DEFAULT 0;
ALTER TABLE shards ADD COLUMN work BIGINT NOT NULL DEFAULT 0;
)sql",
};
constexpr int kSchemaVersion = sizeof(kMigrations) / sizeof(kMigrations[0]);

// The database's clock, in seconds since the epoch: leases and running time use it, so
// that replicas' clocks need not agree.
constexpr const char* kNow = "extract(epoch from clock_timestamp())::float8";

std::string live_run_s() {
  return std::string("run_s + CASE WHEN state = 'running' AND run_tick_at IS NOT NULL AND ") + kNow +
         " - run_tick_at BETWEEN 0 AND " + std::to_string(kRunGapMax_s) + " THEN " + kNow + " - run_tick_at ELSE 0 END";
}

std::string job_columns(bool with_request = true) {
  return std::string("seq, id, analysis, ") + (with_request ? "request" : "'' AS request") +
         ", request_sha256, shards, state, done, created_at, started_at, finished_at, error, "
         "partial, idempotency_key, " +
         live_run_s() + ", interruptions, stop, work_unit, work_total, work_done";
}

std::string select_jobs(const std::string& where, bool with_request = true) {
  return "SELECT " + job_columns(with_request) + " FROM jobs j " + where;
}

std::string advance_run() {
  return std::string("run_s = run_s + CASE WHEN run_tick_at IS NOT NULL AND ") + kNow + " - run_tick_at BETWEEN 0 AND " +
         std::to_string(kRunGapMax_s) + " THEN " + kNow + " - run_tick_at ELSE 0 END, run_tick_at = " + kNow;
}

// A failure that a retry may heal: the connection, the server going down or starting up,
// a full disk, a deadlock or serialization failure, a lock timeout.
bool transient_sqlstate(const std::string& s) {
  return s.rfind("08", 0) == 0 || s.rfind("53", 0) == 0 || s.rfind("57P", 0) == 0 || s.rfind("40", 0) == 0 ||
         s == "55P03" || s.empty();
}

class PgFailure : public std::runtime_error {
 public:
  PgFailure(const std::string& what, bool transient) : std::runtime_error(what), transient_(transient) {}
  bool transient() const { return transient_; }

 private:
  bool transient_;
};

// One query's result; cleared on scope exit.
class Result {
 public:
  explicit Result(PGresult* r) : r_(r) {}
  ~Result() { PQclear(r_); }
  Result(Result&& o) noexcept : r_(o.r_) { o.r_ = nullptr; }
  Result(const Result&) = delete;
  Result& operator=(const Result&) = delete;
  int rows() const { return PQntuples(r_); }
  int columns() const { return PQnfields(r_); }
  bool null(int row, int col) const { return PQgetisnull(r_, row, col) != 0; }
  std::string text(int row, int col) const {
    return std::string(PQgetvalue(r_, row, col), static_cast<std::size_t>(PQgetlength(r_, row, col)));
  }
  long long integer(int row, int col) const { return std::atoll(PQgetvalue(r_, row, col)); }
  double real(int row, int col) const { return std::atof(PQgetvalue(r_, row, col)); }
  bool boolean(int row, int col) const { return PQgetvalue(r_, row, col)[0] == 't'; }
  long long affected() const { return std::atoll(PQcmdTuples(r_)); }

 private:
  PGresult* r_;
};

using Param = std::optional<std::string>;

JobRecord read_job(const Result& r, int row) {
  JobRecord j;
  j.seq = r.integer(row, 0);
  j.id = r.text(row, 1);
  j.analysis = r.text(row, 2);
  j.request = r.text(row, 3);
  j.request_sha256 = r.text(row, 4);
  j.shards = static_cast<std::size_t>(r.integer(row, 5));
  j.state = r.text(row, 6);
  j.done = static_cast<std::size_t>(r.integer(row, 7));
  j.created_at = r.text(row, 8);
  j.started_at = r.text(row, 9);
  j.finished_at = r.text(row, 10);
  j.error = r.text(row, 11);
  j.partial = r.boolean(row, 12);
  j.idempotency_key = r.text(row, 13);
  j.run_s = r.real(row, 14);
  j.interruptions = static_cast<int>(r.integer(row, 15));
  j.stop = r.text(row, 16);
  j.work_unit = r.text(row, 17);
  if (!r.null(row, 18)) j.work_total = r.integer(row, 18);
  j.work_done = r.integer(row, 19);
  return j;
}

std::vector<JobRecord> read_jobs(const Result& r) {
  std::vector<JobRecord> out;
  for (int i = 0; i < r.rows(); ++i) out.push_back(read_job(r, i));
  return out;
}

Param opt(const std::string& s) { return s.empty() ? Param() : Param(s); }

// "postgresql://user@host:port/db": the URI without its password, for logs.
std::string describe_uri(const std::string& uri) {
  char* err = nullptr;
  PQconninfoOption* opts = PQconninfoParse(uri.c_str(), &err);
  if (!opts) {
    const std::string why = err ? err : "unparsable";
    PQfreemem(err);
    throw StoreError("--store '" + uri.substr(0, uri.find('@') == std::string::npos ? uri.size() : 13) +
                     "...' is not a PostgreSQL connection URI: " + why);
  }
  std::string user, host, port, db;
  for (PQconninfoOption* o = opts; o->keyword; ++o) {
    if (!o->val) continue;
    const std::string k = o->keyword;
    if (k == "user") user = o->val;
    if (k == "host") host = o->val;
    if (k == "port") port = o->val;
    if (k == "dbname") db = o->val;
  }
  PQconninfoFree(opts);
  return "postgresql://" + (user.empty() ? "" : user + "@") + (host.empty() ? "localhost" : host) +
         (port.empty() ? "" : ":" + port) + "/" + db;
}

}  // namespace

// A pooled connection in use: queries and transactions.
class PostgresStore::Session {
 public:
  explicit Session(PGconn* c) : c_(c) {}
  PGconn* conn() const { return c_; }

  Result exec(const std::string& sql, const std::vector<Param>& params = {}) {
    std::vector<const char*> values;
    for (const auto& p : params) values.push_back(p ? p->c_str() : nullptr);
    PGresult* r = PQexecParams(c_, sql.c_str(), static_cast<int>(values.size()), nullptr, values.data(), nullptr,
                               nullptr, 0);
    const ExecStatusType st = PQresultStatus(r);
    if (st == PGRES_COMMAND_OK || st == PGRES_TUPLES_OK) return Result(r);
    const char* state = r ? PQresultErrorField(r, PG_DIAG_SQLSTATE) : nullptr;
    const std::string sqlstate = state ? state : "";
    std::string msg = r ? PQresultErrorMessage(r) : PQerrorMessage(c_);
    PQclear(r);
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    const bool lost = PQstatus(c_) != CONNECTION_OK;
    broken_ = broken_ || lost;
    throw PgFailure(msg + (sqlstate.empty() ? "" : " (SQLSTATE " + sqlstate + ")"), lost || transient_sqlstate(sqlstate));
  }

  // Several statements without parameters (a migration).
  void script(const std::string& sql) {
    PGresult* r = PQexec(c_, sql.c_str());
    const bool ok = PQresultStatus(r) == PGRES_COMMAND_OK || PQresultStatus(r) == PGRES_TUPLES_OK;
    std::string msg = ok ? "" : PQresultErrorMessage(r);
    PQclear(r);
    if (ok) return;
    broken_ = broken_ || PQstatus(c_) != CONNECTION_OK;
    throw PgFailure(msg, broken_);
  }

  // body() between BEGIN and COMMIT; ROLLBACK on any exception.
  template <class Body>
  void transaction(Body body) {
    exec("BEGIN");
    try {
      body();
      exec("COMMIT");
    } catch (...) {
      PGresult* r = PQexec(c_, "ROLLBACK");
      PQclear(r);
      broken_ = broken_ || PQstatus(c_) != CONNECTION_OK;
      throw;
    }
  }
  bool broken() const { return broken_; }

 private:
  PGconn* c_;
  bool broken_ = false;
};

PostgresStore::PostgresStore(const std::string& uri, std::size_t pool_size)
    : uri_(uri), described_(describe_uri(uri)), pool_size_(std::max<std::size_t>(2, pool_size)) {
  try {
    give_back(acquire(), false);  // fails early, with the reason, when the database is not there
    migrate();
  } catch (const StoreUnavailable& e) {
    throw StoreError(e.cause());
  } catch (const StoreError& e) {
    throw StoreError(std::string("cannot open ") + e.what());
  }
}

PostgresStore::~PostgresStore() {
  stop_ = true;
  if (listener_.joinable()) listener_.join();
  std::lock_guard<std::mutex> lock(pool_mutex_);
  for (PGconn* c : idle_) PQfinish(c);
  idle_.clear();
}

PGconn* PostgresStore::connect() {
  // Our defaults first: the URI's own settings override them.
  const char* keys[] = {"connect_timeout", "application_name", "dbname", nullptr};
  const char* values[] = {"3", "rollres", uri_.c_str(), nullptr};
  PGconn* c = PQconnectdbParams(keys, values, 1);
  if (!c || PQstatus(c) != CONNECTION_OK) {
    std::string why = c ? PQerrorMessage(c) : "out of memory";
    PQfinish(c);
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    note(false);
    throw StoreUnavailable("the job store " + described_ + " cannot be reached: " + why);
  }
  PGresult* r = PQexec(c, "SET client_min_messages = warning");
  PQclear(r);
  return c;
}

PGconn* PostgresStore::acquire() {
  {
    std::unique_lock<std::mutex> lock(pool_mutex_);
    pool_cv_.wait(lock, [&] { return !idle_.empty() || open_ < pool_size_; });
    if (!idle_.empty()) {
      PGconn* c = idle_.back();
      idle_.pop_back();
      return c;
    }
    ++open_;  // a slot for a new connection, made outside the lock
  }
  try {
    return connect();
  } catch (...) {
    std::lock_guard<std::mutex> lock(pool_mutex_);
    --open_;
    pool_cv_.notify_one();
    throw;
  }
}

void PostgresStore::give_back(PGconn* c, bool broken) {
  std::vector<PGconn*> dead;
  {
    std::lock_guard<std::mutex> lock(pool_mutex_);
    if (broken) {
      // The server closed this one: a restart closed the idle ones too.
      dead.swap(idle_);
      dead.push_back(c);
      open_ -= dead.size();
    } else {
      idle_.push_back(c);
    }
    pool_cv_.notify_all();
  }
  for (PGconn* d : dead) PQfinish(d);
}

template <class Body>
auto PostgresStore::with_session(bool write, Body body) -> decltype(body(std::declval<Session&>())) {
  PGconn* c = acquire();  // throws StoreUnavailable
  Session s(c);
  try {
    if constexpr (std::is_void_v<decltype(body(s))>) {
      body(s);
      give_back(c, s.broken());
      if (write) note(true);
    } else {
      auto out = body(s);
      give_back(c, s.broken());
      if (write) note(true);
      return out;
    }
  } catch (const PgFailure& e) {
    give_back(c, s.broken());
    if (e.transient()) {
      note(false);
      throw StoreUnavailable("the job store " + described_ + ": " + e.what());
    }
    throw StoreError("the job store " + described_ + ": " + e.what());
  } catch (...) {
    give_back(c, s.broken());
    throw;
  }
}

void PostgresStore::migrate() {
  with_session(true, [&](Session& s) {
    s.transaction([&] {
      // Replicas starting together: the first migrates, the others wait here and find the
      // schema current.
      s.exec("SELECT pg_advisory_xact_lock(" + std::to_string(kMigrateLock) + ")");
      s.exec("CREATE TABLE IF NOT EXISTS rollres_schema (version INTEGER PRIMARY KEY, applied_at TIMESTAMPTZ NOT NULL "
             "DEFAULT now())");
      const Result v = s.exec("SELECT COALESCE(MAX(version), 0) FROM rollres_schema");
      const long long version = v.integer(0, 0);
      if (version > kSchemaVersion)
        throw StoreError("the store has schema version " + std::to_string(version) + ", newer than this rollres (" +
                         std::to_string(kSchemaVersion) + ")");
      for (long long k = version; k < kSchemaVersion; ++k) {
        s.script(kMigrations[k]);
        s.exec("INSERT INTO rollres_schema (version) VALUES ($1)", {std::to_string(k + 1)});
      }
    });
  });
}

void PostgresStore::set_event_handler(std::function<void(const StoreEvent&)> handler) {
  std::lock_guard<std::mutex> lock(handler_mutex_);
  handler_ = std::move(handler);
}

void PostgresStore::emit(const StoreEvent& e) {
  std::lock_guard<std::mutex> lock(handler_mutex_);
  if (handler_) handler_(e);
}

void PostgresStore::attach(const std::string& owner) {
  owner_ = owner;
  replica_ = owner.substr(0, owner.rfind('/'));
  if (!listener_.joinable()) listener_ = std::thread([this] { listen_loop(); });
  // This replica's name may hold leases from an earlier life (a SIGKILL, a crash): void
  // them now rather than waiting for them to expire, but only if no live process uses the
  // name (the listener holds an advisory lock on it; see listen_loop).
  with_session(true, [&](Session& s) {
    s.exec("INSERT INTO replicas (name, seen_at) VALUES ($1, " + std::string(kNow) +
               ") ON CONFLICT (name) DO UPDATE SET seen_at = EXCLUDED.seen_at",
           {replica_});
  });
}

void PostgresStore::listen_loop() {
  PGconn* c = nullptr;
  bool voided = false;
  auto backoff = std::chrono::milliseconds(100);
  while (!stop_.load()) {
    if (!c) {
      try {
        c = connect();
      } catch (const StoreUnavailable&) {
        std::this_thread::sleep_for(backoff);
        backoff = std::min(backoff * 2, std::chrono::milliseconds(2000));
        continue;
      }
      backoff = std::chrono::milliseconds(100);
      bool ok = true;
      for (const char* sql : {"LISTEN rollres_work", "LISTEN rollres_stop"}) {
        PGresult* r = PQexec(c, sql);
        ok = ok && PQresultStatus(r) == PGRES_COMMAND_OK;
        PQclear(r);
      }
      // The replica's name lock: held while this process lives (the session ends with it).
      // The first time, wait up to 3 s for a killed predecessor's session to end; having
      // the lock, void that predecessor's leases. After a reconnection, try once.
      const std::string lock_sql = "SELECT pg_try_advisory_lock(hashtextextended('rollres-replica:' || $1, 0))";
      const char* name = replica_.c_str();
      bool locked = false;
      for (int attempt = 0; ok && !locked && attempt < (voided ? 1 : 30) && !stop_.load(); ++attempt) {
        if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
        PGresult* r = PQexecParams(c, lock_sql.c_str(), 1, nullptr, &name, nullptr, nullptr, 0);
        ok = PQresultStatus(r) == PGRES_TUPLES_OK;
        locked = ok && PQgetvalue(r, 0, 0)[0] == 't';
        PQclear(r);
      }
      if (ok && !voided) {
        if (locked) {
          const std::string sql =
              "UPDATE shards SET lease_expires = 0 WHERE lease_owner LIKE $1 || '/%' AND lease_owner <> $2";
          const char* params[] = {replica_.c_str(), owner_.c_str()};
          PGresult* r = PQexecParams(c, sql.c_str(), 2, nullptr, params, nullptr, nullptr, 0);
          ok = PQresultStatus(r) == PGRES_COMMAND_OK;
          PQclear(r);
        } else {
          log_note("rollres: another live process uses the replica name '" + replica_ +
                   "' (--replica-id); leases from an earlier life of this name are left to expire");
        }
        voided = ok;
      }
      if (!ok) {
        PQfinish(c);
        c = nullptr;
        continue;
      }
      emit({StoreEvent::work, ""});  // events may have been missed while disconnected
    }
    pollfd p{PQsocket(c), POLLIN, 0};
    ::poll(&p, 1, 250);
    if (PQconsumeInput(c) == 0) {
      PQfinish(c);
      c = nullptr;
      continue;
    }
    while (PGnotify* n = PQnotifies(c)) {
      const std::string channel = n->relname, payload = n->extra ? n->extra : "";
      PQfreemem(n);
      emit({channel == "rollres_stop" ? StoreEvent::stop : StoreEvent::work, payload});
    }
  }
  if (c) PQfinish(c);
}

std::pair<JobRecord, bool> PostgresStore::insert_job(JobRecord j) {
  return with_session(true, [&](Session& s) {
    std::pair<JobRecord, bool> out;
    s.transaction([&] {
      const Result r = s.exec(
          "INSERT INTO jobs (id, analysis, request, request_sha256, shards, state, created_at, idempotency_key, "
          "work_unit, work_total) VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10::bigint) "
          "ON CONFLICT (idempotency_key) DO NOTHING RETURNING seq",
          {j.id, j.analysis, j.request, j.request_sha256, std::to_string(j.shards), j.state, j.created_at,
           opt(j.idempotency_key), opt(j.work_unit),
           j.work_total ? Param(std::to_string(*j.work_total)) : Param()});
      if (r.rows() == 0) {
        const Result prior = s.exec(select_jobs("WHERE idempotency_key = $1"), {j.idempotency_key});
        if (prior.rows() == 0) throw PgFailure("the idempotency key's job went while inserting", true);
        out = {read_job(prior, 0), true};
        return;
      }
      j.seq = r.integer(0, 0);
      s.exec("INSERT INTO shards (job_id, idx) SELECT $1, generate_series(0, $2::integer - 1)",
             {j.id, std::to_string(j.shards)});
      s.exec("SELECT pg_notify('rollres_work', $1)", {j.id});
      out = {j, false};
    });
    return out;
  });
}

std::optional<JobRecord> PostgresStore::job(const std::string& id) {
  return with_session(false, [&](Session& s) -> std::optional<JobRecord> {
    const Result r = s.exec(select_jobs("WHERE id = $1"), {id});
    if (r.rows() == 0) return std::nullopt;
    return read_job(r, 0);
  });
}

std::optional<JobRecord> PostgresStore::job_by_idempotency_key(const std::string& key) {
  return with_session(false, [&](Session& s) -> std::optional<JobRecord> {
    const Result r = s.exec(select_jobs("WHERE idempotency_key = $1"), {key});
    if (r.rows() == 0) return std::nullopt;
    return read_job(r, 0);
  });
}

std::vector<JobRecord> PostgresStore::list_jobs(std::size_t limit, std::int64_t before) {
  return with_session(false, [&](Session& s) {
    return read_jobs(s.exec(select_jobs("WHERE ($1::bigint = 0 OR seq < $1::bigint) ORDER BY seq DESC LIMIT $2", false),
                            {std::to_string(before), std::to_string(limit)}));
  });
}

std::size_t PostgresStore::queued_jobs() {
  return with_session(false, [&](Session& s) {
    return static_cast<std::size_t>(s.exec("SELECT COUNT(*) FROM jobs WHERE state = 'queued'").integer(0, 0));
  });
}

bool PostgresStore::request_stop(const std::string& id, const std::string& reason, const std::string& error) {
  return with_session(true, [&](Session& s) {
    const Result r = s.exec(
        "UPDATE jobs SET stop = $2, error = COALESCE($3, error) WHERE id = $1 AND stop IS NULL AND state IN "
        "('queued', 'running') RETURNING pg_notify('rollres_stop', id)",
        {id, reason, opt(error)});
    return r.rows() == 1;
  });
}

std::optional<ShardClaim> PostgresStore::claim_shard(const std::string& replica, const StoreTuning& tuning) {
  // The common case in one statement (one round trip): pick the next open shard, lease it and
  // mark its job running. A reclaimed shard at the interruption limit is left to the
  // transaction below, which fails its job and picks again.
  std::optional<ShardClaim> fast;
  const bool at_limit = with_session(true, [&](Session& s) {
    const std::string one = "CASE WHEN p.reclaimed THEN 1 ELSE 0 END";
    const Result r = s.exec(
        "WITH pick AS (SELECT s.job_id, s.idx, s.lease_owner IS NOT NULL AS reclaimed, s.interruptions FROM shards s "
        "JOIN jobs j ON j.id = s.job_id WHERE j.state IN ('queued', 'running') AND j.stop IS NULL "
        "AND s.result IS NULL AND (s.lease_owner IS NULL OR s.lease_expires < " + std::string(kNow) +
            ") ORDER BY j.seq, s.idx LIMIT 1 FOR UPDATE OF s SKIP LOCKED), "
        "claimed AS (UPDATE shards s SET lease_owner = $1, lease_token = s.lease_token + 1, lease_expires = " + kNow +
            " + $2::float8, interruptions = p.interruptions + " + one + " FROM pick p WHERE s.job_id = p.job_id AND "
        "s.idx = p.idx AND NOT (p.reclaimed AND $3::integer > 0 AND p.interruptions + 1 >= $3::integer) "
        "RETURNING s.job_id, s.lease_token), "
        "job AS (UPDATE jobs SET state = 'running', started_at = COALESCE(started_at, $4), interruptions = "
        "interruptions + (SELECT " + one + " FROM pick p), run_tick_at = CASE WHEN run_tick_at IS NULL OR " + kNow +
            " - run_tick_at > " + std::to_string(kRunGapMax_s) + " OR " + kNow + " < run_tick_at THEN " + kNow +
            " ELSE run_tick_at END WHERE id IN (SELECT job_id FROM claimed) RETURNING " + job_columns() + ") "
        "SELECT job.*, claimed.lease_token, pick.idx, pick.reclaimed FROM pick LEFT JOIN claimed ON true "
        "LEFT JOIN job ON true",
        {replica, std::to_string(tuning.lease_s), std::to_string(tuning.max_interruptions), utc_now()});
    if (r.rows() == 0) return false;
    const int extra = r.columns() - 3;  // the job's columns come first
    if (r.null(0, extra)) return true;
    ShardClaim c;
    c.job = read_job(r, 0);
    c.lease = {c.job.id, static_cast<std::size_t>(r.integer(0, extra + 1)), r.integer(0, extra)};
    c.reclaimed = r.boolean(0, extra + 2);
    fast = std::move(c);
    return false;
  });
  if (!at_limit) return fast;
  return with_session(true, [&](Session& s) {
    std::optional<ShardClaim> out;
    s.transaction([&] {
      for (;;) {
        const Result pick = s.exec(
            "SELECT s.job_id, s.idx, s.lease_owner IS NOT NULL, s.interruptions FROM shards s "
            "JOIN jobs j ON j.id = s.job_id WHERE j.state IN ('queued', 'running') AND j.stop IS NULL "
            "AND s.result IS NULL AND (s.lease_owner IS NULL OR s.lease_expires < " +
            std::string(kNow) + ") ORDER BY j.seq, s.idx LIMIT 1 FOR UPDATE OF s SKIP LOCKED");
        if (pick.rows() == 0) return;
        const std::string job_id = pick.text(0, 0), idx = pick.text(0, 1);
        const bool reclaimed = pick.boolean(0, 2);
        const long long lost = pick.integer(0, 3) + (reclaimed ? 1 : 0);
        if (reclaimed && tuning.max_interruptions > 0 && lost >= tuning.max_interruptions) {
          // This shard's runs died with their process too often: it is the suspect.
          s.exec("UPDATE shards SET lease_owner = NULL, lease_expires = NULL, interruptions = $3 "
                 "WHERE job_id = $1 AND idx = $2",
                 {job_id, idx, std::to_string(lost)});
          s.exec("UPDATE jobs SET interruptions = interruptions + 1, stop = 'interrupted', error = $2 "
                 "WHERE id = $1 AND stop IS NULL RETURNING pg_notify('rollres_stop', id)",
                 {job_id, interrupted_problem(job_id, static_cast<std::size_t>(std::stoul(idx)), static_cast<long>(lost))});
          continue;
        }
        const Result t = s.exec("UPDATE shards SET lease_owner = $3, lease_token = lease_token + 1, lease_expires = " +
                                    std::string(kNow) + " + $4::float8, interruptions = $5 "
                                    "WHERE job_id = $1 AND idx = $2 RETURNING lease_token",
                                {job_id, idx, replica, std::to_string(tuning.lease_s), std::to_string(lost)});
        const Result j = s.exec(
            "UPDATE jobs SET state = 'running', started_at = COALESCE(started_at, $2), interruptions = interruptions + "
            "$3::integer, run_tick_at = CASE WHEN run_tick_at IS NULL OR " + std::string(kNow) + " - run_tick_at > " +
                std::to_string(kRunGapMax_s) + " OR " + kNow + " < run_tick_at THEN " + kNow +
                " ELSE run_tick_at END WHERE id = $1 RETURNING " + job_columns(),
            {job_id, utc_now(), reclaimed ? "1" : "0"});
        ShardClaim c;
        c.job = read_job(j, 0);
        c.lease = {job_id, static_cast<std::size_t>(std::stoul(idx)), t.integer(0, 0)};
        c.reclaimed = reclaimed;
        out = std::move(c);
        return;
      }
    });
    return out;
  });
}

std::vector<LeaseStatus> PostgresStore::renew(const std::string& replica, const std::vector<Lease>& leases,
                                              const StoreTuning& tuning) {
  if (leases.empty()) return {};
  std::string ids, idxs, tokens;
  for (const Lease& l : leases) {
    ids += (ids.empty() ? "" : ",") + l.job_id;  // 32 hex digits: no separator inside
    idxs += (idxs.empty() ? "" : ",") + std::to_string(l.index);
    tokens += (tokens.empty() ? "" : ",") + std::to_string(l.token);
  }
  return with_session(true, [&](Session& s) {
    const Result r = s.exec(
        "WITH wanted AS (SELECT * FROM unnest(string_to_array($3, ','), string_to_array($4, ',')::integer[], "
        "string_to_array($5, ',')::bigint[]) AS w(job_id, idx, token)), "
        "mine AS (UPDATE shards s SET lease_expires = " + std::string(kNow) + " + $2::float8 FROM wanted w "
        "WHERE s.job_id = w.job_id AND s.idx = w.idx AND s.lease_token = w.token AND s.lease_owner = $1 "
        "AND s.result IS NULL RETURNING s.job_id, s.idx, s.lease_token), "
        "ticked AS (UPDATE jobs j SET " + advance_run() + " WHERE j.id IN (SELECT job_id FROM mine) "
        "RETURNING j.id, j.run_s, j.stop) "
        "SELECT m.job_id, m.idx, m.lease_token, t.run_s, t.stop FROM mine m JOIN ticked t ON t.id = m.job_id",
        {replica, std::to_string(tuning.lease_s), ids, idxs, tokens});
    std::vector<LeaseStatus> out;
    for (const Lease& l : leases) {
      LeaseStatus st{l, false, "", 0.0};
      for (int i = 0; i < r.rows(); ++i)
        if (r.text(i, 0) == l.job_id && static_cast<std::size_t>(r.integer(i, 1)) == l.index &&
            r.integer(i, 2) == l.token) {
          st.held = true;
          st.run_s = r.real(i, 3);
          st.stop = r.text(i, 4);
        }
      if (!st.held) {
        // Not renewed: taken over, or its job stopped and finished. Say which stop, if any.
        const Result j = s.exec("SELECT stop FROM jobs WHERE id = $1", {l.job_id});
        if (j.rows() == 1) st.stop = j.text(0, 0);
      }
      out.push_back(std::move(st));
    }
    return out;
  });
}

PutResult PostgresStore::put_shard(const std::string& replica, const Lease& l, const std::string& result,
                                   std::int64_t work) {
  return with_session(true, [&](Session& s) {
    const Result r = s.exec(
        "WITH w AS (UPDATE shards SET result = $4, result_sha256 = $5, lease_owner = NULL, lease_expires = NULL, "
        "work = $7::bigint WHERE job_id = $1 AND idx = $2 AND lease_token = $3 AND lease_owner = $6 AND result IS NULL "
        "RETURNING job_id) "
        "UPDATE jobs SET done = done + 1, work_done = work_done + $7::bigint, " + advance_run() +
            " WHERE id IN (SELECT job_id FROM w) RETURNING done >= shards",
        {l.job_id, std::to_string(l.index), std::to_string(l.token), result, api::sha256_hex(result), replica,
         std::to_string(work)});
    PutResult p;
    p.written = r.rows() == 1;
    p.complete = p.written && r.boolean(0, 0);
    return p;
  });
}

void PostgresStore::release(const std::string& replica, const Lease& l) {
  with_session(true, [&](Session& s) {
    s.exec("WITH r AS (UPDATE shards SET lease_owner = NULL, lease_expires = NULL WHERE job_id = $1 AND idx = $2 AND "
           "lease_token = $3 AND lease_owner = $4 RETURNING job_id), "
           "t AS (UPDATE jobs SET " + advance_run() + " WHERE id IN (SELECT job_id FROM r) RETURNING id) "
           "SELECT pg_notify('rollres_work', id) FROM t",
           {l.job_id, std::to_string(l.index), std::to_string(l.token), replica});
  });
}

std::vector<std::pair<std::size_t, std::string>> PostgresStore::shards(const std::string& id, std::size_t first,
                                                                       std::size_t count) {
  return with_session(false, [&](Session& s) {
    std::vector<std::pair<std::size_t, std::string>> out;
    const Result r = s.exec(
        "SELECT idx, result, result_sha256 FROM shards WHERE job_id = $1 AND result IS NOT NULL AND idx >= $2::bigint "
        "ORDER BY idx LIMIT $3::bigint",
        {id, std::to_string(sql_integer(first)), std::to_string(sql_integer(count))});
    for (int i = 0; i < r.rows(); ++i) {
      std::string text = r.text(i, 1);
      if (verified_shard(id, r.integer(i, 0), text, r.text(i, 2))) {
        out.emplace_back(static_cast<std::size_t>(r.integer(i, 0)), std::move(text));
        continue;
      }
      s.transaction([&] {
        // Computed again: the shard goes back to open, and its work off the job's.
        const Result u = s.exec(
            "WITH old AS (SELECT work FROM shards WHERE job_id = $1 AND idx = $2 AND result IS NOT NULL FOR UPDATE) "
            "UPDATE shards SET result = NULL, result_sha256 = NULL, work = 0 FROM old "
            "WHERE job_id = $1 AND idx = $2 AND result IS NOT NULL RETURNING old.work",
            {id, r.text(i, 0)});
        if (u.rows() == 1)
          s.exec("UPDATE jobs SET done = done - 1, work_done = GREATEST(0, work_done - $2::bigint) WHERE id = $1 AND done > 0",
                 {id, u.text(0, 0)});
      });
    }
    return out;
  });
}

std::vector<JobRecord> PostgresStore::settle_candidates(const std::string& id) {
  return with_session(false, [&](Session& s) {
    return read_jobs(s.exec(
        select_jobs("WHERE state IN ('queued', 'running') AND ($1 = '' OR id = $1) AND (done >= shards OR "
                    "(stop IS NOT NULL AND NOT EXISTS (SELECT 1 FROM shards s WHERE s.job_id = j.id AND "
                    "s.result IS NULL AND s.lease_owner IS NOT NULL AND s.lease_expires >= " +
                    std::string(kNow) + "))) ORDER BY seq"),
        {id}));
  });
}

bool PostgresStore::finish(const std::string& id, const std::string& state, const std::string& result,
                           const std::string& error, bool partial, bool keep_shards) {
  return with_session(true, [&](Session& s) {
    bool done = false;
    s.transaction([&] {
      const Result r = s.exec(
          "UPDATE jobs SET state = $2, result = $3, result_sha256 = $4, error = $5, partial = $6, finished_at = $7, " +
              advance_run() + " WHERE id = $1 AND state IN ('queued', 'running')",
          {id, state, opt(result), result.empty() ? Param() : Param(api::sha256_hex(result)), opt(error),
           partial ? "true" : "false", utc_now()});
      done = r.affected() == 1;
      // A stored result holds the finished shards: their rows are no longer needed.
      if (done && !result.empty() && !keep_shards) s.exec("DELETE FROM shards WHERE job_id = $1", {id});
    });
    return done;
  });
}

std::optional<std::string> PostgresStore::result(const std::string& id) {
  auto row = with_session(false, [&](Session& s) -> std::optional<std::pair<std::string, std::string>> {
    const Result r = s.exec("SELECT result, result_sha256 FROM jobs WHERE id = $1 AND result IS NOT NULL", {id});
    if (r.rows() == 0) return std::nullopt;
    return std::make_pair(r.text(0, 0), r.text(0, 1));
  });
  if (!row) return std::nullopt;
  return verified_result(id, std::move(row->first), row->second);
}

std::size_t PostgresStore::purge_finished_before(const std::string& cutoff) {
  return with_session(true, [&](Session& s) {
    std::size_t purged = 0;
    s.transaction([&] {
      // One replica at a time; the others skip this round.
      if (!s.exec("SELECT pg_try_advisory_xact_lock(" + std::to_string(kPurgeLock) + ")").boolean(0, 0)) return;
      purged = static_cast<std::size_t>(
          s.exec("DELETE FROM jobs WHERE state IN ('succeeded', 'failed', 'cancelled') AND finished_at IS NOT NULL AND "
                 "finished_at < $1",
                 {cutoff})
              .affected());
    });
    return purged;
  });
}

void PostgresStore::probe() {
  with_session(true, [&](Session& s) {
    s.exec("INSERT INTO replicas (name, seen_at) VALUES ($1, " + std::string(kNow) +
               ") ON CONFLICT (name) DO UPDATE SET seen_at = EXCLUDED.seen_at",
           {replica_.empty() ? std::string("(unattached)") : replica_});
  });
}

}  // namespace rollres::server
