#include "server/metrics.hpp"

#include <cstdio>

namespace rollres::server {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// Label values are our own route templates and analysis names; escape anyway.
std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

const std::vector<double> kLatencyBounds = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
                                            0.1,    0.25,  0.5,    1,     2.5,  5,     10, 30, 60};
const std::vector<double> kJobBounds = {0.01, 0.1, 0.5, 1, 5, 10, 30, 60, 300, 900, 3600, 14400};

}  // namespace

Histogram::Histogram(std::vector<double> bounds) : bounds_(std::move(bounds)), counts_(bounds_.size() + 1, 0) {}

void Histogram::observe(double v) {
  std::size_t i = 0;
  while (i < bounds_.size() && v > bounds_[i]) ++i;
  ++counts_[i];
  sum_ += v;
  ++count_;
}

void Histogram::render(std::string& out, const std::string& name, const std::string& labels) const {
  const std::string sep = labels.empty() ? "" : ",";
  unsigned long long cumulative = 0;
  for (std::size_t i = 0; i < bounds_.size(); ++i) {
    cumulative += counts_[i];
    out += name + "_bucket{" + labels + sep + "le=\"" + num(bounds_[i]) + "\"} " + std::to_string(cumulative) + "\n";
  }
  cumulative += counts_.back();
  out += name + "_bucket{" + labels + sep + "le=\"+Inf\"} " + std::to_string(cumulative) + "\n";
  const std::string braces = labels.empty() ? "" : "{" + labels + "}";
  out += name + "_sum" + braces + " " + num(sum_) + "\n";
  out += name + "_count" + braces + " " + std::to_string(count_) + "\n";
}

void Metrics::request(const std::string& route, const std::string& method, int status, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++requests_[{route, method, status}];
  latency_.try_emplace(route, kLatencyBounds).first->second.observe(seconds);
}

void Metrics::job_finished(const std::string& analysis, const std::string& state, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  job_time_.try_emplace({analysis, state}, kJobBounds).first->second.observe(seconds);
}

std::string Metrics::render(const Gauges& g) const {
  std::string out;
  std::lock_guard<std::mutex> lock(mutex_);
  out += "# HELP rollres_http_requests_total HTTP requests by route template, method and status.\n";
  out += "# TYPE rollres_http_requests_total counter\n";
  for (const auto& [key, n] : requests_)
    out += "rollres_http_requests_total{route=\"" + esc(std::get<0>(key)) + "\",method=\"" + esc(std::get<1>(key)) +
           "\",status=\"" + std::to_string(std::get<2>(key)) + "\"} " + std::to_string(n) + "\n";
  out += "# HELP rollres_http_request_duration_seconds Time from routing to the response, by route template.\n";
  out += "# TYPE rollres_http_request_duration_seconds histogram\n";
  for (const auto& [route, h] : latency_) h.render(out, "rollres_http_request_duration_seconds", "route=\"" + esc(route) + "\"");
  out += "# HELP rollres_job_duration_seconds Wall time of finished jobs in this process, by analysis and final state.\n";
  out += "# TYPE rollres_job_duration_seconds histogram\n";
  for (const auto& [key, h] : job_time_)
    h.render(out, "rollres_job_duration_seconds", "analysis=\"" + esc(key.first) + "\",state=\"" + esc(key.second) + "\"");
  out += "# HELP rollres_jobs_queued Jobs accepted and not started (the queue depth).\n# TYPE rollres_jobs_queued gauge\n";
  out += "rollres_jobs_queued " + std::to_string(g.jobs_queued) + "\n";
  out += "# HELP rollres_jobs_running Jobs with work in progress.\n# TYPE rollres_jobs_running gauge\n";
  out += "rollres_jobs_running " + std::to_string(g.jobs_running) + "\n";
  out += "# HELP rollres_sync_requests_queued Synchronous analyses waiting for a worker.\n"
         "# TYPE rollres_sync_requests_queued gauge\n";
  out += "rollres_sync_requests_queued " + std::to_string(g.sync_queued) + "\n";
  out += "# HELP rollres_workers Analysis worker threads.\n# TYPE rollres_workers gauge\n";
  out += "rollres_workers " + std::to_string(g.workers) + "\n";
  out += "# HELP rollres_shards_completed_total Job shards computed and persisted.\n"
         "# TYPE rollres_shards_completed_total counter\n";
  out += "rollres_shards_completed_total " + std::to_string(shards_done_.load()) + "\n";
  out += "# HELP rollres_jobs_purged_total Finished jobs deleted after the retention period (--job-retention-s).\n"
         "# TYPE rollres_jobs_purged_total counter\n";
  out += "rollres_jobs_purged_total " + std::to_string(jobs_purged_.load()) + "\n";
  out += "# HELP rollres_integrator_steps_total ODE integrator steps taken by all analyses.\n"
         "# TYPE rollres_integrator_steps_total counter\n";
  out += "rollres_integrator_steps_total " + std::to_string(integrator_steps_.load()) + "\n";
  out += "# HELP rollres_motion_runs_total Full motion runs (the RPM dynamic option) done by all analyses.\n"
         "# TYPE rollres_motion_runs_total counter\n";
  out += "rollres_motion_runs_total " + std::to_string(motion_runs_.load()) + "\n";
  return out;
}

}  // namespace rollres::server
