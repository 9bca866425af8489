#include "server/routes.hpp"

#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "api/errors.hpp"
#include "server/http_negotiation.hpp"
#include "server/import_route.hpp"
#include "server/openapi_data.hpp"
#include "server/parse_integer.hpp"
#include "server/ui_page.hpp"

namespace rollres::server {
namespace {

using api::ApiError;
using api::ErrorCode;
using nlohmann::json;
using httplib::Request;
using httplib::Response;

constexpr const char* kProblemType = "application/problem+json";
constexpr std::size_t kMaxIdempotencyKey = 200;

// ---- route table: labels for /metrics, and 404 versus 405 ----------------------------------

struct RouteDef {
  std::string label;  // a template: "{...}" segments match any one non-empty segment
  std::vector<std::string> methods;
};

// Path matching without std::regex (GCC 12's <regex> trips -Wmaybe-uninitialized under
// the asan preset); httplib gets its patterns as regex text, escaped here.
bool matches_template(const std::string& path, const std::string& tmpl) {
  std::size_t p = 0, t = 0;
  while (p < path.size() && t < tmpl.size()) {
    if (tmpl[t] == '{') {
      const std::size_t close = tmpl.find('}', t);
      const std::size_t seg_end = std::min(path.find('/', p), path.size());
      if (seg_end == p) return false;
      p = seg_end;
      t = close + 1;
    } else if (tmpl[t++] != path[p++]) {
      return false;
    }
  }
  return p == path.size() && t == tmpl.size();
}

std::string regex_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (std::string_view(".^$|()[]{}*+?\\").find(ch) != std::string_view::npos) out += '\\';
    out += ch;
  }
  return out;
}

const std::vector<RouteDef>& route_table() {
  static const std::vector<RouteDef> table = [] {
    std::vector<RouteDef> t;
    for (const auto& a : api::analyses()) t.push_back({a.path, {"POST"}});
    t.push_back({"/v1/jobs", {"GET"}});
    t.push_back({"/v1/jobs/{id}", {"GET", "DELETE"}});
    t.push_back({"/v1/jobs/{id}/result", {"GET"}});
    t.push_back({"/v1/examples", {"GET"}});
    t.push_back({"/v1/examples/{name}", {"GET"}});
    t.push_back({"/v1/import/openrocket", {"POST"}});
    for (const char* p : {"/livez", "/readyz", "/metrics", "/openapi.yaml", "/ui"}) t.push_back({p, {"GET"}});
    return t;
  }();
  return table;
}

const RouteDef* match_route(const std::string& path) {
  for (const auto& r : route_table())
    if (matches_template(path, r.label)) return &r;
  return nullptr;
}

// ---- replies ---------------------------------------------------------------------------------

void problem(Response& res, const ApiError& e) {
  res.status = e.status();
  res.set_content(api::problem_json(e), kProblemType);
  if (e.code() == ErrorCode::queue_full) res.set_header("Retry-After", "2");
  if (e.code() == ErrorCode::not_ready) res.set_header("Retry-After", "1");
}
void problem(Response& res, ErrorCode code, const std::string& detail) { problem(res, ApiError(code, detail)); }

void json_reply(Response& res, int status, const std::string& body) {
  res.status = status;
  res.set_content(body, "application/json");
}

void reply(Response& res, const api::Reply& r) {
  res.status = r.status;
  res.set_content(r.body, r.content_type);
}

// ---- analyses ----------------------------------------------------------------------------------

// The work of a synchronous request, run on a worker: every shard, then combine.
api::Reply compute(const api::Plan& plan, api::Format format, const api::RunContext& ctx) {
  try {
    std::vector<std::string> results(plan.shards);
    for (std::size_t i = 0; i < plan.shards; ++i) {
      if (ctx.cancel && ctx.cancel->load()) return {};
      results[i] = api::run_shard(plan, i, ctx);
    }
    return api::combine(plan, results, format);
  } catch (const ApiError& e) {
    return {e.status(), kProblemType, api::problem_json(e)};
  } catch (const std::exception& e) {
    return {500, kProblemType, api::problem_json(ErrorCode::internal, std::string("the analysis failed: ") + e.what())};
  }
}

struct SyncCall {
  std::mutex mutex;
  std::condition_variable cv;
  bool done = false;
  api::Reply reply;
  std::atomic<bool> abandoned{false};
};

void run_synchronously(ServerState& st, const api::Plan& plan, api::Format format, api::Units units, Response& res) {
  run_on_worker(
      st, [plan, format, units](const api::RunContext& ctx) { return api::in_units(compute(plan, format, ctx), units); },
      res);
}

}  // namespace

void run_on_worker(ServerState& st, std::function<api::Reply(const api::RunContext&)> work, Response& res) {
  auto call = std::make_shared<SyncCall>();
  std::atomic<long>* steps = &st.jobs.integrator_steps();
  st.jobs.run_sync([call, work = std::move(work), steps] {
    api::Reply r;
    if (!call->abandoned.load()) {
      api::RunContext ctx;
      ctx.cancel = &call->abandoned;
      ctx.integrator_steps = steps;
      r = work(ctx);
    }
    std::lock_guard<std::mutex> lock(call->mutex);
    call->reply = std::move(r);
    call->done = true;
    call->cv.notify_all();
  });
  std::unique_lock<std::mutex> lock(call->mutex);
  const auto limit = std::chrono::duration<double>(st.config.sync_wall_limit_s);
  if (!call->cv.wait_for(lock, limit, [&] { return call->done; })) {
    call->abandoned = true;
    problem(res, ErrorCode::time_limit,
            "the request ran past the synchronous limit of " + std::to_string(long(st.config.sync_wall_limit_s)) +
                " s (--sync-wall-limit-s); send it with 'Prefer: respond-async' to run it as a job");
    return;
  }
  reply(res, call->reply);
}

namespace {

void submit_job(ServerState& st, const api::Plan& plan, const Request& req, Response& res) {
  const std::string key = req.get_header_value("Idempotency-Key");
  if (key.size() > kMaxIdempotencyKey)
    return problem(res, ErrorCode::invalid_case, "the Idempotency-Key header is longer than 200 characters");
  const Submitted s = st.jobs.submit(plan, key);
  res.status = 202;
  res.set_header("Location", "/v1/jobs/" + s.job.id);
  res.set_header("Retry-After", "1");
  if (prefers_async(req.get_header_value("Prefer"))) res.set_header("Preference-Applied", "respond-async");
  res.set_content(job_json(s.job), "application/json");
}

void post_analysis(ServerState& st, const api::AnalysisInfo& info, const Request& req, const std::string& body,
                   Response& res) {
  if (!json_content_type(req.get_header_value("Content-Type")))
    return problem(res, ErrorCode::unsupported_media,
                   "the body is '" + req.get_header_value("Content-Type") + "'; send application/json");
  const auto format = negotiate(req.get_header_value("Accept"));
  if (!format)
    return problem(res, ErrorCode::not_acceptable, "Accept '" + req.get_header_value("Accept") +
                                                       "' names none of application/json, text/csv, image/svg+xml, image/png, application/pdf");
  const auto units = api::parse_accept_units(req.get_header_value("Accept-Units"));  // 406 unless si or us
  const api::Plan plan = api::plan(info.name, body);  // parse + validate: 400/422
  if (info.always_job || prefers_async(req.get_header_value("Prefer"))) return submit_job(st, plan, req, res);
  run_synchronously(st, plan, *format, units.value_or(api::result_units(plan)), res);
}

// ---- jobs ----------------------------------------------------------------------------------------

long query_integer(const Request& req, const char* name, long fallback, long lo, long hi) {
  if (!req.has_param(name)) return fallback;
  const std::string v = req.get_param_value(name);
  const std::optional<long> x = parse_integer(v, lo, hi);
  if (!x)
    throw ApiError(ErrorCode::invalid_case, std::string("the query parameter '") + name + "' is '" + v +
                                                "'; it must be an integer from " + std::to_string(lo) + " to " +
                                                std::to_string(hi));
  return *x;
}

void list_jobs(Store& store, const Request& req, Response& res) {
  const long limit = query_integer(req, "limit", 20, 1, 200);
  const long cursor = query_integer(req, "cursor", 0, 0, std::numeric_limits<long>::max());
  std::vector<JobRecord> jobs = store.list_jobs(static_cast<std::size_t>(limit) + 1, cursor);
  json out = {{"jobs", json::array()}, {"next_cursor", nullptr}};
  if (jobs.size() > static_cast<std::size_t>(limit)) {
    jobs.pop_back();
    out["next_cursor"] = std::to_string(jobs.back().seq);
  }
  for (const auto& j : jobs) out["jobs"].push_back(json::parse(job_json(j)));
  json_reply(res, 200, out.dump());
}

bool query_boolean(const Request& req, const char* name, bool fallback) {
  if (!req.has_param(name)) return fallback;
  const std::string v = req.get_param_value(name);
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  throw ApiError(ErrorCode::invalid_case,
                 std::string("the query parameter '") + name + "' is '" + v + "'; it must be true or false");
}

bool finished(const JobRecord& j) { return j.state == "succeeded" || j.state == "failed" || j.state == "cancelled"; }

// The 404 for a job id: unknown, or finished longer ago than the retention period.
std::string no_job(const Config& config, const std::string& id) {
  std::string s = "no job " + id;
  if (config.job_retention_s > 0)
    s += " (finished jobs are kept for " + std::to_string(static_cast<long long>(config.job_retention_s)) +
         " s after they finish: --job-retention-s)";
  return s;
}

void get_job(const ServerState& st, const std::string& id, Response& res) {
  auto job = st.store.job(id);
  if (!job) return problem(res, ErrorCode::not_found, no_job(st.config, id));
  if (!finished(*job)) res.set_header("Retry-After", "1");
  json_reply(res, 200, job_json(*job));
}

void get_result(const ServerState& st, const std::string& id, const Request& req, Response& res) {
  Store& store = st.store;
  const auto job = store.job(id);
  if (!job) return problem(res, ErrorCode::not_found, no_job(st.config, id));
  if (!finished(*job)) {
    problem(res, ErrorCode::job_not_finished,
            "job " + id + " is " + job->state + " (" + std::to_string(job->done) + " of " +
                std::to_string(job->shards) + " shards done)");
    res.set_header("Retry-After", "1");
    return;
  }
  // A failed job answers with its own problem, with its status; ?partial=true asks for the
  // shards it finished (a job stopped at its time limit or after repeated interruptions).
  const bool want_partial = query_boolean(req, "partial", false);
  if (job->state == "failed" && !(want_partial && job->partial)) {
    const json p = json::parse(job->error, nullptr, false);
    res.status = p.is_object() && p.contains("status") && p["status"].is_number_integer() ? p["status"].get<int>() : 500;
    res.set_content(job->error, kProblemType);
    return;
  }
  const auto format = negotiate(req.get_header_value("Accept"));
  if (!format) return problem(res, ErrorCode::not_acceptable, "Accept names no representation of this result");
  const auto result = store.result(id);
  if (!result) return problem(res, ErrorCode::internal, "job " + id + " finished without a stored result");
  const auto units = api::parse_accept_units(req.get_header_value("Accept-Units"));
  reply(res, api::in_units(api::render(job->analysis, *result, *format), units.value_or(api::result_units(*result))));
}

// ---- operations ------------------------------------------------------------------------------

void list_examples(const ServerState& st, Response& res) {
  json out = {{"examples", json::array()}};
  for (const auto& e : st.examples)
    out["examples"].push_back({{"name", e.name}, {"analyses", e.analyses}, {"href", "/v1/examples/" + e.name}});
  json_reply(res, 200, out.dump());
}

void wrong_route(const Request& req, Response& res) {
  const RouteDef* r = match_route(req.path);
  if (!r) return problem(res, ErrorCode::not_found, "no resource at " + req.path + " (see /openapi.yaml)");
  std::string allow;
  for (const auto& m : r->methods) allow += (allow.empty() ? "" : ", ") + m;
  res.set_header("Allow", allow);
  problem(res, ErrorCode::method_not_allowed, req.method + " is not supported on " + req.path + "; use " + allow);
}

// Request timing for the latency histogram: set before routing, read by the logger, on
// the same connection thread.
thread_local std::chrono::steady_clock::time_point t_request_start;
thread_local bool t_request_started = false;

std::string route_label(const std::string& path) {
  const RouteDef* r = match_route(path);
  return r ? r->label : "unmatched";
}

}  // namespace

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

void install_routes(httplib::Server& svr, ServerState& st) {
  const Config& c = st.config;
  svr.set_tcp_nodelay(true);
  svr.set_payload_max_length(c.max_body_bytes);
  svr.set_keep_alive_max_count(static_cast<std::size_t>(c.keep_alive_max));
  // Short: an idle keep-alive connection holds a connection thread, and delays the drain
  // after SIGTERM by up to this long (httplib checks for stop only between requests).
  svr.set_keep_alive_timeout(2);
  svr.set_read_timeout(c.read_timeout_s, 0);
  svr.set_write_timeout(c.read_timeout_s, 0);
  const std::size_t threads = static_cast<std::size_t>(c.http_threads);
  svr.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };

  svr.set_pre_routing_handler([](const Request& req, Response& res) {
    t_request_start = std::chrono::steady_clock::now();
    t_request_started = true;
    // A method a known path does not take, or an unknown path, is answered before httplib
    // waits for a body that a bodiless PUT/DELETE never sends. Requests with a body go on
    // to the catch-all handlers below, so that the body is consumed (keep-alive stays sane).
    const bool bodiless = !req.has_header("Transfer-Encoding") &&
                          (!req.has_header("Content-Length") || req.get_header_value("Content-Length") == "0");
    if (!bodiless) return httplib::Server::HandlerResponse::Unhandled;
    const RouteDef* r = match_route(req.path);
    const std::string method = req.method == "HEAD" ? "GET" : req.method;
    if (r && std::find(r->methods.begin(), r->methods.end(), method) != r->methods.end())
      return httplib::Server::HandlerResponse::Unhandled;
    wrong_route(req, res);
    return httplib::Server::HandlerResponse::Handled;
  });
  svr.set_logger([&st](const Request& req, const Response& res) {
    const double seconds =
        t_request_started ? std::chrono::duration<double>(std::chrono::steady_clock::now() - t_request_start).count() : 0;
    t_request_started = false;
    st.metrics.request(route_label(req.path), req.method, res.status, seconds);
  });
  // Statuses httplib sets itself (413 payload, 400 bad request line): give them a problem body.
  svr.set_error_handler(httplib::Server::HandlerWithResponse([&c](const Request&, Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    if (res.status == 413)
      problem(res, ErrorCode::payload_too_large,
              "the request body is larger than the limit of " + std::to_string(c.max_body_bytes) +
                  " bytes (--max-body-bytes)");
    else if (res.status == 404)
      problem(res, ErrorCode::not_found, "no such resource");
    else if (res.status == 400)
      problem(res, ErrorCode::malformed_json, "the HTTP request could not be parsed");
    else
      res.set_content(json{{"type", "about:blank"}, {"title", "HTTP " + std::to_string(res.status)},
                           {"status", res.status}, {"detail", "the HTTP request was refused"}}.dump(),
                      kProblemType);
    return httplib::Server::HandlerResponse::Handled;
  }));
  svr.set_exception_handler([](const Request&, Response& res, std::exception_ptr ep) {
    try {
      std::rethrow_exception(ep);
    } catch (const ApiError& e) {
      problem(res, e);
    } catch (const std::exception& e) {
      problem(res, ErrorCode::internal, std::string("unexpected error: ") + e.what());
    } catch (...) {
      problem(res, ErrorCode::internal, "unexpected error");
    }
  });

  // Handlers throw ApiError for 4xx; the exception handler turns it into problem+json.
  // Analyses read their body through a content reader: httplib's own body reading caps
  // application/x-www-form-urlencoded (curl -d's default) at 8 KiB with a 413.
  for (const auto& a : api::analyses()) {
    const api::AnalysisInfo info = a;
    svr.Post(regex_escape(info.path), [&st, info](const Request& req, Response& res, const httplib::ContentReader& read) {
      std::string body;
      const bool ok = req.is_multipart_form_data()
                          ? read([](const httplib::MultipartFormData&) { return true; },
                                 [](const char*, std::size_t) { return true; })  // drained, then refused (415)
                          : read([&body](const char* data, std::size_t n) {
                              body.append(data, n);
                              return true;
                            });
      if (!ok) {
        if (res.status == 413)
          return problem(res, ErrorCode::payload_too_large,
                         "the request body is larger than the limit of " + std::to_string(st.config.max_body_bytes) +
                             " bytes (--max-body-bytes)");
        return problem(res, ErrorCode::malformed_json, "the request body could not be read");
      }
      post_analysis(st, info, req, body, res);
    });
  }
  svr.Get("/v1/jobs", [&st](const Request& req, Response& res) { list_jobs(st.store, req, res); });
  svr.Get("/v1/jobs/([^/]+)/result",
          [&st](const Request& req, Response& res) { get_result(st, req.matches[1], req, res); });
  svr.Get("/v1/jobs/([^/]+)", [&st](const Request& req, Response& res) { get_job(st, req.matches[1], res); });
  svr.Delete("/v1/jobs/([^/]+)", [&st](const Request& req, Response& res) {
    const auto job = st.jobs.cancel(req.matches[1], std::chrono::milliseconds(1000));
    if (!job) return problem(res, ErrorCode::not_found, no_job(st.config, req.matches[1]));
    json_reply(res, 200, job_json(*job));
  });
  svr.Get("/v1/examples", [&st](const Request&, Response& res) { list_examples(st, res); });
  svr.Get("/v1/examples/([^/]+)", [](const Request& req, Response& res) {
    res.set_content(api::example(std::string(req.matches[1])), "application/json");  // throws not_found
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

  install_import_routes(svr, st);  // server/import_route.cpp

  // Last: anything else is a 404, or a 405 on a known path.
  svr.Get(".*", wrong_route);
  svr.Post(".*", wrong_route);
  svr.Put(".*", wrong_route);
  svr.Patch(".*", wrong_route);
  svr.Delete(".*", wrong_route);
  svr.Options(".*", wrong_route);
}

}  // namespace rollres::server
