#include "server/replies.hpp"

#include <httplib.h>

#include <nlohmann/json.hpp>

#include "server/log.hpp"
#include "server/request_context.hpp"

namespace rollres::server {

void internal_error(httplib::Response& res, const std::string& detail) {
  const std::string& id = this_request().id;
  log_error(id, detail);
  res.status = 500;
  res.set_content(api::internal_problem_json(id), kProblemType);
}

void close_after_reply(httplib::Response& res) {
  this_request().close_after = true;
  res.set_header("Connection", "close");
}

void problem(httplib::Response& res, const api::ApiError& e) {
  if (e.status() >= 500 && e.code() == api::ErrorCode::internal) return internal_error(res, e.detail());
  res.status = e.status();
  res.set_content(api::problem_json(e, this_request().id), kProblemType);
  if (e.code() == api::ErrorCode::queue_full) res.set_header("Retry-After", "2");
  if (e.code() == api::ErrorCode::not_ready || e.code() == api::ErrorCode::busy) res.set_header("Retry-After", "1");
  if (e.code() == api::ErrorCode::unauthorized) res.set_header("WWW-Authenticate", "Bearer realm=\"rollres\"");
}

void problem(httplib::Response& res, api::ErrorCode code, const std::string& detail) {
  problem(res, api::ApiError(code, detail));
}

void json_reply(httplib::Response& res, int status, const std::string& body) {
  res.status = status;
  res.set_content(body, "application/json");
}

void reply(httplib::Response& res, const api::Reply& r) {
  if (r.status >= 500 && r.status != 503) return internal_error(res, r.body);
  res.status = r.status;
  if (r.status >= 400 && r.content_type == kProblemType) {
    // The facade does not know the request id; every problem carries it.
    nlohmann::json p = nlohmann::json::parse(r.body, nullptr, false);
    if (p.is_object()) {
      p["request_id"] = this_request().id;
      return res.set_content(p.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), kProblemType);
    }
  }
  res.set_content(r.body, r.content_type);
}

}  // namespace rollres::server
