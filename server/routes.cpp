// The routes' common parts: the checks every request passes before routing (request id,
// path, auth), httplib's error and exception hooks, the access log, and the operation
// routes. The analyses and the jobs install their own (routes_analyses.cpp, routes_jobs.cpp).
#include "server/routes.hpp"

#include <algorithm>
#include <chrono>

#include <nlohmann/json.hpp>

#include "api/utf8.hpp"
#include "server/auth.hpp"
#include "server/import_route.hpp"
#include "server/openapi_data.hpp"
#include "server/replies.hpp"
#include "server/request_checks.hpp"
#include "server/request_context.hpp"
#include "server/route_table.hpp"
#include "server/routes_internal.hpp"
#include "server/ui_page.hpp"

namespace rollres::server {
namespace {

using api::ApiError;
using api::ErrorCode;
using httplib::Request;
using httplib::Response;
using HandlerResponse = httplib::Server::HandlerResponse;

// With --auth-token-file, /v1/* and /metrics need one of its tokens.
void check_token(const ServerState& st, const Request& req) {
  if (!st.tokens.enabled() || !needs_token(req.path)) return;
  const std::string given = req.get_header_value("Authorization");
  if (st.tokens.accepts(given)) return;
  throw ApiError(ErrorCode::unauthorized,
                 given.empty() ? "this resource needs 'Authorization: Bearer <token>' (the server runs with --auth-token-file)"
                               : "the bearer token is not one this server accepts",
                 {{"Authorization", given.empty() ? "is required" : "holds no accepted bearer token", "header"}});
}

// The request id (the client's X-Request-Id, or a new one) and the path, before routing.
// A bodiless request that no route takes is answered here, before httplib would wait for
// a body that a bodiless DELETE never sends.
HandlerResponse before_routing(const ServerState& st, const Request& req, Response& res) {
  RequestContext& ctx = this_request();
  const std::string given = req.get_header_value("X-Request-Id");
  const bool id_ok = given.empty() || valid_request_id(given);
  if (!given.empty() && id_ok) ctx.id = given;
  res.set_header("X-Request-Id", ctx.id);
  try {
    if (!id_ok)
      throw ApiError(ErrorCode::bad_request, "the X-Request-Id header must be 1 to 128 visible ASCII characters",
                     {{"X-Request-Id", "must be 1 to 128 visible ASCII characters", "header"}});
    check_path(req.path);
    check_token(st, req);
  } catch (const ApiError& e) {
    close_after_reply(res);
    problem(res, e);
    return HandlerResponse::Handled;
  }
  const bool bodiless = !req.has_header("Transfer-Encoding") &&
                        (!req.has_header("Content-Length") || req.get_header_value("Content-Length") == "0");
  // httplib reads no body for these: the connection cannot carry another request.
  if (!bodiless && (req.method == "GET" || req.method == "HEAD" || req.method == "OPTIONS")) close_after_reply(res);
  if (!bodiless) return HandlerResponse::Unhandled;
  const RouteDef* r = match_route(req.path);
  if (r && route_takes(*r, req.method)) return HandlerResponse::Unhandled;
  wrong_route(req, res);
  return HandlerResponse::Handled;
}

// Statuses httplib sets itself (413, 415, 400): a problem body with the request id.
HandlerResponse on_error(const Config& c, const Request&, Response& res) {
  if (!res.has_header("X-Request-Id")) res.set_header("X-Request-Id", this_request().id);
  if (!res.body.empty()) return HandlerResponse::Unhandled;
  if (res.status == 413)
    problem(res, ErrorCode::payload_too_large,
            "the request body is larger than the limit of " + std::to_string(c.max_body_bytes) + " bytes (--max-body-bytes)");
  else if (res.status == 415)
    problem(res, ErrorCode::unsupported_media, "the Content-Encoding is not one of gzip, deflate, br");
  else if (res.status == 404)
    problem(res, ErrorCode::not_found, "no such resource");
  else if (res.status == 400)
    problem(res, ErrorCode::bad_request, "the HTTP request could not be parsed");
  else
    res.set_content(nlohmann::json{{"type", "about:blank"}, {"title", "HTTP " + std::to_string(res.status)},
                                   {"status", res.status}, {"detail", "the HTTP request was refused"},
                                   {"request_id", this_request().id}}
                        .dump(),
                    kProblemType);
  return HandlerResponse::Handled;
}

// Handlers throw ApiError for 4xx; anything else is an internal error, logged. Nothing
// thrown here may leave: httplib calls this from its own catch block.
void on_exception(Response& res, std::exception_ptr ep) {
  try {
    try {
      std::rethrow_exception(ep);
    } catch (const ApiError& e) {
      problem(res, e);
    } catch (const std::exception& e) {
      internal_error(res, std::string("unexpected error: ") + e.what());
    } catch (...) {
      internal_error(res, "unexpected error of an unknown type");
    }
  } catch (...) {
    res.status = 500;
    res.body.clear();
  }
}

// A method label for /metrics from a closed set: a client's invented methods must not
// create series.
std::string method_label(const std::string& m) {
  for (const char* known : {"GET", "HEAD", "POST", "PUT", "PATCH", "DELETE", "OPTIONS"})
    if (m == known) return m;
  return m.empty() ? "none" : "other";
}

void install_hooks(HttpServer& svr, ServerState& st) {
  svr.set_pre_routing_handler([&st](const Request& req, Response& res) { return before_routing(st, req, res); });
  svr.set_error_handler(
      httplib::Server::HandlerWithResponse([&c = st.config](const Request& req, Response& res) { return on_error(c, req, res); }));
  svr.set_exception_handler([](const Request&, Response& res, std::exception_ptr ep) { on_exception(res, ep); });
  svr.set_access_log([&st](const AccessRecord& r) {
    st.metrics.request(route_label(r.path), method_label(r.method), r.status, r.seconds);
    log_access(r);
  });
}

// Requests with a body that no analysis takes: the body is read (within the limit) so that
// the connection stays usable, then the route answers.
void install_fallbacks(HttpServer& svr, ServerState& st) {
  const auto with_body = [&st](const Request& req, Response& res, const httplib::ContentReader& read) {
    if (!read_body(req, read, st.config.max_body_bytes, res)) return;
    const RouteDef* r = match_route(req.path);
    if (req.method == "DELETE" && r && r->label == "/v1/jobs/{id}")
      return delete_job(st, req.path.substr(std::string("/v1/jobs/").size()), res);
    wrong_route(req, res);
  };
  svr.Post(".*", with_body);
  svr.Put(".*", with_body);
  svr.Patch(".*", with_body);
  svr.Delete(".*", with_body);
  svr.Get(".*", wrong_route);
  svr.Options(".*", wrong_route);
}

}  // namespace

void wrong_route(const Request& req, Response& res) {
  const RouteDef* r = match_route(req.path);
  if (!r)
    return problem(res, ErrorCode::not_found, "no resource at " + api::printable(req.path, 200) + " (see /openapi.yaml)");
  std::string allow;
  for (const auto& m : r->methods) allow += (allow.empty() ? "" : ", ") + m;
  res.set_header("Allow", allow);
  problem(res, ErrorCode::method_not_allowed,
          api::printable(req.method, 16) + " is not supported on " + api::printable(req.path, 200) + "; use " + allow);
}

void install_operation_routes(httplib::Server& svr, ServerState& st) {
  svr.Get("/v1/examples", [&st](const Request&, Response& res) {
    nlohmann::json out = {{"examples", nlohmann::json::array()}};
    for (const auto& e : st.examples)
      out["examples"].push_back({{"name", e.name}, {"analyses", e.analyses}, {"href", "/v1/examples/" + e.name}});
    json_reply(res, 200, out.dump());
  });
  svr.Get("/v1/examples/([^/]+)", [](const Request& req, Response& res) {
    res.set_content(api::example(api::printable(req.matches[1].str(), 100)), "application/json");  // throws not_found
  });
  svr.Get("/livez", [](const Request&, Response& res) { json_reply(res, 200, R"({"status":"alive"})"); });
  svr.Get("/readyz", [&st](const Request&, Response& res) {
    if (!st.ready.load()) return problem(res, ErrorCode::not_ready, "the server is starting or draining");
    if (!st.jobs.store_ready()) return problem(res, ErrorCode::not_ready, "the job store cannot be reached or written");
    json_reply(res, 200, R"({"status":"ready"})");
  });
  svr.Get("/metrics", [&st](const Request&, Response& res) {
    res.set_content(st.jobs.label_metrics(st.metrics.render(st.jobs.gauges()) + st.jobs.metrics_text()),
                    "text/plain; version=0.0.4; charset=utf-8");
  });
  svr.Get("/openapi.yaml", [](const Request&, Response& res) {
    res.set_content(std::string(openapi_yaml()), "application/yaml");
  });
  svr.Get("/ui", [](const Request&, Response& res) { res.set_content(std::string(ui_html()), "text/html; charset=utf-8"); });
}

std::vector<ExampleInfo> survey_examples() {
  std::vector<ExampleInfo> out;
  for (const std::string& name : api::example_names()) {
    ExampleInfo e{name, {}};
    const std::string text = api::example(name);
    for (const auto& a : api::analyses()) {
      try {
        api::plan(a.name, text);
        e.analyses.push_back(a.name);
      } catch (const std::exception&) {
      }
    }
    out.push_back(std::move(e));
  }
  return out;
}

ConnectionLimits connection_limits(const Config& c) {
  ConnectionLimits l;
  l.head.max_header_bytes = c.max_header_bytes;
  l.head.max_headers = c.max_headers;
  l.head.max_body_bytes = c.max_body_bytes;
  l.max_connections = c.max_connections;
  l.header_timeout = std::chrono::milliseconds(static_cast<long>(c.header_timeout_s * 1e3));
  l.body_timeout = std::chrono::milliseconds(static_cast<long>(c.body_timeout_s * 1e3));
  l.read_timeout = std::chrono::milliseconds(static_cast<long>(c.read_timeout_s) * 1000);
  l.write_timeout = l.read_timeout;
  l.keep_alive_timeout = std::chrono::milliseconds(static_cast<long>(c.keep_alive_timeout_s * 1e3));
  l.keep_alive_max = static_cast<std::size_t>(c.keep_alive_max);
  return l;
}

void install_routes(HttpServer& svr, ServerState& st) {
  svr.set_tcp_nodelay(true);
  install_hooks(svr, st);
  // Order matters: httplib takes the first pattern that matches, so the catch-alls go last.
  install_analysis_routes(svr, st);
  install_job_routes(svr, st);
  install_operation_routes(svr, st);
  install_import_routes(svr, st);  // server/import_route.cpp
  install_fallbacks(svr, st);
}

}  // namespace rollres::server
