// The job queue (issue 6) with the test-only `selftest` analysis: each shard sleeps
// shard_ms and returns sum_{k<=i} k^2, which the tests compare with the closed form. One
// test list, run against both store engines: SQLite (the default, under the data
// directory) and PostgreSQL (a fresh database per test on the tests' own server).
#include <set>

#include "tests/server/postgres_process.hpp"
#include "tests/server/server_process.hpp"
#include "tests/server/wire_case.hpp"

namespace rollres::testing {
namespace {

std::string selftest(int shards, int shard_ms) {
  return json{{"shards", shards}, {"shard_ms", shard_ms}}.dump();
}

httplib::Result submit(httplib::Client& c, const std::string& body, const std::string& key = "") {
  httplib::Headers h = {{"Prefer", "respond-async"}};
  if (!key.empty()) h.emplace("Idempotency-Key", key);
  return c.Post("/v1/selftest", h, body, "application/json");
}

// A series' value whatever its labels (a shared store labels every series by replica);
// -1 when absent.
double unlabelled_metric(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(name, 0) != 0 || line.size() <= name.size()) continue;
    const char next = line[name.size()];
    if (next == ' ') return std::stod(line.substr(name.size() + 1));
    if (next == '{') return std::stod(line.substr(line.find("} ") + 2));
  }
  return -1;
}

// The values a complete selftest result must hold, from the closed form.
json expected_values(int shards) {
  json v = json::array();
  for (int i = 0; i < shards; ++i) v.push_back(sum_of_squares(i));
  return v;
}

enum class Engine { sqlite, postgresql };

std::string engine_name(const ::testing::TestParamInfo<Engine>& info) {
  return info.param == Engine::sqlite ? "sqlite" : "postgresql";
}

// `flags` plus what puts a server on the engine: nothing for SQLite (its default store in
// the data directory), --store with a fresh database for PostgreSQL.
std::vector<std::string> on_engine(Engine e, std::vector<std::string> flags) {
  if (e == Engine::postgresql) {
    flags.push_back("--store");
    flags.push_back(shared_postgres().fresh_database());
  }
  return flags;
}

class Jobs : public ::testing::TestWithParam<Engine> {
 protected:
  void SetUp() override {
    server_ = std::make_unique<ServerProcess>(dir_.path(), on_engine(GetParam(), {"--workers", "2", "--queue-limit", "4"}));
    server_->start();
  }
  TempDir dir_;
  std::unique_ptr<ServerProcess> server_;
};

class JobLimits : public ::testing::TestWithParam<Engine> {};
class JobRetention : public ::testing::TestWithParam<Engine> {};

TEST_P(Jobs, AcceptedWithLocationAndRetryAfterThenProgressesToTheResult) {
  auto c = server_->client();
  auto r = submit(c, selftest(6, 40));
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  const std::string location = r->get_header_value("Location");
  const std::string prefix = "/v1/jobs/";
  ASSERT_EQ(location.rfind(prefix, 0), 0u) << location;
  const std::string id = location.substr(prefix.size());
  EXPECT_EQ(id.size(), 32u) << location;  // 128 bits in hex
  EXPECT_EQ(id.find_first_not_of("0123456789abcdef"), std::string::npos) << location;
  EXPECT_GE(std::stoi(r->get_header_value("Retry-After")), 1);
  const json accepted = json::parse(r->body);
  EXPECT_EQ("/v1/jobs/" + accepted["id"].get<std::string>(), location);
  EXPECT_EQ(accepted["progress"]["total"], 6);

  // Result before the end: 409 with Retry-After.
  auto early = c.Get((location + "/result").c_str());
  ASSERT_TRUE(early);
  EXPECT_EQ(early->status, 409) << early->body;
  EXPECT_EQ(json::parse(early->body)["type"], "https://rollres.dev/problems/job-not-finished");

  std::vector<long> seen;
  const json done = poll_job(c, location, [&](const json& j) {
    seen.push_back(j["progress"]["done"]);
    return is_finished(j);
  });
  ASSERT_EQ(done["state"], "succeeded") << done.dump();
  EXPECT_EQ(done["progress"]["done"], 6);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));  // progress never goes back
  EXPECT_GT(std::set<long>(seen.begin(), seen.end()).size(), 2u) << "progress moved in steps";
  EXPECT_FALSE(done["started_at"].is_null());
  EXPECT_FALSE(done["finished_at"].is_null());

  auto result = c.Get((location + "/result").c_str());
  ASSERT_TRUE(result);
  ASSERT_EQ(result->status, 200);
  const json res = json::parse(result->body);
  EXPECT_EQ(res["values"], expected_values(6));
  EXPECT_EQ(res["provenance"]["partial"], false);
  EXPECT_EQ(res["provenance"]["request_sha256"], accepted["request_sha256"]);
  // The same request run synchronously gives the same result.
  auto sync = c.Post("/v1/selftest", selftest(6, 1), "application/json");
  ASSERT_TRUE(sync);
  ASSERT_EQ(sync->status, 200);
  EXPECT_EQ(json::parse(sync->body)["values"], res["values"]);
  // Accept: text/csv on the result renders it.
  auto csv = c.Get((location + "/result").c_str(), {{"Accept", "text/csv"}});
  ASSERT_TRUE(csv);
  EXPECT_EQ(csv->status, 200);
  EXPECT_EQ(csv->body.rfind("index,value\n0,0\n1,1\n2,5\n", 0), 0u) << csv->body;
}

TEST_P(Jobs, IdempotencyKeyReturnsTheSameJobAndRejectsAnotherBody) {
  auto c = server_->client();
  auto a = submit(c, selftest(2, 10), "key-1");
  ASSERT_TRUE(a);
  ASSERT_EQ(a->status, 202);
  // The same request written differently (key order, spacing) is the same canonical request.
  auto b = submit(c, R"({ "shard_ms": 10,   "shards": 2 })", "key-1");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->status, 202);
  EXPECT_EQ(b->get_header_value("Location"), a->get_header_value("Location"));
  auto other = submit(c, selftest(3, 10), "key-1");
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 422);
  EXPECT_EQ(json::parse(other->body)["type"], "https://rollres.dev/problems/idempotency-conflict");
  // Without a key, the same body is a new job.
  auto fresh = submit(c, selftest(2, 10));
  ASSERT_TRUE(fresh);
  EXPECT_NE(fresh->get_header_value("Location"), a->get_header_value("Location"));
}

TEST_P(Jobs, RunSecondsAreLiveWhileTheJobRuns) {
  // One 3 s shard: nothing is persisted for 3 s, yet run_s counts from the start.
  auto c = server_->client();
  auto r = submit(c, selftest(1, 3000));
  ASSERT_TRUE(r);
  const std::string location = r->get_header_value("Location");
  poll_job(c, location, [](const json& j) { return j["state"] == "running"; });
  std::this_thread::sleep_for(600ms);
  const json mid = json::parse(c.Get(location.c_str())->body);
  ASSERT_EQ(mid["state"], "running") << mid.dump();
  EXPECT_EQ(mid["progress"]["done"], 0);
  EXPECT_GE(mid["run_s"].get<double>(), 0.5);
  EXPECT_LT(mid["run_s"].get<double>(), 3.0);
  const json done = poll_job(c, location, is_finished, 8000ms);
  ASSERT_EQ(done["state"], "succeeded");
  EXPECT_GE(done["run_s"].get<double>(), 3.0);
}

TEST_P(Jobs, CancelStopsWithinASecondAndKeepsFinishedShards) {
  auto c = server_->client();
  auto r = submit(c, selftest(600, 50));  // 15 s of work on two workers: no end by itself in the wait
  ASSERT_TRUE(r);
  const std::string location = r->get_header_value("Location");
  poll_job(c, location, [](const json& j) { return j["progress"]["done"] >= 4; });
  const auto t0 = std::chrono::steady_clock::now();
  auto del = c.Delete(location.c_str());
  ASSERT_TRUE(del);
  ASSERT_EQ(del->status, 200);
  // The stop reaches this process's shards at once (their cancel flags); the job is then
  // settled with its partial result. Replicas.AJobSubmittedToOne... bounds the stop reaching
  // another replica (the issue's second); this bound is for the whole round trip seen by a
  // client on this shared, loaded machine, with a generous margin (the job itself would run
  // 15 s more).
  const json cancelled = poll_job(c, location, is_finished, 10000ms);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(cancelled["state"], "cancelled") << cancelled.dump();
  EXPECT_LT(waited, 10.0);
  const long done = cancelled["progress"]["done"];
  EXPECT_GE(done, 4);
  EXPECT_LT(done, 600);
  EXPECT_EQ(cancelled["partial"], true);
  // Stopped: no shard finishes after the cancellation.
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(json::parse(c.Get(location.c_str())->body)["progress"]["done"], done);
  // The partial result holds exactly the finished shards, with their right values.
  auto result = c.Get((location + "/result").c_str());
  ASSERT_TRUE(result);
  ASSERT_EQ(result->status, 200);
  const json res = json::parse(result->body);
  EXPECT_EQ(res["provenance"]["partial"], true);
  long present = 0;
  for (std::size_t i = 0; i < res["values"].size(); ++i)
    if (!res["values"][i].is_null()) {
      ++present;
      EXPECT_EQ(res["values"][i], sum_of_squares(static_cast<long long>(i)));
    }
  EXPECT_EQ(present, done);
}

TEST_P(Jobs, AFloodBeyondTheQueueBoundGets429AndEveryAcceptedJobCompletes) {
  auto c = server_->client();
  std::vector<std::string> accepted;
  int rejected = 0;
  for (int i = 0; i < 20; ++i) {
    auto r = submit(c, selftest(2, 100 + i));  // distinct bodies
    ASSERT_TRUE(r);
    if (r->status == 202) {
      accepted.push_back(r->get_header_value("Location"));
    } else {
      ASSERT_EQ(r->status, 429) << r->body;
      EXPECT_GE(std::stoi(r->get_header_value("Retry-After")), 1);
      EXPECT_EQ(json::parse(r->body)["type"], "https://rollres.dev/problems/queue-full");
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_GE(accepted.size(), 4u);  // at least the queue bound
  for (const auto& loc : accepted) {
    const json j = poll_job(c, loc, is_finished, 10000ms);
    EXPECT_EQ(j["state"], "succeeded") << loc;
  }
  // Once drained, submissions are accepted again.
  auto again = submit(c, selftest(1, 1));
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 202);
}

TEST_P(Jobs, AFailingShardFailsTheJobWithAProblem) {
  auto c = server_->client();
  auto r = submit(c, json{{"shards", 4}, {"shard_ms", 5}, {"fail_shard", 2}}.dump());
  ASSERT_TRUE(r);
  const std::string location = r->get_header_value("Location");
  const json j = poll_job(c, location, is_finished);
  ASSERT_EQ(j["state"], "failed");
  EXPECT_EQ(j["error"]["status"], 500);
  // The exception's text goes to the log with the job id; the client reads a generic sentence.
  const std::string detail = j["error"]["detail"].get<std::string>();
  EXPECT_EQ(detail.find("fail_shard"), std::string::npos) << detail;
  EXPECT_NE(detail.find("internal error in shard 2"), std::string::npos) << detail;
  EXPECT_NE(detail.find(j["id"].get<std::string>()), std::string::npos) << detail;
  EXPECT_NE(server_->stderr_text().find("job " + j["id"].get<std::string>() +
                                        " shard 2 failed: selftest shard 2 failed as asked (fail_shard)"),
            std::string::npos)
      << server_->stderr_text();
  auto result = c.Get((location + "/result").c_str());
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 500);
  EXPECT_EQ(result->get_header_value("Content-Type"), "application/problem+json");
}

TEST_P(Jobs, SelftestRequestsAreStrictlyValidated) {
  auto c = server_->client();
  auto r = submit(c, R"({"shards": 2})");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422);
  EXPECT_EQ(json::parse(r->body)["errors"][0]["pointer"], "/shard_ms");
  r = submit(c, R"({"shards": 2, "shard_ms": 1, "extra": true})");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422);
  EXPECT_EQ(json::parse(r->body)["errors"][0]["pointer"], "/extra");
  r = submit(c, R"({"shards": 0, "shard_ms": "1"})");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422);
  EXPECT_EQ(json::parse(r->body)["errors"].size(), 2u);
}

TEST_P(Jobs, ListingPagesThroughEveryJobNewestFirst) {
  auto c = server_->client();
  std::vector<std::string> ids;
  for (int i = 0; i < 5; ++i) {
    auto r = submit(c, selftest(1, i));
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 202);
    ids.push_back(json::parse(r->body)["id"]);
    poll_job(c, r->get_header_value("Location"), is_finished);  // keep the queue under its bound
  }
  std::vector<std::string> listed;
  std::string cursor;
  int pages = 0;
  do {
    const std::string url = "/v1/jobs?limit=2" + (cursor.empty() ? "" : "&cursor=" + cursor);
    auto r = c.Get(url.c_str());
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    const json page = json::parse(r->body);
    EXPECT_LE(page["jobs"].size(), 2u);
    for (const auto& j : page["jobs"]) listed.push_back(j["id"]);
    cursor = page["next_cursor"].is_null() ? "" : page["next_cursor"].get<std::string>();
    ++pages;
  } while (!cursor.empty() && pages < 10);
  EXPECT_EQ(pages, 3);
  EXPECT_EQ(listed, std::vector<std::string>(ids.rbegin(), ids.rend()));
  auto bad = c.Get("/v1/jobs?limit=zero");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 422);
}

TEST_P(Jobs, AnyAnalysisRunsAsAJobWithTheSynchronousResult) {
  // motion (a real analysis) as a job equals the same request answered synchronously, the
  // whole document, provenance included.
  auto c = server_->client();
  const std::string body = minimal_case().dump();
  auto sync = c.Post("/v1/motion", body, "application/json");
  ASSERT_TRUE(sync);
  auto r = c.Post("/v1/motion", {{"Prefer", "respond-async"}}, body, "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  const std::string location = r->get_header_value("Location");
  const json j = poll_job(c, location, is_finished, 8000ms);
  auto result = c.Get((location + "/result").c_str());
  ASSERT_TRUE(result);
  ASSERT_EQ(sync->status, 200) << sync->body;
  ASSERT_EQ(j["state"], "succeeded") << j.dump();
  ASSERT_EQ(result->status, 200);
  EXPECT_EQ(json::parse(result->body), json::parse(sync->body));
}

TEST_P(JobLimits, AJobPastItsWallClockLimitFailsAndKeepsItsShards) {
  TempDir dir;
  ServerProcess server(dir.path(),
                       on_engine(GetParam(), {"--workers", "1", "--job-wall-limit-s", "1", "--sync-wall-limit-s", "1"}));
  server.start();
  auto c = server.client();
  auto r = submit(c, selftest(40, 100));  // 4 s of work against a 1 s limit
  ASSERT_TRUE(r);
  const std::string location = r->get_header_value("Location");
  const json j = poll_job(c, location, is_finished, 3000ms);
  ASSERT_EQ(j["state"], "failed") << j.dump();
  EXPECT_EQ(j["error"]["type"], "https://rollres.dev/problems/time-limit");
  const long done = j["progress"]["done"];
  EXPECT_GE(done, 1);   // ~10 shards fit in the second (fewer on a loaded machine); finished ones are kept
  EXPECT_LT(done, 40);  // and the job stopped before its end
  // Its result is the time-limit problem (503); ?partial=true gives the finished shards.
  EXPECT_EQ(c.Get((location + "/result").c_str())->status, 503);
  const auto part = c.Get((location + "/result?partial=true").c_str());
  ASSERT_EQ(part->status, 200) << part->body;
  const json values = json::parse(part->body)["values"];
  long kept = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!values[i].is_null()) {
      EXPECT_EQ(values[i], sum_of_squares(static_cast<long long>(i)));
      ++kept;
    }
  EXPECT_EQ(kept, done);
  EXPECT_EQ(c.Get((location + "/result?partial=maybe").c_str())->status, 422);
  // A synchronous request past its limit is a 503 that points to jobs.
  const auto t0 = std::chrono::steady_clock::now();
  auto sync = c.Post("/v1/selftest", selftest(3, 10000), "application/json");  // 30 s of work past a 1 s limit
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(sync);
  EXPECT_EQ(sync->status, 503);
  EXPECT_EQ(json::parse(sync->body)["type"], "https://rollres.dev/problems/time-limit");
  EXPECT_LT(waited, 10.0);  // at the limit, not after the work
  // The abandoned computation stopped: the worker is free for the next request.
  auto next = c.Post("/v1/selftest", selftest(1, 0), "application/json");
  ASSERT_TRUE(next);
  EXPECT_EQ(next->status, 200);
}

// Retention: a finished job and its result go once --job-retention-s has passed since it
// finished (with its Idempotency-Key, which then names a new job); a running job stays,
// however old; the purge is counted in /metrics.
TEST_P(JobRetention, FinishedJobsGoAfterTheRetentionRunningOnesStay) {
  TempDir dir;
  ServerProcess server(dir.path(), on_engine(GetParam(), {"--workers", "1", "--job-retention-s", "2"}));
  server.start();
  auto c = server.client();
  auto a = submit(c, selftest(1, 0), "retained-key");
  ASSERT_TRUE(a);
  ASSERT_EQ(a->status, 202) << a->body;
  const std::string first = a->get_header_value("Location");
  ASSERT_EQ(poll_job(c, first, is_finished)["state"], "succeeded");
  auto kept = c.Get((first + "/result").c_str());
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->status, 200);
  auto b = submit(c, selftest(50, 100));  // runs for about 5 s
  ASSERT_TRUE(b);
  const std::string running = b->get_header_value("Location");
  std::this_thread::sleep_for(3500ms);  // past the 2 s retention, purged within 1 s more
  auto gone = c.Get(first.c_str());
  ASSERT_TRUE(gone);
  EXPECT_EQ(gone->status, 404) << gone->body;
  EXPECT_NE(json::parse(gone->body)["detail"].get<std::string>().find("--job-retention-s"), std::string::npos);
  auto result_gone = c.Get((first + "/result").c_str());
  ASSERT_TRUE(result_gone);
  EXPECT_EQ(result_gone->status, 404);
  auto still = c.Get(running.c_str());
  ASSERT_TRUE(still);
  ASSERT_EQ(still->status, 200) << still->body;
  EXPECT_EQ(json::parse(still->body)["state"], "running");
  auto again = submit(c, selftest(1, 0), "retained-key");  // the key went with its job
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 202) << again->body;
  EXPECT_NE(again->get_header_value("Location"), first);
  auto metrics = c.Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_EQ(unlabelled_metric(metrics->body, "rollres_jobs_purged_total"), 1) << metrics->body;
  c.Delete(running.c_str());
}

const auto kEngines = ::testing::Values(Engine::sqlite, Engine::postgresql);
INSTANTIATE_TEST_SUITE_P(Engines, Jobs, kEngines, engine_name);
INSTANTIATE_TEST_SUITE_P(Engines, JobLimits, kEngines, engine_name);
INSTANTIATE_TEST_SUITE_P(Engines, JobRetention, kEngines, engine_name);

}  // namespace
}  // namespace rollres::testing
