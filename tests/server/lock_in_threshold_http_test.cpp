// POST /v1/lock-in-threshold against a real server: always a job (202 without Prefer), its
// progress counts runs besides orientations (progress.work, unit "runs", no total known in
// advance), and /metrics' rollres_motion_runs_total grows by the runs the result reports.
#include "tests/server/server_process.hpp"
#include "tests/support/lock_in_wire_case.hpp"

namespace rollres::testing {
namespace {

class LockInThresholdHttp : public SharedServerTest<LockInThresholdHttp> {
 public:
  static std::unique_ptr<ServerProcess> make_server(const TempDir& dir) {
    return std::make_unique<ServerProcess>(dir.path(), std::vector<std::string>{"--workers", "1"});
  }
};

// The constant-conditions lock-in vehicle (tests/support/known_cases lock_in_case), two
// orientations, runs released from the steady resonant state for 100 s.
json threshold_request() {
  json body = lock_in_case_json();
  body["options"]["orientations"] = 2;
  body["options"]["motion"] = {
      {"t_start_s", 0}, {"t_end_s", 100}, {"initial", {{"start", "steady_resonant"}}}, {"lock_in_duration_s", 100}};
  return body;
}

TEST_F(LockInThresholdHttp, AJobWhoseProgressAndMetricsCountItsRuns) {
  auto c = server_->client();
  const double before = counter(c.Get("/metrics")->body, "rollres_motion_runs_total");
  auto r = c.Post("/v1/lock-in-threshold", threshold_request().dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  const std::string location = r->get_header_value("Location");
  // A bound on the event, not a timing: the job is small, the bound generous.
  const json job = poll_job(c, location, is_finished, std::chrono::minutes(10));
  ASSERT_EQ(job.value("state", ""), "succeeded") << job.dump();
  auto res = c.Get((location + "/result").c_str());
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  const json result = json::parse(res->body);
  const long runs = result.at("runs");
  ASSERT_GT(runs, 2);
  EXPECT_EQ(job["progress"]["done"], 2);
  EXPECT_EQ(job["progress"]["total"], 2);
  EXPECT_EQ(job["progress"]["work"], (json{{"unit", "runs"}, {"done", runs}, {"total", nullptr}})) << job.dump();
  const double after = counter(c.Get("/metrics")->body, "rollres_motion_runs_total");
  EXPECT_EQ(after - before, static_cast<double>(runs));
}

}  // namespace
}  // namespace rollres::testing
