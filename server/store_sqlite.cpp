#include "server/store_sqlite.hpp"

#include <sqlite3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>

namespace rollres::server {
namespace {

// 1: the first store. 2: jobs.run_s, jobs.interruptions and jobs.checkpointed (added to a
// version-1 store on open).
constexpr int kSchemaVersion = 2;

const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS jobs (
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
  checkpointed INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX IF NOT EXISTS jobs_state ON jobs(state);
CREATE TABLE IF NOT EXISTS shard_results (
  job_id TEXT NOT NULL,
  idx INTEGER NOT NULL,
  result TEXT NOT NULL,
  PRIMARY KEY (job_id, idx)
) WITHOUT ROWID;
)sql";

// One prepared statement; finalized on scope exit.
class Stmt {
 public:
  Stmt(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK)
      throw StoreError(sqlite3_errmsg(db));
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
    throw StoreError(sqlite3_errmsg(db_));
  }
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

constexpr const char* kJobColumns =
    "seq, id, analysis, request, request_sha256, shards, state, done, created_at, started_at, finished_at, error, "
    "partial, idempotency_key, run_s, interruptions, checkpointed";

JobRecord read_job(const Stmt& s) {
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
  j.checkpointed = s.integer(16) != 0;
  return j;
}

std::string select_jobs(const char* where) { return std::string("SELECT ") + kJobColumns + " FROM jobs " + where; }

}  // namespace

std::string utc_now() { return utc_from_now(0.0); }

std::string utc_from_now(double offset_s) {
  using namespace std::chrono;
  const auto now = time_point_cast<milliseconds>(system_clock::now()) + milliseconds(std::llround(offset_s * 1e3));
  const std::time_t t = system_clock::to_time_t(now);
  const long ms = static_cast<long>(duration_cast<milliseconds>(now.time_since_epoch()).count() % 1000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03ldZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return buf;
}

Store::Store(const std::string& data_dir) {
  namespace fs = std::filesystem;
  path_ = (fs::path(data_dir) / "rollres.db").string();
  const std::string refuse =
      " Refusing to start with an empty store: move the file (with its -wal and -shm files) away to start afresh, "
      "or restore a backup.";
  std::error_code ec;
  if (fs::exists(path_, ec) && !fs::is_regular_file(path_, ec))
    throw StoreError("the job store " + path_ + " is not a regular file." + refuse);
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError("cannot open the job store " + path_ + ": " + why + ".");
  }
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
    {
      Stmt mode(db_, "PRAGMA journal_mode=WAL");
      if (!mode.step() || mode.text(0) != "wal") throw StoreError("cannot switch the store to WAL mode");
    }
    exec("PRAGMA synchronous=FULL");
    std::int64_t version = 0;
    {
      Stmt v(db_, "PRAGMA user_version");
      if (v.step()) version = v.integer(0);
    }
    if (version > kSchemaVersion)
      throw StoreError("the store has schema version " + std::to_string(version) + ", newer than this rollres (" +
                       std::to_string(kSchemaVersion) + ")");
    if (version == 1) {
      exec("ALTER TABLE jobs ADD COLUMN run_s REAL NOT NULL DEFAULT 0");
      exec("ALTER TABLE jobs ADD COLUMN interruptions INTEGER NOT NULL DEFAULT 0");
      exec("ALTER TABLE jobs ADD COLUMN checkpointed INTEGER NOT NULL DEFAULT 0");
    }
    exec(kSchema);
    exec(("PRAGMA user_version=" + std::to_string(kSchemaVersion)).c_str());
  } catch (const StoreError& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError("the job store " + path_ + " is unreadable or corrupt: " + e.what() + "." + refuse);
  }
}

Store::~Store() {
  if (db_) sqlite3_close(db_);
}

void Store::exec(const char* sql) {
  char* msg = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &msg) != SQLITE_OK) {
    const std::string why = msg ? msg : sqlite3_errmsg(db_);
    sqlite3_free(msg);
    throw StoreError(why);
  }
}

template <class Body>
void Store::transaction(Body body) {
  exec("BEGIN IMMEDIATE");
  try {
    body();
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void Store::insert_job(JobRecord& j) {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt s(db_,
         "INSERT INTO jobs (id, analysis, request, request_sha256, shards, state, done, created_at, idempotency_key) "
         "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
  s.bind(1, j.id).bind(2, j.analysis).bind(3, j.request).bind(4, j.request_sha256);
  s.bind(5, static_cast<std::int64_t>(j.shards)).bind(6, j.state).bind(7, static_cast<std::int64_t>(j.done));
  s.bind(8, j.created_at).bind_or_null(9, j.idempotency_key);
  s.step();
  j.seq = sqlite3_last_insert_rowid(db_);
}

std::optional<JobRecord> Store::job(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt s(db_, select_jobs("WHERE id = ?1").c_str());
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_job(s);
}

std::optional<JobRecord> Store::job_by_idempotency_key(const std::string& key) {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt s(db_, select_jobs("WHERE idempotency_key = ?1").c_str());
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  return read_job(s);
}

std::vector<JobRecord> Store::list_jobs(std::size_t limit, std::int64_t before) {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt s(db_, select_jobs("WHERE (?1 = 0 OR seq < ?1) ORDER BY seq DESC LIMIT ?2").c_str());
  s.bind(1, before).bind(2, static_cast<std::int64_t>(limit));
  std::vector<JobRecord> out;
  while (s.step()) out.push_back(read_job(s));
  return out;
}

std::vector<JobRecord> Store::unfinished_jobs() {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt s(db_, select_jobs("WHERE state IN ('queued', 'running') ORDER BY seq ASC").c_str());
  std::vector<JobRecord> out;
  while (s.step()) out.push_back(read_job(s));
  return out;
}

void Store::mark_running(const std::string& id, const std::string& started_at) {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt s(db_, "UPDATE jobs SET state = 'running', started_at = COALESCE(started_at, ?2) WHERE id = ?1");
  s.bind(1, id).bind(2, started_at);
  s.step();
}

void Store::put_shard(const std::string& id, std::size_t index, const std::string& result, double run_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  transaction([&] {
    {
      Stmt s(db_, "INSERT OR REPLACE INTO shard_results (job_id, idx, result) VALUES (?1, ?2, ?3)");
      s.bind(1, id).bind(2, static_cast<std::int64_t>(index)).bind(3, result);
      s.step();
    }
    Stmt s(db_,
           "UPDATE jobs SET done = (SELECT COUNT(*) FROM shard_results WHERE job_id = ?1), run_s = MAX(run_s, ?2) "
           "WHERE id = ?1");
    s.bind(1, id).bind(2, run_s);
    s.step();
  });
}

void Store::checkpoint(const std::string& id, double run_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt s(db_, "UPDATE jobs SET run_s = MAX(run_s, ?2), checkpointed = 1 WHERE id = ?1");
  s.bind(1, id).bind(2, run_s);
  s.step();
}

int Store::note_resume(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  int interruptions = 0;
  transaction([&] {
    {
      Stmt s(db_,
             "UPDATE jobs SET interruptions = interruptions + (1 - checkpointed), checkpointed = 0 "
             "WHERE id = ?1 AND state = 'running'");
      s.bind(1, id);
      s.step();
    }
    Stmt s(db_, "SELECT interruptions FROM jobs WHERE id = ?1");
    s.bind(1, id);
    if (s.step()) interruptions = static_cast<int>(s.integer(0));
  });
  return interruptions;
}

std::vector<std::pair<std::size_t, std::string>> Store::shards(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt s(db_, "SELECT idx, result FROM shard_results WHERE job_id = ?1 ORDER BY idx");
  s.bind(1, id);
  std::vector<std::pair<std::size_t, std::string>> out;
  while (s.step()) out.emplace_back(static_cast<std::size_t>(s.integer(0)), s.text(1));
  return out;
}

void Store::finish(const std::string& id, const std::string& state, const std::string& result,
                   const std::string& error, bool partial, const std::string& finished_at, double run_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  transaction([&] {
    {
      Stmt s(db_,
             "UPDATE jobs SET state = ?2, result = ?3, error = ?4, partial = ?5, finished_at = ?6, "
             "run_s = MAX(run_s, ?7), checkpointed = 0 WHERE id = ?1");
      s.bind(1, id).bind(2, state).bind_or_null(3, result).bind_or_null(4, error);
      s.bind(5, std::int64_t{partial ? 1 : 0}).bind(6, finished_at).bind(7, run_s);
      s.step();
    }
    // A stored result holds the finished shards: their rows are no longer needed.
    if (!result.empty()) {
      Stmt s(db_, "DELETE FROM shard_results WHERE job_id = ?1");
      s.bind(1, id);
      s.step();
    }
  });
}

std::size_t Store::purge_finished_before(const std::string& cutoff) {
  static const std::string kOld =
      "state IN ('succeeded', 'failed', 'cancelled') AND finished_at IS NOT NULL AND finished_at < ?1";
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t purged = 0;
  transaction([&] {
    {
      Stmt s(db_, ("DELETE FROM shard_results WHERE job_id IN (SELECT id FROM jobs WHERE " + kOld + ")").c_str());
      s.bind(1, cutoff);
      s.step();
    }
    Stmt s(db_, ("DELETE FROM jobs WHERE " + kOld).c_str());
    s.bind(1, cutoff);
    s.step();
    purged = static_cast<std::size_t>(sqlite3_changes(db_));
  });
  return purged;
}

std::optional<std::string> Store::result(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt s(db_, "SELECT result FROM jobs WHERE id = ?1 AND result IS NOT NULL");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return s.text(0);
}

}  // namespace rollres::server
