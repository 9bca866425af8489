#include "server/store_sqlite.hpp"

#include <sqlite3.h>

#include <chrono>
#include <limits>
#include <filesystem>
#include <iostream>

#include "api/sha256.hpp"

namespace rollres::server {
namespace {

// 1: the first store. 2: jobs.run_s, jobs.interruptions and jobs.checkpointed. 3: one row
// per shard with its lease (owner, token) and interruption count, results checked by
// SHA-256, jobs.stop and jobs.run_tick_at (shard_results and checkpointed retire).
// 4: work progress (jobs.work_unit, work_total, work_done; shards.work).
constexpr int kSchemaVersion = 4;

const char* kSchema = R"sql(
CREATE TABLE jobs (
  seq INTEGER PRIMARY KEY AUTOINCREMENT,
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
  partial INTEGER NOT NULL DEFAULT 0,
  idempotency_key TEXT UNIQUE,
  run_s REAL NOT NULL DEFAULT 0,
  interruptions INTEGER NOT NULL DEFAULT 0,
  stop TEXT,
  run_tick_at REAL,
  result_sha256 TEXT
);
CREATE INDEX jobs_state ON jobs(state);
)sql";

// Shared by the fresh schema and the migration from 2.
const char* kShardsTable = R"sql(
CREATE TABLE shards (
  job_id TEXT NOT NULL,
  idx INTEGER NOT NULL,
  result TEXT,
  result_sha256 TEXT,
  lease_owner TEXT,
  lease_token INTEGER NOT NULL DEFAULT 0,
  interruptions INTEGER NOT NULL DEFAULT 0,
  PRIMARY KEY (job_id, idx)
) WITHOUT ROWID;
CREATE INDEX shards_open ON shards(job_id, idx) WHERE result IS NULL;
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value) WITHOUT ROWID;
)sql";

const char* kMigrate1To2 = R"sql(
ALTER TABLE jobs ADD COLUMN run_s REAL NOT NULL DEFAULT 0;
ALTER TABLE jobs ADD COLUMN interruptions INTEGER NOT NULL DEFAULT 0;
ALTER TABLE jobs ADD COLUMN checkpointed INTEGER NOT NULL DEFAULT 0;
)sql";

// Version 2 kept only finished shards (shard_results) and marked a clean stop on the job
// (checkpointed). A running job without the mark was interrupted: its lowest open shard
// was in flight, so it gets a dead holder ('') whose reclaim counts the interruption.
const char* kMigrate2To3 = R"sql(
ALTER TABLE jobs ADD COLUMN stop TEXT;
ALTER TABLE jobs ADD COLUMN run_tick_at REAL;
ALTER TABLE jobs ADD COLUMN result_sha256 TEXT;
WITH RECURSIVE n(i) AS (
  SELECT 0 UNION ALL
  SELECT i + 1 FROM n WHERE i + 1 < (SELECT COALESCE(MAX(shards), 0) FROM jobs WHERE state IN ('queued', 'running')))
INSERT INTO shards (job_id, idx, result)
  SELECT j.id, n.i, r.result FROM jobs j JOIN n ON n.i < j.shards
  LEFT JOIN shard_results r ON r.job_id = j.id AND r.idx = n.i
  WHERE j.state IN ('queued', 'running');
UPDATE shards SET lease_owner = '' WHERE (job_id, idx) IN (
  SELECT s.job_id, MIN(s.idx) FROM shards s JOIN jobs j ON j.id = s.job_id
  WHERE j.state = 'running' AND j.checkpointed = 0 AND s.result IS NULL GROUP BY s.job_id);
UPDATE jobs SET done = (SELECT COUNT(*) FROM shards s WHERE s.job_id = jobs.id AND s.result IS NOT NULL)
  WHERE state IN ('queued', 'running');
DROP TABLE shard_results;
)sql";

// Applied to every store below version 4, a fresh one included (after the version-3 schema).
const char* kMigrate3To4 = R"sql(
ALTER TABLE jobs ADD COLUMN work_unit TEXT;
ALTER TABLE jobs ADD COLUMN work_total INTEGER;
ALTER TABLE jobs ADD COLUMN work_done INTEGER NOT NULL DEFAULT 0;
ALTER TABLE shards ADD COLUMN work INTEGER NOT NULL DEFAULT 0;
)sql";

bool transient(int rc) {
  switch (rc & 0xff) {
    case SQLITE_FULL:
    case SQLITE_IOERR:
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
    case SQLITE_CANTOPEN:
    case SQLITE_READONLY:
    case SQLITE_PROTOCOL:
    case SQLITE_NOMEM:
      return true;
    default:
      return false;
  }
}

// A failed SQLite call: the error the store interface promises.
class SqliteFailure : public std::runtime_error {
 public:
  SqliteFailure(int rc, const std::string& what) : std::runtime_error(what), rc_(rc) {}
  int rc() const { return rc_; }

 private:
  int rc_;
};

// One prepared statement; finalized on scope exit.
class Stmt {
 public:
  Stmt(sqlite3* db, const std::string& sql) : db_(db) {
    const int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr);
    if (rc != SQLITE_OK) throw SqliteFailure(rc, sqlite3_errmsg(db));
  }
  ~Stmt() { sqlite3_finalize(s_); }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;

  Stmt& bind(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Stmt& bind_or_null(int i, const std::string& v) {
    if (v.empty()) sqlite3_bind_null(s_, i);
    else bind(i, v);
    return *this;
  }
  Stmt& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Stmt& bind(int i, double v) {
    sqlite3_bind_double(s_, i, v);
    return *this;
  }
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw SqliteFailure(rc, sqlite3_errmsg(db_));
  }
  bool null(int col) const { return sqlite3_column_type(s_, col) == SQLITE_NULL; }
  std::string text(int col) const {
    const unsigned char* t = sqlite3_column_text(s_, col);
    return t ? std::string(reinterpret_cast<const char*>(t), static_cast<std::size_t>(sqlite3_column_bytes(s_, col)))
             : std::string();
  }
  std::int64_t integer(int col) const { return sqlite3_column_int64(s_, col); }
  double real(int col) const { return sqlite3_column_double(s_, col); }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};

// Seconds since the epoch: the clock of run_tick_at (one process uses the file).
double now_s() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

// The job columns read_job() reads, in its order; a listing selects no request (Store::list_jobs).
std::string job_columns(bool with_request) {
  return std::string("seq, id, analysis, ") + (with_request ? "request" : "'' AS request") +
         ", request_sha256, shards, state, done, created_at, started_at, finished_at, error, "
         "partial, idempotency_key, run_s, interruptions, stop, run_tick_at, work_unit, work_total, work_done";
}

// run_s is live: a running job adds the time since its last tick, when that is recent.
JobRecord read_job(const Stmt& s, double now) {
  JobRecord j;
  j.seq = s.integer(0);
  j.id = s.text(1);
  j.analysis = s.text(2);
  j.request = s.text(3);
  j.request_sha256 = s.text(4);
  j.shards = static_cast<std::size_t>(s.integer(5));
  j.state = s.text(6);
  j.done = static_cast<std::size_t>(s.integer(7));
  j.created_at = s.text(8);
  j.started_at = s.text(9);
  j.finished_at = s.text(10);
  j.error = s.text(11);
  j.partial = s.integer(12) != 0;
  j.idempotency_key = s.text(13);
  j.run_s = s.real(14);
  j.interruptions = static_cast<int>(s.integer(15));
  j.stop = s.text(16);
  if (j.state == "running" && !s.null(17)) {
    const double gap = now - s.real(17);
    if (gap >= 0 && gap <= kRunGapMax_s) j.run_s += gap;
  }
  j.work_unit = s.text(18);
  if (!s.null(19)) j.work_total = s.integer(19);
  j.work_done = s.integer(20);
  return j;
}

std::string select_jobs(const std::string& where, bool with_request = true) {
  return "SELECT " + job_columns(with_request) + " FROM jobs " + where;
}

// The run-time tick of a job as SQL: ?N is now (seconds since the epoch).
std::string advance_run(int now_param) {
  const std::string n = "?" + std::to_string(now_param);
  return "run_s = run_s + CASE WHEN run_tick_at IS NOT NULL AND " + n + " - run_tick_at BETWEEN 0 AND " +
         std::to_string(kRunGapMax_s) + " THEN " + n + " - run_tick_at ELSE 0 END, run_tick_at = " + n;
}

}  // namespace

SqliteStore::SqliteStore(const std::string& path, bool init_store) : path_(path) {
  namespace fs = std::filesystem;
  const std::string refuse =
      " Refusing to start with an empty store: move the file (with its -wal and -shm files) away to start afresh, "
      "or restore a backup.";
  std::error_code ec;
  const bool existed = fs::exists(path_, ec);
  if (existed && !fs::is_regular_file(path_, ec))
    throw StoreError("the job store " + path_ + " is not a regular file." + refuse);
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError("cannot open the job store " + path_ + ": " + why + ".");
  }
  std::string no_schema;  // set: the refusal is this sentence alone
  try {
    sqlite3_busy_timeout(db_, 5000);
    // quick_check reads every page: a file that is not SQLite fails here ("file is not a
    // database"), a damaged one returns rows other than "ok".
    {
      Stmt check(db_, "PRAGMA quick_check");
      std::string report;
      while (check.step()) {
        const std::string row = check.text(0);
        if (row != "ok") report += (report.empty() ? "" : "; ") + row;
      }
      if (!report.empty()) throw StoreError("integrity check failed: " + report.substr(0, 500));
    }
    std::int64_t tables = 0;
    {
      Stmt t(db_, "SELECT COUNT(*) FROM sqlite_master");
      if (t.step()) tables = t.integer(0);
    }
    if (existed && tables == 0 && !init_store) {
      no_schema = "the job store " + path_ + " exists but holds no schema (" + std::to_string(fs::file_size(path_, ec)) +
                  " bytes): it may be a store that lost its data. Refusing to start with an empty store: restore a "
                  "backup, or start once with --init-store to make it a new, empty store.";
      throw StoreError(no_schema);
    }
    {
      Stmt mode(db_, "PRAGMA journal_mode=WAL");
      if (!mode.step() || mode.text(0) != "wal") throw StoreError("cannot switch the store to WAL mode");
    }
    exec("PRAGMA synchronous=FULL");
    migrate(init_store);
  } catch (const StoreError& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    if (!no_schema.empty()) throw;
    throw StoreError("the job store " + path_ + " is unreadable or corrupt: " + e.what() + "." + refuse);
  } catch (const SqliteFailure& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError("the job store " + path_ + " is unreadable or corrupt: " + e.what() + "." + refuse);
  }
}

SqliteStore::~SqliteStore() {
  if (db_) sqlite3_close(db_);
}

void SqliteStore::migrate(bool) {
  std::int64_t version = 0;
  {
    Stmt v(db_, "PRAGMA user_version");
    if (v.step()) version = v.integer(0);
  }
  if (version > kSchemaVersion)
    throw StoreError("the store has schema version " + std::to_string(version) + ", newer than this rollres (" +
                     std::to_string(kSchemaVersion) + ")");
  if (version == kSchemaVersion) return;
  transaction([&] {
    if (version == 0) {
      exec(kSchema);
      exec(kShardsTable);
    }
    if (version == 1) exec(kMigrate1To2);
    if (version == 1 || version == 2) {
      exec(kShardsTable);
      exec(kMigrate2To3);
      // Checksums for what earlier versions stored without one.
      for (const char* table : {"jobs", "shards"}) {
        const bool jobs = std::string(table) == "jobs";
        std::vector<std::pair<std::string, std::string>> rows;  // key, sha
        {
          Stmt s(db_, jobs ? "SELECT id, result FROM jobs WHERE result IS NOT NULL"
                           : "SELECT job_id || '/' || idx, result FROM shards WHERE result IS NOT NULL");
          while (s.step()) rows.emplace_back(s.text(0), api::sha256_hex(s.text(1)));
        }
        for (const auto& [key, sha] : rows) {
          Stmt u(db_, jobs ? "UPDATE jobs SET result_sha256 = ?2 WHERE id = ?1"
                           : "UPDATE shards SET result_sha256 = ?2 WHERE job_id || '/' || idx = ?1");
          u.bind(1, key).bind(2, sha);
          u.step();
        }
      }
    }
    exec(kMigrate3To4);
    exec(("PRAGMA user_version=" + std::to_string(kSchemaVersion)).c_str());
  });
}

void SqliteStore::exec(const char* sql) {
  char* msg = nullptr;
  const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &msg);
  if (rc != SQLITE_OK) {
    const std::string why = msg ? msg : sqlite3_errmsg(db_);
    sqlite3_free(msg);
    throw SqliteFailure(rc, why);
  }
}

template <class Body>
void SqliteStore::transaction(Body body) {
  exec("BEGIN IMMEDIATE");
  try {
    body();
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

template <class Body>
auto SqliteStore::guarded(bool write, Body body) -> decltype(body()) {
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    if constexpr (std::is_void_v<decltype(body())>) {
      body();
      if (write) note(true);
    } else {
      auto out = body();
      if (write) note(true);
      return out;
    }
  } catch (const SqliteFailure& e) {
    if (transient(e.rc())) {
      note(false);
      throw StoreUnavailable("the job store " + path_ + ": " + e.what());
    }
    throw StoreError("the job store " + path_ + ": " + e.what());
  }
}

void SqliteStore::set_event_handler(std::function<void(const StoreEvent&)> handler) { handler_ = std::move(handler); }

void SqliteStore::emit(const StoreEvent& e) {
  if (handler_) handler_(e);
}

void SqliteStore::attach(const std::string& replica) {
  guarded(true, [&] {
    owner_ = replica;
    // Whoever held a lease before is gone (the data directory's lock makes this process
    // the store's only user): '' marks a dead holder, and its reclaim counts.
    Stmt s(db_, "UPDATE shards SET lease_owner = '' WHERE lease_owner IS NOT NULL AND lease_owner <> ?1");
    s.bind(1, replica);
    s.step();
  });
}

std::pair<JobRecord, bool> SqliteStore::insert_job(JobRecord j) {
  auto out = guarded(true, [&] {
    std::pair<JobRecord, bool> r;
    transaction([&] {
      if (!j.idempotency_key.empty()) {
        Stmt s(db_, select_jobs("WHERE idempotency_key = ?1"));
        s.bind(1, j.idempotency_key);
        if (s.step()) {
          r = {read_job(s, now_s()), true};
          return;
        }
      }
      {
        Stmt s(db_,
               "INSERT INTO jobs (id, analysis, request, request_sha256, shards, state, done, created_at, "
               "idempotency_key, work_unit, work_total) VALUES (?1, ?2, ?3, ?4, ?5, ?6, 0, ?7, ?8, ?9, ?10)");
        s.bind(1, j.id).bind(2, j.analysis).bind(3, j.request).bind(4, j.request_sha256);
        s.bind(5, static_cast<std::int64_t>(j.shards)).bind(6, j.state).bind(7, j.created_at);
        s.bind_or_null(8, j.idempotency_key).bind_or_null(9, j.work_unit);
        if (j.work_total) s.bind(10, *j.work_total);
        s.step();
      }
      j.seq = sqlite3_last_insert_rowid(db_);
      Stmt s(db_,
             "WITH RECURSIVE n(i) AS (SELECT 0 UNION ALL SELECT i + 1 FROM n WHERE i + 1 < ?2) "
             "INSERT INTO shards (job_id, idx) SELECT ?1, i FROM n");
      s.bind(1, j.id).bind(2, static_cast<std::int64_t>(j.shards));
      s.step();
      r = {j, false};
    });
    return r;
  });
  if (!out.second) emit({StoreEvent::work, out.first.id});
  return out;
}

std::optional<JobRecord> SqliteStore::job(const std::string& id) {
  return guarded(false, [&]() -> std::optional<JobRecord> {
    Stmt s(db_, select_jobs("WHERE id = ?1"));
    s.bind(1, id);
    if (!s.step()) return std::nullopt;
    return read_job(s, now_s());
  });
}

std::optional<JobRecord> SqliteStore::job_by_idempotency_key(const std::string& key) {
  return guarded(false, [&]() -> std::optional<JobRecord> {
    Stmt s(db_, select_jobs("WHERE idempotency_key = ?1"));
    s.bind(1, key);
    if (!s.step()) return std::nullopt;
    return read_job(s, now_s());
  });
}

std::vector<JobRecord> SqliteStore::list_jobs(std::size_t limit, std::int64_t before) {
  return guarded(false, [&] {
    Stmt s(db_, select_jobs("WHERE (?1 = 0 OR seq < ?1) ORDER BY seq DESC LIMIT ?2", false));
    s.bind(1, before).bind(2, static_cast<std::int64_t>(limit));
    std::vector<JobRecord> out;
    const double now = now_s();
    while (s.step()) out.push_back(read_job(s, now));
    return out;
  });
}

std::size_t SqliteStore::queued_jobs() {
  return guarded(false, [&] {
    Stmt s(db_, "SELECT COUNT(*) FROM jobs WHERE state = 'queued'");
    return s.step() ? static_cast<std::size_t>(s.integer(0)) : std::size_t{0};
  });
}

bool SqliteStore::request_stop(const std::string& id, const std::string& reason, const std::string& error) {
  const bool set = guarded(true, [&] {
    Stmt s(db_,
           "UPDATE jobs SET stop = ?2, error = COALESCE(?3, error) "
           "WHERE id = ?1 AND stop IS NULL AND state IN ('queued', 'running')");
    s.bind(1, id).bind(2, reason).bind_or_null(3, error);
    s.step();
    return sqlite3_changes(db_) == 1;
  });
  if (set) emit({StoreEvent::stop, id});
  return set;
}

std::optional<ShardClaim> SqliteStore::claim_shard(const std::string& replica, const StoreTuning& tuning) {
  std::vector<std::string> stopped;
  auto claim = guarded(true, [&] {
    std::optional<ShardClaim> out;
    transaction([&] {
      for (;;) {
        Stmt pick(db_,
                  "SELECT s.job_id, s.idx, s.lease_owner IS NOT NULL, s.interruptions FROM jobs j "
                  "JOIN shards s ON s.job_id = j.id "
                  "WHERE j.state IN ('queued', 'running') AND j.stop IS NULL AND s.result IS NULL "
                  "AND (s.lease_owner IS NULL OR s.lease_owner <> ?1) ORDER BY j.seq, s.idx LIMIT 1");
        pick.bind(1, replica);
        if (!pick.step()) return;
        const std::string job_id = pick.text(0);
        const std::int64_t idx = pick.integer(1);
        const bool reclaimed = pick.integer(2) != 0;
        const std::int64_t lost = pick.integer(3) + (reclaimed ? 1 : 0);
        const double now = now_s();
        if (reclaimed && tuning.max_interruptions > 0 && lost >= tuning.max_interruptions) {
          // This shard's runs died with their process too often: it is the suspect.
          Stmt s(db_, "UPDATE shards SET lease_owner = NULL, interruptions = ?3 WHERE job_id = ?1 AND idx = ?2");
          s.bind(1, job_id).bind(2, idx).bind(3, lost);
          s.step();
          Stmt j(db_,
                 "UPDATE jobs SET interruptions = interruptions + 1, stop = 'interrupted', error = ?2 "
                 "WHERE id = ?1 AND stop IS NULL");
          j.bind(1, job_id).bind(2, interrupted_problem(job_id, static_cast<std::size_t>(idx), static_cast<long>(lost)));
          j.step();
          stopped.push_back(job_id);
          continue;
        }
        {
          Stmt s(db_,
                 "UPDATE shards SET lease_owner = ?3, lease_token = lease_token + 1, interruptions = ?4 "
                 "WHERE job_id = ?1 AND idx = ?2");
          s.bind(1, job_id).bind(2, idx).bind(3, replica).bind(4, lost);
          s.step();
        }
        {
          Stmt j(db_,
                 "UPDATE jobs SET state = 'running', started_at = COALESCE(started_at, ?2), "
                 "interruptions = interruptions + ?3, run_tick_at = CASE WHEN run_tick_at IS NULL OR ?4 - run_tick_at > " +
                     std::to_string(kRunGapMax_s) + " OR ?4 < run_tick_at THEN ?4 ELSE run_tick_at END WHERE id = ?1");
          j.bind(1, job_id).bind(2, utc_now()).bind(3, std::int64_t{reclaimed ? 1 : 0}).bind(4, now);
          j.step();
        }
        ShardClaim c;
        {
          Stmt s(db_, select_jobs("WHERE id = ?1"));
          s.bind(1, job_id);
          s.step();
          c.job = read_job(s, now);
        }
        Stmt t(db_, "SELECT lease_token FROM shards WHERE job_id = ?1 AND idx = ?2");
        t.bind(1, job_id).bind(2, idx);
        t.step();
        c.lease = {job_id, static_cast<std::size_t>(idx), t.integer(0)};
        c.reclaimed = reclaimed;
        out = std::move(c);
        return;
      }
    });
    return out;
  });
  for (const auto& id : stopped) emit({StoreEvent::stop, id});
  return claim;
}

std::vector<LeaseStatus> SqliteStore::renew(const std::string& replica, const std::vector<Lease>& leases,
                                            const StoreTuning&) {
  if (leases.empty()) return {};
  return guarded(true, [&] {
    std::vector<LeaseStatus> out;
    transaction([&] {
      const double now = now_s();
      for (const Lease& l : leases) {
        LeaseStatus st{l, false, "", 0.0};
        {
          Stmt s(db_,
                 "SELECT s.lease_owner = ?3 AND s.lease_token = ?4 AND s.result IS NULL, j.stop FROM shards s "
                 "JOIN jobs j ON j.id = s.job_id WHERE s.job_id = ?1 AND s.idx = ?2");
          s.bind(1, l.job_id).bind(2, static_cast<std::int64_t>(l.index)).bind(3, replica).bind(4, l.token);
          if (s.step()) {
            st.held = s.integer(0) != 0;
            st.stop = s.text(1);
          }
        }
        out.push_back(std::move(st));
      }
      // One tick per job that runs here.
      for (std::size_t i = 0; i < out.size(); ++i) {
        bool first = true;
        for (std::size_t k = 0; k < i; ++k) first = first && out[k].lease.job_id != out[i].lease.job_id;
        if (!out[i].held || !first) continue;
        Stmt s(db_, "UPDATE jobs SET " + advance_run(2) + " WHERE id = ?1 RETURNING run_s");
        s.bind(1, out[i].lease.job_id).bind(2, now);
        if (s.step()) out[i].run_s = s.real(0);
        while (s.step()) {
        }
      }
      for (auto& st : out)
        for (const auto& o : out)
          if (o.lease.job_id == st.lease.job_id) st.run_s = std::max(st.run_s, o.run_s);
    });
    return out;
  });
}

PutResult SqliteStore::put_shard(const std::string& replica, const Lease& l, const std::string& result,
                                 std::int64_t work) {
  return guarded(true, [&] {
    PutResult r;
    transaction([&] {
      {
        Stmt s(db_,
               "UPDATE shards SET result = ?5, result_sha256 = ?6, lease_owner = NULL, work = ?7 "
               "WHERE job_id = ?1 AND idx = ?2 AND lease_token = ?3 AND lease_owner = ?4 AND result IS NULL");
        s.bind(1, l.job_id).bind(2, static_cast<std::int64_t>(l.index)).bind(3, l.token).bind(4, replica);
        s.bind(5, result).bind(6, api::sha256_hex(result)).bind(7, work);
        s.step();
        if (sqlite3_changes(db_) != 1) return;
      }
      r.written = true;
      Stmt s(db_, "UPDATE jobs SET done = done + 1, work_done = work_done + ?3, " + advance_run(2) +
                      " WHERE id = ?1 RETURNING done >= shards");
      s.bind(1, l.job_id).bind(2, now_s()).bind(3, work);
      if (s.step()) r.complete = s.integer(0) != 0;
      while (s.step()) {
      }
    });
    return r;
  });
}

void SqliteStore::release(const std::string& replica, const Lease& l) {
  guarded(true, [&] {
    Stmt s(db_,
           "UPDATE shards SET lease_owner = NULL WHERE job_id = ?1 AND idx = ?2 AND lease_token = ?3 AND lease_owner = ?4");
    s.bind(1, l.job_id).bind(2, static_cast<std::int64_t>(l.index)).bind(3, l.token).bind(4, replica);
    s.step();
    Stmt j(db_, "UPDATE jobs SET " + advance_run(2) + " WHERE id = ?1");
    j.bind(1, l.job_id).bind(2, now_s());
    j.step();
  });
  emit({StoreEvent::work, l.job_id});
}

std::vector<std::pair<std::size_t, std::string>> SqliteStore::shards(const std::string& id, std::size_t first,
                                                                     std::size_t count) {
  return guarded(false, [&] {
    std::vector<std::pair<std::size_t, std::string>> out;
    std::vector<std::int64_t> damaged;
    {
      Stmt s(db_,
             "SELECT idx, result, result_sha256 FROM shards WHERE job_id = ?1 AND result IS NOT NULL AND idx >= ?2 "
             "ORDER BY idx LIMIT ?3");
      s.bind(1, id).bind(2, sql_integer(first)).bind(3, sql_integer(count));
      while (s.step()) {
        std::string text = s.text(1);
        if (!verified_shard(id, s.integer(0), text, s.text(2))) {
          damaged.push_back(s.integer(0));
          continue;
        }
        out.emplace_back(static_cast<std::size_t>(s.integer(0)), std::move(text));
      }
    }
    for (const std::int64_t idx : damaged) {
      // Computed again: the shard goes back to open, and its work off the job's.
      std::int64_t work = 0;
      {
        Stmt w(db_, "SELECT work FROM shards WHERE job_id = ?1 AND idx = ?2");
        w.bind(1, id).bind(2, idx);
        if (w.step()) work = w.integer(0);
      }
      Stmt u(db_, "UPDATE shards SET result = NULL, result_sha256 = NULL, work = 0 WHERE job_id = ?1 AND idx = ?2");
      u.bind(1, id).bind(2, idx);
      u.step();
      Stmt j(db_, "UPDATE jobs SET done = done - 1, work_done = MAX(0, work_done - ?2) WHERE id = ?1 AND done > 0");
      j.bind(1, id).bind(2, work);
      j.step();
    }
    return out;
  });
}

std::vector<JobRecord> SqliteStore::settle_candidates(const std::string& id) {
  return guarded(false, [&] {
    Stmt s(db_, select_jobs("j WHERE state IN ('queued', 'running') AND (?2 = '' OR id = ?2) AND (done >= shards OR "
                            "(stop IS NOT NULL AND NOT EXISTS (SELECT 1 FROM shards s WHERE s.job_id = j.id AND "
                            "s.result IS NULL AND s.lease_owner = ?1))) ORDER BY seq"));
    s.bind(1, owner_).bind(2, id);
    std::vector<JobRecord> out;
    const double now = now_s();
    while (s.step()) out.push_back(read_job(s, now));
    return out;
  });
}

bool SqliteStore::finish(const std::string& id, const std::string& state, const std::string& result,
                         const std::string& error, bool partial, bool keep_shards) {
  return guarded(true, [&] {
    bool done = false;
    transaction([&] {
      {
        Stmt s(db_,
               "UPDATE jobs SET state = ?2, result = ?3, result_sha256 = ?4, error = ?5, partial = ?6, "
               "finished_at = ?7, " + advance_run(8) + " WHERE id = ?1 AND state IN ('queued', 'running')");
        s.bind(1, id).bind(2, state).bind_or_null(3, result).bind_or_null(4, result.empty() ? "" : api::sha256_hex(result));
        s.bind_or_null(5, error).bind(6, std::int64_t{partial ? 1 : 0}).bind(7, utc_now()).bind(8, now_s());
        s.step();
        done = sqlite3_changes(db_) == 1;
      }
      // A stored result holds the finished shards: their rows are no longer needed.
      if (done && !result.empty() && !keep_shards) {
        Stmt s(db_, "DELETE FROM shards WHERE job_id = ?1");
        s.bind(1, id);
        s.step();
      }
    });
    return done;
  });
}

std::optional<std::string> SqliteStore::result(const std::string& id) {
  auto row = guarded(false, [&]() -> std::optional<std::pair<std::string, std::string>> {
    Stmt s(db_, "SELECT result, result_sha256 FROM jobs WHERE id = ?1 AND result IS NOT NULL");
    s.bind(1, id);
    if (!s.step()) return std::nullopt;
    return std::make_pair(s.text(0), s.text(1));
  });
  if (!row) return std::nullopt;
  return verified_result(id, std::move(row->first), row->second);
}

std::size_t SqliteStore::purge_finished_before(const std::string& cutoff) {
  // A literal, not a std::string: the keeper thread may still run this while exit() destroys
  // statics (docs/architecture.md, "Threading model").
  static constexpr char kOld[] =
      "state IN ('succeeded', 'failed', 'cancelled') AND finished_at IS NOT NULL AND finished_at < ?1";
  return guarded(true, [&] {
    std::size_t purged = 0;
    transaction([&] {
      {
        Stmt s(db_, std::string("DELETE FROM shards WHERE job_id IN (SELECT id FROM jobs WHERE ") + kOld + ")");
        s.bind(1, cutoff);
        s.step();
      }
      Stmt s(db_, std::string("DELETE FROM jobs WHERE ") + kOld);
      s.bind(1, cutoff);
      s.step();
      purged = static_cast<std::size_t>(sqlite3_changes(db_));
    });
    return purged;
  });
}

void SqliteStore::probe() {
  guarded(true, [&] {
    Stmt s(db_, "INSERT OR REPLACE INTO meta (key, value) VALUES ('probe', ?1)");
    s.bind(1, utc_now());
    s.step();
  });
}

}  // namespace rollres::server
