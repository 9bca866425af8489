#include "server/jobs.hpp"

#include <algorithm>
#include <iostream>
#include <random>

#include <nlohmann/json.hpp>

#include "api/errors.hpp"

namespace rollres::server {

using api::ApiError;
using api::ErrorCode;
using nlohmann::json;
using steady = std::chrono::steady_clock;

struct JobManager::Active {
  JobRecord rec;
  api::Plan plan;
  std::vector<std::string> results;  // empty: not done
  std::vector<char> done, in_flight;
  std::size_t done_count = 0, running = 0;
  std::size_t next = 0;  // shards below this are done or in flight (claims only move forward)
  std::atomic<bool> cancel{false};
  Stop stop = Stop::none;
  std::string error;  // problem+json when stop is failed
  bool started = false, finalizing = false;
  steady::time_point started_at{};  // the first shard in this process
  double prior_run_s = 0.0;         // running time in earlier processes (from the store)
  // Running time over every process so far.
  double run_s(steady::time_point now) const {
    return prior_run_s + (started ? std::chrono::duration<double>(now - started_at).count() : 0.0);
  }
};

std::string new_job_id() {
  std::random_device rd;  // getrandom(2) on Linux
  static const char* hex = "0123456789abcdef";
  std::string id;
  for (int i = 0; i < 4; ++i) {
    const std::uint32_t r = rd();
    for (int k = 0; k < 8; ++k) id += hex[(r >> (4 * k)) & 0xF];
  }
  return id;
}

std::string job_json(const JobRecord& j) {
  auto opt = [](const std::string& s) { return s.empty() ? json() : json(s); };
  json out = {{"id", j.id},
              {"analysis", j.analysis},
              {"state", j.state},
              {"progress", {{"done", j.done}, {"total", j.shards}}},
              {"created_at", j.created_at},
              {"started_at", opt(j.started_at)},
              {"finished_at", opt(j.finished_at)},
              {"request_sha256", j.request_sha256},
              {"partial", j.partial},
              {"run_s", j.run_s},
              {"interruptions", j.interruptions},
              {"error", j.error.empty() ? json() : json::parse(j.error, nullptr, false)},
              {"links", {{"self", "/v1/jobs/" + j.id}, {"result", "/v1/jobs/" + j.id + "/result"}}}};
  if (!j.idempotency_key.empty()) out["idempotency_key"] = j.idempotency_key;
  return out.dump();
}

JobManager::JobManager(Store& store, Metrics& metrics, JobOptions options)
    : store_(store), metrics_(metrics), options_(options) {
  options_.workers = std::max<std::size_t>(1, options_.workers);
}

JobManager::~JobManager() { shutdown(std::chrono::milliseconds(0)); }

void JobManager::start() {
  std::vector<std::shared_ptr<Active>> resumed;
  for (JobRecord& rec : store_.unfinished_jobs()) {
    auto a = std::make_shared<Active>();
    a->plan.analysis = rec.analysis;
    a->plan.canonical_request = rec.request;
    a->plan.request_sha256 = rec.request_sha256;
    a->plan.shards = rec.shards;
    a->results.assign(rec.shards, std::string());
    a->done.assign(rec.shards, 0);
    a->in_flight.assign(rec.shards, 0);
    for (auto& [index, result] : store_.shards(rec.id)) {
      if (index >= rec.shards || a->done[index]) continue;
      a->results[index] = std::move(result);
      a->done[index] = 1;
      ++a->done_count;
    }
    if (rec.state == "running") rec.interruptions = store_.note_resume(rec.id);
    a->prior_run_s = rec.run_s;
    if (!api::find_analysis(rec.analysis)) {
      a->stop = Stop::failed;
      a->error = api::problem_json(ErrorCode::not_found, "the job's analysis '" + rec.analysis +
                                                             "' is not available in this server; the job cannot resume");
    } else if (options_.max_interruptions > 0 && rec.interruptions >= options_.max_interruptions) {
      a->stop = Stop::interrupted;
    }
    a->rec = std::move(rec);
    resumed.push_back(std::move(a));
  }
  std::unique_lock<std::mutex> lock(mutex_);
  for (auto& a : resumed) active_.push_back(a);
  for (auto& a : resumed) settle(lock, a);  // jobs whose every shard was persisted
  for (std::size_t i = 0; i < options_.workers; ++i) threads_.emplace_back([this] { worker_loop(); });
  watchdog_ = std::thread([this] { watchdog_loop(); });
}

std::size_t JobManager::queued_locked() const {
  return static_cast<std::size_t>(
      std::count_if(active_.begin(), active_.end(), [](const auto& a) { return !a->started && a->stop == Stop::none; }));
}

Gauges JobManager::gauges() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Gauges g;
  g.jobs_queued = queued_locked();
  g.jobs_running = static_cast<std::size_t>(
      std::count_if(active_.begin(), active_.end(), [](const auto& a) { return a->started; }));
  g.sync_queued = sync_.size();
  g.workers = options_.workers;
  return g;
}

std::optional<double> JobManager::live_run_s(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& a : active_)
    if (a->rec.id == id && a->started) return a->run_s(steady::now());
  return std::nullopt;
}

Submitted JobManager::submit(const api::Plan& plan, const std::string& key) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!key.empty()) {
    if (auto prior = store_.job_by_idempotency_key(key)) {
      if (prior->analysis == plan.analysis && prior->request_sha256 == plan.request_sha256) return {*prior, true};
      throw ApiError(ErrorCode::idempotency_conflict,
                     "Idempotency-Key '" + key + "' was first used for job " + prior->id +
                         " with a different request (" + prior->analysis + ", SHA-256 " + prior->request_sha256 + ")");
    }
  }
  if (draining_ || stopping_) throw ApiError(ErrorCode::not_ready, "the server is shutting down; retry shortly");
  if (queued_locked() >= options_.queue_limit)
    throw ApiError(ErrorCode::queue_full, "the job queue holds its limit of " + std::to_string(options_.queue_limit) +
                                              " jobs waiting to start; retry later");
  auto a = std::make_shared<Active>();
  a->plan = plan;
  a->rec.id = new_job_id();
  a->rec.analysis = plan.analysis;
  a->rec.request = plan.canonical_request;
  a->rec.request_sha256 = plan.request_sha256;
  a->rec.shards = plan.shards;
  a->rec.created_at = utc_now();
  a->rec.idempotency_key = key;
  a->results.assign(plan.shards, std::string());
  a->done.assign(plan.shards, 0);
  a->in_flight.assign(plan.shards, 0);
  store_.insert_job(a->rec);
  active_.push_back(a);
  work_cv_.notify_all();
  return {a->rec, false};
}

std::optional<JobRecord> JobManager::cancel(const std::string& id, std::chrono::milliseconds wait) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    auto it = std::find_if(active_.begin(), active_.end(), [&](const auto& a) { return a->rec.id == id; });
    if (it != active_.end()) {
      std::shared_ptr<Active> a = *it;
      if (a->stop == Stop::none) {
        a->stop = Stop::cancelled;
        a->cancel = true;
      }
      settle(lock, a);
      settled_cv_.wait_for(lock, wait, [&] {
        return std::find(active_.begin(), active_.end(), a) == active_.end();
      });
    }
  }
  return store_.job(id);
}

void JobManager::run_sync(std::function<void()> task) {
  std::lock_guard<std::mutex> lock(mutex_);
  sync_.push_back(std::move(task));
  work_cv_.notify_all();  // the watchdog waits on this condition too
}

bool JobManager::claim(std::shared_ptr<Active>& job, std::size_t& index) {
  if (draining_ || stopping_) return false;
  for (const auto& a : active_) {
    if (a->stop != Stop::none || a->finalizing) continue;
    // A claimed shard is either persisted or, if its job is stopping, never claimed again
    // in this process; so the scan resumes where the last claim left off.
    while (a->next < a->done.size() && (a->done[a->next] || a->in_flight[a->next])) ++a->next;
    if (a->next < a->done.size()) {
      job = a;
      index = a->next;
      return true;
    }
  }
  return false;
}

void JobManager::worker_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    std::shared_ptr<Active> job;
    std::size_t index = 0;
    work_cv_.wait(lock, [&] { return stopping_ || !sync_.empty() || claim(job, index); });
    if (!sync_.empty()) {
      auto task = std::move(sync_.front());
      sync_.pop_front();
      lock.unlock();
      task();  // catches its own errors (routes.cpp)
      lock.lock();
      continue;
    }
    if (!job) return;  // stopping
    job->in_flight[index] = 1;
    ++job->running;
    ++in_flight_;
    const bool first = !job->started;
    if (first) {
      job->started = true;
      job->started_at = steady::now();
      job->rec.state = "running";
      if (job->rec.started_at.empty()) job->rec.started_at = utc_now();
    }
    lock.unlock();
    bool marked = true;
    if (first) {
      try {
        store_.mark_running(job->rec.id, job->rec.started_at);
      } catch (const std::exception& e) {
        marked = false;
        std::lock_guard<std::mutex> guard(mutex_);
        if (job->stop == Stop::none) {
          job->stop = Stop::failed;
          job->error = api::problem_json(ErrorCode::internal, std::string("cannot update the job store: ") + e.what());
          job->cancel = true;
        }
      }
    }
    if (marked) run_claimed(job, index);
    lock.lock();
    --job->running;
    --in_flight_;
    job->in_flight[index] = 0;
    settle(lock, job);
    settled_cv_.notify_all();
  }
}

void JobManager::run_claimed(const std::shared_ptr<Active>& job, std::size_t index) {
  api::RunContext ctx;
  ctx.cancel = &job->cancel;
  ctx.integrator_steps = &metrics_.integrator_steps();
  std::string result, problem;
  try {
    result = api::run_shard(job->plan, index, ctx);
  } catch (const ApiError& e) {
    problem = api::problem_json(e);
  } catch (const std::exception& e) {
    problem = api::problem_json(ErrorCode::internal, "shard " + std::to_string(index) + " failed: " + e.what());
  }
  // A shard that returns while its job is being stopped may be incomplete (analyses
  // return early on RunContext::cancel): it is not kept, and is redone on resume.
  if (job->cancel.load()) return;
  if (!problem.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (job->stop == Stop::none) {
      job->stop = Stop::failed;
      job->error = problem;
      job->cancel = true;
    }
    return;
  }
  try {
    store_.put_shard(job->rec.id, index, result, job->run_s(steady::now()));
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (job->stop == Stop::none) {
      job->stop = Stop::failed;
      job->error = api::problem_json(ErrorCode::internal, std::string("cannot persist a shard: ") + e.what());
      job->cancel = true;
    }
    return;
  }
  metrics_.shard_done();
  std::lock_guard<std::mutex> lock(mutex_);
  job->results[index] = std::move(result);
  job->done[index] = 1;
  ++job->done_count;
}

void JobManager::settle(std::unique_lock<std::mutex>& lock, const std::shared_ptr<Active>& job) {
  if (job->running > 0 || job->finalizing || job->stop == Stop::shutdown) return;
  const bool complete = job->done_count == job->done.size();
  if (!complete && job->stop == Stop::none) {
    work_cv_.notify_all();  // shards left to claim
    return;
  }
  job->finalizing = true;
  // Every shard finished before the stop took effect: the result is whole.
  const Stop stop = complete && job->stop != Stop::failed ? Stop::none : job->stop;
  std::string state, result, error = job->error;
  lock.unlock();
  bool partial = false;
  try {
    if (stop == Stop::none || stop == Stop::cancelled || stop == Stop::time_limit || stop == Stop::interrupted) {
      partial = stop != Stop::none;
      result = api::combine(job->plan, job->results, api::Format::json, partial).body;
    }
    state = stop == Stop::none ? "succeeded" : stop == Stop::cancelled ? "cancelled" : "failed";
    if (stop == Stop::time_limit)
      error = api::problem_json(
          ErrorCode::time_limit,
          "the job ran past its wall-clock limit of " + std::to_string(static_cast<long>(options_.job_wall_limit_s)) +
              " s (--job-wall-limit-s, summed over restarts); its finished shards are kept: GET " +
              "/v1/jobs/" + job->rec.id + "/result?partial=true");
    if (stop == Stop::interrupted)
      error = api::problem_json(
          ErrorCode::internal,
          "the server stopped without a clean shutdown " + std::to_string(job->rec.interruptions) +
              " times while this job ran (a crash or SIGKILL), the limit of --job-max-interruptions; it is not "
              "resumed again, so that it cannot keep the server in a crash loop. Its finished shards are kept: GET "
              "/v1/jobs/" + job->rec.id + "/result?partial=true; submit it again to rerun it");
  } catch (const ApiError& e) {
    state = "failed";
    error = api::problem_json(e);
  } catch (const std::exception& e) {
    state = "failed";
    error = api::problem_json(ErrorCode::internal, std::string("combining the shards failed: ") + e.what());
  }
  const std::string finished = utc_now();
  const double run_s = job->run_s(steady::now());
  try {
    store_.finish(job->rec.id, state, result, state == "failed" ? error : std::string(), partial, finished, run_s);
  } catch (const std::exception&) {
    // The job stays unfinished in the store and resumes on restart; nothing else to do.
  }
  metrics_.job_finished(job->rec.analysis, state, run_s);
  lock.lock();
  active_.erase(std::remove(active_.begin(), active_.end(), job), active_.end());
  settled_cv_.notify_all();
}

void JobManager::watchdog_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  // Retention: finished jobs older than retention_s are purged at start and then every
  // tenth of the retention period (at least every second, at most every minute).
  const double purge_every_s = std::clamp(options_.retention_s / 10.0, 1.0, 60.0);
  steady::time_point next_purge = steady::now();
  while (!stopping_) {
    const auto now = steady::now();
    if (options_.retention_s > 0 && now >= next_purge) {
      next_purge = now + std::chrono::milliseconds(static_cast<long>(purge_every_s * 1e3));
      lock.unlock();  // the store has its own lock; submissions need not wait for the purge
      try {
        metrics_.jobs_purged(store_.purge_finished_before(utc_from_now(-options_.retention_s)));
      } catch (const std::exception& e) {
        std::cerr << "rollres: purging finished jobs failed: " << e.what() << "\n";
      }
      lock.lock();
      continue;
    }
    for (const auto& a : active_)
      if (a->started && a->stop == Stop::none && a->run_s(now) > options_.job_wall_limit_s) {
        a->stop = Stop::time_limit;
        a->cancel = true;
      }
    std::vector<std::shared_ptr<Active>> idle;
    for (const auto& a : active_)
      if (a->stop == Stop::time_limit && a->running == 0 && !a->finalizing) idle.push_back(a);
    for (const auto& a : idle) settle(lock, a);
    work_cv_.wait_for(lock, std::chrono::milliseconds(100));
  }
}

void JobManager::begin_drain() {
  std::lock_guard<std::mutex> lock(mutex_);
  draining_ = true;
}

void JobManager::shutdown(std::chrono::milliseconds grace) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (threads_.empty() && !watchdog_.joinable()) return;
    draining_ = true;
    settled_cv_.wait_for(lock, grace, [&] { return in_flight_ == 0; });
    // Checkpoint: interrupt what still runs; the finished shards are in the store and the
    // jobs stay queued/running there, so a restart resumes them.
    for (const auto& a : active_)
      if (!a->finalizing) {
        if (a->stop == Stop::none) a->stop = Stop::shutdown;
        a->cancel = true;
      }
    settled_cv_.wait(lock, [&] { return in_flight_ == 0; });
    // A clean stop: the next start resumes these jobs without counting an interruption.
    const auto now = steady::now();
    for (const auto& a : active_)
      if (!a->finalizing && (a->started || a->rec.state == "running")) {
        try {
          store_.checkpoint(a->rec.id, a->run_s(now));
        } catch (const std::exception& e) {
          std::cerr << "rollres: checkpointing job " << a->rec.id << " failed: " << e.what() << "\n";
        }
      }
    stopping_ = true;
    work_cv_.notify_all();
  }
  for (auto& t : threads_) t.join();
  threads_.clear();
  if (watchdog_.joinable()) watchdog_.join();
}

}  // namespace rollres::server
