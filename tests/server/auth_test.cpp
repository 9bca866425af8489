// Issue 14: optional bearer-token authentication (--auth-token-file). Without a token the
// API and /metrics answer 401; either token in the file opens them; the health endpoints
// and the specification stay open. A token file that is unusable stops the start.
#include <fstream>

#include "tests/server/server_process.hpp"
#include "tests/server/wire_case.hpp"

namespace rollres::testing {
namespace {

class Auth : public SharedServerTest<Auth> {
 public:
  static std::unique_ptr<ServerProcess> make_server(const TempDir& dir) {
    std::ofstream(dir.path() + "/tokens") << "# the CI runner\nci-token-1\n\n  second.token~2  \n";
    return std::make_unique<ServerProcess>(dir.path() + "/data",
                                           std::vector<std::string>{"--workers", "1", "--auth-token-file", dir.path() + "/tokens"});
  }
};

TEST_F(Auth, TheApiAndMetricsNeedATokenTheHealthEndpointsDoNot) {
  auto c = server_->client();
  for (const char* path : {"/v1/jobs", "/v1/examples", "/metrics", "/v1/jobs/0123456789abcdef0123456789abcdef"}) {
    auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 401) << path << ": " << r->body;
    EXPECT_EQ(r->get_header_value("WWW-Authenticate"), "Bearer realm=\"rollres\"") << path;
    EXPECT_EQ(json::parse(r->body)["type"], "https://rollres.dev/problems/unauthorized");
    r = c.Get(path, {{"Authorization", "Bearer wrong-token"}});
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 401) << path;
  }
  for (const char* token : {"ci-token-1", "second.token~2"}) {
    auto r = c.Get("/v1/jobs", {{"Authorization", std::string("Bearer ") + token}});
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200) << token << ": " << r->body;
    r = c.Get("/metrics", {{"Authorization", std::string("bearer ") + token}});  // the scheme is case-insensitive
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200) << token;
  }
  for (const char* path : {"/livez", "/readyz", "/openapi.yaml"}) {
    auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 200) << path;
  }
}

TEST_F(Auth, AnAnalysisWithoutATokenIs401BeforeItsBodyIsRead) {
  auto c = server_->client();
  const std::string body = minimal_case().dump();
  auto r = c.Post("/v1/resonance", body, "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  r = c.Post("/v1/resonance", {{"Authorization", "Bearer ci-token-1"}}, body, "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  // A token is never a prefix match, nor matched with another scheme.
  for (const char* wrong : {"Bearer ci-token", "Bearer ci-token-12", "Basic ci-token-1", "ci-token-1", "Bearer "}) {
    r = c.Get("/v1/jobs", {{"Authorization", wrong}});
    ASSERT_TRUE(r) << wrong;
    EXPECT_EQ(r->status, 401) << wrong;
  }
}

TEST(AuthStart, AnUnusableTokenFileStopsTheStartWithExit1) {
  TempDir dir;
  std::ofstream(dir.path() + "/empty") << "# nothing but a comment\n\n";
  std::ofstream(dir.path() + "/bad") << "good-token\nhas space\n";
  for (const std::string& file : {dir.path() + "/missing", dir.path() + "/empty", dir.path() + "/bad"}) {
    TempDir logs;
    ServerProcess s(dir.path() + "/data", {"--auth-token-file", file}, logs.path());
    s.spawn();
    const auto code = s.wait_exit(10000ms);
    ASSERT_TRUE(code.has_value()) << file;
    EXPECT_EQ(*code, 1) << file;
    EXPECT_NE(s.stderr_text().find(file), std::string::npos) << s.stderr_text();
  }
}

TEST(AuthStart, TheEnvironmentVariableNamesTheTokenFile) {
  TempDir dir;
  std::ofstream(dir.path() + "/tokens") << "env-token\n";
  ::setenv("ROLLRES_AUTH_TOKEN_FILE", (dir.path() + "/tokens").c_str(), 1);
  ServerProcess s(dir.path() + "/data", {"--workers", "1"});
  s.start();
  ::unsetenv("ROLLRES_AUTH_TOKEN_FILE");
  auto c = s.client();
  auto without = c.Get("/v1/jobs");
  ASSERT_TRUE(without);
  EXPECT_EQ(without->status, 401);
  auto with = c.Get("/v1/jobs", {{"Authorization", "Bearer env-token"}});
  ASSERT_TRUE(with);
  EXPECT_EQ(with->status, 200);
}

}  // namespace
}  // namespace rollres::testing
