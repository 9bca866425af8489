// `rollres run`: the same facade call as the server, from the command line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include "tests/server/server_process.hpp"

namespace {

struct Output {
  int code = -1;
  std::string out;
};

Output sh(const std::string& args, const std::string& env = {}) {
  Output o;
  const std::string cmd = (env.empty() ? "" : "env " + env + " ") + std::string(ROLLRES_BINARY) + " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return o;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) o.out.append(buf, n);
  const int status = pclose(p);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

// A directory of this test process's own (::testing::TempDir() is /tmp, shared by every
// test process on the machine, other checkouts' suites included).
const std::string& scratch() {
  static const rollres::testing::TempDir dir;
  return dir.path();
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
  // PNG and PDF through librsvg: a real PNG of the page's size (760 px wide at 2x) and a PDF.
  const std::string png = scratch() + "/motion.png";
  ASSERT_EQ(sh("run motion " + kExample + " --format png -o " + png).code, 0);
  std::ifstream in(png, std::ios::binary);
  std::string head(24, '\0');
  in.read(head.data(), 24);
  EXPECT_EQ(head.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const auto be32 = [&](std::size_t at) {
    return (unsigned(static_cast<unsigned char>(head[at])) << 24) | (unsigned(static_cast<unsigned char>(head[at + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(head[at + 2])) << 8) | unsigned(static_cast<unsigned char>(head[at + 3]));
  };
  EXPECT_EQ(be32(16), 1520u);  // IHDR width: 760 SVG px at scale 2
  EXPECT_GT(be32(20), 1520u);  // five plots stacked
  const Output pdf = sh("run motion " + kExample + " --format pdf");
  ASSERT_EQ(pdf.code, 0);
  EXPECT_EQ(pdf.out.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.out.find("/Count 1"), std::string::npos);  // one page
}

TEST(Cli, InvalidCaseExitsTwoWithProblemJson) {
  const std::string bad = scratch() + "/bad_case.json";
  std::ofstream(bad) << R"({"vehicle": {"colour": "red"}})";
  const Output o = sh("run motion " + bad);
  EXPECT_EQ(o.code, 2);  // invalid input, as a usage error
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j.at("status"), 422);
  EXPECT_FALSE(j.at("errors").empty());
}

TEST(Cli, ADeeplyNestedCaseExitsTwoWithAProblemNotACrash) {
  // 200,000 nested arrays (a 1.2 MB file with spaces) once segfaulted `rollres run motion`.
  const std::string deep = scratch() + "/deep_case.json";
  {
    std::ofstream f(deep);
    f << "{\"vehicle\": ";
    for (int i = 0; i < 200000; ++i) f << "[ ";
    for (int i = 0; i < 200000; ++i) f << "] ";
    f << "}";
  }
  const Output o = sh("run motion " + deep);
  EXPECT_EQ(o.code, 2) << o.out.substr(0, 300);
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j.at("status"), 400);
  EXPECT_NE(j.at("detail").get<std::string>().find("deeper than 64 levels"), std::string::npos) << o.out.substr(0, 300);
  EXPECT_EQ(j.at("errors").at(0).at("pointer").get<std::string>().rfind("/vehicle/0/0/", 0), 0u);
}

TEST(Cli, MisuseExitsTwoEverywhere) {
  for (const char* cmd : {"run motion /no/such/file.json", "run nosuch " ROLLRES_SOURCE_DIR "/examples/aerobee150.json",
                          "run", "run motion", "frobnicate", "", "serve --no-such-flag", "serve --port 70000",
                          "serve --port", "check", "check a.json --bogus", "check /no/such/design.json",
                          "run motion - --format xml"})
    EXPECT_EQ(sh(std::string(cmd) + " </dev/null").code, 2) << cmd;
  EXPECT_EQ(sh("--version").code, 0);
  EXPECT_EQ(sh("--version").out, "rollres " ROLLRES_VERSION "\n");
}

// Each command has its own help (exit 0), naming its own options and their environment variables.
TEST(Cli, EachCommandHasItsOwnHelp) {
  const Output top = sh("--help");
  EXPECT_EQ(top.code, 0);
  for (const char* word : {"serve", "run", "check", "analyses: motion resonance cg-tolerance"})
    EXPECT_NE(top.out.find(word), std::string::npos) << word << " in\n" << top.out;
  const Output serve = sh("serve --help");
  EXPECT_EQ(serve.code, 0);
  for (const char* word : {"--port", "ROLLRES_PORT", "--data-dir", "ROLLRES_DATA_DIR", "--job-wall-limit-s"})
    EXPECT_NE(serve.out.find(word), std::string::npos) << word << " in\n" << serve.out;
  EXPECT_EQ(serve.out.find("--junit"), std::string::npos) << serve.out;
  const Output check = sh("check --help");
  EXPECT_EQ(check.code, 0);
  for (const char* word : {"--junit", "--quiet", "--server", "ROLLRES_TOKEN_FILE", "exit status"})
    EXPECT_NE(check.out.find(word), std::string::npos) << word << " in\n" << check.out;
  EXPECT_EQ(check.out.find("--data-dir"), std::string::npos) << check.out;
  const Output run = sh("run -h");
  EXPECT_EQ(run.code, 0);
  for (const char* word : {"--format", "ROLLRES_FORMAT", "analyses: motion resonance cg-tolerance"})
    EXPECT_NE(run.out.find(word), std::string::npos) << word << " in\n" << run.out;
  EXPECT_EQ(sh("serve --port 9 --help").code, 0);
}

// An environment variable sets an option; the flag wins over it.
TEST(Cli, EnvironmentVariablesSetOptions) {
  const Output env = sh("run motion " + kExample, "ROLLRES_FORMAT=csv");
  EXPECT_EQ(env.code, 0);
  EXPECT_EQ(env.out.rfind("time_s,", 0), 0u) << env.out.substr(0, 200);
  const Output flag = sh("run motion " + kExample + " --format svg", "ROLLRES_FORMAT=csv");
  EXPECT_EQ(flag.out.rfind("<svg", 0), 0u) << flag.out.substr(0, 200);
  EXPECT_EQ(sh("serve", "ROLLRES_PORT=notaport").code, 2);
}

}  // namespace
