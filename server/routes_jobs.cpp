// GET /v1/jobs, GET and DELETE /v1/jobs/{id}, GET /v1/jobs/{id}/result.
#include <limits>

#include <nlohmann/json.hpp>

#include "api/utf8.hpp"
#include "server/http_negotiation.hpp"
#include "server/parse_integer.hpp"
#include "server/replies.hpp"
#include "server/request_checks.hpp"
#include "server/routes_internal.hpp"

namespace rollres::server {
namespace {

using api::ApiError;
using api::ErrorCode;
using httplib::Request;
using httplib::Response;
using nlohmann::json;

ApiError bad_parameter(const char* name, const std::string& value, const std::string& rule) {
  return ApiError(ErrorCode::invalid_case,
                  std::string("the query parameter '") + name + "' is '" + api::printable(value) + "'; " + rule,
                  {{name, rule, "parameter"}});
}

long query_integer(const Request& req, const char* name, long fallback, long lo, long hi) {
  if (!req.has_param(name)) return fallback;
  const std::string v = req.get_param_value(name);
  const std::optional<long> x = parse_integer(v, lo, hi);
  if (!x) throw bad_parameter(name, v, "it must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
  return *x;
}

bool query_boolean(const Request& req, const char* name, bool fallback) {
  if (!req.has_param(name)) return fallback;
  const std::string v = req.get_param_value(name);
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  throw bad_parameter(name, v, "it must be true or false");
}

// The job as a client sees it: a stored internal error whose detail is an exception's
// message (server/jobs.cpp: a shard, the store or the combination threw) becomes a generic
// sentence, as a synchronous 500 does; the detail stays in the job store for the operator.
// The job manager's own sentences (an analysis gone, too many interruptions) are served.
JobRecord for_client(JobRecord job) {
  if (job.error.empty()) return job;
  const json p = json::parse(job.error, nullptr, false);
  const std::string detail = p.is_object() ? p.value("detail", "") : "";
  const auto from_exception = [&detail] {
    if (detail.rfind("shard ", 0) == 0 && detail.find(" failed: ") != std::string::npos) return true;
    for (const char* prefix : {"cannot update the job store: ", "cannot persist a shard: ", "combining the shards failed: "})
      if (detail.rfind(prefix, 0) == 0) return true;
    return false;
  };
  if (!p.is_object() || from_exception())
    job.error = api::problem_json(ErrorCode::internal, "job " + job.id +
                                                           " stopped on an internal error; its detail is kept in the "
                                                           "server's job store");
  return job;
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
  for (const auto& j : jobs) out["jobs"].push_back(job_value(for_client(j)));
  json_reply(res, 200, out.dump());
}

bool finished(const JobRecord& j) { return j.state == "succeeded" || j.state == "failed" || j.state == "cancelled"; }

// The 404 for a job id: unknown, or finished longer ago than the retention period.
std::string no_job(const Config& config, const std::string& id) {
  std::string s = "no job " + api::printable(id, 64);
  if (config.job_retention_s > 0)
    s += " (finished jobs are kept for " + std::to_string(static_cast<long long>(config.job_retention_s)) +
         " s after they finish: --job-retention-s)";
  return s;
}

std::optional<JobRecord> find_job(const ServerState& st, const std::string& id) {
  if (!is_job_id(id)) return std::nullopt;  // no store query for what cannot be an id
  return st.store.job(id);
}

void get_job(const ServerState& st, const std::string& id, Response& res) {
  auto job = find_job(st, id);
  if (!job) return problem(res, ErrorCode::not_found, no_job(st.config, id));
  if (!finished(*job)) res.set_header("Retry-After", "1");
  json_reply(res, 200, job_json(for_client(*job)));
}

void failed_result(const JobRecord& stored, Response& res) {
  const JobRecord job = for_client(stored);
  const json p = json::parse(job.error, nullptr, false);
  res.status = p.is_object() && p.contains("status") && p["status"].is_number_integer() ? p["status"].get<int>() : 500;
  if (res.status < 400 || res.status > 599) res.status = 500;
  res.set_content(job.error, kProblemType);
}

// The CSV of an analysis that makes it from the shards the store kept (api::csv_from_shards);
// nullopt when the store kept none (a job finished by an earlier version): the result's CSV.
std::optional<api::Reply> csv_from_kept_shards(const ServerState& st, const JobRecord& job) {
  std::vector<std::string> texts(job.shards);
  std::size_t present = 0;
  for (auto& [index, text] : st.store.shards(job.id))
    if (index < texts.size() && texts[index].empty()) {
      texts[index] = std::move(text);
      ++present;
    }
  if (present == 0) return std::nullopt;
  if (present < job.done)  // a damaged shard (the store logged it): the CSV would lack its samples
    throw ApiError(ErrorCode::store_damaged, "job " + job.id + ": " + std::to_string(present) + " of its " +
                                                 std::to_string(job.done) + " finished shards could be read");
  api::Plan plan;
  plan.analysis = job.analysis;
  plan.canonical_request = job.request;
  plan.request_sha256 = job.request_sha256;
  plan.shards = job.shards;
  return api::shards_csv(plan, texts);
}

void get_result(const ServerState& st, const std::string& id, const Request& req, Response& res) {
  const auto job = find_job(st, id);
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
  if (job->state == "failed" && !(want_partial && job->partial)) return failed_result(*job, res);
  const auto format = negotiate(req.get_header_value("Accept"));
  if (!format) return problem(res, ErrorCode::not_acceptable, "Accept names no representation of this result");
  const auto units = accept_units(req.get_header_value("Accept-Units"));  // 406 unless si or us
  const auto result = st.store.result(id);
  if (!result) return problem(res, ErrorCode::internal, "job " + id + " finished without a stored result");
  const api::Units to = units.value_or(api::result_units(*result));
  if (*format == api::Format::csv && api::csv_from_shards(job->analysis))
    if (auto csv = csv_from_kept_shards(st, *job)) return reply(res, api::in_units(std::move(*csv), to));
  reply(res, api::in_units(api::render(job->analysis, *result, *format), to));
}

}  // namespace

void delete_job(ServerState& st, const std::string& id, Response& res) {
  const auto job = is_job_id(id) ? st.jobs.cancel(id, std::chrono::milliseconds(1000)) : std::nullopt;
  if (!job) return problem(res, ErrorCode::not_found, no_job(st.config, id));
  json_reply(res, 200, job_json(for_client(*job)));
}

void install_job_routes(httplib::Server& svr, ServerState& st) {
  svr.Get("/v1/jobs", [&st](const Request& req, Response& res) { list_jobs(st.store, req, res); });
  svr.Get("/v1/jobs/([^/]+)/result",
          [&st](const Request& req, Response& res) { get_result(st, req.matches[1], req, res); });
  svr.Get("/v1/jobs/([^/]+)", [&st](const Request& req, Response& res) { get_job(st, req.matches[1], res); });
  svr.Delete("/v1/jobs/([^/]+)", [&st](const Request& req, Response& res) { delete_job(st, req.matches[1], res); });
}

}  // namespace rollres::server
