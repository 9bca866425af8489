// Starts the real `rollres serve` (ROLLRES_BINARY) on a free loopback port with a temporary
// data directory, for the HTTP tests. Header-only: each tests/server/*_test.cpp includes it.
#pragma once

#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace rollres::testing {

using json = nlohmann::json;
using namespace std::chrono_literals;

// A fresh directory under /tmp, removed on destruction.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "rollres-test-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all, ec);
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One `rollres serve` child process. Start() waits until /readyz answers 200.
class ServerProcess {
 public:
  // data_dir: where the store lives (kept across restarts by the caller's TempDir).
  ServerProcess(std::string data_dir, std::vector<std::string> extra = {}, std::string log_dir = "")
      : data_dir_(std::move(data_dir)), extra_(std::move(extra)), log_dir_(log_dir.empty() ? tmp_.path() : log_dir) {}
  ~ServerProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  // Forks and execs the binary; returns the child's pid.
  pid_t spawn() {
    const std::string port_file = log_dir_ + "/port";
    std::filesystem::remove(port_file);
    std::vector<std::string> args = {ROLLRES_BINARY, "serve", "--host", "127.0.0.1", "--port", "0",
                                     "--port-file", port_file, "--data-dir", data_dir_};
    args.insert(args.end(), extra_.begin(), extra_.end());
    const std::string log = log_dir_ + "/stderr.log";
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setenv("ROLLRES_ENABLE_SELFTEST", "1", 1);
      if (FILE* f = std::freopen(log.c_str(), "a", stderr)) (void)f;
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      std::_Exit(127);
    }
    return pid_;
  }

  // Starts the server and waits (up to 10 s) for it to be ready. Fails the test otherwise.
  void start() {
    spawn();
    start_spawned();
  }
  // The waiting half of start(), after spawn(): several servers can then start together.
  void start_spawned() {
    const std::string port_file = log_dir_ + "/port";
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        FAIL() << "rollres serve exited during start: " << stderr_text();
      }
      const std::string p = read_text(port_file);
      if (!p.empty() && p.back() == '\n') {
        port_ = std::stoi(p);
        httplib::Client c("127.0.0.1", port_);
        c.set_connection_timeout(1s);
        if (auto r = c.Get("/readyz"); r && r->status == 200) return;
      }
      std::this_thread::sleep_for(10ms);
    }
    FAIL() << "rollres serve did not become ready in 10 s: " << stderr_text();
  }

  // Sends `sig` and waits up to `timeout` for the exit; returns the exit code (or 128+signal),
  // or nullopt when it did not exit in time.
  std::optional<int> stop(int sig, std::chrono::milliseconds timeout = 10000ms) {
    if (pid_ <= 0) return std::nullopt;
    ::kill(pid_, sig);
    return wait_exit(timeout);
  }
  std::optional<int> wait_exit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(10ms);
    }
    return std::nullopt;
  }

  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_connection_timeout(2s);
    c.set_read_timeout(10s);
    c.set_keep_alive(true);
    return c;
  }
  std::string stderr_text() const { return read_text(log_dir_ + "/stderr.log"); }

 private:
  TempDir tmp_;
  std::string data_dir_;
  std::vector<std::string> extra_;
  std::string log_dir_;
  pid_t pid_ = -1;
  int port_ = 0;
};

// A test suite that shares one real server, started once for the suite in its own temporary
// directory: Suite::make_server(dir) builds it (its flags, and any file it reads).
template <class Suite>
class SharedServerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>();
    server_ = Suite::make_server(*dir_);
    server_->start();
  }
  static void TearDownTestSuite() {
    server_.reset();
    dir_.reset();
  }
  static inline std::unique_ptr<TempDir> dir_;
  static inline std::unique_ptr<ServerProcess> server_;
};

inline json body_json(const httplib::Result& r) {
  return r ? json::parse(r->body, nullptr, false) : json();
}

// One series of a /metrics text (`name` or `name{labels}` exactly as served); nullopt when the
// text has no such line.
inline std::optional<double> metric_value(const std::string& text, const std::string& series) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(series + " ", 0) == 0) return std::stod(line.substr(series.size() + 1));
  return std::nullopt;
}

// A series that must be there (a gauge, a counter the server always serves): -1 when absent,
// so that any expected value fails.
inline double metric(const std::string& text, const std::string& series) { return metric_value(text, series).value_or(-1); }

// A counter, which Prometheus text leaves out until its first increment: 0 when absent.
inline double counter(const std::string& text, const std::string& series) { return metric_value(text, series).value_or(0); }

// Polls GET url until pred(job) holds or the timeout passes; returns the last job seen.
template <class Pred>
json poll_job(httplib::Client& c, const std::string& url, Pred pred, std::chrono::milliseconds timeout = 5000ms) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  json job;
  while (std::chrono::steady_clock::now() < deadline) {
    auto r = c.Get(url);
    if (r && r->status == 200) {
      job = json::parse(r->body);
      if (pred(job)) return job;
    }
    std::this_thread::sleep_for(10ms);
  }
  return job;
}

inline bool is_finished(const json& j) {
  const std::string s = j.value("state", "");
  return s == "succeeded" || s == "failed" || s == "cancelled";
}

// The selftest analysis's shard value, from the closed form sum_{k=0}^{i} k^2 = i(i+1)(2i+1)/6.
inline long long sum_of_squares(long long i) { return i * (i + 1) * (2 * i + 1) / 6; }

}  // namespace rollres::testing
