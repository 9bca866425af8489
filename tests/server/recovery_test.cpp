// Reliability of the job store (issue 6): a SIGKILL mid-job loses nothing, SIGTERM drains
// and exits 0, and a corrupt or unusable store stops the start with a clear message.
#include <sqlite3.h>

#include <fstream>
#include <memory>

#include "api/dispatch.hpp"
#include "tests/server/server_process.hpp"

namespace rollres::testing {
namespace {

httplib::Result submit(httplib::Client& c, const std::string& body) {
  return c.Post("/v1/selftest", {{"Prefer", "respond-async"}}, body, "application/json");
}

const std::string kSweep = json{{"shards", 24}, {"shard_ms", 40}}.dump();

// Starts `s` and submits `body` as a job; returns its Location ("" after a failed check).
std::string start_with_job(ServerProcess& s, const std::string& body) {
  s.start();
  auto c = s.client();
  auto r = submit(c, body);
  EXPECT_TRUE(r && r->status == 202) << (r ? r->body : std::string("no reply"));
  return r ? r->get_header_value("Location") : std::string();
}

// The result document of the same request run without interruption, on its own server.
json uninterrupted_result() {
  TempDir dir;
  ServerProcess s(dir.path(), {"--workers", "2"});
  s.start();
  auto c = s.client();
  auto r = c.Post("/v1/selftest", kSweep, "application/json");
  return r && r->status == 200 ? json::parse(r->body) : json();
}

TEST(Recovery, SigkillMidJobThenRestartFinishesWithTheUninterruptedResult) {
  TempDir dir;
  std::string location;
  long done_before = 0;
  {
    ServerProcess s(dir.path(), {"--workers", "1"});
    s.start();
    auto c = s.client();
    auto r = submit(c, kSweep);
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 202);
    location = r->get_header_value("Location");
    const json mid = poll_job(c, location, [](const json& j) { return j["progress"]["done"] >= 5; });
    done_before = mid["progress"]["done"];
    ASSERT_LT(done_before, 24);
    ASSERT_EQ(s.stop(SIGKILL), 128 + SIGKILL);
  }
  ServerProcess again(dir.path(), {"--workers", "2"});
  again.start();
  auto c = again.client();
  const json j = poll_job(c, location, is_finished, 8000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump() << again.stderr_text();
  EXPECT_EQ(j["progress"]["done"], 24);
  // Work progress survives the kill, counted once per written shard: shard i is i + 1 samples.
  EXPECT_EQ(j["progress"]["work"], (json{{"unit", "samples"}, {"done", 24 * 25 / 2}, {"total", 24 * 25 / 2}}))
      << j.dump();
  // Only unfinished shards were redone: at most 24 - (what was seen done before the kill).
  const double redone = counter(c.Get("/metrics")->body, "rollres_shards_completed_total");
  EXPECT_LE(redone, 24 - done_before);
  EXPECT_GE(redone, 1);
  const json result = json::parse(c.Get((location + "/result").c_str())->body);
  EXPECT_EQ(result["provenance"]["partial"], false);
  EXPECT_EQ(result, uninterrupted_result());  // the whole document, provenance included
  for (std::size_t i = 0; i < 24; ++i) EXPECT_EQ(result["values"][i], sum_of_squares(static_cast<long long>(i)));
}

TEST(Recovery, SigtermDrainsExitsZeroAndTheJobResumes) {
  TempDir dir;
  std::string location;
  {
    ServerProcess s(dir.path(), {"--workers", "1"});
    location = start_with_job(s, kSweep);
    auto c = s.client();
    poll_job(c, location, [](const json& j) { return j["progress"]["done"] >= 3; });
    const auto code = s.stop(SIGTERM, 8000ms);
    ASSERT_TRUE(code.has_value()) << "no exit within 8 s of SIGTERM";
    EXPECT_EQ(*code, 0) << s.stderr_text();
    EXPECT_NE(s.stderr_text().find("SIGTERM"), std::string::npos);
  }
  ServerProcess again(dir.path(), {"--workers", "2"});
  again.start();
  auto c = again.client();
  const json before = json::parse(c.Get(location.c_str())->body);
  EXPECT_TRUE(before["state"] == "running" || before["state"] == "succeeded") << before.dump();
  EXPECT_GE(before["progress"]["done"], 3);  // the shards finished before SIGTERM were kept
  const json j = poll_job(c, location, is_finished, 8000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump();
  EXPECT_EQ(j["interruptions"], 0);  // a drain is a clean stop, not an interruption
  const json result = json::parse(c.Get((location + "/result").c_str())->body);
  for (std::size_t i = 0; i < 24; ++i) EXPECT_EQ(result["values"][i], sum_of_squares(static_cast<long long>(i)));
}

// An elastic contour sweep (issue 14): each of its two shards runs 20 RPM-FLEXCOR passes on a
// 200-element mesh with up to 1000 slop iterations each, seconds of CPU that look
// uncancellable from outside (the flag is seen only between eigensolutions and slop steps).
std::string slow_flex_sweep() {
  json c = json::parse(api::example("aerobee150"));
  c["options"] = {{"sweep", {{"parameter", "c_m0"}, {"values", {0.0005, 0.001}}}},
                  {"variants", {"elastic"}},
                  {"cg_tolerance", {{"gamma_family_deg", {0}}}},
                  {"flexcor", {{"min_elements", 200}, {"elastic_modes", 80}, {"max_passes", 20}, {"max_slop_iterations", 1000}}}};
  return c.dump();
}

// Waits for `location` to finish (a bound on the event, not on the machine's speed: the sweep
// takes seconds quiet, minutes on a loaded machine); returns its result document.
json finished_result(httplib::Client& c, const std::string& location, const std::string& log) {
  const json j = poll_job(c, location, is_finished, 900s);
  EXPECT_EQ(j.value("state", ""), "succeeded") << j.dump() << log;
  auto r = c.Get((location + "/result").c_str());
  return r && r->status == 200 ? json::parse(r->body) : json();
}

TEST(Recovery, SigtermDuringAFlexSweepExitsZeroWithinTheDrainTimeoutAndTheJobResumes) {
  const std::string body = slow_flex_sweep();
  json uninterrupted;
  {
    TempDir dir;
    ServerProcess s(dir.path(), {"--workers", "2"});
    s.start();
    auto c = s.client();
    auto r = c.Post("/v1/contours", body, "application/json");
    ASSERT_TRUE(r && r->status == 202) << (r ? r->body : std::string("no reply"));
    uninterrupted = finished_result(c, r->get_header_value("Location"), s.stderr_text());
    ASSERT_TRUE(uninterrupted.contains("contours")) << uninterrupted.dump();
  }
  TempDir dir;
  std::string location;
  constexpr auto kDrain = 2s;
  constexpr auto kMargin = 8s;  // the process's exit after the deadline, on a loaded machine
  {
    ServerProcess s(dir.path(), {"--workers", "1", "--drain-timeout-s", "2"});
    s.start();
    auto c = s.client();
    auto r = c.Post("/v1/contours", body, "application/json");
    ASSERT_TRUE(r && r->status == 202) << (r ? r->body : std::string("no reply"));
    location = r->get_header_value("Location");
    const json running = poll_job(c, location, [](const json& j) { return j["state"] == "running"; }, 60s);
    ASSERT_EQ(running["state"], "running") << running.dump();
    const auto code = s.stop(SIGTERM, kDrain + kMargin);
    ASSERT_TRUE(code.has_value()) << "no exit within the 2 s drain timeout + 8 s of SIGTERM: " << s.stderr_text();
    EXPECT_EQ(*code, 0) << s.stderr_text();
    EXPECT_NE(s.stderr_text().find("SIGTERM"), std::string::npos) << s.stderr_text();
  }
  ServerProcess again(dir.path(), {"--workers", "2"});
  again.start();
  auto c = again.client();
  const json before = json::parse(c.Get(location.c_str())->body);
  EXPECT_LT(before["progress"]["done"], 2) << before.dump();  // the drain stopped a shard in flight
  const json result = finished_result(c, location, again.stderr_text());
  EXPECT_EQ(result["provenance"]["partial"], false) << result.dump().substr(0, 400);
  EXPECT_EQ(result["contours"], uninterrupted["contours"]);  // no cancelled shard was kept as done
  EXPECT_EQ(result, uninterrupted);  // the whole document, provenance included
}

// SIGKILLs the server once the job has `at_least` shards done; returns the job as last seen.
json kill_when_done(ServerProcess& s, const std::string& location, long at_least) {
  auto c = s.client();
  const json mid = poll_job(c, location, [&](const json& j) { return j["progress"]["done"] >= at_least; }, 8000ms);
  EXPECT_EQ(s.stop(SIGKILL), 128 + SIGKILL);
  return mid;
}

TEST(Recovery, AShardThatKeepsKillingTheServerFailsItsJobInsteadOfLooping) {
  // Shard 0 (4 s) is running at both deaths (--job-max-interruptions 2): the third start
  // fails the job rather than run it again, with the finished shards kept as a partial result.
  TempDir dir;
  const std::vector<std::string> flags = {"--workers", "1", "--job-max-interruptions", "2"};
  const std::string slow = json{{"shards", 2}, {"shard_ms", 4000}}.dump();
  auto kill_while_running = [&](ServerProcess& s, const std::string& location) {
    auto c = s.client();
    const json seen = poll_job(c, location, [](const json& j) { return j["state"] == "running"; });
    EXPECT_EQ(seen["progress"]["done"], 0) << seen.dump();
    std::this_thread::sleep_for(200ms);
    EXPECT_EQ(s.stop(SIGKILL), 128 + SIGKILL);
  };
  std::string location;
  {
    ServerProcess s(dir.path(), flags);
    location = start_with_job(s, slow);
    kill_while_running(s, location);
  }
  {
    ServerProcess s(dir.path(), flags);
    s.start();
    kill_while_running(s, location);
  }
  ServerProcess s(dir.path(), flags);
  s.start();
  auto c = s.client();
  const json j = poll_job(c, location, is_finished, 5000ms);
  ASSERT_EQ(j["state"], "failed") << j.dump();
  EXPECT_EQ(j["interruptions"], 2);
  EXPECT_EQ(j["partial"], true);
  const std::string detail = j["error"]["detail"];
  EXPECT_NE(detail.find("--job-max-interruptions"), std::string::npos) << detail;
  EXPECT_NE(detail.find("shard 0"), std::string::npos) << detail;
  EXPECT_NE(detail.find("2 times"), std::string::npos) << detail;
  // Nothing ran in the third process.
  EXPECT_EQ(counter(c.Get("/metrics")->body, "rollres_shards_completed_total"), 0);
  // The result is the job's problem; ?partial=true gives the shards it finished (none).
  const auto failed = c.Get((location + "/result").c_str());
  EXPECT_EQ(failed->status, 500);
  EXPECT_EQ(json::parse(failed->body)["detail"], detail);
  const auto part = c.Get((location + "/result?partial=true").c_str());
  ASSERT_EQ(part->status, 200) << part->body;
  const json result = json::parse(part->body);
  EXPECT_EQ(result["provenance"]["partial"], true);
  EXPECT_EQ(result["values"], json::array({nullptr, nullptr}));
}

TEST(Recovery, DeathsOnDifferentShardsDoNotFailAJobThatIsNotTheirCause) {
  // Three counted deaths with --job-max-interruptions 2, each while a different shard runs (as
  // when other requests crash the server): no shard is a suspect twice, and the job finishes
  // with the uninterrupted result. A SIGKILL that lands between one shard's write and the next
  // claim interrupts nothing and is not counted, so the test kills until the store has counted
  // three (each restart's view of the job says how many it counted), at most six times.
  TempDir dir;
  const std::vector<std::string> flags = {"--workers", "1", "--job-max-interruptions", "2"};
  std::string location;
  long done = 0;
  int deaths = 0;
  std::unique_ptr<ServerProcess> s;
  for (;;) {
    s = std::make_unique<ServerProcess>(dir.path(), flags);
    if (deaths == 0) location = start_with_job(*s, kSweep);
    else s->start();
    auto c = s->client();
    const json mid = poll_job(c, location, [&](const json& j) { return j["progress"]["done"] >= done + 3; }, 8000ms);
    if (mid["interruptions"] >= 3) break;
    ASSERT_LT(deaths, 6) << "six SIGKILLs mid-sweep, yet the store counted " << mid["interruptions"];
    EXPECT_EQ(s->stop(SIGKILL), 128 + SIGKILL);
    ++deaths;
    done = mid["progress"]["done"];
  }
  auto c = s->client();
  const json j = poll_job(c, location, is_finished, 8000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump() << s->stderr_text();
  EXPECT_GE(j["interruptions"], 3);
  EXPECT_LE(j["interruptions"], deaths);
  EXPECT_EQ(json::parse(c.Get((location + "/result").c_str())->body), uninterrupted_result());
}

TEST(Recovery, TheWallClockLimitCountsTheRunningTimeBeforeARestart) {
  // 40 shards of 100 ms on one worker take 4 s; the limit is 3 s. Killed after 20 shards
  // (>= 2 s run), the restarted job has at most ~1 s left: it stops at the limit well
  // short of 40. A limit counted afresh after the restart would let it finish: the 20 shards
  // left take 2 s.
  TempDir dir;
  const std::vector<std::string> flags = {"--workers", "1", "--job-wall-limit-s", "3"};
  std::string location;
  double run_before = 0;
  {
    ServerProcess s(dir.path(), flags);
    location = start_with_job(s, json{{"shards", 40}, {"shard_ms", 100}}.dump());
    const json mid = kill_when_done(s, location, 20);
    run_before = mid["run_s"];
    EXPECT_GE(run_before, 1.9) << mid.dump();
  }
  ServerProcess s(dir.path(), flags);
  s.start();
  auto c = s.client();
  const json j = poll_job(c, location, is_finished, 8000ms);
  ASSERT_EQ(j["state"], "failed") << j.dump();
  EXPECT_LT(j["progress"]["done"], 36);
  EXPECT_GE(j["run_s"].get<double>(), 3.0);
  EXPECT_GE(j["run_s"].get<double>(), run_before);
  const std::string detail = j["error"]["detail"];
  EXPECT_NE(detail.find("summed over restarts"), std::string::npos) << detail;
}

// Runs SQL on a store file outside the server; false (with the message) on failure.
::testing::AssertionResult run_sql(const std::string& db_path, const char* sql) {
  sqlite3* db = nullptr;
  if (sqlite3_open(db_path.c_str(), &db) != SQLITE_OK) return ::testing::AssertionFailure() << "cannot open " << db_path;
  char* msg = nullptr;
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &msg);
  const std::string why = msg ? msg : "";
  sqlite3_free(msg);
  sqlite3_close(db);
  if (rc != SQLITE_OK) return ::testing::AssertionFailure() << why;
  return ::testing::AssertionSuccess();
}

// Reads rows from a store file outside the server.
std::vector<std::vector<std::string>> query(const std::string& db_path, const std::string& sql) {
  std::vector<std::vector<std::string>> rows;
  sqlite3* db = nullptr;
  if (sqlite3_open(db_path.c_str(), &db) != SQLITE_OK) return rows;
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) == SQLITE_OK)
    while (sqlite3_step(st) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int i = 0; i < sqlite3_column_count(st); ++i) {
        const unsigned char* t = sqlite3_column_text(st, i);
        row.push_back(t ? reinterpret_cast<const char*>(t) : "");
      }
      rows.push_back(std::move(row));
    }
  sqlite3_finalize(st);
  sqlite3_close(db);
  return rows;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("''") : std::string(1, ch);
  return out + "'";
}

// The schemas of the earlier store versions, as those versions wrote them.
const char* kSchemaV1 = R"sql(
CREATE TABLE jobs (seq INTEGER PRIMARY KEY AUTOINCREMENT, id TEXT NOT NULL UNIQUE, analysis TEXT NOT NULL,
  request TEXT NOT NULL, request_sha256 TEXT NOT NULL, shards INTEGER NOT NULL, state TEXT NOT NULL,
  done INTEGER NOT NULL DEFAULT 0, created_at TEXT NOT NULL, started_at TEXT, finished_at TEXT, error TEXT,
  result TEXT, partial INTEGER NOT NULL DEFAULT 0, idempotency_key TEXT UNIQUE);
CREATE INDEX jobs_state ON jobs(state);
CREATE TABLE shard_results (job_id TEXT NOT NULL, idx INTEGER NOT NULL, result TEXT NOT NULL,
  PRIMARY KEY (job_id, idx)) WITHOUT ROWID;
PRAGMA user_version = 1;
)sql";
const char* kSchemaV2Additions = R"sql(
ALTER TABLE jobs ADD COLUMN run_s REAL NOT NULL DEFAULT 0;
ALTER TABLE jobs ADD COLUMN interruptions INTEGER NOT NULL DEFAULT 0;
ALTER TABLE jobs ADD COLUMN checkpointed INTEGER NOT NULL DEFAULT 0;
PRAGMA user_version = 2;
)sql";

// A job stopped mid-run in an old-version store: the job and the finished shards of a real
// run (killed after 3 shards), written as version 1 or 2 kept them.
std::string old_store_with_job(const std::string& dir, int version, bool checkpointed) {
  TempDir live;
  std::string location;
  {
    ServerProcess s(live.path(), {"--workers", "1"});
    location = start_with_job(s, kSweep);
    kill_when_done(s, location, 3);
  }
  const std::string db = live / "rollres.db";
  const auto job = query(db, "SELECT id, analysis, request, request_sha256, shards, created_at, started_at FROM jobs");
  const auto shards = query(db, "SELECT idx, result FROM shards WHERE result IS NOT NULL");
  EXPECT_EQ(job.size(), 1u);
  EXPECT_GE(shards.size(), 3u);
  std::string sql = kSchemaV1;
  if (version >= 2) sql += kSchemaV2Additions;
  const auto& j = job.at(0);
  sql += "INSERT INTO jobs (id, analysis, request, request_sha256, shards, state, done, created_at, started_at) VALUES (" +
         quoted(j[0]) + ", " + quoted(j[1]) + ", " + quoted(j[2]) + ", " + quoted(j[3]) + ", " + j[4] + ", 'running', " +
         std::to_string(shards.size()) + ", " + quoted(j[5]) + ", " + quoted(j[6]) + ");";
  for (const auto& r : shards)
    sql += "INSERT INTO shard_results (job_id, idx, result) VALUES (" + quoted(j[0]) + ", " + r[0] + ", " + quoted(r[1]) +
           ");";
  if (checkpointed) sql += "UPDATE jobs SET checkpointed = 1;";
  EXPECT_TRUE(run_sql(dir + "/rollres.db", sql.c_str()));
  return location;
}

TEST(Recovery, AVersionOneStoreIsMigratedAndItsJobsResume) {
  TempDir dir;
  const std::string location = old_store_with_job(dir.path(), 1, false);
  ServerProcess again(dir.path(), {"--workers", "2"});
  again.start();
  auto c = again.client();
  const json mid = json::parse(c.Get(location.c_str())->body);
  EXPECT_GE(mid["progress"]["done"], 3) << mid.dump();  // the version-1 shards were kept
  const json j = poll_job(c, location, is_finished, 8000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump() << again.stderr_text();
  EXPECT_EQ(j["interruptions"], 1);  // it was running without a clean stop: one shard run was lost
  const json result = json::parse(c.Get((location + "/result").c_str())->body);
  EXPECT_EQ(result, uninterrupted_result());
  EXPECT_LE(counter(c.Get("/metrics")->body, "rollres_shards_completed_total"), 24 - mid["progress"]["done"].get<long>());
}

TEST(Recovery, AVersionTwoStoreKeepsItsCleanStop) {
  TempDir dir;
  const std::string location = old_store_with_job(dir.path(), 2, true);
  ServerProcess again(dir.path(), {"--workers", "2"});
  again.start();
  auto c = again.client();
  const json j = poll_job(c, location, is_finished, 8000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump() << again.stderr_text();
  EXPECT_EQ(j["interruptions"], 0);  // checkpointed by a drain: not an interruption
  EXPECT_EQ(json::parse(c.Get((location + "/result").c_str())->body), uninterrupted_result());
}

// Version 3 (before work progress): the same job, killed after 3 shards, in a store whose
// work columns are dropped again. It migrates, resumes, and counts the work of the shards
// nothing: the job was accepted without a work unit, so its progress stays in shards.
TEST(Recovery, AVersionThreeStoreIsMigratedAndItsJobsResume) {
  TempDir dir;
  std::string location;
  {
    ServerProcess s(dir.path(), {"--workers", "1"});
    location = start_with_job(s, kSweep);
    kill_when_done(s, location, 3);
  }
  ASSERT_TRUE(run_sql(dir / "rollres.db",
                      "ALTER TABLE jobs DROP COLUMN work_unit; ALTER TABLE jobs DROP COLUMN work_total;"
                      "ALTER TABLE jobs DROP COLUMN work_done; ALTER TABLE shards DROP COLUMN work;"
                      "PRAGMA user_version = 3;"));
  ServerProcess again(dir.path(), {"--workers", "2"});
  again.start();
  auto c = again.client();
  const json j = poll_job(c, location, is_finished, 8000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump() << again.stderr_text();
  EXPECT_EQ(json::parse(c.Get((location + "/result").c_str())->body), uninterrupted_result());
  EXPECT_EQ(j["progress"]["done"], 24);
  EXPECT_FALSE(j["progress"].contains("work")) << "a version-3 job has no work unit: " << j.dump();
  // A job accepted after the migration counts its work.
  auto r = submit(c, json{{"shards", 3}, {"shard_ms", 0}}.dump());
  ASSERT_TRUE(r && r->status == 202) << (r ? r->body : std::string("no reply"));
  const json k = poll_job(c, r->get_header_value("Location"), is_finished, 8000ms);
  EXPECT_EQ(k["progress"]["work"], (json{{"unit", "samples"}, {"done", 6}, {"total", 6}})) << k.dump();
}

// Starts a server that must refuse to start; returns its exit code and stderr.
std::pair<int, std::string> refused_start(const std::string& data_dir) {
  ServerProcess s(data_dir);
  s.spawn();
  const auto code = s.wait_exit(5000ms);
  return {code.value_or(-1), s.stderr_text()};
}

TEST(Recovery, ACorruptStoreStopsTheStartWithAClearMessage) {
  TempDir dir;
  {
    std::ofstream garbage(dir / "rollres.db", std::ios::binary);
    for (int i = 0; i < 4096; ++i) garbage.put(static_cast<char>((i * 7919) % 251));
  }
  const auto [code, err] = refused_start(dir.path());
  EXPECT_NE(code, 0);
  EXPECT_NE(code, -1) << "it did not exit";
  EXPECT_NE(err.find("corrupt"), std::string::npos) << err;
  EXPECT_NE(err.find(dir / "rollres.db"), std::string::npos) << err;
  // The garbage is left as it was: nothing was silently replaced.
  EXPECT_EQ(std::filesystem::file_size(dir / "rollres.db"), 4096u);
}

TEST(Recovery, AStoreWithDamagedPagesIsRefused) {
  TempDir dir;
  {
    ServerProcess s(dir.path());
    s.start();
    auto c = s.client();
    for (int i = 0; i < 30; ++i) submit(c, json{{"shards", 1}, {"shard_ms", i}}.dump());
    c.stop();  // no idle keep-alive connection to wait for
    ASSERT_EQ(s.stop(SIGTERM), 0);
  }
  // Keep the valid header page, overwrite the rest with a pattern.
  const auto size = std::filesystem::file_size(dir / "rollres.db");
  ASSERT_GT(size, 4096u * 2);
  {
    std::fstream f(dir / "rollres.db", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(4096);
    for (std::uintmax_t i = 4096; i < size; ++i) f.put('\x5a');
  }
  std::filesystem::remove(dir / "rollres.db-wal");
  std::filesystem::remove(dir / "rollres.db-shm");
  const auto [code, err] = refused_start(dir.path());
  EXPECT_NE(code, 0);
  EXPECT_NE(err.find("corrupt"), std::string::npos) << err;
}

TEST(Recovery, AnUnusableDataDirectoryStopsTheStart) {
  TempDir dir;
  {
    std::ofstream file(dir / "plain-file");
    file << "not a directory\n";
  }
  auto [code, err] = refused_start(dir / "plain-file");
  EXPECT_NE(code, 0);
  EXPECT_NE(err.find("not a directory"), std::string::npos) << err;

  std::filesystem::create_directories(dir / "d/rollres.db");  // the store path is a directory
  std::tie(code, err) = refused_start(dir / "d");
  EXPECT_NE(code, 0);
  EXPECT_NE(err.find("not a regular file"), std::string::npos) << err;

  if (::geteuid() != 0) {  // root reads and writes through permissions
    std::filesystem::create_directories(dir / "locked");
    std::filesystem::permissions(dir / "locked", std::filesystem::perms::none);
    std::tie(code, err) = refused_start(dir / "locked");
    EXPECT_NE(code, 0);
    EXPECT_NE(err.find("not readable and writable"), std::string::npos) << err;
  }
}

TEST(Recovery, TwoServersCannotShareADataDirectory) {
  TempDir dir;
  ServerProcess first(dir.path());
  first.start();
  const auto [code, err] = refused_start(dir.path());
  EXPECT_NE(code, 0);
  EXPECT_NE(err.find("another rollres serve"), std::string::npos) << err;
}

}  // namespace
}  // namespace rollres::testing
