// How the routes answer. Every error leaves as problem+json with the request id; an
// internal error (a 500) shows the client only that id, and its detail goes to the log.
#pragma once

#include <string>

#include "api/dispatch.hpp"
#include "api/errors.hpp"

namespace httplib {
struct Response;
}

namespace rollres::server {

inline constexpr const char* kProblemType = "application/problem+json";

void problem(httplib::Response& res, const api::ApiError& e);
void problem(httplib::Response& res, api::ErrorCode code, const std::string& detail);
void json_reply(httplib::Response& res, int status, const std::string& body);
// A facade reply; a 500 among them is logged and answered as problem() does.
void reply(httplib::Response& res, const api::Reply& r);
// The connection closes after this reply (its body was not read, or not to its end), and
// the reply says so.
void close_after_reply(httplib::Response& res);
// The 500 for an internal error: logs `detail` under the current request id.
void internal_error(httplib::Response& res, const std::string& detail);

}  // namespace rollres::server
