#include "server/jobs.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <set>

#include <nlohmann/json.hpp>

#include "api/errors.hpp"
#include "server/log.hpp"

namespace rollres::server {

using api::ApiError;
using api::ErrorCode;
using nlohmann::json;
using steady = std::chrono::steady_clock;
using std::chrono::milliseconds;

// A shard this process runs.
struct JobManager::Running {
  Lease lease;
  std::atomic<bool> cancel{false};
  // Why cancel was set (guarded by the manager's mutex): the job was stopped, the lease was
  // taken over (nothing may be written), or the drain.
  bool job_stopped = false, lease_lost = false, shutdown = false;
  bool limit_requested = false;
  // Cancelled to give a reserved worker back to a synchronous request (yield_locked).
  bool yielded = false;
};

namespace {

// An internal failure (a bug, a library's exception) of a job: the detail goes to the log
// with the job id, the job keeps a generic sentence that names where to look (issue 14: no
// internal message reaches a client).
std::string internal_problem(const std::string& job_id, std::optional<std::size_t> shard, const char* what) {
  const std::string where = shard ? "shard " + std::to_string(*shard) : std::string("combining the shards");
  log_note("rollres: job " + job_id + " " + where + " failed: " + what);
  return api::problem_json(ErrorCode::internal, "the job failed with an internal error in " + where +
                                                    "; the server log has the detail under job " + job_id);
}

std::string random_hex(int words) {
  std::random_device rd;  // getrandom(2) on Linux
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (int i = 0; i < words; ++i) {
    const std::uint32_t r = rd();
    for (int k = 0; k < 8; ++k) out += hex[(r >> (4 * k)) & 0xF];
  }
  return out;
}

// Shards, and the work in the analysis's own unit when it counts one (docs/service.md, Jobs).
json progress_json(const JobRecord& j) {
  json out = {{"done", j.done}, {"total", j.shards}};
  if (!j.work_unit.empty())
    out["work"] = {{"unit", j.work_unit},
                   {"done", j.work_done},
                   {"total", j.work_total ? json(*j.work_total) : json()}};
  return out;
}

bool finished_state(const std::string& s) { return s == "succeeded" || s == "failed" || s == "cancelled"; }

}  // namespace

std::string new_job_id() { return random_hex(4); }

json job_value(const JobRecord& j) {
  auto opt = [](const std::string& s) { return s.empty() ? json() : json(s); };
  // A stop's cause is the job's error once it has failed; while it settles, none is shown.
  const bool show_error = j.state == "failed" && !j.error.empty();
  json out = {{"id", j.id},
              {"analysis", j.analysis},
              {"state", j.state},
              {"progress", progress_json(j)},
              {"created_at", j.created_at},
              {"started_at", opt(j.started_at)},
              {"finished_at", opt(j.finished_at)},
              {"request_sha256", j.request_sha256},
              {"partial", j.partial},
              {"run_s", j.run_s},
              {"interruptions", j.interruptions},
              {"error", show_error ? json::parse(j.error, nullptr, false) : json()},
              {"links", {{"self", "/v1/jobs/" + j.id}, {"result", "/v1/jobs/" + j.id + "/result"}}}};
  if (!j.idempotency_key.empty()) out["idempotency_key"] = j.idempotency_key;
  return out;
}

std::string job_json(const JobRecord& j) { return job_value(j).dump(); }

JobManager::JobManager(Store& store, Metrics& metrics, JobOptions options)
    : store_(store), metrics_(metrics), options_(std::move(options)) {
  tuning_.lease_s = options_.lease_s;
  tuning_.max_interruptions = options_.max_interruptions;
  threads_wanted_ = std::max<std::size_t>(1, options_.workers);
  shard_capacity_ = options_.workers > options_.sync_reserved ? options_.workers - options_.sync_reserved : 0;
  owner_ = options_.replica + "/" + random_hex(2);
}

JobManager::~JobManager() {
  if (!drain(steady::now())) {
    // A computation ignored its cancel flag; its thread uses this object.
    log_note("rollres: a worker is still computing at exit");
    std::_Exit(0);
  }
}

void JobManager::start() {
  store_.set_event_handler([this](const StoreEvent& e) { on_event(e); });
  store_.attach(owner_);
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i = 0; i < threads_wanted_; ++i) threads_.emplace_back([this] { worker_loop(); });
  keeper_ = std::thread([this] { keeper_loop(); });
}

Gauges JobManager::gauges() const {
  Gauges g;
  try {
    last_queued_ = store_.queued_jobs();
  } catch (const std::exception&) {
  }
  g.jobs_queued = last_queued_.load();
  std::lock_guard<std::mutex> lock(mutex_);
  std::set<std::string> jobs;
  for (const auto& r : running_) jobs.insert(r->lease.job_id);
  g.jobs_running = jobs.size();
  g.sync_queued = sync_.size();
  g.workers = options_.workers;
  return g;
}

std::string JobManager::metrics_text() const {
  std::size_t running = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running = running_.size();
  }
  std::string out;
  auto line = [&](const char* name, const char* type, const char* help, const std::string& value) {
    out += std::string("# HELP ") + name + " " + help + "\n# TYPE " + name + " " + type + "\n" + name + " " + value + "\n";
  };
  line("rollres_store_up", "gauge", "1 when the job store could be reached and written at its last use.",
       store_.healthy() ? "1" : "0");
  line("rollres_shards_running", "gauge", "Job shards running in this process.", std::to_string(running));
  line("rollres_shard_workers", "gauge",
       "Workers that may run job shards at any time (the rest are reserved for synchronous requests, and run shards "
       "only while none waits).",
       std::to_string(shard_capacity_));
  line("rollres_shard_yields_total", "counter",
       "Shards a reserved worker gave back to a synchronous request (released to run again; no interruption counts).",
       std::to_string(yields_.load()));
  line("rollres_shard_reclaims_total", "counter", "Shards claimed from a holder whose lease had expired (it died).",
       std::to_string(reclaims_.load()));
  line("rollres_shard_leases_lost_total", "counter",
       "Shards this process stopped because another took their expired lease over (its result was not written).",
       std::to_string(leases_lost_.load()));
  line("rollres_store_errors_total", "counter", "Job store operations that failed (each retry counts).",
       std::to_string(store_errors_.load()));
  return out;
}

std::string JobManager::label_metrics(const std::string& text) const {
  if (!options_.label_metrics) return text;
  std::string label = "replica=\"";
  for (char ch : options_.replica) {
    if (ch == '\\' || ch == '"') label += '\\';
    label += ch == '\n' ? ' ' : ch;
  }
  label += "\"";
  std::string out;
  out.reserve(text.size() + text.size() / 4);
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    if (line.empty() || line[0] == '#') {
      out += line + "\n";
      continue;
    }
    const std::size_t name_end = line.find_first_of("{ ");
    if (name_end == std::string::npos) {
      out += line + "\n";
      continue;
    }
    if (line[name_end] == '{')
      out += line.substr(0, name_end + 1) + label + (line[name_end + 1] == '}' ? "" : ",") + line.substr(name_end + 1);
    else
      out += line.substr(0, name_end) + "{" + label + "}" + line.substr(name_end);
    out += "\n";
  }
  return out;
}

void JobManager::log_store_error(const char* what, const std::exception& e) {
  store_errors_.fetch_add(1);
  const auto now = steady::now();
  std::lock_guard<std::mutex> lock(log_mutex_);
  if (now - last_store_log_ < std::chrono::seconds(5)) return;  // one line per 5 s of trouble
  last_store_log_ = now;
  const auto* u = dynamic_cast<const StoreUnavailable*>(&e);
  log_note("rollres: " + std::string(what) + ": " + (u ? u->cause() : std::string(e.what())) +
           (u ? " (retrying with backoff)" : ""));
}

template <class Op>
bool JobManager::with_retry(const char* what, Op op) {
  milliseconds backoff(100);
  for (;;) {
    try {
      op();
      return true;
    } catch (const StoreUnavailable& e) {
      log_store_error(what, e);
    } catch (const std::exception& e) {
      log_store_error(what, e);
      return false;
    }
    const auto until = steady::now() + backoff;
    while (steady::now() < until) {
      if (abandon_.load()) return false;
      std::this_thread::sleep_for(milliseconds(20));
    }
    backoff = std::min(backoff * 2, milliseconds(5000));
  }
}

void JobManager::on_event(const StoreEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (e.kind == StoreEvent::work) {
    claim_hint_ = true;
    work_cv_.notify_all();
    return;
  }
  for (const auto& r : running_)
    if (r->lease.job_id == e.job_id) {
      r->job_stopped = true;
      r->cancel = true;
    }
  settled_cv_.notify_all();
}

Submitted JobManager::submit(const api::Plan& plan, const std::string& key) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (draining_ || stopping_) throw ApiError(ErrorCode::not_ready, "the server is shutting down; retry shortly");
  }
  auto same = [&](const JobRecord& prior) {
    if (prior.analysis == plan.analysis && prior.request_sha256 == plan.request_sha256) return;
    throw ApiError(ErrorCode::idempotency_conflict,
                   "Idempotency-Key '" + key + "' was first used for job " + prior.id + " with a different request (" +
                       prior.analysis + ", SHA-256 " + prior.request_sha256 + ")");
  };
  if (!key.empty()) {
    if (auto prior = store_.job_by_idempotency_key(key)) {
      same(*prior);
      return {*prior, true};
    }
  }
  if (store_.queued_jobs() >= options_.queue_limit)
    throw ApiError(ErrorCode::queue_full, "the job queue holds its limit of " + std::to_string(options_.queue_limit) +
                                              " jobs waiting to start; retry later");
  JobRecord rec;
  rec.id = new_job_id();
  rec.analysis = plan.analysis;
  rec.request = plan.canonical_request;
  rec.request_sha256 = plan.request_sha256;
  rec.shards = plan.shards;
  rec.work_unit = plan.work_unit;
  rec.work_total = plan.work_total;
  rec.created_at = utc_now();
  rec.idempotency_key = key;
  auto [stored, existing] = store_.insert_job(rec);
  if (existing) same(stored);  // a concurrent submission with the key won
  return {stored, existing};
}

std::optional<JobRecord> JobManager::cancel(const std::string& id, milliseconds wait) {
  const auto deadline = steady::now() + wait;
  std::optional<JobRecord> job = store_.job(id);
  if (!job || finished_state(job->state)) return job;
  store_.request_stop(id, "cancelled", "");
  settle(id);  // nothing running: it finishes now
  for (;;) {
    job = store_.job(id);
    if (!job || finished_state(job->state) || steady::now() >= deadline) return job;
    std::unique_lock<std::mutex> lock(mutex_);
    settled_cv_.wait_for(lock, milliseconds(20));
  }
}

void JobManager::run_sync(std::function<void()> task) {
  std::lock_guard<std::mutex> lock(mutex_);
  sync_.push_back(std::move(task));
  yield_locked();
  work_cv_.notify_all();
}

// Up to shard_capacity_ shards run at any time; beyond it a worker (a reserved one) borrows
// a shard only while no synchronous task waits, and yield_locked() takes it back.
bool JobManager::can_claim_locked() const {
  if (draining_ || stopping_ || claiming_ || shard_capacity_ == 0) return false;
  return running_.size() < shard_capacity_ || sync_.empty();
}

// Synchronous tasks beyond the workers that are free take back borrowed workers: the newest
// shards beyond shard_capacity_ are cancelled, and run_claimed releases their leases (no
// interruption counts; any worker resumes them from the start).
void JobManager::yield_locked() {
  std::size_t yielding = 0;
  for (const auto& r : running_) yielding += r->yielded;
  const std::size_t busy = running_.size() - yielding + sync_running_ + (claiming_ ? 1 : 0);
  std::size_t free = threads_wanted_ > busy ? threads_wanted_ - busy : 0;
  std::size_t borrowed = running_.size() - yielding > shard_capacity_ ? running_.size() - yielding - shard_capacity_ : 0;
  for (auto it = running_.rbegin(); it != running_.rend() && sync_.size() > free + yielding && borrowed > 0; ++it) {
    Running& r = **it;
    if (r.yielded || r.cancel.load()) continue;
    r.yielded = true;
    r.cancel = true;
    ++yielding;
    --borrowed;
    yields_.fetch_add(1);
  }
}

void JobManager::worker_loop() {
  // Idle workers wake on a store event (a new job, a released shard) and otherwise poll
  // every quarter lease (0.25 to 2 s), for leases that expired without an event (their
  // holder died).
  const milliseconds poll(static_cast<long>(std::clamp(options_.lease_s / 4.0, 0.25, 2.0) * 1e3));
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    if (!sync_.empty()) {
      auto task = std::move(sync_.front());
      sync_.pop_front();
      ++sync_running_;
      lock.unlock();
      task();  // catches its own errors (routes.cpp)
      lock.lock();
      --sync_running_;
      if (sync_.empty()) work_cv_.notify_all();  // borrowing is allowed again
      continue;
    }
    if (stopping_) break;
    if (!can_claim_locked() || (!claim_hint_ && steady::now() < next_poll_)) {
      if (can_claim_locked()) work_cv_.wait_until(lock, next_poll_);
      else work_cv_.wait(lock);
      continue;
    }
    claiming_ = true;
    lock.unlock();
    std::optional<ShardClaim> claim;
    bool failed = false;
    try {
      claim = store_.claim_shard(owner_, tuning_);
    } catch (const std::exception& e) {
      log_store_error("claiming a shard failed", e);
      failed = true;
    }
    lock.lock();
    claiming_ = false;
    work_cv_.notify_all();
    if (failed) {
      claim_backoff_ = std::min(std::max(claim_backoff_ * 2, milliseconds(100)), milliseconds(5000));
      claim_hint_ = false;
      next_poll_ = steady::now() + claim_backoff_;
      continue;
    }
    claim_backoff_ = milliseconds(0);
    if (!claim) {
      claim_hint_ = false;
      next_poll_ = steady::now() + poll;
      continue;
    }
    if (claim->reclaimed) reclaims_.fetch_add(1);
    auto r = std::make_shared<Running>();
    r->lease = claim->lease;
    running_.push_back(r);
    yield_locked();  // a synchronous task that came while this worker claimed
    claim_hint_ = true;  // there may be more
    lock.unlock();
    run_claimed(r, claim->job);
    lock.lock();
    running_.erase(std::remove(running_.begin(), running_.end(), r), running_.end());
    claim_hint_ = true;
    settled_cv_.notify_all();
  }
  exited_.fetch_add(1);
}

void JobManager::run_claimed(const std::shared_ptr<Running>& r, const JobRecord& job) {
  const Lease& lease = r->lease;
  api::Plan plan;
  plan.analysis = job.analysis;
  plan.canonical_request = job.request;
  plan.request_sha256 = job.request_sha256;
  plan.shards = job.shards;
  std::string result, problem;
  std::atomic<long> work{0};  // this shard's, in the analysis's work unit
  if (!api::find_analysis(job.analysis)) {
    problem = api::problem_json(ErrorCode::not_found, "the job's analysis '" + job.analysis +
                                                          "' is not available in this server; the job cannot run");
  } else {
    api::RunContext ctx;
    ctx.cancel = &r->cancel;
    ctx.integrator_steps = &metrics_.integrator_steps();
    ctx.motion_runs = &metrics_.motion_runs();
    ctx.work_done = &work;
    try {
      result = api::run_shard(plan, lease.index, ctx);
    } catch (const ApiError& e) {
      problem = e.code() == ErrorCode::internal ? internal_problem(lease.job_id, lease.index, e.what()) : api::problem_json(e);
    } catch (const std::exception& e) {
      problem = internal_problem(lease.job_id, lease.index, e.what());
    }
  }
  bool lost = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    lost = r->lease_lost;
  }
  // A shard that returns once cancelled may be incomplete (analyses return early on
  // RunContext::cancel): it is not kept. Its lease goes back, unless it was taken over.
  if (r->cancel.load()) {
    if (!lost) {
      with_retry("releasing a shard failed", [&] { store_.release(owner_, lease); });
      settle(lease.job_id);
    }
    return;
  }
  if (!problem.empty()) {
    with_retry("failing a job failed", [&] { store_.request_stop(lease.job_id, "failed", problem); });
    with_retry("releasing a shard failed", [&] { store_.release(owner_, lease); });
    settle(lease.job_id);
    return;
  }
  PutResult put;
  if (!with_retry("writing a shard result failed", [&] { put = store_.put_shard(owner_, lease, result, work.load()); })) return;
  if (!put.written) {
    leases_lost_.fetch_add(1);
    log_note("rollres: job " + lease.job_id + " shard " + std::to_string(lease.index) +
             ": the lease was taken over by another worker; this result is not written");
    return;
  }
  metrics_.shard_done();
  if (put.complete) settle(lease.job_id);
}

void JobManager::settle(const std::string& id) {
  std::vector<JobRecord> ready;
  try {
    ready = store_.settle_candidates(id);
  } catch (const std::exception& e) {
    log_store_error("settling a job failed (the keeper retries)", e);
    return;
  }
  for (const auto& job : ready) finalize(job);
}

void JobManager::finalize(const JobRecord& job) {
  api::Plan plan;
  plan.analysis = job.analysis;
  plan.canonical_request = job.request;
  plan.request_sha256 = job.request_sha256;
  plan.shards = job.shards;
  std::vector<std::string> results(job.shards);
  std::size_t present = 0;
  try {
    for (auto& [index, text] : store_.shards(job.id))
      if (index < results.size() && results[index].empty()) {
        results[index] = std::move(text);
        ++present;
      }
  } catch (const std::exception& e) {
    log_store_error("reading a job's shards failed (the keeper retries)", e);
    return;
  }
  const bool complete = present == job.shards;
  if (job.stop.empty() && !complete) return;  // a damaged shard went back to be computed again
  // Every shard finished before the stop took effect: the result is whole.
  const std::string stop = complete && job.stop != "failed" ? std::string() : job.stop;
  std::string state = stop.empty() ? "succeeded" : stop == "cancelled" ? "cancelled" : "failed";
  std::string result, error = job.error;
  bool partial = false;
  try {
    if (stop != "failed") {
      partial = !stop.empty();
      result = api::combine(plan, results, api::Format::json, partial).body;
    }
    if (stop == "time_limit" && error.empty())
      error = api::problem_json(ErrorCode::time_limit, "the job ran past its wall-clock limit");
    if (stop == "interrupted" && error.empty()) error = interrupted_problem(job.id, 0, job.interruptions);
    if (state != "failed") error.clear();
  } catch (const ApiError& e) {
    state = "failed";
    error = e.code() == ErrorCode::internal ? internal_problem(job.id, std::nullopt, e.what()) : api::problem_json(e);
  } catch (const std::exception& e) {
    state = "failed";
    error = internal_problem(job.id, std::nullopt, e.what());
  }
  bool mine = false;
  try {
    mine = store_.finish(job.id, state, result, error, partial, api::csv_from_shards(job.analysis));
  } catch (const std::exception& e) {
    log_store_error("finishing a job failed (the keeper retries)", e);
    return;
  }
  if (!mine) return;  // another process finished it first
  finished_here_.fetch_add(1);
  metrics_.job_finished(job.analysis, state, job.run_s);
  std::lock_guard<std::mutex> lock(mutex_);
  settled_cv_.notify_all();
}

void JobManager::renew_leases() {
  std::vector<Lease> leases;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& r : running_)
      if (!r->lease_lost) leases.push_back(r->lease);
  }
  if (leases.empty()) return;
  std::vector<LeaseStatus> statuses;
  try {
    statuses = store_.renew(owner_, leases, tuning_);
  } catch (const std::exception& e) {
    log_store_error("renewing shard leases failed", e);
    return;
  }
  std::vector<std::string> over_limit;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& s : statuses)
      for (const auto& r : running_) {
        if (r->lease.job_id != s.lease.job_id || r->lease.index != s.lease.index || r->lease.token != s.lease.token)
          continue;
        if (!s.held) {
          r->lease_lost = true;
          r->cancel = true;
        } else if (!s.stop.empty()) {
          r->job_stopped = true;
          r->cancel = true;
        } else if (s.run_s > options_.job_wall_limit_s && !r->limit_requested) {
          r->limit_requested = true;
          if (std::find(over_limit.begin(), over_limit.end(), s.lease.job_id) == over_limit.end())
            over_limit.push_back(s.lease.job_id);
        }
      }
  }
  for (const auto& id : over_limit) {
    const std::string problem = api::problem_json(
        ErrorCode::time_limit,
        "the job ran past its wall-clock limit of " + std::to_string(static_cast<long>(options_.job_wall_limit_s)) +
            " s (--job-wall-limit-s, summed over restarts); its finished shards are kept: GET /v1/jobs/" + id +
            "/result?partial=true");
    try {
      store_.request_stop(id, "time_limit", problem);
    } catch (const std::exception& e) {
      log_store_error("stopping a job at its time limit failed", e);
    }
    // The store's event reaches this process too; set the flags in case it is late.
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& r : running_)
      if (r->lease.job_id == id) {
        r->job_stopped = true;
        r->cancel = true;
      }
  }
}

void JobManager::keeper_loop() {
  const auto tick = milliseconds(static_cast<long>(std::clamp(options_.lease_s / 4.0, 0.05, 0.25) * 1e3));
  // Retention: finished jobs older than retention_s are purged at start and then every
  // tenth of the retention period (at least every second, at most every minute).
  const auto purge_every = milliseconds(static_cast<long>(std::clamp(options_.retention_s / 10.0, 1.0, 60.0) * 1e3));
  auto next_purge = steady::now();
  auto next_sweep = steady::now();
  auto next_probe = steady::now();
  bool was_healthy = true;
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    renew_leases();
    const auto now = steady::now();
    if (now >= next_sweep) {
      // Jobs that are complete or stopped with nothing running, whose finisher died or
      // failed to write: any process finishes them.
      next_sweep = now + milliseconds(1000);
      settle("");
    }
    if (options_.retention_s > 0 && now >= next_purge) {
      next_purge = now + purge_every;
      try {
        metrics_.jobs_purged(store_.purge_finished_before(utc_from_now(-options_.retention_s)));
      } catch (const std::exception& e) {
        log_store_error("purging finished jobs failed", e);
      }
    }
    if (!store_.healthy() || (store_.shared() && now >= next_probe)) {
      next_probe = now + milliseconds(1000);
      try {
        store_.probe();
      } catch (const std::exception& e) {
        log_store_error("the job store is still unavailable", e);
      }
    }
    const bool healthy = store_.healthy();
    if (healthy && !was_healthy) {  // claims that failed meanwhile back off: try now
      std::lock_guard<std::mutex> relock(mutex_);
      claim_hint_ = true;
      work_cv_.notify_all();
    }
    was_healthy = healthy;
    lock.lock();
    keeper_cv_.wait_for(lock, tick);
  }
}

void JobManager::begin_drain() {
  std::lock_guard<std::mutex> lock(mutex_);
  draining_ = true;
  work_cv_.notify_all();
}

bool JobManager::drain(steady::time_point deadline) {
  std::vector<Lease> stuck;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (threads_.empty() && !keeper_.joinable()) return true;
    draining_ = true;
    work_cv_.notify_all();
    const auto left = deadline - steady::now();
    const auto margin = std::min<steady::duration>(milliseconds(500), left / 4);
    settled_cv_.wait_until(lock, deadline - margin, [&] { return running_.empty(); });
    // Checkpoint: interrupt what still runs. The finished shards are in the store; the
    // interrupted ones give their leases back, so that any process resumes them at once.
    for (const auto& r : running_) {
      r->shutdown = true;
      r->cancel = true;
    }
    settled_cv_.wait_until(lock, deadline - margin / 2, [&] { return running_.empty(); });
    for (const auto& r : running_) stuck.push_back(r->lease);
    abandon_ = true;
  }
  for (const auto& l : stuck) {
    try {
      store_.release(owner_, l);
    } catch (const std::exception& e) {
      log_note("rollres: checkpointing job " + l.job_id + " shard " + std::to_string(l.index) + " failed: " + e.what());
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    work_cv_.notify_all();
    keeper_cv_.notify_all();
  }
  if (keeper_.joinable()) keeper_.join();
  if (!stuck.empty()) {
    log_note("rollres: " + std::to_string(stuck.size()) +
             " shard(s) ignored cancellation past the drain deadline; they were checkpointed and resume elsewhere");
    return false;
  }
  for (auto& t : threads_) t.join();
  threads_.clear();
  return true;
}

void JobManager::shutdown(milliseconds grace) {
  if (!drain(steady::now() + grace)) std::_Exit(0);
}

}  // namespace rollres::server
