// /v1/monte-carlo as a job on real server processes: the result is byte for byte the same with
// 1 and 2 workers, and after a SIGKILL mid-job and a restart; progress counts samples; every
// run is counted in /metrics.
#include <algorithm>
#include <sstream>

#include "api/dispatch.hpp"
#include "api/units_us.hpp"
#include "tests/server/server_process.hpp"

namespace rollres::testing {
namespace {

constexpr long kSamples = 120;
constexpr long kShard = 6;  // 20 shards
constexpr long kListed = 10;  // samples listed in the result; the CSV has every one

// A normal distribution, its parameters in `unit` ("_m", "_deg" or "").
json normal(double mean, double sigma, const std::string& unit = "") {
  return {{"distribution", "normal"}, {"mean" + unit, mean}, {"sigma" + unit, sigma}};
}

std::string mc_body() {
  json c = json::parse(api::example("aerobee150"));
  c["options"] = {{"aero_model", "linear"},
                  {"samples", kSamples},
                  {"shard_size", kShard},
                  {"seed", 3},
                  {"listed_samples", kListed},
                  {"dispersions",
                   {{"cg_offset", {{"y", normal(0.0, 0.004, "_m")}, {"z", normal(0.0, 0.004, "_m")}}},
                    {"thrust_misalignment", {{"magnitude", normal(0.3, 0.05, "_deg")}}},
                    {"mass_scale", normal(1.0, 0.02)}}}};
  return c.dump();
}

// The job's result bytes; `before_finish` runs on the submitted job's Location first.
template <class Before>
std::string run_job(ServerProcess& s, Before before_finish) {
  auto c = s.client();
  auto r = c.Post("/v1/monte-carlo", mc_body(), "application/json");
  EXPECT_TRUE(r && r->status == 202) << (r ? r->body : std::string("no reply"));
  if (!r || r->status != 202) return "";
  const std::string location = r->get_header_value("Location");
  if (!before_finish(location)) return location;
  // A bound on the event (the job's end), not on the machine's speed.
  const json j = poll_job(c, location, is_finished, 600'000ms);
  EXPECT_EQ(j["state"], "succeeded") << j.dump();
  EXPECT_EQ(j["progress"]["work"]["unit"], "samples") << j.dump();
  EXPECT_EQ(j["progress"]["work"]["done"], kSamples);
  EXPECT_EQ(j["progress"]["work"]["total"], kSamples);
  auto res = c.Get((location + "/result").c_str());
  return res && res->status == 200 ? res->body : std::string();
}

std::string result_with_workers(const char* workers) {
  TempDir dir;
  ServerProcess s(dir.path(), {"--workers", workers});
  s.start();
  return run_job(s, [](const std::string&) { return true; });
}

TEST(MonteCarloJobs, OneAndTwoWorkersGiveTheSameBytes) {
  {  // every sample is one motion run in /metrics
    TempDir dir;
    ServerProcess s(dir.path(), {"--workers", "2"});
    s.start();
    std::string location;
    const std::string result = run_job(s, [&](const std::string& l) {
      location = l;
      return true;
    });
    ASSERT_FALSE(result.empty());
    auto c = s.client();
    EXPECT_EQ(counter(c.Get("/metrics")->body, "rollres_motion_runs_total"), kSamples);
    // The result lists kListed samples; its CSV, made from the shards the store kept, has
    // them all, and its head is the listed samples' CSV.
    EXPECT_EQ(json::parse(result)["samples"]["index"].size(), static_cast<std::size_t>(kListed));
    auto csv = c.Get((location + "/result").c_str(), {{"Accept", "text/csv"}});
    ASSERT_TRUE(csv && csv->status == 200) << (csv ? csv->body : std::string("no reply"));
    EXPECT_EQ(std::count(csv->body.begin(), csv->body.end(), '\n'), kSamples + 1);
    const std::string head = api::render("monte-carlo", result, api::Format::csv).body;
    EXPECT_EQ(csv->body.compare(0, head.size(), head), 0) << head.substr(0, 300);
    // Sent as it is written, a page of shards at a time (20 shards: more than one page), with
    // the rows in sample order; in US units, the same table as the whole-table conversion.
    EXPECT_EQ(csv->get_header_value("Transfer-Encoding"), "chunked");
    EXPECT_FALSE(csv->has_header("Content-Length"));
    std::istringstream rows(csv->body);
    std::string line;
    std::getline(rows, line);
    for (long i = 0; std::getline(rows, line); ++i) EXPECT_EQ(line.substr(0, line.find(',')), std::to_string(i));
    auto us = c.Get((location + "/result").c_str(), {{"Accept", "text/csv"}, {"Accept-Units", "us"}});
    ASSERT_TRUE(us && us->status == 200) << (us ? us->body : std::string("no reply"));
    EXPECT_EQ(us->body, api::units::csv_to_us(csv->body));
    EXPECT_NE(us->body, csv->body);  // the example's dispersions include a c.g. offset in m
  }
  const std::string one = result_with_workers("1");
  const std::string two = result_with_workers("2");
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(one, two);
  const json r = json::parse(one);
  EXPECT_EQ(r["samples_done"], kSamples);
  EXPECT_EQ(r["shards_done"], kSamples / kShard);
}

TEST(MonteCarloJobs, SigkillMidJobAndResumeGiveTheSameBytes) {
  TempDir dir;
  std::string location;
  long done_before = 0;
  {
    ServerProcess s(dir.path(), {"--workers", "1"});
    s.start();
    location = run_job(s, [&](const std::string& loc) {
      auto c = s.client();
      const json mid = poll_job(c, loc, [](const json& j) { return j["progress"]["done"] >= 3 || is_finished(j); }, 600'000ms);
      done_before = mid["progress"]["done"];
      return false;  // kill it instead
    });
    ASSERT_LT(done_before, kSamples / kShard) << "the job finished before the kill; the test saw nothing resume";
    ASSERT_EQ(s.stop(SIGKILL), 128 + SIGKILL);
  }
  ServerProcess again(dir.path(), {"--workers", "2"});
  again.start();
  auto c = again.client();
  const json j = poll_job(c, location, is_finished, 600'000ms);
  ASSERT_EQ(j["state"], "succeeded") << j.dump() << again.stderr_text();
  // Only unfinished shards were run again, each counted once per sample in /metrics.
  const double redone = counter(c.Get("/metrics")->body, "rollres_shards_completed_total");
  EXPECT_LE(redone, kSamples / kShard - done_before);
  auto res = c.Get((location + "/result").c_str());
  ASSERT_TRUE(res && res->status == 200);
  EXPECT_EQ(res->body, result_with_workers("2"));
}

}  // namespace
}  // namespace rollres::testing
