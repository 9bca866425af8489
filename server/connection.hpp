// The connection layer under httplib 0.11. httplib parses requests and routes them; it
// cannot bound how long a head or a body takes (its read timeout restarts with every byte,
// so one byte every few seconds holds a connection thread for ever), caps neither the head
// nor its field count, waits for bodies that an invalid Content-Length never ends, and
// queues connections behind a fixed thread pool, so that idle keep-alive connections
// starve new ones. HttpServer keeps httplib's parser and routing, and owns everything
// around them:
// - each connection has its own thread (ConnectionPool), up to max_connections; past it a
//   new connection gets an immediate 503 with Retry-After and is closed;
// - a request's head is read whole under one deadline (header_timeout) and a size cap, and
//   checked (server/http_head.hpp) before httplib sees it: 431, 400, 411, 413 or 408;
// - a Range field is dropped from the head before httplib reads it (RFC 9110 section 14.2
//   lets a server ignore Range): every reply is whole, and a malformed Range is no 416;
// - the body is read under its own deadline (body_timeout), a silence limit per read
//   (read_timeout) and a cap on the raw bytes; the routes cap the decoded bytes;
// - idle keep-alive connections wait in poll(2) for keep_alive_timeout, and close at once
//   when the server stops (an eventfd), so a drain is never held up by an idle client;
// - the listening socket queues up to kListenBacklog connections that the accept loop has
//   not taken yet (httplib's compiled-in backlog is 5: a burst of connections past it lost
//   its SYNs, and each waited the 1 s, 3 s, 7 s of TCP's retransmission);
// - no exception leaves a connection thread.
#pragma once

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>

#include "server/http_head.hpp"
#include "server/log.hpp"

namespace rollres::server {

// Connections the kernel completes and queues before the accept loop takes them. Linux caps
// it at net.core.somaxconn (4096 on current kernels).
constexpr int kListenBacklog = 4096;

struct ConnectionLimits {
  HeadLimits head;
  std::size_t max_connections = 512;
  std::chrono::milliseconds header_timeout{10000};  // the whole head, from the connection or its first byte
  std::chrono::milliseconds body_timeout{60000};    // the whole body
  std::chrono::milliseconds read_timeout{10000};    // silence within a body
  std::chrono::milliseconds write_timeout{10000};   // a reply that the client does not read
  std::chrono::milliseconds keep_alive_timeout{5000};
  std::size_t keep_alive_max = 1000;                // requests per connection
};

// httplib's TaskQueue, one thread per connection: a connection never waits for another to
// finish. Threads are reused for up to 10 s. Past max_serving live connections, a task runs
// with rejecting() true: it must answer 503 and close. Thread-safe.
class ConnectionPool final : public httplib::TaskQueue {
 public:
  ConnectionPool(std::size_t max_serving, std::size_t max_rejecting);
  void enqueue(std::function<void()> fn) override;
  void shutdown() override;  // waits for every connection to finish
  // True on a thread running a task past the connection cap.
  static bool rejecting();
  std::size_t serving() const;

 private:
  struct Task {
    std::function<void()> fn;
    bool reject = false;
  };
  void run();

  const std::size_t max_serving_, max_rejecting_;
  mutable std::mutex mutex_;
  std::condition_variable work_cv_, done_cv_;
  std::deque<Task> tasks_;
  std::size_t serving_ = 0, rejecting_ = 0, threads_ = 0, idle_ = 0;
  bool stop_ = false;
};

class HttpServer final : public httplib::Server {
 public:
  explicit HttpServer(ConnectionLimits limits);
  ~HttpServer() override;
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Binds host:port (0: any free port) with SO_REUSEADDR only (httplib's default adds
  // SO_REUSEPORT, with which a second server binds the same port and the kernel splits the
  // requests between two stores) and listens with kListenBacklog. Returns the port, or -1
  // with errno telling why.
  int bind_listener(const std::string& host, int port);
  // Every reply, whether httplib routed it or the connection layer refused the request.
  void set_access_log(std::function<void(const AccessRecord&)> log);
  // Ends listen_after_bind(): idle connections and unfinished heads close at once, running
  // handlers finish.
  void stop_serving();
  bool stopping() const { return stopping_.load(); }
  std::size_t open_connections() const;

  // The whole request path on bytes in memory, as a connection would serve them (the head
  // guard, httplib's parser, routing, the handlers, error rendering and the access log):
  // for the fuzz target and tests. Returns the bytes that would be written.
  std::string serve_bytes(std::string_view input);

 private:
  class Stream;
  bool process_and_close_socket(socket_t sock) override;
  void serve_connection(Stream& s);
  bool serve_one(Stream& s, bool first, bool last);
  void refuse(Stream& s, int status, const std::string& detail, const std::string& method, const std::string& target,
              const std::string& header);
  void reject_busy(int fd);
  void log(const AccessRecord& r) const;

  const ConnectionLimits limits_;
  std::atomic<std::size_t> connections_{0};
  std::function<void(const AccessRecord&)> access_log_;
  std::atomic<bool> stopping_{false};
  int stop_fd_ = -1;      // eventfd, readable once stopping
  int listen_fd_ = -1;    // the socket httplib last created for bind_listener
};

}  // namespace rollres::server
