// `rollres run`: the same facade call as the server, from the command line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace {

struct Output {
  int code = -1;
  std::string out;
};

Output sh(const std::string& args) {
  Output o;
  const std::string cmd = std::string(ROLLRES_BINARY) + " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return o;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) o.out.append(buf, n);
  const int status = pclose(p);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

const std::string kExample = std::string(ROLLRES_SOURCE_DIR) + "/examples/aerobee150.json";

TEST(Cli, RunPrintsTheResultWithProvenance) {
  const Output o = sh("run motion " + kExample);
  ASSERT_EQ(o.code, 0) << o.out.substr(0, 300);
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j.at("provenance").at("analysis"), "motion");
  EXPECT_EQ(j.at("provenance").at("request_sha256").get<std::string>().size(), 64u);
}

TEST(Cli, FormatCsvAndSvg) {
  const Output csv = sh("run motion " + kExample + " --format csv");
  ASSERT_EQ(csv.code, 0);
  EXPECT_EQ(csv.out.rfind("time_s,", 0), 0u);
  const Output svg = sh("run motion " + kExample + " --format=svg");
  ASSERT_EQ(svg.code, 0);
  EXPECT_EQ(svg.out.rfind("<svg", 0), 0u);
  EXPECT_EQ(sh("run motion " + kExample + " --format xml").code, 2);
}

TEST(Cli, InvalidCaseExitsOneWithProblemJson) {
  const std::string bad = ::testing::TempDir() + "/bad_case.json";
  std::ofstream(bad) << R"({"vehicle": {"colour": "red"}})";
  const Output o = sh("run motion " + bad);
  EXPECT_EQ(o.code, 1);
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j.at("status"), 422);
  EXPECT_FALSE(j.at("errors").empty());
}

TEST(Cli, MisuseExitsTwo) {
  EXPECT_EQ(sh("run motion /no/such/file.json").code, 2);
  EXPECT_EQ(sh("frobnicate").code, 2);
  EXPECT_EQ(sh("--version").code, 0);
  EXPECT_EQ(sh("--help").code, 0);
  // Help after a subcommand is help, not an unknown option; it names every analysis.
  for (const char* cmd : {"serve --help", "run --help", "check -h", "serve --port 9 --help"}) {
    const auto o = sh(cmd);
    EXPECT_EQ(o.code, 0) << cmd;
    EXPECT_NE(o.out.find("analyses: motion resonance cg-tolerance"), std::string::npos) << cmd << ": " << o.out;
  }
  EXPECT_EQ(sh("serve --no-such-flag").code, 2);
}

}  // namespace
