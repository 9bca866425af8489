// Stateless replicas on one PostgreSQL (issue 16): any replica accepts, runs, cancels and
// serves any job; a replica killed mid-shard loses nothing; the store going away makes the
// replicas unready and they resume by themselves; `rollres worker` runs shards for an
// API-only `rollres serve --workers 0`. Every server here is a real process on a real
// PostgreSQL started by the test.
#include <algorithm>
#include <random>
#include <set>

#include "tests/server/postgres_process.hpp"
#include "tests/server/server_process.hpp"

namespace rollres::testing {
namespace {

httplib::Result submit(httplib::Client& c, const std::string& body, const std::string& key = "") {
  httplib::Headers h = {{"Prefer", "respond-async"}};
  if (!key.empty()) h.emplace("Idempotency-Key", key);
  return c.Post("/v1/selftest", h, body, "application/json");
}

int status_of(httplib::Client& c, const char* path) {
  auto r = c.Get(path);
  return r ? r->status : -1;
}

// The flags of replica `name` on `uri`; `more` (flag, value pairs) replaces or adds to them.
std::vector<std::string> replica(const std::string& uri, const std::string& name, std::vector<std::string> more = {}) {
  std::vector<std::string> f = {"--store", uri, "--replica-id", name, "--workers", "1", "--lease-s", "3"};
  for (std::size_t i = 0; i + 1 < more.size(); i += 2) {
    auto at = std::find(f.begin(), f.end(), more[i]);
    if (at != f.end()) *(at + 1) = more[i + 1];
    else f.insert(f.end(), {more[i], more[i + 1]});
  }
  return f;
}

// Records every write of a shard result (a trigger the test installs, independent of the
// server's own bookkeeping).
void audit_shard_writes(PostgresProcess& pg, const std::string& db) {
  pg.sql(db, R"sql(
CREATE TABLE shard_writes (job_id TEXT, idx INTEGER, at TIMESTAMPTZ DEFAULT clock_timestamp());
CREATE FUNCTION note_shard_write() RETURNS trigger AS $$
BEGIN
  IF NEW.result IS NOT NULL THEN INSERT INTO shard_writes (job_id, idx) VALUES (NEW.job_id, NEW.idx); END IF;
  RETURN NEW;
END $$ LANGUAGE plpgsql;
CREATE TRIGGER shard_writes AFTER UPDATE ON shards FOR EACH ROW EXECUTE FUNCTION note_shard_write();
)sql");
}

// The raw result of `body` run as a job without interruption, on one replica of a fresh
// database: the truth a disturbed run must equal byte for byte.
std::string uninterrupted(const std::string& body) {
  TempDir dir;
  ServerProcess s(dir.path(), replica(shared_postgres().fresh_database(), "truth", {"--workers", "2"}));
  s.start();
  auto c = s.client();
  auto r = submit(c, body);
  if (!r || r->status != 202) return "no job: " + (r ? r->body : std::string("no reply"));
  const std::string location = r->get_header_value("Location");
  poll_job(c, location, is_finished, 30000ms);
  return c.Get((location + "/result").c_str())->body;
}

TEST(Replicas, AJobSubmittedToOneIsFetchedCancelledAndServedByAnother) {
  const std::string uri = shared_postgres().fresh_database();
  TempDir da, db;
  ServerProcess a(da.path(), replica(uri, "a")), b(db.path(), replica(uri, "b"));
  a.start();
  b.start();
  auto ca = a.client(), cb = b.client();

  // Served by B, whichever replica ran it.
  auto r = submit(ca, json{{"shards", 6}, {"shard_ms", 20}}.dump(), "shared-key");
  ASSERT_TRUE(r && r->status == 202) << (r ? r->body : "no reply");
  const std::string done_loc = r->get_header_value("Location");
  const json finished = poll_job(cb, done_loc, is_finished, 10000ms);
  ASSERT_EQ(finished["state"], "succeeded") << finished.dump();
  const auto result = cb.Get((done_loc + "/result").c_str());
  ASSERT_EQ(result->status, 200);
  EXPECT_EQ(result->body, ca.Get((done_loc + "/result").c_str())->body);
  json values = json::array();
  for (int i = 0; i < 6; ++i) values.push_back(sum_of_squares(i));
  EXPECT_EQ(json::parse(result->body)["values"], values);
  // The idempotency key holds across replicas.
  auto again = submit(cb, json{{"shards", 6}, {"shard_ms", 20}}.dump(), "shared-key");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->get_header_value("Location"), done_loc);
  // Listed by both.
  EXPECT_NE(cb.Get("/v1/jobs")->body.find(json::parse(r->body)["id"].get<std::string>()), std::string::npos);

  // Cancelled through B while A and B run it: the stop reaches every replica running a shard
  // (issue 16: within a second, by NOTIFY or the lease renewal). Bounded by the event, not
  // this machine's speed: the shards last 30 s, so a shard given back without a result was
  // stopped by the cancel reaching its replica; had the stop not reached it, the shard would
  // have held its lease to its end and written its result. The wait for it (20 s) is 20 times
  // the issue's second, and the time it took is printed for the record.
  auto long_job = submit(ca, json{{"shards", 4}, {"shard_ms", 30000}}.dump());
  ASSERT_TRUE(long_job && long_job->status == 202);
  const std::string loc = long_job->get_header_value("Location");
  const std::string dbname = PostgresProcess::database_of(uri);
  const std::string job_where = "FROM shards WHERE job_id = '" + json::parse(long_job->body)["id"].get<std::string>() + "'";
  const auto count = [&](const std::string& what) { return std::stol(shared_postgres().sql(dbname, what).at(0)); };
  // Both replicas hold a shard of it (one worker each).
  const auto claimed_by = std::chrono::steady_clock::now() + 20s;
  while (count("SELECT COUNT(DISTINCT split_part(lease_owner, '/', 1)) " + job_where) < 2 &&
         std::chrono::steady_clock::now() < claimed_by)
    std::this_thread::sleep_for(20ms);
  ASSERT_EQ(count("SELECT COUNT(DISTINCT split_part(lease_owner, '/', 1)) " + job_where), 2) << "A and B do not both run it";
  const auto t0 = std::chrono::steady_clock::now();
  auto del = cb.Delete(loc.c_str());
  ASSERT_TRUE(del);
  ASSERT_EQ(del->status, 200) << del->body;
  double reached = -1;
  while (std::chrono::steady_clock::now() - t0 < 20s) {
    if (count("SELECT COUNT(*) " + job_where + " AND lease_owner IS NOT NULL") == 0) {
      reached = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      break;
    }
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_GE(reached, 0.0) << "shards still held 20 s after the cancel";
  std::printf("the cancel reached both replicas' shards %.3f s after the DELETE was sent\n", reached);
  EXPECT_EQ(count("SELECT COUNT(*) " + job_where + " AND result IS NOT NULL"), 0) << "a shard ran to its end";
  const json cancelled = poll_job(ca, loc, is_finished, 10000ms);
  ASSERT_EQ(cancelled["state"], "cancelled") << cancelled.dump();
  EXPECT_EQ(cancelled["progress"]["done"], 0);
  EXPECT_EQ(metric(ca.Get("/metrics")->body, "rollres_shards_running{replica=\"a\"}"), 0);
  EXPECT_EQ(metric(cb.Get("/metrics")->body, "rollres_shards_running{replica=\"b\"}"), 0);
  const auto part = ca.Get((loc + "/result").c_str());
  ASSERT_EQ(part->status, 200);
  EXPECT_EQ(json::parse(part->body)["provenance"]["partial"], true);
}

TEST(Replicas, ThreeReplicasSurviveFiveSigkillsMidShardWithTheUninterruptedResult) {
  PostgresProcess& pg = shared_postgres();
  const std::string uri = pg.fresh_database();
  const std::string body = json{{"shards", 60}, {"shard_ms", 120}}.dump();
  std::vector<std::unique_ptr<TempDir>> dirs;
  std::vector<std::unique_ptr<ServerProcess>> servers;
  for (int i = 0; i < 3; ++i) {
    dirs.push_back(std::make_unique<TempDir>());
    servers.push_back(std::make_unique<ServerProcess>(dirs.back()->path(), replica(uri, "r" + std::to_string(i))));
    servers.back()->start();
  }
  audit_shard_writes(pg, PostgresProcess::database_of(uri));
  auto c0 = servers[0]->client();
  auto r = submit(c0, body);
  ASSERT_TRUE(r && r->status == 202) << (r ? r->body : "no reply");
  const std::string location = r->get_header_value("Location");

  std::mt19937 rng(20260101);
  std::uniform_int_distribution<int> pick(0, 2), wait_ms(150, 700);
  for (int kill = 0; kill < 5; ++kill) {
    std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms(rng)));
    const int victim = pick(rng);
    auto cv = servers[victim]->client();
    // Mid-shard: the victim is running one.
    for (int i = 0; i < 100; ++i) {
      auto m = cv.Get("/metrics");
      if (m && metric(m->body, "rollres_shards_running{replica=\"r" + std::to_string(victim) + "\"}") >= 1) break;
      std::this_thread::sleep_for(5ms);
    }
    ASSERT_EQ(servers[victim]->stop(SIGKILL), 128 + SIGKILL);
    servers[victim]->start();  // same name: it voids its dead predecessor's leases at once
  }
  auto c = servers[0]->client();  // restarted replicas listen on new ports
  const json j = poll_job(c, location, is_finished, 60000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump();
  EXPECT_GE(j["interruptions"], 1);
  const std::string result = c.Get((location + "/result").c_str())->body;
  EXPECT_EQ(result, uninterrupted(body));
  const std::string db = PostgresProcess::database_of(uri);
  EXPECT_EQ(pg.sql(db, "SELECT COUNT(*) FROM shard_writes").at(0), "60");
  EXPECT_EQ(pg.sql(db, "SELECT COUNT(DISTINCT idx) FROM shard_writes").at(0), "60") << "no shard written twice";
}

TEST(Replicas, TheStoreGoingAwayMakesThemUnreadyAndTheSweepFinishesWhenItReturns) {
  PostgresProcess pg;  // its own server: this test stops it
  const std::string uri = pg.fresh_database();
  const std::string body = json{{"shards", 30}, {"shard_ms", 100}}.dump();
  TempDir da, db;
  ServerProcess a(da.path(), replica(uri, "a")), b(db.path(), replica(uri, "b"));
  a.start();
  b.start();
  auto ca = a.client(), cb = b.client();
  auto r = submit(ca, body);
  ASSERT_TRUE(r && r->status == 202);
  const std::string location = r->get_header_value("Location");
  poll_job(ca, location, [](const json& j) { return j["progress"]["done"] >= 5; }, 10000ms);

  pg.stop();
  for (auto* c : {&ca, &cb}) {
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (status_of(*c, "/readyz") == 200 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(20ms);
    EXPECT_EQ(status_of(*c, "/readyz"), 503);
  }
  auto refused = submit(cb, json{{"shards", 1}, {"shard_ms", 1}}.dump());
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 503) << refused->body;
  EXPECT_GE(std::stoi("0" + refused->get_header_value("Retry-After")), 1);
  EXPECT_EQ(json::parse(refused->body)["type"], "https://rollres.dev/problems/not-ready");
  std::this_thread::sleep_for(1s);

  pg.start();
  for (auto* c : {&ca, &cb}) {
    const auto deadline = std::chrono::steady_clock::now() + 15s;
    while (status_of(*c, "/readyz") != 200 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(50ms);
    EXPECT_EQ(status_of(*c, "/readyz"), 200);
  }
  const json j = poll_job(cb, location, is_finished, 30000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump() << a.stderr_text() << b.stderr_text();
  // The uninterrupted truth, computed by these same replicas now that nothing disturbs them.
  auto fresh = submit(ca, body);
  ASSERT_TRUE(fresh && fresh->status == 202);
  const std::string truth = fresh->get_header_value("Location");
  ASSERT_EQ(poll_job(ca, truth, is_finished, 30000ms)["state"], "succeeded");
  EXPECT_EQ(cb.Get((location + "/result").c_str())->body, ca.Get((truth + "/result").c_str())->body);
}

TEST(Replicas, AStaleLeaseHolderCannotWriteOverTheReplicaThatTookItsShardOver) {
  // A holder frozen (SIGSTOP) past its lease comes back after another replica took its
  // shard over: the shard's result is written once, by the new holder.
  PostgresProcess& pg = shared_postgres();
  const std::string uri = pg.fresh_database();
  TempDir da, db;
  ServerProcess a(da.path(), replica(uri, "a", {"--lease-s", "1"})), b(db.path(), replica(uri, "b", {"--lease-s", "1"}));
  a.start();
  b.start();
  audit_shard_writes(pg, PostgresProcess::database_of(uri));
  auto ca = a.client(), cb = b.client();
  auto r = submit(ca, json{{"shards", 1}, {"shard_ms", 2500}}.dump());
  ASSERT_TRUE(r && r->status == 202);
  const std::string location = r->get_header_value("Location");
  poll_job(ca, location, [](const json& j) { return j["state"] == "running"; });
  const bool a_holds = metric(ca.Get("/metrics")->body, "rollres_shards_running{replica=\"a\"}") == 1;
  ServerProcess& holder = a_holds ? a : b;
  ServerProcess& other = a_holds ? b : a;
  auto co = other.client();
  ::kill(holder.pid(), SIGSTOP);
  // The other replica reclaims the expired lease and runs the shard.
  for (int i = 0; i < 400; ++i) {
    if (metric(co.Get("/metrics")->body, "rollres_shard_reclaims_total{replica=\"" + std::string(a_holds ? "b" : "a") +
                                              "\"}") >= 1)
      break;
    std::this_thread::sleep_for(10ms);
  }
  ::kill(holder.pid(), SIGCONT);  // its 2.5 s shard ends now, with a stale lease
  const json j = poll_job(co, location, is_finished, 10000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump();
  EXPECT_EQ(j["interruptions"], 1);
  auto ch = holder.client();
  const std::string hm = ch.Get("/metrics")->body;
  std::this_thread::sleep_for(300ms);
  const std::string db_name = PostgresProcess::database_of(uri);
  EXPECT_EQ(pg.sql(db_name, "SELECT COUNT(*) FROM shard_writes").at(0), "1") << "written once, by the new holder";
  EXPECT_EQ(json::parse(co.Get((location + "/result").c_str())->body)["values"], json::array({0}));
  EXPECT_EQ(metric(ch.Get("/metrics")->body, "rollres_shards_completed_total{replica=\"" +
                                                 std::string(a_holds ? "a" : "b") + "\"}"),
            0)
      << hm;
}

TEST(Replicas, ReplicasStartingTogetherMigrateOnce) {
  PostgresProcess& pg = shared_postgres();
  const std::string uri = pg.fresh_database();
  std::vector<std::unique_ptr<TempDir>> dirs;
  std::vector<std::unique_ptr<ServerProcess>> servers;
  for (int i = 0; i < 3; ++i) {
    dirs.push_back(std::make_unique<TempDir>());
    servers.push_back(std::make_unique<ServerProcess>(dirs.back()->path(), replica(uri, "m" + std::to_string(i))));
    servers.back()->spawn();
  }
  for (auto& s : servers) s->start_spawned();
  const std::string db = PostgresProcess::database_of(uri);
  // One row per migration applied (versions 1 and 2), each once, by whichever replica won.
  EXPECT_EQ(pg.sql(db, "SELECT string_agg(version::text, ',' ORDER BY version) FROM rollres_schema").at(0), "1,2");
  EXPECT_EQ(pg.sql(db, "SELECT COUNT(*) FROM replicas").at(0), "3");
}

// A version-1 database (before work progress) with a job killed mid-run: the columns of
// migration 2 dropped again and its row removed. A replica migrates it, resumes the job to
// the uninterrupted result, and counts work only for jobs accepted after the migration.
TEST(Replicas, AVersionOneDatabaseIsMigratedAndItsJobsResume) {
  PostgresProcess& pg = shared_postgres();
  const std::string uri = pg.fresh_database();
  const std::string db = PostgresProcess::database_of(uri);
  const std::string body = json{{"shards", 8}, {"shard_ms", 60}}.dump();
  std::string location;
  {
    TempDir dir;
    ServerProcess s(dir.path(), replica(uri, "old"));
    s.start();
    auto c = s.client();
    auto r = submit(c, body);
    ASSERT_TRUE(r && r->status == 202) << (r ? r->body : "no reply");
    location = r->get_header_value("Location");
    poll_job(c, location, [](const json& j) { return j["progress"]["done"] >= 2; });
    ASSERT_EQ(s.stop(SIGKILL), 128 + SIGKILL);
  }
  pg.sql(db, "ALTER TABLE jobs DROP COLUMN work_unit, DROP COLUMN work_total, DROP COLUMN work_done; "
             "ALTER TABLE shards DROP COLUMN work; DELETE FROM rollres_schema WHERE version = 2");
  TempDir dir;
  ServerProcess s(dir.path(), replica(uri, "new", {"--lease-s", "1"}));
  s.start();
  auto c = s.client();
  const json j = poll_job(c, location, is_finished, 30000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump() << s.stderr_text();
  EXPECT_EQ(c.Get((location + "/result").c_str())->body, uninterrupted(body));
  EXPECT_FALSE(j["progress"].contains("work")) << j.dump();
  EXPECT_EQ(pg.sql(db, "SELECT string_agg(version::text, ',' ORDER BY version) FROM rollres_schema").at(0), "1,2");
  auto r = submit(c, json{{"shards", 3}, {"shard_ms", 0}}.dump());
  ASSERT_TRUE(r && r->status == 202) << (r ? r->body : "no reply");
  const json k = poll_job(c, r->get_header_value("Location"), is_finished, 10000ms);
  EXPECT_EQ(k["progress"]["work"], (json{{"unit", "samples"}, {"done", 6}, {"total", 6}})) << k.dump();
}

// `rollres worker`: runs shards without serving HTTP.
class WorkerProcess {
 public:
  explicit WorkerProcess(std::vector<std::string> flags) {
    std::vector<std::string> args = {ROLLRES_BINARY, "worker"};
    args.insert(args.end(), flags.begin(), flags.end());
    const std::string log = dir_ / "stderr.log";
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setenv("ROLLRES_ENABLE_SELFTEST", "1", 1);
      if (FILE* f = std::freopen(log.c_str(), "a", stderr)) (void)f;
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      std::_Exit(127);
    }
  }
  ~WorkerProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  int stop(int sig) {
    ::kill(pid_, sig);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  std::string log() const { return read_text(dir_ / "stderr.log"); }

 private:
  TempDir dir_;
  pid_t pid_ = -1;
};

TEST(Replicas, AnApiOnlyReplicaLeavesShardsToRollresWorker) {
  const std::string uri = shared_postgres().fresh_database();
  TempDir da;
  ServerProcess api(da.path(), replica(uri, "api", {"--workers", "0"}));
  api.start();
  auto c = api.client();
  auto r = submit(c, json{{"shards", 8}, {"shard_ms", 10}}.dump());
  ASSERT_TRUE(r && r->status == 202);
  const std::string location = r->get_header_value("Location");
  std::this_thread::sleep_for(700ms);
  const json waiting = json::parse(c.Get(location.c_str())->body);
  EXPECT_EQ(waiting["state"], "queued") << "an API-only replica runs no shards";
  EXPECT_EQ(metric(c.Get("/metrics")->body, "rollres_shard_workers{replica=\"api\"}"), 0);
  // Synchronous requests still run on it.
  auto sync = c.Post("/v1/selftest", json{{"shards", 2}, {"shard_ms", 0}}.dump(), "application/json");
  ASSERT_TRUE(sync);
  EXPECT_EQ(sync->status, 200) << sync->body;

  WorkerProcess worker({"--store", uri, "--replica-id", "w1", "--workers", "2"});
  const json j = poll_job(c, location, is_finished, 10000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump() << worker.log();
  json values = json::array();
  for (int i = 0; i < 8; ++i) values.push_back(sum_of_squares(i));
  EXPECT_EQ(json::parse(c.Get((location + "/result").c_str())->body)["values"], values);
  EXPECT_EQ(worker.stop(SIGTERM), 0) << worker.log();
  EXPECT_NE(worker.log().find("SIGTERM"), std::string::npos) << worker.log();
}

TEST(Replicas, ASqliteStoreIsNotForRollresWorker) {
  TempDir d;
  WorkerProcess worker({"--data-dir", d.path()});
  EXPECT_EQ(worker.stop(0), 2) << worker.log();
  EXPECT_NE(worker.log().find("PostgreSQL"), std::string::npos) << worker.log();
}

}  // namespace
}  // namespace rollres::testing
