// Issue 14: no connection can starve the others. Slow heads (slowloris), slow bodies, idle
// keep-alive connections and a flood of connections each meet a bound (a deadline, a
// timeout, a cap with a fast 503), and the service keeps answering meanwhile.
#include <algorithm>
#include <atomic>
#include <thread>

#include "tests/server/raw_http.hpp"
#include "tests/server/server_process.hpp"
#include "tests/server/wire_case.hpp"

namespace rollres::testing {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The median of five timings of `request` (each on a new connection): robust to a moment
// of load on a shared machine, while a starved server fails it by orders of magnitude.
template <class F>
double median_seconds(F request) {
  std::vector<double> t;
  for (int i = 0; i < 5; ++i) {
    const auto t0 = Clock::now();
    request();
    t.push_back(seconds_since(t0));
  }
  std::sort(t.begin(), t.end());
  return t[2];
}

// Sends a head one byte per `every` for as long as `stop` is false.
class Slowloris {
 public:
  Slowloris(int port, int connections, std::chrono::milliseconds every) {
    for (int i = 0; i < connections; ++i) conns_.emplace_back(port);
    thread_ = std::thread([this, every] {
      const std::string head = "GET /livez HTTP/1.1\r\nHost: x\r\nX-Slow: " + std::string(10000, 'a');
      std::size_t at = 0;
      while (!stop_.load() && at < head.size()) {
        for (auto& c : conns_) c.send(head.substr(at, 1));
        ++at;
        for (auto waited = 0ms; waited < every && !stop_.load(); waited += 10ms) std::this_thread::sleep_for(10ms);
      }
    });
  }
  ~Slowloris() {
    stop_ = true;
    thread_.join();
  }
  std::vector<RawConnection>& connections() { return conns_; }

 private:
  std::vector<RawConnection> conns_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST(SlowClients, SlowHeadsAndIdleConnectionsStarveNothing) {
  TempDir dir;
  ServerProcess server(dir.path(), {"--workers", "2", "--header-timeout-s", "8", "--keep-alive-timeout-s", "30"});
  server.start();
  Slowloris slow(server.port(), 8, 1000ms);
  // 200 idle keep-alive connections, each after one answered request.
  std::vector<RawConnection> idle;
  for (int i = 0; i < 200; ++i) {
    idle.emplace_back(server.port());
    ASSERT_TRUE(idle.back().send("GET /livez HTTP/1.1\r\nHost: x\r\n\r\n"));
    ASSERT_EQ(status_of(idle.back().read_reply()), 200) << i;
  }
  std::this_thread::sleep_for(300ms);
  const double livez = median_seconds([&] {
    auto c = server.client();
    auto r = c.Get("/livez");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
  });
  const std::string small = minimal_case().dump();
  const double sync = median_seconds([&] {
    auto c = server.client();
    auto r = c.Post("/v1/resonance", small, "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200) << r->body;
  });
  EXPECT_LT(livez, 0.2);
  EXPECT_LT(sync, 0.2);
  // The slow heads are cut at the header deadline with a 408 and closed.
  for (auto& c : slow.connections()) {
    const std::string reply = c.read_reply(15000ms);
    EXPECT_EQ(status_of(reply), 408) << reply;
  }
}

TEST(SlowClients, ASlowBodyIsCutAtItsDeadlineWith408) {
  TempDir dir;
  ServerProcess server(dir.path(), {"--workers", "1", "--body-timeout-s", "2"});
  server.start();
  RawConnection c(server.port());
  ASSERT_TRUE(c.send("POST /v1/motion HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 1000\r\n\r\n"));
  const auto t0 = Clock::now();
  while (!c.readable(0ms) && seconds_since(t0) < 20 && c.send(" ")) std::this_thread::sleep_for(200ms);
  const std::string reply = c.read_reply(5000ms);
  EXPECT_EQ(status_of(reply), 408) << reply;
  EXPECT_LT(seconds_since(t0), 10);
}

TEST(SlowClients, IdleConnectionsCloseAfterTheKeepAliveTimeoutAndEachCarriesAtMostTheRequestCap) {
  TempDir dir;
  ServerProcess server(dir.path(), {"--workers", "1", "--keep-alive-timeout-s", "1", "--keep-alive-max", "3"});
  server.start();
  {
    RawConnection c(server.port());
    ASSERT_TRUE(c.send("GET /livez HTTP/1.1\r\nHost: x\r\n\r\n"));
    ASSERT_EQ(status_of(c.read_reply()), 200);
    EXPECT_TRUE(c.closed_within(5000ms)) << "an idle connection stayed open past the keep-alive timeout";
  }
  RawConnection c(server.port());
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(c.send("GET /livez HTTP/1.1\r\nHost: x\r\n\r\n"));
    const std::string reply = c.read_reply();
    ASSERT_EQ(status_of(reply), 200) << i;
    EXPECT_EQ(header_of(reply, "Connection") == "close", i == 2) << reply;
  }
  EXPECT_TRUE(c.closed_within(2000ms));
}

TEST(SlowClients, PastTheConnectionCapANewConnectionGetsAFast503WithRetryAfter) {
  TempDir dir;
  ServerProcess server(dir.path(), {"--workers", "1", "--max-connections", "20"});
  server.start();
  std::vector<RawConnection> held;
  for (int i = 0; i < 20; ++i) {
    held.emplace_back(server.port());
    ASSERT_TRUE(held.back().send("GET /livez HTTP/1.1\r\nHost: x\r\n\r\n"));
    ASSERT_EQ(status_of(held.back().read_reply()), 200) << i;
  }
  const auto t0 = Clock::now();
  RawConnection extra(server.port());
  extra.send("GET /livez HTTP/1.1\r\nHost: x\r\n\r\n");
  const std::string reply = extra.read_reply(5000ms);
  EXPECT_EQ(status_of(reply), 503) << reply;
  EXPECT_EQ(header_of(reply, "Retry-After"), "1") << reply;
  EXPECT_EQ(json::parse(body_of(reply))["type"], "https://rollres.dev/problems/busy");
  EXPECT_LT(seconds_since(t0), 2.0);
  // Once connections go (their threads see the close when the scheduler runs them), new
  // ones are served again.
  held.clear();
  int status = 0;
  for (const auto t1 = Clock::now(); status != 200 && seconds_since(t1) < 30; std::this_thread::sleep_for(50ms)) {
    RawConnection c(server.port());
    c.send("GET /livez HTTP/1.1\r\nHost: x\r\n\r\n");
    status = status_of(c.read_reply(5000ms));
    ASSERT_TRUE(status == 200 || status == 503) << status;
  }
  EXPECT_EQ(status, 200);
}

}  // namespace
}  // namespace rollres::testing
