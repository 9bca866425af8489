// GET /v1/jobs, GET and DELETE /v1/jobs/{id}, GET /v1/jobs/{id}/result.
#include <limits>
#include <memory>

#include <nlohmann/json.hpp>

#include "api/utf8.hpp"
#include "server/http_negotiation.hpp"
#include "server/log.hpp"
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

// A job's CSV made from the shards the store kept (api::csv_from_shards) is sent as it is
// written, kCsvShardPage shards at a time: a download of 1e6 samples holds one page of
// shards and their rows, never the whole table.
constexpr std::size_t kCsvShardPage = 16;

// How many kept shards can be read (each is checked against its SHA-256), a page at a time.
std::size_t readable_shards(Store& store, const std::string& id) {
  std::size_t n = 0;
  for (std::size_t next = 0;;) {
    const auto page = store.shards(id, next, kCsvShardPage);
    if (page.empty()) return n;
    n += page.size();
    next = page.back().first + 1;
  }
}

// The writing of one download, on the connection's thread (httplib calls it per chunk).
struct CsvDownload {
  Store& store;
  std::string job_id;
  std::size_t shards_expected;
  std::unique_ptr<api::ShardCsv> writer;
  std::size_t next = 0, shards_sent = 0;
  bool header_sent = false;

  // Writes the next chunk; false cuts the reply short (its chunked body then has no end, so
  // the client sees an incomplete download): a shard became unreadable after the count.
  bool write(httplib::DataSink& sink) {
    std::string text = header_sent ? std::string() : writer->header();
    header_sent = true;
    const auto page = store.shards(job_id, next, kCsvShardPage);
    for (const auto& [index, result] : page) {
      text += writer->rows(result);
      next = index + 1;
    }
    shards_sent += page.size();
    if (!text.empty() && !sink.write(text.data(), text.size())) return false;
    if (!page.empty()) return true;
    if (shards_sent < shards_expected) {
      log_note("rollres: job " + job_id + ": the CSV download stopped after " + std::to_string(shards_sent) + " of " +
               std::to_string(shards_expected) + " shards (a shard could no longer be read)");
      return false;
    }
    sink.done();
    return true;
  }
};

// False when the store kept no shards (a job finished by an earlier version): the result's
// CSV is then the answer.
bool send_csv_from_kept_shards(const ServerState& st, const JobRecord& job, api::Units to, Response& res) {
  const std::size_t present = readable_shards(st.store, job.id);
  if (present == 0) return false;
  if (present < job.done)  // a damaged shard (the store logged it): the CSV would lack its samples
    throw ApiError(ErrorCode::store_damaged, "job " + job.id + ": " + std::to_string(present) + " of its " +
                                                 std::to_string(job.done) + " finished shards could be read");
  api::Plan plan;
  plan.analysis = job.analysis;
  plan.canonical_request = job.request;
  plan.request_sha256 = job.request_sha256;
  plan.shards = job.shards;
  auto download = std::make_shared<CsvDownload>(CsvDownload{st.store, job.id, present, api::shards_csv_writer(plan, to)});
  res.status = 200;
  res.set_chunked_content_provider("text/csv; charset=utf-8", [download](std::size_t, httplib::DataSink& sink) {
    try {
      return download->write(sink);
    } catch (const std::exception& e) {  // nothing may leave into httplib's writer
      log_note("rollres: job " + download->job_id + ": the CSV download failed: " + e.what());
      return false;
    }
  });
  return true;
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
  if (*format == api::Format::csv && api::csv_from_shards(job->analysis) && send_csv_from_kept_shards(st, *job, to, res))
    return;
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
