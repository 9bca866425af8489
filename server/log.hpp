// The server's logs, as JSON lines through spdlog: one access line per reply (method,
// path, status, bytes, duration, request id) and the error lines that explain a 500 (the
// client sees only the request id). Thread-safe; a log that cannot be written never fails
// a reply.
#pragma once

#include <cstddef>
#include <string>

namespace rollres::server {

// One line of the access log: what was asked and answered.
struct AccessRecord {
  std::string method, path, request_id;
  int status = 0;
  std::size_t bytes = 0;  // reply body
  double seconds = 0;
};

// Where the access log goes: "stderr" (the default), "off", or a file path (appended to).
// Throws std::runtime_error naming the file when it cannot be opened.
void configure_logs(const std::string& access_log);
void log_access(const AccessRecord& r);
// An error line: what went wrong inside, under the request id the client was given.
void log_error(const std::string& request_id, const std::string& detail);
// A plain line of the running service on standard error ("rollres: job ... failed: ..."),
// written whole, under the same lock as the JSON lines that share the stream, so that no
// line is ever split by another thread's (jobs, stores and the drain write these).
void log_note(const std::string& line);

}  // namespace rollres::server
