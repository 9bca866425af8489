// deploy/ as written (issue 16): the compose file and the Kubernetes manifests hold what
// they promise (checked by parsing them), and deploy/haproxy.cfg, run by Debian's haproxy in
// front of three real replicas on a real PostgreSQL, carries a sweep through a replica's
// drain without a failed request.
#include <sys/wait.h>

#include <cstdio>
#include <set>

#include "tests/server/postgres_process.hpp"
#include "tests/server/server_process.hpp"

namespace rollres::testing {
namespace {

const std::string kDeploy = std::string(ROLLRES_SOURCE_DIR) + "/deploy";

// The YAML files as JSON, through Debian's python3-yaml (scripts/install-deps.sh).
json yaml_file(const std::string& path) {
  const std::string cmd = "/usr/bin/python3 -c 'import json, sys, yaml; print(json.dumps(list(yaml.safe_load_all("
                          "open(sys.argv[1])))))' " + path + " 2>&1";
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    ::pclose(p);
  }
  const json j = json::parse(out, nullptr, false);
  if (!j.is_array() || j.empty()) ADD_FAILURE() << "cannot read " << path << " as YAML: " << out;
  return j.is_array() && !j.empty() ? j : json::array({json::object()});
}

TEST(Deploy, TheComposeFileRunsPostgresThreeReplicasAndHaproxyWithHealthChecks) {
  const json c = yaml_file(kDeploy + "/compose.yaml")[0];
  const json& s = c["services"];
  ASSERT_TRUE(s.is_object()) << c.dump();
  for (const char* name : {"postgres", "rollres-1", "rollres-2", "rollres-3", "haproxy"}) {
    ASSERT_TRUE(s.contains(name)) << name;
    EXPECT_TRUE(s[name].contains("healthcheck")) << name;
  }
  std::set<std::string> ids;
  for (const char* name : {"rollres-1", "rollres-2", "rollres-3"}) {
    const json& env = s[name]["environment"];
    EXPECT_EQ(env["ROLLRES_STORE"].get<std::string>().rfind("postgresql://", 0), 0u) << name;
    EXPECT_NE(env["ROLLRES_STORE"].get<std::string>().find("@postgres:5432/"), std::string::npos) << name;
    ids.insert(env["ROLLRES_REPLICA_ID"].get<std::string>());
    EXPECT_EQ(s[name]["depends_on"]["postgres"]["condition"], "service_healthy") << name;
    EXPECT_NE(s[name]["healthcheck"]["test"].dump().find("/readyz"), std::string::npos) << name;
  }
  EXPECT_EQ(ids.size(), 3u) << "each replica its own --replica-id";
  EXPECT_NE(s["haproxy"]["build"]["dockerfile_inline"].get<std::string>().find("apt-get install"), std::string::npos);
  EXPECT_EQ(s["haproxy"]["environment"]["REPLICA_2"], "rollres-2:8080");
  EXPECT_NE(s["postgres"]["image"].get<std::string>().find("bookworm"), std::string::npos);
}

TEST(Deploy, TheKubernetesManifestsProbeLivezAndReadyzAndTakeTheUriFromTheSecret) {
  const json d = yaml_file(kDeploy + "/k8s/deployment.yaml")[0];
  const json svc = yaml_file(kDeploy + "/k8s/service.yaml")[0];
  const json secret = yaml_file(kDeploy + "/k8s/secret.yaml")[0];
  EXPECT_EQ(d["kind"], "Deployment");
  EXPECT_EQ(svc["kind"], "Service");
  EXPECT_EQ(secret["kind"], "Secret");
  const json& ctr = d["spec"]["template"]["spec"]["containers"][0];
  EXPECT_EQ(ctr["livenessProbe"]["httpGet"]["path"], "/livez");
  EXPECT_EQ(ctr["readinessProbe"]["httpGet"]["path"], "/readyz");
  bool uri_from_secret = false;
  for (const auto& e : ctr["env"])
    if (e["name"] == "ROLLRES_STORE") {
      const json& ref = e["valueFrom"]["secretKeyRef"];
      uri_from_secret = ref["name"] == secret["metadata"]["name"] && secret["stringData"].contains(ref["key"].get<std::string>());
    }
  EXPECT_TRUE(uri_from_secret) << ctr.dump();
  EXPECT_EQ(svc["spec"]["selector"], d["spec"]["template"]["metadata"]["labels"]);
  EXPECT_GT(d["spec"]["template"]["spec"]["terminationGracePeriodSeconds"].get<int>(), 30) << "past the drain timeout";
  // runAsNonRoot needs a numeric user: the Dockerfile's USER is a name the kubelet cannot check.
  const json& sc = ctr["securityContext"];
  if (sc.value("runAsNonRoot", false)) {
    ASSERT_TRUE(sc.contains("runAsUser") && sc["runAsUser"].is_number_integer()) << sc.dump();
    EXPECT_GT(sc["runAsUser"].get<int>(), 0);
  }
}

// Debian's haproxy running deploy/haproxy.cfg, with the addresses from the environment.
class Haproxy {
 public:
  Haproxy(int port, const std::vector<int>& replicas) : port_(port) {
    if (!std::filesystem::exists("/usr/sbin/haproxy"))
      throw std::runtime_error("haproxy is not installed (scripts/install-deps.sh installs Debian's haproxy)");
    const std::string log = dir_ / "haproxy.log";
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setenv("LISTEN", ("127.0.0.1:" + std::to_string(port)).c_str(), 1);
      for (std::size_t i = 0; i < replicas.size(); ++i)
        ::setenv(("REPLICA_" + std::to_string(i + 1)).c_str(), ("127.0.0.1:" + std::to_string(replicas[i])).c_str(), 1);
      if (FILE* f = std::freopen(log.c_str(), "a", stderr)) (void)f;
      ::dup2(2, 1);
      const std::string cfg = kDeploy + "/haproxy.cfg";
      ::execl("/usr/sbin/haproxy", "haproxy", "-db", "-f", cfg.c_str(), static_cast<char*>(nullptr));
      std::_Exit(127);
    }
  }
  ~Haproxy() {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_connection_timeout(2s);
    c.set_read_timeout(10s);
    return c;
  }
  std::string log() const { return read_text(dir_ / "haproxy.log"); }
  int port() const { return port_; }

 private:
  TempDir dir_;
  int port_;
  pid_t pid_ = -1;
};

TEST(Deploy, HaproxyCarriesASweepThroughAReplicasDrain) {
  const std::string uri = shared_postgres().fresh_database();
  std::vector<std::unique_ptr<TempDir>> dirs;
  std::vector<std::unique_ptr<ServerProcess>> replicas;
  std::vector<int> ports;
  for (int i = 1; i <= 3; ++i) {
    dirs.push_back(std::make_unique<TempDir>());
    replicas.push_back(std::make_unique<ServerProcess>(
        dirs.back()->path(), std::vector<std::string>{"--store", uri, "--replica-id", "rollres-" + std::to_string(i),
                                                      "--workers", "1", "--drain-timeout-s", "5"}));
    replicas.back()->start();
    ports.push_back(replicas.back()->port());
  }
  Haproxy lb(free_loopback_port(), ports);
  auto c = lb.client();
  for (int i = 0; i < 300; ++i) {
    auto r = c.Get("/readyz");
    if (r && r->status == 200) break;
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_EQ(c.Get("/readyz")->status, 200) << lb.log();

  auto r = c.Post("/v1/selftest", {{"Prefer", "respond-async"}}, json{{"shards", 40}, {"shard_ms", 60}}.dump(),
                  "application/json");
  ASSERT_TRUE(r && r->status == 202) << (r ? r->body : "no reply") << lb.log();
  const std::string location = r->get_header_value("Location");
  // One replica drains mid-sweep: HAProxy moves its traffic to the others.
  poll_job(c, location, [](const json& j) { return j["progress"]["done"] >= 5; }, 10000ms);
  ::kill(replicas[1]->pid(), SIGTERM);
  int polls = 0, failed = 0;
  std::string failures;
  json j;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (std::chrono::steady_clock::now() < deadline) {
    auto g = c.Get(location.c_str());
    ++polls;
    if (!g || g->status != 200) {
      ++failed;
      failures += (g ? std::to_string(g->status) + " " + g->body : "no reply: " + httplib::to_string(g.error())) + "\n";
    } else {
      j = json::parse(g->body);
      if (is_finished(j)) break;
    }
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(failed, 0) << "of " << polls << " requests through HAProxy\n" << failures << lb.log();
  ASSERT_EQ(j["state"], "succeeded") << j.dump();
  EXPECT_EQ(replicas[1]->wait_exit(10000ms), 0) << replicas[1]->stderr_text();
  const json values = json::parse(c.Get((location + "/result").c_str())->body)["values"];
  ASSERT_EQ(values.size(), 40u);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(values[i], sum_of_squares(i));

  // The README's sweep command, as written (but for the port), through HAProxy.
  const std::string readme = read_text(std::string(ROLLRES_SOURCE_DIR) + "/README.md");
  const std::size_t at = readme.find("    curl -s localhost:8080/v1/examples/aerobee150 | python3");
  ASSERT_NE(at, std::string::npos) << "the README's sweep command";
  std::string cmd = readme.substr(at + 4, readme.find('\n', at) - at - 4);
  for (std::size_t p; (p = cmd.find("localhost:8080")) != std::string::npos;)
    cmd.replace(p, 14, "127.0.0.1:" + std::to_string(lb.port()));
  std::string out;
  if (FILE* pipe = ::popen(("PATH=/usr/bin:/bin; " + cmd + " 2>&1").c_str(), "r")) {
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
    ::pclose(pipe);
  }
  ASSERT_NE(out.find("HTTP/1.1 202"), std::string::npos) << cmd << "\n" << out;
  const json sweep = json::parse(out.substr(out.find("\r\n\r\n") + 4));
  EXPECT_EQ(sweep["progress"]["total"], 60);
  const json swept = poll_job(c, sweep["links"]["self"].get<std::string>(), is_finished, 120000ms);
  EXPECT_EQ(swept["state"], "succeeded") << swept.dump();
}

}  // namespace
}  // namespace rollres::testing
