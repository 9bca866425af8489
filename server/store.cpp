#include "server/store.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "api/sha256.hpp"
#include "server/log.hpp"
#include "server/store_postgres.hpp"
#include "server/store_sqlite.hpp"

namespace rollres::server {

void Store::note(bool ok) {
  if (healthy_.exchange(ok) != ok)
    log_note("rollres: the job store " + describe() + (ok ? " is available again" : " is unavailable"));
}

std::string Store::verified_result(const std::string& job_id, std::string text, const std::string& sha256) const {
  if (api::sha256_hex(text) == sha256) return text;
  log_note("rollres: job " + job_id + ": the stored result in " + describe() + " (" + std::to_string(text.size()) +
           " bytes) does not match its SHA-256 " + sha256.substr(0, 16) +
           "...: the store was damaged or edited; restore it from a backup or submit the job again");
  throw api::ApiError(api::ErrorCode::store_damaged,
                      "the stored result of job " + job_id +
                          " failed its integrity check (SHA-256); the server log has the details. Submit the job "
                          "again to recompute it");
}

bool Store::verified_shard(const std::string& job_id, std::int64_t index, const std::string& text,
                           const std::string& sha256) const {
  if (api::sha256_hex(text) == sha256) return true;
  log_note("rollres: job " + job_id + " shard " + std::to_string(index) + ": its stored result in " + describe() +
           " does not match its SHA-256 (the store was damaged or edited); the shard is computed again");
  return false;
}

bool is_postgres_spec(const std::string& spec) {
  return spec.rfind("postgresql://", 0) == 0 || spec.rfind("postgres://", 0) == 0;
}

std::unique_ptr<Store> open_store(const StoreOptions& o) {
  if (is_postgres_spec(o.spec)) return std::make_unique<PostgresStore>(o.spec, o.connections);
  std::string path;
  if (o.spec.empty()) {
    path = (std::filesystem::path(o.data_dir) / "rollres.db").string();
  } else if (o.spec.rfind("sqlite:", 0) == 0 && o.spec.size() > 7) {
    path = o.spec.substr(7);
  } else {
    throw StoreError("--store '" + o.spec +
                     "' names no store: use sqlite:PATH (the default is sqlite:<data-dir>/rollres.db) or "
                     "postgresql://user@host:port/database");
  }
  return std::make_unique<SqliteStore>(path, o.init_store);
}

std::string interrupted_problem(const std::string& job_id, std::size_t index, long times) {
  return api::problem_json(
      api::ErrorCode::internal,
      "shard " + std::to_string(index) + " of this job was running each of the " + std::to_string(times) +
          " times a server died without a clean shutdown (a crash or SIGKILL), the limit of "
          "--job-max-interruptions; it is not run again, so that it cannot keep the servers in a crash loop. Its "
          "finished shards are kept: GET /v1/jobs/" + job_id + "/result?partial=true; submit it again to rerun it");
}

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

}  // namespace rollres::server
