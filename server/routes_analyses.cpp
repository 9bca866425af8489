// POST /v1/<analysis>: the headers are checked on the connection thread, the body is read
// under its limits, and everything else (validation, which may generate a trajectory, and
// the computation) runs on a worker under the synchronous wall limit. A job is submitted
// once a worker has validated its request.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>

#include "api/utf8.hpp"
#include "server/http_negotiation.hpp"
#include "server/replies.hpp"
#include "server/request_checks.hpp"
#include "server/request_context.hpp"
#include "server/route_table.hpp"
#include "server/routes_internal.hpp"

namespace rollres::server {
namespace {

using api::ApiError;
using api::ErrorCode;
using httplib::Request;
using httplib::Response;

using Work = std::function<api::Reply(const api::RunContext&)>;

// Holds one of the places for work on a worker (--sync-queue-limit) while the work runs,
// whether or not its waiter still waits.
struct SyncSlot {
  std::shared_ptr<std::atomic<std::size_t>> count;
  ~SyncSlot() { count->fetch_sub(1); }
};

// One request's work on a worker, shared with the connection thread that waits for it.
struct WorkerCall {
  std::mutex mutex;
  std::condition_variable cv;
  bool done = false;
  std::atomic<bool> cancel{false};  // the waiter gave up: stop soon
  api::Reply reply;
  std::unique_ptr<SyncSlot> slot;  // released when the work ends, before the waiter is told
};

// Runs on a worker. Every error becomes a reply here: nothing leaves the task.
// `counters`: the /metrics counters the work adds to.
void run_call(WorkerCall& call, const Work& work, const std::string& request_id, api::RunContext counters) {
  api::Reply r;
  try {
    api::RunContext ctx = std::move(counters);
    ctx.cancel = &call.cancel;
    r = work(ctx);
  } catch (const ApiError& e) {
    r = {e.status(), kProblemType, api::problem_json(e, request_id)};
  } catch (const std::exception& e) {
    r = {500, kProblemType, std::string("on a worker: ") + e.what()};
  } catch (...) {
    r = {500, kProblemType, "on a worker: an exception of an unknown type"};
  }
  std::lock_guard<std::mutex> lock(call.mutex);
  // The place is free before the reply can reach the client: its next request must find it
  // free (it was still taken, and answered 503, while the worker's task object lived on).
  call.slot.reset();
  call.reply = std::move(r);
  call.done = true;
  call.cv.notify_all();
}

// Waits for the call until the synchronous wall limit or the end of the drain's grace; on
// either the work is cancelled (analyses stop at their next check) and the reply says why.
bool await_call(const ServerState& st, WorkerCall& call, Response& res) {
  using clock = std::chrono::steady_clock;
  const double limit_s = st.config.sync_wall_limit_s;
  const auto deadline = clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(limit_s));
  std::unique_lock<std::mutex> lock(call.mutex);
  while (!call.done) {
    if (st.stop_waiting.load()) {
      call.cancel = true;
      problem(res, ErrorCode::not_ready, "the server is shutting down; the request was stopped: send it again");
      return false;
    }
    if (clock::now() >= deadline) {
      call.cancel = true;
      problem(res, ErrorCode::time_limit,
              "the request ran past the synchronous limit of " + std::to_string(long(limit_s)) +
                  " s (--sync-wall-limit-s) and was stopped; send it with 'Prefer: respond-async' to run it as a job");
      return false;
    }
    call.cv.wait_until(lock, std::min(deadline, clock::now() + std::chrono::milliseconds(100)));
  }
  return true;
}

// Runs `work` on a worker and waits for it; the reply when it finished, nullopt when it
// was refused (no place left) or stopped (the wall limit, the drain), with `res` set.
std::optional<api::Reply> on_worker(ServerState& st, Work work, Response& res) {
  if (st.sync_in_flight->fetch_add(1) >= st.sync_queue_limit) {
    st.sync_in_flight->fetch_sub(1);
    problem(res, ErrorCode::busy,
            "every one of the " + std::to_string(st.sync_queue_limit) +
                " places for requests waiting on a worker is taken (--sync-queue-limit); retry shortly");
    return std::nullopt;
  }
  auto call = std::make_shared<WorkerCall>();
  call->slot.reset(new SyncSlot{st.sync_in_flight});  // the place taken above
  api::RunContext counters;
  counters.integrator_steps = &st.jobs.integrator_steps();
  counters.motion_runs = &st.jobs.motion_runs();
  st.jobs.run_sync([call, work = std::move(work), id = this_request().id, counters] {
    run_call(*call, work, id, counters);
  });
  if (!await_call(st, *call, res)) return std::nullopt;
  return std::move(call->reply);
}

void submit_job(ServerState& st, const api::Plan& plan, const Request& req, Response& res) {
  const Submitted s = st.jobs.submit(plan, req.get_header_value("Idempotency-Key"));
  res.status = 202;
  res.set_header("Location", "/v1/jobs/" + s.job.id);
  res.set_header("Retry-After", "1");
  if (prefers_async(req.get_header_value("Prefer"))) res.set_header("Preference-Applied", "respond-async");
  res.set_content(job_json(s.job), "application/json");
}

// What a request asks for in its headers.
struct Asked {
  api::Format format = api::Format::json;
  std::optional<api::Units> units;  // Accept-Units; nullopt: the case's own
};

// The headers, before the body is read: the representation asked for. Throws ApiError.
Asked check_headers(const ServerState& st, const Request& req) {
  const std::string type = req.get_header_value("Content-Type");
  if (!json_content_type(type))
    throw ApiError(ErrorCode::unsupported_media, "the body is '" + api::printable(type) + "'; send application/json",
                   {{"Content-Type", "must be application/json", "header"}});
  const auto format = negotiate(req.get_header_value("Accept"));
  if (!format)
    throw ApiError(ErrorCode::not_acceptable,
                   "Accept '" + api::printable(req.get_header_value("Accept")) +
                       "' names none of application/json, text/csv, image/svg+xml, image/png, application/pdf",
                   {{"Accept", "names no representation served here", "header"}});
  Asked asked;
  asked.format = *format;
  asked.units = accept_units(req.get_header_value("Accept-Units"));
  check_idempotency_key(req.get_header_value("Idempotency-Key"));
  if (st.draining.load()) throw ApiError(ErrorCode::not_ready, "the server is shutting down; retry shortly");
  return asked;
}

void post_analysis(ServerState& st, const api::AnalysisInfo& info, const Request& req,
                   const httplib::ContentReader& read, Response& res) {
  Asked asked;
  try {
    asked = check_headers(st, req);
  } catch (const ApiError& e) {
    close_after_reply(res);  // the body is left unread
    return problem(res, e);
  }
  auto body = std::make_shared<std::string>();
  if (auto b = read_body(req, read, st.config.max_body_bytes, res)) *body = std::move(*b);
  else return;
  const std::string name = info.name;
  if (!(info.always_job || prefers_async(req.get_header_value("Prefer")))) {
    const auto work = [name, body, asked](const api::RunContext& ctx) {
      return api::run(name, *body, asked.format, ctx, asked.units);
    };
    if (auto r = on_worker(st, work, res)) reply(res, *r);
    return;
  }
  // A job: validated on a worker, then submitted here. While the store cannot write (/readyz
  // 503) it is refused at once: with no worker reserved (--workers 1), the validation would
  // wait behind a shard that retries its write until the store returns.
  if (!st.jobs.store_ready()) return problem(res, ErrorCode::not_ready, "the job store is unavailable; retry shortly");
  auto plan = std::make_shared<std::optional<api::Plan>>();
  const auto r = on_worker(st, [name, body, plan](const api::RunContext&) {
    *plan = api::plan(name, *body);
    return api::Reply{202, "application/json", ""};
  }, res);
  if (!r) return;
  if (!*plan) return reply(res, *r);
  submit_job(st, **plan, req, res);
}

}  // namespace

void run_on_worker(ServerState& st, std::function<api::Reply(const api::RunContext&)> work, Response& res) {
  if (auto r = on_worker(st, std::move(work), res)) reply(res, *r);
}

std::optional<std::string> read_body(const Request& req, const httplib::ContentReader& read, std::size_t limit,
                                     Response& res) {
  std::string body;
  bool over = false;
  const auto count = [&](const char* data, std::size_t n) {
    if (body.size() + n > limit) {
      over = true;
      return false;
    }
    body.append(data, n);
    return true;
  };
  bool ok = false;
  if (req.is_multipart_form_data()) {  // drained within the limit, then refused by the route (415)
    ok = read([](const httplib::MultipartFormData&) { return true; },
              [&](const char* data, std::size_t n) { return count(data, n) && (body.clear(), true); });
  } else {
    ok = read(count);
  }
  RequestContext& ctx = this_request();
  ctx.body_bytes = body.size();
  ctx.body_complete = ok;
  if (ok) return body;
  close_after_reply(res);
  if (over || ctx.body_over_limit)
    problem(res, ErrorCode::payload_too_large,
            "the request body is larger than the limit of " + std::to_string(limit) +
                " bytes (--max-body-bytes), counted after decoding");
  else if (ctx.body_timed_out)
    problem(res, ErrorCode::request_timeout, "the request body did not arrive in time (--body-timeout-s, --read-timeout-s)");
  else if (ctx.stopping)
    problem(res, ErrorCode::not_ready, "the server is shutting down; retry shortly");
  else if (res.status == 415)
    problem(res, ErrorCode::unsupported_media, "the Content-Encoding is not one of gzip, deflate, br");
  else
    problem(res, ErrorCode::bad_request, "the request body could not be read: its framing or encoding is broken");
  return std::nullopt;
}

void install_analysis_routes(httplib::Server& svr, ServerState& st) {
  for (const auto& a : api::analyses()) {
    const api::AnalysisInfo info = a;
    svr.Post(regex_escape(info.path), [&st, info](const Request& req, Response& res, const httplib::ContentReader& read) {
      post_analysis(st, info, req, read, res);
    });
  }
}

}  // namespace rollres::server
