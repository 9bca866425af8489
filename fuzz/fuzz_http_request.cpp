// libFuzzer target for the whole in-process request path: the input is the bytes a client
// sends on one connection (one or more requests, heads and bodies), served as a connection
// would serve them (server/connection.hpp, HttpServer::serve_bytes): the head guard,
// httplib's parser, routing, every route and its reader, the workers, error rendering and
// the access log, over a real SQLite store in a temporary directory.
//
// A bug is: an exception out of serve_bytes, a sanitizer report, a reply that is not HTTP,
// a 500 (an internal error), or an error reply whose body is not problem+json with a
// request id.
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "server/connection.hpp"
#include "server/log.hpp"
#include "server/routes.hpp"
#include "server/store.hpp"
#include "server/worker.hpp"

namespace {

using namespace rollres::server;

struct Harness {
  std::string dir;
  Config config;
  std::unique_ptr<Store> store;
  Metrics metrics;
  std::unique_ptr<JobManager> jobs;
  std::unique_ptr<ServerState> state;
  std::unique_ptr<HttpServer> server;

  // The server as `rollres serve` builds it (job_options, survey_examples), on small limits:
  // two workers, one reserved for synchronous requests (a job shard never holds up the next
  // input), and every computation bounded by a short wall limit (sync and job).
  // The store is SQLite in a temporary directory, on tmpfs when there is one (the same engine
  // and statements; its synchronous commits then cost no disk flush), removed at exit.
  Harness() {
    std::string pattern = std::filesystem::is_directory("/dev/shm") ? "/dev/shm/rollres-fuzz-XXXXXX" : "/tmp/rollres-fuzz-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) std::abort();
    dir = pattern;
    config.data_dir = dir;
    config.workers = 2;
    config.sync_reserved = 1;
    config.max_body_bytes = 1 << 16;
    config.sync_wall_limit_s = 0.05;
    config.job_wall_limit_s = 0.05;
    config.queue_limit = 8;
    config.job_retention_s = 1;  // keep the store small
    config.sync_queue_limit = 8;
    configure_logs("off");
    store = open_store({config.store, config.data_dir, config.init_store});  // SQLite in dir
    jobs = std::make_unique<JobManager>(*store, metrics, job_options(config, true));
    state.reset(new ServerState{config, *store, *jobs, metrics, survey_examples()});  // atomics: built in place
    state->sync_queue_limit = config.sync_queue_limit;
    server = std::make_unique<HttpServer>(connection_limits(config));
    install_routes(*server, *state);
    jobs->start();
    state->ready = true;
  }
};

Harness* the_harness = nullptr;

// At the fuzzer's normal exit: stops the workers, then removes the store's directory.
void remove_store() {
  the_harness->jobs->shutdown(std::chrono::seconds(2));
  std::error_code ignored;
  std::filesystem::remove_all(the_harness->dir, ignored);
}

Harness& harness() {
  if (the_harness == nullptr) {
    the_harness = new Harness;  // never destroyed: remove_store() stops what it started
    std::atexit(remove_store);
  }
  return *the_harness;
}

[[noreturn]] void bug(const std::string& what, std::string_view reply) {
  std::fprintf(stderr, "fuzz_http_request: %s\n--- reply ---\n%.*s\n", what.c_str(),
               static_cast<int>(std::min<std::size_t>(reply.size(), 2000)), reply.data());
  std::abort();
}

// The length of a chunked body at the start of `rest` (RFC 9112 section 7.1: hex sizes, no
// extensions or trailers from this server), up to and with its last chunk; npos when cut short.
std::size_t chunked_length(std::string_view rest) {
  std::size_t at = 0;
  for (;;) {
    const std::size_t eol = rest.find("\r\n", at);
    if (eol == std::string_view::npos || eol == at) return std::string_view::npos;
    std::size_t size = 0;
    const auto [end, ec] = std::from_chars(rest.data() + at, rest.data() + eol, size, 16);
    if (ec != std::errc() || end != rest.data() + eol || size > rest.size()) return std::string_view::npos;
    at = eol + 2 + size;
    if (at + 2 > rest.size() || rest.substr(at, 2) != "\r\n") return std::string_view::npos;
    at += 2;
    if (size == 0) return at;
  }
}

// Checks each reply in the output: a status line, headers, and (for an error) a problem
// body. Replies are split by their Content-Length, or their chunks (a job's CSV).
void check_replies(std::string_view out, bool head_requested) {
  while (!out.empty()) {
    if (out.substr(0, 9) != "HTTP/1.1 " || out.size() < 12) bug("not an HTTP reply", out);
    const int status = std::atoi(std::string(out.substr(9, 3)).c_str());
    if (status < 100 || status > 599) bug("a status out of range", out);
    const std::size_t head_end = out.find("\r\n\r\n");
    if (head_end == std::string_view::npos) bug("a reply without the end of its head", out);
    const std::string head(out.substr(0, head_end));
    std::size_t length = 0;
    if (const std::size_t cl = head.find("\r\nContent-Length: "); cl != std::string::npos)
      length = std::strtoul(head.c_str() + cl + 18, nullptr, 10);
    // A reply to HEAD, error or not, states the length of a body it does not carry: one that
    // the next reply or the end of the output follows at once, when the input asked with HEAD.
    const std::string_view rest = out.substr(head_end + 4);
    const bool bodiless = head_requested && (rest.empty() || rest.substr(0, 9) == "HTTP/1.1 ");
    if (bodiless) length = 0;
    else if (head.find("\r\nTransfer-Encoding: chunked") != std::string::npos) {
      length = chunked_length(rest);
      if (length == std::string_view::npos) bug("a chunked body cut short", out);
      if (status >= 400) bug("a chunked error reply", out);
    }
    if (head_end + 4 + length > out.size()) bug("a body shorter than its Content-Length", out);
    const std::string_view body = out.substr(head_end + 4, length);
    if (status == 500) bug("an internal error", out);
    if (status >= 400 && head.find("Content-Type: application/problem+json") == std::string::npos)
      bug("an error that is not problem+json", out);
    if (status >= 400 && !bodiless) {
      const nlohmann::json p = nlohmann::json::parse(body, nullptr, false);
      if (!p.is_object() || !p.contains("type") || !p.contains("detail") || p.value("status", 0) != status)
        bug("an error body that is not a problem", out);
      if (!p.contains("request_id")) bug("a problem without a request id", out);
    }
    out.remove_prefix(head_end + 4 + length);  // a 100 Continue has no body and precedes its reply
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Harness& h = harness();
  std::string out;
  try {
    out = h.server->serve_bytes(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const std::exception& e) {
    bug(std::string("an exception left the request path: ") + e.what(), "");
  } catch (...) {
    bug("an exception of an unknown type left the request path", "");
  }
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  // A request may start anywhere a body ended, not only at the start of a line: "HEAD "
  // anywhere in the input may be one (long run 7: a HEAD right after a body's last byte).
  check_replies(out, in.find("HEAD ") != std::string_view::npos);
  return 0;
}
