// POST /v1/import/openrocket on a real server, and `rollres import openrocket` (issue 18):
// both request forms, the imported case posted unchanged to an analysis, and the refusals
// (415, 413, 422 with the part's pointer), after which the server still answers.
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <set>

#include "tests/server/server_process.hpp"
#include "tests/support/shared_data.hpp"

namespace rollres::testing {
namespace {

constexpr const char* kPath = "/v1/import/openrocket";

class ImportHttp : public SharedServerTest<ImportHttp> {
 public:
  static std::unique_ptr<ServerProcess> make_server(const TempDir& dir) {
    // A body limit above every shared design (the largest is 331 kB) and below 1 MB.
    return std::make_unique<ServerProcess>(dir.path(), std::vector<std::string>{"--workers", "1", "--max-body-bytes", "1000000"});
  }
};

std::set<std::string> codes(const json& result) {
  std::set<std::string> out;
  for (const auto& w : result.at("warnings")) out.insert(w.at("code").get<std::string>());
  return out;
}

TEST_F(ImportHttp, RawDesignGivesACaseThatMotionAcceptsUnchanged) {
  auto c = server_->client();
  const std::string ork = shared_openrocket_file("A_simple_model_rocket.ork");
  auto r = c.Post(kPath, ork, "application/zip");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body.substr(0, 1000);
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/json");
  const json result = json::parse(r->body);
  EXPECT_EQ(result.at("status"), "imported");
  auto m = c.Post("/v1/motion", result.at("case").dump(), "application/json");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->status, 200) << m->body.substr(0, 1000);
  // application/octet-stream is the same design.
  auto o = c.Post(kPath, ork, "application/octet-stream");
  ASSERT_TRUE(o);
  EXPECT_EQ(o->status, 200);
  EXPECT_EQ(json::parse(o->body).at("case"), result.at("case"));
}

TEST_F(ImportHttp, MultipartWithAMotorAndOptions) {
  auto c = server_->client();
  httplib::MultipartFormDataItems items = {
      {"design", shared_openrocket_file("Two_stage_high_power_rocket.ork"), "Two_stage_high_power_rocket.ork", "application/zip"},
      {"motor", shared_openrocket_file("Klima_C6.eng"), "Klima_C6.eng", "text/plain"}};
  auto r = c.Post((std::string(kPath) + "?stages_attached=1&roll_model=openrocket_like").c_str(), items);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body.substr(0, 1000);
  const json result = json::parse(r->body);
  EXPECT_EQ(result.at("flight").at("stages_attached"), 1);
  EXPECT_EQ(result.at("provenance").at("options").at("roll_model"), "openrocket_like");
  EXPECT_TRUE(codes(result).count("motor_not_used"));  // the design's flight data is the trajectory
}

TEST_F(ImportHttp, RefusalsNameThePartAndTheServerStaysUp) {
  auto c = server_->client();
  auto expect = [](const httplib::Result& r, int status, const std::string& pointer) {
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, status) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
    const json p = json::parse(r->body);
    EXPECT_FALSE(p.at("detail").get<std::string>().empty());
    if (!pointer.empty()) {
      ASSERT_TRUE(p.contains("errors")) << r->body;
      EXPECT_EQ(p["errors"][0]["pointer"], pointer);
    }
  };
  expect(c.Post(kPath, "garbage", "application/zip"), 422, "/design");
  expect(c.Post(kPath, "{}", "application/json"), 415, "");
  expect(c.Post(kPath, std::string(1200000, 'x'), "application/zip"), 413, "");
  expect(c.Post((std::string(kPath) + "?colour=red").c_str(), shared_openrocket_file("A_simple_model_rocket.ork"), "application/zip"),
         422, "/options/colour");
  httplib::MultipartFormDataItems no_design = {{"motor", shared_openrocket_file("Klima_C6.eng"), "Klima_C6.eng", "text/plain"}};
  expect(c.Post(kPath, no_design), 422, "/design");
  httplib::MultipartFormDataItems extra = {{"design", "x", "d.ork", "application/zip"}, {"colour", "red", "", ""}};
  expect(c.Post(kPath, extra), 422, "/colour");
  auto g = c.Get(kPath);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->status, 405);
  auto live = c.Get("/livez");
  ASSERT_TRUE(live);
  EXPECT_EQ(live->status, 200);
}

// ---- the command line ----------------------------------------------------------------------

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

TEST(ImportCli, CaseOnlyOutputRunsAsItIs) {
  TempDir dir;
  const std::string case_file = dir / "case.json";
  const Output i = sh("import openrocket " + shared_openrocket_path("A_simple_model_rocket.ork") + " --case-only -o " + case_file);
  ASSERT_EQ(i.code, 0);
  const Output r = sh("run resonance " + case_file);
  EXPECT_EQ(r.code, 0) << r.out.substr(0, 500);
  const Output whole = sh("import openrocket " + shared_openrocket_path("Tube_fin_rocket.ork"));
  ASSERT_EQ(whole.code, 0);
  EXPECT_TRUE(codes(json::parse(whole.out)).count("tube_fins"));
}

TEST(ImportCli, RejectedFilesExitTwoWithTheProblem) {
  TempDir dir;
  std::ofstream(dir / "bad.ork") << "not a design";
  const Output o = sh("import openrocket " + (dir / "bad.ork"));
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(json::parse(o.out).at("status"), 422);
  EXPECT_EQ(sh("import openrocket " + (dir / "missing.ork")).code, 2);
  EXPECT_EQ(sh("import openrocket " + shared_openrocket_path("A_simple_model_rocket.ork") + " --trajectory sideways").code, 2);
}

}  // namespace
}  // namespace rollres::testing
