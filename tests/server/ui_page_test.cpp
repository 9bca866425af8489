// The web page at /ui in headless Chromium, against a real `rollres serve` on a free port:
// load it, run the Aerobee 150 example through the motion analysis as a job, and check
// that the plots appear with their axes and series. A screenshot goes to artifacts/.
// If Chromium cannot run, this test FAILS (it never skips).
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/support/xml_summary.hpp"

namespace {

using json = nlohmann::json;

// `rollres serve --port 0 --port-file F --data-dir D`, stopped with SIGTERM at the end.
class Server {
 public:
  Server() {
    char dir[] = "/tmp/rollres_ui_test_XXXXXX";
    if (!mkdtemp(dir)) throw std::runtime_error("mkdtemp failed");
    dir_ = dir;
    const std::string port_file = dir_ + "/port";
    pid_ = fork();
    if (pid_ == 0) {
      const std::string data = dir_ + "/data", log = dir_ + "/server.log";
      FILE* f = std::freopen(log.c_str(), "w", stderr);
      (void)f;
      execl(ROLLRES_BINARY, ROLLRES_BINARY, "serve", "--host", "127.0.0.1", "--port", "0", "--port-file",
            port_file.c_str(), "--data-dir", data.c_str(), "--workers", "1", static_cast<char*>(nullptr));
      _exit(127);
    }
    for (int i = 0; i < 300 && port_ == 0; ++i) {
      std::ifstream in(port_file);
      int p = 0;
      if (in >> p && p > 0) port_ = p;
      else std::this_thread::sleep_for(std::chrono::milliseconds(50));
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        throw std::runtime_error("rollres serve exited early; see " + dir_ + "/server.log");
      }
    }
    if (port_ == 0) throw std::runtime_error("rollres serve wrote no port file within 15 s");
  }
  ~Server() {
    stop();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  void stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    int status = 0;
    for (int i = 0; i < 100; ++i) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  int port() const { return port_; }
  std::string url(const std::string& path) const { return "http://127.0.0.1:" + std::to_string(port_) + path; }

 private:
  std::string dir_;
  pid_t pid_ = -1;
  int port_ = 0;
};

TEST(UiPage, IsOneSelfContainedHtmlDocument) {
  Server server;
  httplib::Client cli("127.0.0.1", server.port());
  const auto r = cli.Get("/ui");
  ASSERT_TRUE(r) << "no answer from /ui";
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type").rfind("text/html", 0), 0u) << r->get_header_value("Content-Type");
  const std::string& page = r->body;
  EXPECT_EQ(page.rfind("<!doctype html>", 0), 0u);
  // Works offline: nothing is fetched from elsewhere.
  for (const char* external : {"http://", "https://", "<link", "src=", "@import", "url(http"})
    EXPECT_EQ(page.find(external), std::string::npos) << external;
  // The registry's analyses are all offered.
  for (const char* a : {"\"motion\"", "\"resonance\"", "\"cg-tolerance\"", "\"contours\"", "\"checks\""})
    EXPECT_NE(page.find(a), std::string::npos) << a;
}

TEST(UiPage, RunsTheAerobeeExampleInChromiumAndShowsThePlots) {
  Server server;
  httplib::Client cli("127.0.0.1", server.port());
  const auto ex = cli.Get("/v1/examples");
  ASSERT_TRUE(ex && ex->status == 200) << "GET /v1/examples failed";
  const json list = json::parse(ex->body);
  const json& items = list.is_array() ? list : list.at("examples");
  std::vector<std::string> names;
  for (const auto& e : items) names.push_back(e.is_string() ? e.get<std::string>() : e.at("name").get<std::string>());
  ASSERT_FALSE(names.empty()) << "the server lists no examples";
  // The Aerobee 150 example; any listed example if it is missing (said in the output).
  std::string example = names.front();
  for (const auto& n : names)
    if (n == "aerobee150") example = n;
  if (example != "aerobee150") std::cout << "[ note ] no aerobee150 example; using " << example << "\n";

  const std::string artifacts = std::string(ROLLRES_SOURCE_DIR) + "/artifacts";
  const std::string shot = artifacts + "/ui_motion_" + example + ".png";
  std::remove(shot.c_str());
  int status = 0;
  const std::string cmd = std::string("/usr/bin/python3 ") + ROLLRES_SOURCE_DIR + "/tests/support/ui_browser.py '" +
                          server.url("/ui#example=" + example + "&analysis=motion&run=1") + "' '" + shot + "' 120";
  char err_name[] = "/tmp/rollres_ui_browser_XXXXXX";  // not a fixed name: every test process shares /tmp
  const int err_fd = mkstemp(err_name);
  ASSERT_GE(err_fd, 0);
  close(err_fd);
  const std::string err_path = err_name;
  const std::string out = rollres::testing::run_command(cmd + " 2>'" + err_path + "'", &status);
  std::ifstream errf(err_path);
  const std::string err((std::istreambuf_iterator<char>(errf)), {});
  std::remove(err_path.c_str());
  ASSERT_EQ(status, 0) << "headless Chromium could not drive the page (this is a failure, not a skip):\n" << err;
  const json s = json::parse(out);
  std::cout << "[ page ] " << s.dump().substr(0, 1500) << "\n";

  EXPECT_FALSE(s["timed_out"]) << "the page did not finish: " << s["status"];
  ASSERT_EQ(s["state"], "done") << "status line: " << s["status"] << "\nsummary: " << s["summary"];
  EXPECT_TRUE(s["exceptions"].empty()) << s["exceptions"].dump();
  EXPECT_EQ(s["example"], example);
  EXPECT_GT(s["case_length"].get<int>(), 100);
  EXPECT_TRUE(s["job_url"].is_string()) << "the run should have gone through a job";
  EXPECT_TRUE(s["result_keys"].dump().find("provenance") != std::string::npos);

  // The motion plots: the alpha-beta locus, the inertial attitude locus, alpha_T(t), p(t)
  // with p_res. Each with both axes labelled with units, ticks, and drawn series.
  ASSERT_GE(s["plots"].size(), 4u) << s["plots"].dump();
  for (const auto& p : s["plots"]) {
    EXPECT_TRUE(p["title"].is_string());
    EXPECT_NE(p["x_label"].get<std::string>().find('('), std::string::npos) << p.dump();  // a unit
    EXPECT_NE(p["y_label"].get<std::string>().find('('), std::string::npos) << p.dump();
    EXPECT_GE(p["x_ticks"].get<int>(), 3);
    EXPECT_GE(p["y_ticks"].get<int>(), 3);
    ASSERT_FALSE(p["series"].empty()) << p.dump();
    EXPECT_EQ(p["legend"].size(), p["series"].size());
    // The main curve is drawn; the others (p_res, the start and end dots of a locus) too.
    EXPECT_GE(p["series"][0]["points"].get<int>(), 100) << p.dump();
    for (const auto& ser : p["series"]) EXPECT_GE(ser["points"].get<int>(), 1) << p.dump();
    EXPECT_GT(p["width"].get<double>(), 300) << "the plot is not laid out visibly";
  }
  const std::string titles = s["plots"].dump();
  EXPECT_NE(titles.find("alpha_T"), std::string::npos);
  EXPECT_NE(titles.find("p_res"), std::string::npos);
  EXPECT_EQ(s["downloads_enabled"].size(), 3u) << s["downloads_enabled"].dump();
  // The CSV download is the motion time histories (the columns of `series`).
  ASSERT_TRUE(s["csv_header"].is_string()) << s.dump().substr(0, 300);
  EXPECT_EQ(s["csv_header"].get<std::string>().rfind("time_s,alpha_deg,beta_deg,alpha_t_deg", 0), 0u) << s["csv_header"];

  // The screenshot is a PNG of the whole page.
  std::ifstream png(shot, std::ios::binary);
  ASSERT_TRUE(png) << "no screenshot at " << shot;
  char sig[8] = {};
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(s["screenshot"]["height"].get<int>(), 900);
}

}  // namespace
