// Store faults heal without a restart, and the job queue's other guarantees (issue 14): a
// full disk makes the store unwritable, /readyz 503 and submissions 503 with Retry-After,
// and the queue retries until space returns; a store file without a schema is refused; a
// damaged stored result is a named 500 that the log explains, and a damaged shard is
// computed again; a running sweep borrows the reserved worker only while no synchronous
// request waits.
#include <sqlite3.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <utility>

#include "tests/server/server_process.hpp"

namespace rollres::testing {
namespace {

httplib::Result submit(httplib::Client& c, const std::string& body) {
  return c.Post("/v1/selftest", {{"Prefer", "respond-async"}}, body, "application/json");
}

::testing::AssertionResult run_sql(const std::string& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  if (sqlite3_open(db_path.c_str(), &db) != SQLITE_OK) return ::testing::AssertionFailure() << "cannot open " << db_path;
  char* msg = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &msg);
  const std::string why = msg ? msg : "";
  sqlite3_free(msg);
  sqlite3_close(db);
  if (rc != SQLITE_OK) return ::testing::AssertionFailure() << why;
  return ::testing::AssertionSuccess();
}

void expect_values(const json& values, int shards) {
  ASSERT_EQ(values.size(), static_cast<std::size_t>(shards)) << values.dump();
  for (int i = 0; i < shards; ++i) EXPECT_EQ(values[i], sum_of_squares(i)) << i;
}

int status_of(httplib::Client& c, const char* path) {
  auto r = c.Get(path);
  return r ? r->status : -1;
}

// A small tmpfs mounted on a fresh directory (CI runs as root), unmounted at the end.
class SmallDisk {
 public:
  explicit SmallDisk(const std::string& size) {
    ok_ = ::mount("tmpfs", dir_.path().c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
    if (!ok_) why_ = std::strerror(errno);
  }
  ~SmallDisk() {
    if (ok_) ::umount2(dir_.path().c_str(), MNT_DETACH);
  }
  bool ok() const { return ok_; }
  const std::string& why() const { return why_; }
  const std::string& path() const { return dir_.path(); }
  // Writes zeros until the file system is full; returns the bytes written.
  std::size_t fill(const std::string& name) {
    std::FILE* f = std::fopen((dir_ / name).c_str(), "wb");
    if (!f) return 0;
    static const char zeros[16384] = {};
    std::size_t total = 0;
    for (;;) {
      const std::size_t n = std::fwrite(zeros, 1, sizeof zeros, f);
      total += n;
      if (n < sizeof zeros || std::fflush(f) != 0) break;
    }
    std::fclose(f);
    return total;
  }

 private:
  TempDir dir_;
  bool ok_ = false;
  std::string why_;
};

TEST(StoreFaults, AFullDiskMakesTheServiceUnreadyAndTheQueueHealsWhenSpaceReturns) {
  SmallDisk disk("4m");
  ASSERT_TRUE(disk.ok()) << "this test mounts a tmpfs to fill it (run as root, as CI does): " << disk.why();
  ServerProcess server(disk.path(), {"--workers", "1"});
  server.start();
  auto c = server.client();
  std::vector<std::string> jobs;
  for (int i = 0; i < 3; ++i) {
    auto r = submit(c, json{{"shards", 10}, {"shard_ms", 60 + i}}.dump());
    ASSERT_TRUE(r && r->status == 202) << (r ? r->body : "no reply");
    jobs.push_back(r->get_header_value("Location"));
  }
  poll_job(c, jobs[0], [](const json& j) { return j["progress"]["done"] >= 1; });
  ASSERT_GT(disk.fill("filler"), 0u);

  // Unwritable: not ready, and submissions get a 503 with Retry-After (nothing is accepted
  // that could not be stored).
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (status_of(c, "/readyz") == 200 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(20ms);
  ASSERT_EQ(status_of(c, "/readyz"), 503) << server.stderr_text();
  auto refused = submit(c, json{{"shards", 1}, {"shard_ms", 1}}.dump());
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 503) << refused->body;
  EXPECT_GE(std::stoi("0" + refused->get_header_value("Retry-After")), 1);
  EXPECT_EQ(json::parse(refused->body)["type"], "https://rollres.dev/problems/not-ready");
  const json stuck = json::parse(c.Get(jobs.back().c_str())->body);
  EXPECT_NE(stuck["state"], "succeeded");

  // Space returns: ready again and every job finishes, without a restart.
  std::filesystem::remove(disk.path() + "/filler");
  for (const auto& loc : jobs) {
    const json j = poll_job(c, loc, is_finished, 30000ms);
    ASSERT_EQ(j["state"], "succeeded") << j.dump() << server.stderr_text();
    expect_values(json::parse(c.Get((loc + "/result").c_str())->body)["values"], 10);
  }
  EXPECT_EQ(status_of(c, "/readyz"), 200);
  auto again = submit(c, json{{"shards", 1}, {"shard_ms", 1}}.dump());
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 202) << again->body;
  const std::string metrics = c.Get("/metrics")->body;
  EXPECT_GT(metric(metrics, "rollres_store_errors_total"), 0) << metrics;
  EXPECT_EQ(metric(metrics, "rollres_store_up"), 1);
  EXPECT_NE(server.stderr_text().find("is available again"), std::string::npos) << server.stderr_text();
}

// Starts a server that must refuse to start; returns its exit code and stderr.
std::pair<int, std::string> refused_start(const std::string& data_dir, std::vector<std::string> flags = {}) {
  ServerProcess s(data_dir, std::move(flags));
  s.spawn();
  const auto code = s.wait_exit(5000ms);
  return {code.value_or(-1), s.stderr_text()};
}

TEST(StoreFaults, AStoreFileWithoutASchemaIsRefusedUnlessInitStore) {
  TempDir dir;
  { std::ofstream empty(dir / "rollres.db"); }
  const auto [code, err] = refused_start(dir.path());
  EXPECT_EQ(code, 1) << err;
  EXPECT_NE(err.find("holds no schema"), std::string::npos) << err;
  EXPECT_NE(err.find("--init-store"), std::string::npos) << err;
  EXPECT_EQ(std::filesystem::file_size(dir / "rollres.db"), 0u);  // left as it was
  {
    ServerProcess s(dir.path(), {"--init-store"});
    s.start();
    auto c = s.client();
    auto r = submit(c, json{{"shards", 2}, {"shard_ms", 1}}.dump());
    ASSERT_TRUE(r && r->status == 202);
    EXPECT_EQ(poll_job(c, r->get_header_value("Location"), is_finished)["state"], "succeeded");
    c.stop();
    EXPECT_EQ(s.stop(SIGTERM), 0);
  }
  ServerProcess s(dir.path());  // a store with its schema needs no flag
  s.start();
}

TEST(StoreFaults, ADamagedStoredResultIsANamed500AndTheLogSaysWhy) {
  TempDir dir;
  std::string edited, binary;
  {
    ServerProcess s(dir.path(), {"--workers", "1"});
    s.start();
    auto c = s.client();
    for (std::string* loc : {&edited, &binary}) {
      auto r = submit(c, json{{"shards", 3}, {"shard_ms", 1}}.dump());
      ASSERT_TRUE(r && r->status == 202);
      *loc = r->get_header_value("Location");
      ASSERT_EQ(poll_job(c, *loc, is_finished)["state"], "succeeded");
    }
    c.stop();
    ASSERT_EQ(s.stop(SIGTERM), 0);
  }
  const std::string id_edited = edited.substr(edited.rfind('/') + 1), id_binary = binary.substr(binary.rfind('/') + 1);
  // One value changed (valid JSON, wrong content); one result replaced by invalid UTF-8.
  ASSERT_TRUE(run_sql(dir / "rollres.db",
                      "UPDATE jobs SET result = replace(result, '[0,1,5]', '[0,1,6]') WHERE id = '" + id_edited +
                          "'; UPDATE jobs SET result = CAST(X'7b2276616c756573223a22ff22' AS TEXT) WHERE id = '" +
                          id_binary + "';"));
  ServerProcess s(dir.path());
  s.start();
  auto c = s.client();
  for (const std::string& loc : {edited, binary}) {
    auto r = c.Get((loc + "/result").c_str());
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 500) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
    const json p = json::parse(r->body);  // valid JSON: no damaged byte is served
    EXPECT_EQ(p["type"], "https://rollres.dev/problems/stored-result-damaged");
    EXPECT_EQ(c.Get(loc.c_str())->status, 200);  // the job itself is still listed
  }
  const std::string log = s.stderr_text();
  for (const std::string& id : {id_edited, id_binary}) {
    const auto at = log.find("job " + id);
    ASSERT_NE(at, std::string::npos) << log;
    EXPECT_NE(log.find("SHA-256", at), std::string::npos) << log;
  }
}

TEST(StoreFaults, ADamagedShardResultIsComputedAgain) {
  TempDir dir;
  std::string location;
  {
    ServerProcess s(dir.path(), {"--workers", "1"});
    s.start();
    auto c = s.client();
    auto r = submit(c, json{{"shards", 12}, {"shard_ms", 50}}.dump());
    ASSERT_TRUE(r && r->status == 202);
    location = r->get_header_value("Location");
    poll_job(c, location, [](const json& j) { return j["progress"]["done"] >= 3; });
    ASSERT_EQ(s.stop(SIGKILL), 128 + SIGKILL);
  }
  ASSERT_TRUE(run_sql(dir / "rollres.db", "UPDATE shards SET result = '{\"index\":1,\"value\":999}' WHERE idx = 1;"));
  ServerProcess s(dir.path(), {"--workers", "1"});
  s.start();
  auto c = s.client();
  const json j = poll_job(c, location, is_finished, 8000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump() << s.stderr_text();
  expect_values(json::parse(c.Get((location + "/result").c_str())->body)["values"], 12);
  EXPECT_NE(s.stderr_text().find("computed again"), std::string::npos) << s.stderr_text();
}

// The time a synchronous request took, and its status.
std::pair<double, int> timed_sync_request(httplib::Client& c) {
  const auto t0 = std::chrono::steady_clock::now();
  auto sync = c.Post("/v1/selftest", json{{"shards", 1}, {"shard_ms", 0}}.dump(), "application/json");
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), sync ? sync->status : 0};
}

// Waits (up to 5 s) until `pred` holds of /metrics' value `name`; returns the last value.
double wait_for_metric(httplib::Client& c, const char* name, const std::function<bool(double)>& pred) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  double v = metric(c.Get("/metrics")->body, name);
  while (!pred(v) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
    v = metric(c.Get("/metrics")->body, name);
  }
  return v;
}

// Submits a selftest sweep to a server with two workers and waits until both run its shards
// (the reserved one borrowed one); its Location, or "" when either did not happen.
std::string submit_on_both_workers(httplib::Client& c, int shards, int shard_ms) {
  auto r = submit(c, json{{"shards", shards}, {"shard_ms", shard_ms}}.dump());
  if (!r || r->status != 202) return "";
  if (wait_for_metric(c, "rollres_shards_running", [](double v) { return v >= 2; }) != 2) return "";
  return r->get_header_value("Location");
}

TEST(SyncReservation, ASweepBorrowsTheReservedWorkerAndGivesItBackToASynchronousRequest) {
  // Two workers: one is reserved for synchronous requests (the default, a quarter rounded
  // up). While none waits, a sweep of 30 s shards runs on both; a small request cancels the
  // borrowed shard (released, to run again) and is answered at once instead of after a
  // shard. By the event, not this machine's speed: a request that waited for a shard would
  // wait some 25 s or more, and the bound (10 s) is far from both.
  TempDir dir;
  ServerProcess server(dir.path(), {"--workers", "2"});
  server.start();
  auto c = server.client();
  const std::string location = submit_on_both_workers(c, 4, 30000);
  ASSERT_NE(location, "") << "the reserved worker did not borrow a shard while no synchronous request waited";
  EXPECT_EQ(metric(c.Get("/metrics")->body, "rollres_shard_workers"), 1);
  for (int i = 1; i <= 3; ++i) {
    const auto [waited, status] = timed_sync_request(c);
    EXPECT_EQ(status, 200);
    EXPECT_LT(waited, 10.0) << "a synchronous request waited for a 30 s shard";
    EXPECT_EQ(metric(c.Get("/metrics")->body, "rollres_shard_yields_total"), i);
    EXPECT_EQ(wait_for_metric(c, "rollres_shards_running", [](double v) { return v >= 2; }), 2)
        << "the reserved worker did not borrow a shard again";
  }
  c.Delete(location.c_str());
}

TEST(SyncReservation, AJobWhoseShardsWereYieldedFinishesWithEveryValue) {
  // Shards of 1.5 s on two workers, and a synchronous request every 0.4 s for the job's first
  // seconds: borrowed shards are given back and run again, and the job's result is whole.
  TempDir dir;
  ServerProcess server(dir.path(), {"--workers", "2"});
  server.start();
  auto c = server.client();
  const std::string location = submit_on_both_workers(c, 6, 1500);
  ASSERT_NE(location, "");
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(timed_sync_request(c).second, 200);
    std::this_thread::sleep_for(400ms);
  }
  EXPECT_GE(metric(c.Get("/metrics")->body, "rollres_shard_yields_total"), 1);
  const json j = poll_job(c, location, is_finished, 30000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump() << server.stderr_text();
  expect_values(json::parse(c.Get((location + "/result").c_str())->body)["values"], 6);
}

TEST(SyncReservation, WithEveryWorkerReservedNoShardRuns) {
  TempDir dir;
  ServerProcess server(dir.path(), {"--workers", "2", "--sync-reserved-workers", "2"});
  server.start();
  auto c = server.client();
  auto r = submit(c, json{{"shards", 2}, {"shard_ms", 0}}.dump());
  ASSERT_TRUE(r && r->status == 202);
  std::this_thread::sleep_for(1500ms);  // idle workers poll at least every 2 s; claims are at once
  EXPECT_EQ(metric(c.Get("/metrics")->body, "rollres_shard_workers"), 0);
  EXPECT_EQ(metric(c.Get("/metrics")->body, "rollres_shards_completed_total"), 0);
  EXPECT_EQ(timed_sync_request(c).second, 200);
}

}  // namespace
}  // namespace rollres::testing
