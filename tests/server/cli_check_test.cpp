// `rollres check`: exit status, JUnit output and invalid designs, called in-process through
// run_check (what main() calls for `rollres check`), and through the binary for its parsing.
#include "server/cli_check.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <fstream>

#include "tests/server/server_process.hpp"
#include "tests/support/wire_case.hpp"
#include "tests/support/xml_summary.hpp"

namespace rollres::server {
namespace {

using json = nlohmann::json;

// A directory of this test process's own. ::testing::TempDir() is /tmp, shared by every test
// process on the machine (other checkouts' suites too): fixed names there raced, a
// concurrent run removing or rewriting usage_junit.xml between this test's write and read.
const std::string& scratch() {
  static const rollres::testing::TempDir dir;
  return dir.path();
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = scratch() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

int check(const std::vector<std::string>& words) {
  CheckOptions o;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i] == "--junit") o.junit = words[++i];
    else if (words[i] == "--output") o.output = words[++i];
    else if (words[i] == "--quiet") o.quiet = true;
    else if (words[i] == "--server") o.server = words[++i];
    else if (words[i] == "--token-file") o.token_file = words[++i];
    else o.design = words[i];
  }
  return run_check(o);
}

int binary(const std::string& args, const std::string& env = {}) {
  int status = 0;
  rollres::testing::run_command((env.empty() ? "" : "env " + env + " ") + std::string(ROLLRES_BINARY) + " " + args +
                                    " >/dev/null 2>&1 </dev/null",
                                &status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The one failed testcase of a check that could not judge the design, containing `why`.
void expect_one_failed_case(const std::string& junit, const std::string& why) {
  const json s = rollres::testing::junit_summary(junit);
  ASSERT_EQ(s["suites"].size(), 1u) << s.dump();
  const json& cases = s["suites"][0]["cases"];
  ASSERT_EQ(cases.size(), 1u) << s.dump();
  EXPECT_EQ(cases[0]["outcome"], "failure");
  EXPECT_NE(cases[0]["message"].get<std::string>().find(why), std::string::npos) << cases[0].dump();
}

TEST(CliCheck, UsageAndUnreadableFilesExitTwoAndStillWriteJunit) {
  const std::string junit = scratch() + "/usage_junit.xml";
  std::remove(junit.c_str());
  EXPECT_EQ(check({"/nonexistent/design.json", "--junit", junit}), 2);
  expect_one_failed_case(junit, "cannot read /nonexistent/design.json");
  std::remove(junit.c_str());
  EXPECT_EQ(binary("check a.json --bogus --junit " + junit), 2);
  expect_one_failed_case(junit, "--bogus");
  std::remove(junit.c_str());
  EXPECT_EQ(binary("check --junit " + junit), 2);
  expect_one_failed_case(junit, "design is required");
  EXPECT_EQ(binary("check"), 2);
}

TEST(CliCheck, InvalidDesignExitsTwoWithTheProblemAsAFailedTestCase) {
  json d = rollres::testing::minimal_wire_case();
  d["criteria"] = {{{"kind", "max_alpha_t"}}};  // the limit is missing
  const std::string out = scratch() + "/invalid_out.json";
  const std::string junit = scratch() + "/invalid_junit.xml";
  std::remove(junit.c_str());
  EXPECT_EQ(check({write_temp("invalid.json", d.dump()), "--output", out, "--quiet", "--junit", junit}), 2);
  const json p = json::parse(read_file(out));
  EXPECT_EQ(p["status"], 422);
  EXPECT_EQ(p["errors"][0]["pointer"], "/criteria/0/max_alpha_t_deg");
  expect_one_failed_case(junit, "/criteria/0/max_alpha_t_deg");
  // The same through the binary, with the JUnit path from the environment.
  std::remove(junit.c_str());
  EXPECT_EQ(binary("check " + write_temp("invalid.json", d.dump()) + " --quiet", "ROLLRES_CHECK_JUNIT=" + junit), 2);
  expect_one_failed_case(junit, "/criteria/0/max_alpha_t_deg");
}

TEST(CliCheck, FailingDesignExitsOneAndJunitNamesEachCriterion) {
  json d = rollres::testing::minimal_wire_case();
  d["criteria"] = {{{"kind", "max_alpha_t"}, {"name", "alpha_T under 10 deg"}, {"max_alpha_t_deg", 10.0}},
                   {{"kind", "no_lock_in"}, {"name", "no lock-in"}},
                   {{"kind", "max_alpha_t"}, {"name", "alpha_T under 1e-6 deg"}, {"max_alpha_t_deg", 1e-6}}};
  const std::string junit = scratch() + "/cli_junit.xml";
  const std::string out = scratch() + "/cli_out.json";
  const int rc = check({write_temp("design.json", d.dump()), "--junit", junit, "--output", out, "--quiet"});
  const json res = json::parse(read_file(out));
  EXPECT_EQ(rc, res["passed"].get<bool>() ? 0 : 1);
  EXPECT_EQ(rc, 1);
  const json s = rollres::testing::junit_summary(junit);
  ASSERT_EQ(s["suites"].size(), 1u);
  const json& cases = s["suites"][0]["cases"];
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[0]["name"], "alpha_T under 10 deg");
  EXPECT_EQ(cases[1]["name"], "no lock-in");
  EXPECT_EQ(cases[2]["name"], "alpha_T under 1e-6 deg");
  // The case trims at a few hundredths of a degree (its motion result): far above 1e-6 deg.
  EXPECT_EQ(cases[2]["outcome"], "failure");
  EXPECT_NE(cases[2]["message"].get<std::string>().find("above the limit"), std::string::npos);
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string status = res["criteria"][i]["status"];
    EXPECT_EQ(cases[i]["outcome"], status == "pass" ? "pass" : status == "fail" ? "failure" : "error");
  }
  EXPECT_EQ(cases[0]["outcome"], "pass");  // trims at hundredths of a degree
}

// --server: the same check on a running server gives the same verdict as in-process, and a
// server that does not answer fails the check (exit 1) with the JUnit file saying so.
TEST(CliCheck, ChecksOnARunningServer) {
  json d = rollres::testing::minimal_wire_case();
  d["criteria"] = {{{"kind", "max_alpha_t"}, {"name", "alpha_T under 10 deg"}, {"max_alpha_t_deg", 10.0}},
                   {{"kind", "max_alpha_t"}, {"name", "alpha_T under 1e-6 deg"}, {"max_alpha_t_deg", 1e-6}}};
  const std::string design = write_temp("remote.json", d.dump());
  rollres::testing::TempDir data;
  rollres::testing::ServerProcess server(data.path());
  server.start();
  const std::string url = "http://127.0.0.1:" + std::to_string(server.port());
  const std::string local_out = scratch() + "/local.json", remote_out = scratch() + "/remote_out.json";
  const std::string junit = scratch() + "/remote_junit.xml";
  EXPECT_EQ(check({design, "--output", local_out, "--quiet"}), 1);
  EXPECT_EQ(check({design, "--output", remote_out, "--quiet", "--server", url, "--junit", junit}), 1);
  const json local = json::parse(read_file(local_out)), remote = json::parse(read_file(remote_out));
  EXPECT_EQ(remote["provenance"]["request_sha256"], local["provenance"]["request_sha256"]);
  ASSERT_EQ(remote["criteria"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(remote["criteria"][i]["status"], local["criteria"][i]["status"]);
  EXPECT_EQ(rollres::testing::junit_summary(junit)["suites"][0]["cases"].size(), 2u);
  // It ran as a job (Prefer: respond-async), which no synchronous wall-clock limit stops: a
  // check of an envelope or a Monte Carlo may take longer than --sync-wall-limit-s.
  auto c = server.client();
  const auto jobs = c.Get("/v1/jobs");
  ASSERT_TRUE(jobs);
  const json listed = json::parse(jobs->body);
  ASSERT_EQ(listed.at("jobs").size(), 1u) << jobs->body;
  EXPECT_EQ(listed["jobs"][0].at("analysis"), "checks");
  EXPECT_EQ(listed["jobs"][0].at("state"), "succeeded");
  EXPECT_EQ(listed["jobs"][0].at("request_sha256"), local["provenance"]["request_sha256"]);
  server.stop(SIGTERM);
  EXPECT_EQ(check({design, "--quiet", "--server", url, "--junit", junit}), 1);
  expect_one_failed_case(junit, "no answer from " + url);
}

// Against a server run with --auth-token-file: --token-file takes the token from a file of
// the server's own format (comments and blank lines skipped), or ROLLRES_TOKEN_FILE does;
// without it, or with a wrong one, the check exits 2 saying the server refused, and the JUnit
// file says so too.
TEST(CliCheck, ChecksOnAServerThatNeedsAToken) {
  json d = rollres::testing::minimal_wire_case();
  d["criteria"] = {{{"kind", "max_alpha_t"}, {"name", "alpha_T under 10 deg"}, {"max_alpha_t_deg", 10.0}}};
  rollres::testing::TempDir dir;
  const std::string design = dir.path() + "/design.json", junit = dir.path() + "/junit.xml";
  const std::string tokens = dir.path() + "/tokens", wrong = dir.path() + "/wrong", empty = dir.path() + "/empty";
  std::ofstream(design) << d.dump();
  std::ofstream(tokens) << "# CI\n\n  check-token.7  \nsecond-token\n";
  std::ofstream(wrong) << "not-the-token\n";
  std::ofstream(empty) << "# nothing here\n\n";
  rollres::testing::ServerProcess server(dir.path() + "/data", {"--workers", "1", "--auth-token-file", tokens});
  server.start();
  const std::string url = "http://127.0.0.1:" + std::to_string(server.port());
  const int passed_or_failed = check({design, "--quiet", "--server", url, "--token-file", tokens, "--junit", junit});
  EXPECT_TRUE(passed_or_failed == 0 || passed_or_failed == 1) << passed_or_failed;
  EXPECT_EQ(passed_or_failed, check({design, "--quiet"})) << "the verdict of the same design checked here";
  EXPECT_EQ(rollres::testing::junit_summary(junit)["suites"][0]["cases"].size(), 1u);
  EXPECT_EQ(binary("check " + design + " --quiet --server " + url, "ROLLRES_TOKEN_FILE=" + tokens), passed_or_failed)
      << "the token file from ROLLRES_TOKEN_FILE";
  EXPECT_EQ(binary("check " + design + " --quiet --server " + url), 2);
  EXPECT_EQ(check({design, "--quiet", "--server", url, "--junit", junit}), 2);
  expect_one_failed_case(junit, "401");
  EXPECT_EQ(check({design, "--quiet", "--server", url, "--token-file", wrong, "--junit", junit}), 2);
  expect_one_failed_case(junit, "401");
  EXPECT_EQ(check({design, "--quiet", "--server", url, "--token-file", empty, "--junit", junit}), 2);
  expect_one_failed_case(junit, "holds no token");
}

}  // namespace
}  // namespace rollres::server
