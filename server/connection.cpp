#include "server/connection.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <thread>

#include "api/errors.hpp"
#include "server/log.hpp"
#include "server/request_context.hpp"

namespace rollres::server {
namespace {

using Clock = std::chrono::steady_clock;

enum class Admission { serve, reject, reject_now };
thread_local Admission t_admission = Admission::serve;

int ms_until(Clock::time_point t) {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(ms, 0, INT_MAX));
}

// Waits for `events` on fd, or for stop_fd (when >= 0) to become readable, until `deadline`.
// 1: ready (a read or write will tell EOF or error), 0: deadline passed, -1: poll failed,
// -2: stopping.
int wait_fd(int fd, short events, int stop_fd, Clock::time_point deadline) {
  for (;;) {
    pollfd p[2] = {{fd, events, 0}, {stop_fd, POLLIN, 0}};
    const int n = ::poll(p, stop_fd >= 0 ? 2 : 1, ms_until(deadline));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return -1;
    if (n == 0) return 0;
    if (stop_fd >= 0 && (p[1].revents & POLLIN)) return -2;
    return 1;
  }
}

std::string seconds_text(std::chrono::milliseconds d) {
  const long ms = static_cast<long>(d.count());
  return ms % 1000 == 0 ? std::to_string(ms / 1000) + " s" : std::to_string(ms) + " ms";
}

const char* reason_phrase(int status) {
  switch (status) {
    case 400: return "Bad Request";
    case 408: return "Request Timeout";
    case 411: return "Length Required";
    case 413: return "Payload Too Large";
    case 414: return "URI Too Long";
    case 431: return "Request Header Fields Too Large";
    case 503: return "Service Unavailable";
    default: return "Error";
  }
}

api::ErrorCode code_for(int status) {
  switch (status) {
    case 408: return api::ErrorCode::request_timeout;
    case 411: return api::ErrorCode::length_required;
    case 413: return api::ErrorCode::payload_too_large;
    case 414: return api::ErrorCode::uri_too_long;
    case 431: return api::ErrorCode::headers_too_large;
    case 503: return api::ErrorCode::busy;
    default: return api::ErrorCode::bad_request;
  }
}

// A complete reply written by the connection layer itself (httplib never saw the request).
std::string raw_reply(int status, const std::string& body, const std::string& request_id) {
  std::string out = "HTTP/1.1 " + std::to_string(status) + " " + reason_phrase(status) + "\r\n";
  out += "Content-Type: application/problem+json\r\nContent-Length: " + std::to_string(body.size()) + "\r\n";
  out += "Connection: close\r\nX-Request-Id: " + request_id + "\r\n";
  if (status == 503) out += "Retry-After: 1\r\n";
  return out + "\r\n" + body;
}

// After an error reply: stop sending, and read what the client still sends for a moment,
// so that closing does not reset the connection before the client has read the reply.
void linger_close(int fd, std::chrono::milliseconds for_at_most) {
  ::shutdown(fd, SHUT_WR);
  const auto deadline = Clock::now() + for_at_most;
  char sink[4096];
  std::size_t drained = 0;
  while (drained < (1u << 20) && wait_fd(fd, POLLIN, -1, deadline) == 1) {
    const ssize_t n = ::recv(fd, sink, sizeof sink, MSG_DONTWAIT);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) break;
    drained += static_cast<std::size_t>(n);
  }
}

bool send_all(int fd, const char* data, std::size_t size, Clock::time_point deadline) {
  std::size_t sent = 0;
  while (sent < size) {
    if (wait_fd(fd, POLLOUT, -1, deadline) != 1) return false;
    const ssize_t n = ::send(fd, data + sent, size - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

void address_of(int fd, bool peer, std::string& ip, int& port) {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  const int rc = peer ? ::getpeername(fd, reinterpret_cast<sockaddr*>(&addr), &len)
                      : ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  ip.clear();
  port = 0;
  if (rc != 0) return;
  char text[INET6_ADDRSTRLEN] = {};
  if (addr.ss_family == AF_INET) {
    const auto* a = reinterpret_cast<const sockaddr_in*>(&addr);
    ::inet_ntop(AF_INET, &a->sin_addr, text, sizeof text);
    port = ntohs(a->sin_port);
  } else if (addr.ss_family == AF_INET6) {
    const auto* a = reinterpret_cast<const sockaddr_in6*>(&addr);
    ::inet_ntop(AF_INET6, &a->sin6_addr, text, sizeof text);
    port = ntohs(a->sin6_port);
  }
  ip = text;
}

}  // namespace

// ---- ConnectionPool ------------------------------------------------------------------------

ConnectionPool::ConnectionPool(std::size_t max_serving, std::size_t max_rejecting)
    : max_serving_(std::max<std::size_t>(1, max_serving)), max_rejecting_(max_rejecting) {}

bool ConnectionPool::rejecting() { return t_admission != Admission::serve; }

std::size_t ConnectionPool::serving() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return serving_;
}

void ConnectionPool::enqueue(std::function<void()> fn) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (serving_ >= max_serving_ && rejecting_ >= max_rejecting_) {
    // Past every budget: refuse on the accepting thread, without waiting for the client.
    lock.unlock();
    t_admission = Admission::reject_now;
    fn();
    t_admission = Admission::serve;
    return;
  }
  const bool reject = serving_ >= max_serving_;
  ++(reject ? rejecting_ : serving_);
  tasks_.push_back({std::move(fn), reject});
  if (tasks_.size() > idle_) {
    ++threads_;
    std::thread([this] { run(); }).detach();
  } else {
    work_cv_.notify_one();
  }
}

void ConnectionPool::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    ++idle_;
    work_cv_.wait_for(lock, std::chrono::seconds(10), [&] { return !tasks_.empty() || stop_; });
    --idle_;
    if (tasks_.empty()) break;  // idle for 10 s, or stopping
    Task task = std::move(tasks_.front());
    tasks_.pop_front();
    lock.unlock();
    t_admission = task.reject ? Admission::reject : Admission::serve;
    try {
      task.fn();
    } catch (...) {
      // process_and_close_socket catches everything; nothing is left to do here.
    }
    t_admission = Admission::serve;
    lock.lock();
    --(task.reject ? rejecting_ : serving_);
  }
  --threads_;
  // The last touch of this object: shutdown() may destroy it once the thread has exited.
  std::notify_all_at_thread_exit(done_cv_, std::move(lock));
}

void ConnectionPool::shutdown() {
  std::unique_lock<std::mutex> lock(mutex_);
  stop_ = true;
  work_cv_.notify_all();
  done_cv_.wait(lock, [&] { return threads_ == 0; });
}

// ---- the stream httplib reads and writes -----------------------------------------------------

// Reads a connection's bytes into a buffer until a head is complete, then lets httplib
// read that head and the body from it, under the body's deadline and raw-byte cap. With no
// socket (fd < 0) it serves bytes from memory and collects what is written.
class HttpServer::Stream final : public httplib::Stream {
 public:
  Stream(int fd, int stop_fd, const ConnectionLimits& limits) : fd_(fd), stop_fd_(stop_fd), limits_(limits) {}
  Stream(std::string_view input, const ConnectionLimits& limits) : limits_(limits), buf_(input) {}

  enum class Head { ready, closed, timeout, too_large, stopping };

  // Waits until `first_byte_by` for the next request to start; once it has, the head must
  // be whole within the header timeout (`from_first_byte`), or by `first_byte_by` too.
  Head next_head(Clock::time_point first_byte_by, bool from_first_byte) {
    buf_.erase(0, pos_);
    pos_ = 0;
    consumed_ = 0;
    Clock::time_point deadline = first_byte_by;
    bool started = !buf_.empty();
    if (started && from_first_byte) deadline = Clock::now() + limits_.header_timeout;
    for (;;) {
      head_length_ = head_length(buf_);
      if (head_length_ != std::string::npos) return Head::ready;
      if (buf_.size() > limits_.head.max_header_bytes) return Head::too_large;
      if (fd_ < 0) return Head::closed;
      const int w = wait_fd(fd_, POLLIN, stop_fd_, deadline);
      if (w == -2) return Head::stopping;
      if (w == 0) return started ? Head::timeout : Head::closed;
      if (w < 0) return Head::closed;
      char chunk[4096];
      const ssize_t n = ::recv(fd_, chunk, sizeof chunk, MSG_DONTWAIT);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (n <= 0) return Head::closed;
      if (!started && from_first_byte) deadline = Clock::now() + limits_.header_timeout;
      started = true;
      buf_.append(chunk, static_cast<std::size_t>(n));
    }
  }
  std::string_view head() const { return std::string_view(buf_).substr(0, head_length_); }
  // Removes the head's fields named `name` before httplib reads the head.
  void drop_field(std::string_view name) {
    const std::string kept = without_field(head(), name);
    buf_.replace(0, head_length_, kept);
    head_length_ = kept.size();
  }

  // The request's raw-byte budget and body deadline, once its head is accepted.
  void begin_request(const HeadVerdict& v) {
    std::size_t body_cap = 0;
    if (v.framing == BodyFraming::length) body_cap = static_cast<std::size_t>(v.content_length);
    // Chunk framing costs a few bytes per chunk; twice the limit is room for any sane client.
    if (v.framing == BodyFraming::chunked) body_cap = 2 * limits_.head.max_body_bytes + 65536;
    raw_cap_ = head_length_ + body_cap;
    chunked_ = v.framing == BodyFraming::chunked;
    body_deadline_ = Clock::now() + limits_.body_timeout;
  }
  // Whether httplib read the body to its end, so that the next request starts where it is.
  bool body_consumed(const HeadVerdict& v) const {
    if (v.framing == BodyFraming::length) return consumed_ == head_length_ + v.content_length;
    if (v.framing == BodyFraming::chunked) return this_request().body_complete;
    return consumed_ == head_length_;
  }
  const std::string& output() const { return out_; }
  int fd() const { return fd_; }

  bool is_readable() const override { return pos_ < buf_.size() || fd_ < 0 || wait_fd(fd_, POLLIN, -1, Clock::now()) == 1; }
  bool is_writable() const override {
    return fd_ < 0 || wait_fd(fd_, POLLOUT, -1, Clock::now() + limits_.write_timeout) == 1;
  }

  ssize_t read(char* ptr, size_t size) override {
    if (consumed_ >= raw_cap_) {
      if (!chunked_) return 0;  // the end of a body with a length, or of no body at all
      this_request().body_over_limit = true;
      return -1;
    }
    size = std::min(size, raw_cap_ - consumed_);
    if (pos_ < buf_.size()) {
      const std::size_t n = std::min(size, buf_.size() - pos_);
      std::memcpy(ptr, buf_.data() + pos_, n);
      pos_ += n;
      consumed_ += n;
      return static_cast<ssize_t>(n);
    }
    if (fd_ < 0) return 0;  // the end of the input
    // The client may hold the rest of its body until the bytes it sent are acknowledged
    // (Nagle's algorithm, on a client that writes the head and the body apart), and the kernel
    // delays that ACK by up to 40 ms: acknowledge now.
    const int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_QUICKACK, &one, sizeof one);
    for (;;) {
      const int w = wait_fd(fd_, POLLIN, stop_fd_, std::min(body_deadline_, Clock::now() + limits_.read_timeout));
      if (w == -2) this_request().stopping = true;
      if (w == 0) this_request().body_timed_out = true;
      if (w != 1) return -1;
      const ssize_t n = ::recv(fd_, ptr, size, MSG_DONTWAIT);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (n > 0) consumed_ += static_cast<std::size_t>(n);
      return n;
    }
  }

  ssize_t write(const char* ptr, size_t size) override {
    if (fd_ < 0) {
      out_.append(ptr, size);
      return static_cast<ssize_t>(size);
    }
    return send_all(fd_, ptr, size, Clock::now() + limits_.write_timeout) ? static_cast<ssize_t>(size) : -1;
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    if (fd_ >= 0) return address_of(fd_, true, ip, port);
    ip = "127.0.0.1";
    port = 0;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    if (fd_ >= 0) return address_of(fd_, false, ip, port);
    ip = "127.0.0.1";
    port = 0;
  }
  socket_t socket() const override { return fd_; }

 private:
  int fd_ = -1, stop_fd_ = -1;
  const ConnectionLimits& limits_;
  std::string buf_;  // bytes received and not yet read by httplib, from pos_
  std::size_t pos_ = 0;
  std::size_t head_length_ = 0;
  std::size_t consumed_ = 0;  // bytes of this request read by httplib
  std::size_t raw_cap_ = 0;
  bool chunked_ = false;
  Clock::time_point body_deadline_{};
  std::string out_;
};

// ---- HttpServer -------------------------------------------------------------------------------

HttpServer::HttpServer(ConnectionLimits limits) : limits_(limits) {
  stop_fd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  const std::size_t cap = limits_.max_connections;
  new_task_queue = [cap] { return new ConnectionPool(cap, std::max<std::size_t>(16, cap / 16)); };
  set_keep_alive_max_count(limits_.keep_alive_max);
  set_keep_alive_timeout(std::max<time_t>(1, static_cast<time_t>(limits_.keep_alive_timeout.count() / 1000)));
  set_payload_max_length(limits_.head.max_body_bytes);
}

int HttpServer::bind_listener(const std::string& host, int port) {
  listen_fd_ = -1;
  set_socket_options([this](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    listen_fd_ = sock;  // httplib binds and listens on the last socket it creates here
  });
  errno = 0;
  int bound = port;
  if (port == 0) bound = bind_to_any_port(host);
  else if (!bind_to_port(host, port)) bound = -1;
  if (bound <= 0) return -1;
  // listen(2) again on a listening socket sets its backlog.
  if (listen_fd_ < 0) errno = EBADF;
  if (listen_fd_ < 0 || ::listen(listen_fd_, kListenBacklog) != 0) return -1;
  return bound;
}

HttpServer::~HttpServer() {
  if (stop_fd_ >= 0) ::close(stop_fd_);
}

void HttpServer::set_access_log(std::function<void(const AccessRecord&)> log) {
  access_log_ = std::move(log);
  // Recorded before the reply is written (httplib calls the post-routing handler after the
  // error handler, just before the status line; its logger only after the last byte): a
  // client that has its reply finds it counted in /metrics and in the access log.
  set_post_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    const RequestContext& c = this_request();
    this->log({req.method, req.path, c.id, res.status, res.body.size(),
         std::chrono::duration<double>(Clock::now() - c.start).count()});
  });
}

void HttpServer::log(const AccessRecord& r) const {
  if (!access_log_) return;
  try {
    access_log_(r);
  } catch (...) {
    // A log that fails must not fail the reply.
  }
}

void HttpServer::stop_serving() {
  stopping_ = true;
  if (stop_fd_ >= 0) {
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(stop_fd_, &one, sizeof one);
  }
  stop();
}

std::size_t HttpServer::open_connections() const { return connections_.load(); }

bool HttpServer::process_and_close_socket(socket_t sock) {
  if (ConnectionPool::rejecting()) {
    reject_busy(sock);
    ::close(sock);
    return true;
  }
  ++connections_;
  try {
    Stream s(sock, stop_fd_, limits_);
    serve_connection(s);
  } catch (const std::exception& e) {
    log_error(this_request().id, std::string("connection: ") + e.what());
  } catch (...) {
    log_error(this_request().id, "connection: an unknown exception");
  }
  --connections_;
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return true;
}

std::string HttpServer::serve_bytes(std::string_view input) {
  Stream s(input, limits_);
  serve_connection(s);  // exceptions propagate: the fuzz target reports them
  return s.output();
}

void HttpServer::serve_connection(Stream& s) {
  for (std::size_t n = 0; n < limits_.keep_alive_max; ++n)
    if (!serve_one(s, n == 0, n + 1 == limits_.keep_alive_max)) return;
}

// One request on the connection; false when the connection must close after it.
bool HttpServer::serve_one(Stream& s, bool first, bool last) {
  const Clock::time_point start = Clock::now();
  const Stream::Head head = s.next_head(start + (first ? limits_.header_timeout : limits_.keep_alive_timeout), !first);
  if (head == Stream::Head::timeout)
    refuse(s, 408, "the request head did not arrive within " + seconds_text(limits_.header_timeout) +
                       " (--header-timeout-s)", "", "", "");
  if (head == Stream::Head::too_large)
    refuse(s, 431, "the request head is larger than the limit of " + std::to_string(limits_.head.max_header_bytes) +
                       " bytes (--max-header-bytes)", "", "", "");
  if (head != Stream::Head::ready) return false;
  const HeadVerdict v = check_head(s.head(), limits_.head);
  if (v.status != 0) {
    refuse(s, v.status, v.detail, v.method, v.target, v.header);
    return false;
  }
  s.drop_field("Range");  // ignored (RFC 9110 section 14.2): every reply is whole; see without_field
  s.begin_request(v);
  begin_request(new_request_id());
  const bool closing = last || stopping_.load();
  bool connection_closed = false;
  const bool ok = process_request(s, closing, connection_closed, nullptr);
  return ok && !connection_closed && !closing && !this_request().close_after && s.body_consumed(v);
}

void HttpServer::refuse(Stream& s, int status, const std::string& detail, const std::string& method,
                        const std::string& target, const std::string& header) {
  begin_request(new_request_id());
  std::vector<api::FieldError> errors;
  if (!header.empty()) errors.push_back({header, detail, "header"});
  const std::string body = api::problem_json(api::ApiError(code_for(status), detail, errors), this_request().id);
  const std::string reply = raw_reply(status, body, this_request().id);
  log({method, target.substr(0, target.find('?')), this_request().id, status, body.size(),
       std::chrono::duration<double>(Clock::now() - this_request().start).count()});  // before the client has it
  s.write(reply.data(), reply.size());
  if (s.fd() >= 0) linger_close(s.fd(), std::chrono::milliseconds(1000));
}

void HttpServer::reject_busy(int fd) {
  begin_request(new_request_id());
  const std::string body = api::problem_json(
      api::ApiError(api::ErrorCode::busy, "the server holds its limit of " + std::to_string(limits_.max_connections) +
                                              " connections (--max-connections); retry shortly"),
      this_request().id);
  const std::string reply = raw_reply(503, body, this_request().id);
  log({"", "", this_request().id, 503, body.size(), 0.0});  // before the client has it
  // A fresh socket's send buffer takes the whole reply at once; never wait for the client.
  [[maybe_unused]] const ssize_t n = ::send(fd, reply.data(), reply.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  const bool on_accept_thread = t_admission == Admission::reject_now;
  linger_close(fd, on_accept_thread ? std::chrono::milliseconds(0) : std::chrono::milliseconds(500));
}

}  // namespace rollres::server
