// The request being served on this thread. A connection thread serves one request at a
// time from head to reply, so the connection layer (server/connection.cpp), the routes and
// the access log share its facts here rather than through httplib's header map.
// Work handed to a worker copies what it needs (the request id) first.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace rollres::server {

struct RequestContext {
  std::string id;  // X-Request-Id: the client's (validated) or one made here
  std::chrono::steady_clock::time_point start{};
  std::size_t body_bytes = 0;   // decoded body bytes a handler read
  bool body_complete = false;   // a handler read the whole body
  bool close_after = false;     // the connection cannot carry another request
  // Why the connection stopped delivering the body (set by the connection's stream).
  bool body_over_limit = false;  // more raw bytes than any body within the limit needs
  bool body_timed_out = false;   // the body deadline or the read timeout passed
  bool stopping = false;         // the server began to drain
};

RequestContext& this_request();
// Resets the context for a new request with this id.
void begin_request(std::string id);
// 32 hex digits from a per-thread generator seeded by the OS (not a secret: a log key).
std::string new_request_id();
// A client's X-Request-Id is kept when it is 1 to 128 visible ASCII characters.
bool valid_request_id(const std::string& id);

}  // namespace rollres::server
