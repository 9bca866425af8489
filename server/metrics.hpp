// Prometheus text metrics: requests by route, method and status, latency histograms per
// route, job durations, shards and integrator steps. Gauges (queue depth, running jobs)
// are read at scrape time from a callback.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

namespace rollres::server {

class Histogram {
 public:
  explicit Histogram(std::vector<double> bounds);
  void observe(double v);
  // Appends the _bucket, _sum and _count lines for `name` with extra `labels` ("" or `a="b"`).
  void render(std::string& out, const std::string& name, const std::string& labels) const;

 private:
  std::vector<double> bounds_;
  std::vector<unsigned long long> counts_;  // per bucket, not cumulative; last is +Inf
  double sum_ = 0;
  unsigned long long count_ = 0;
};

struct Gauges {
  std::size_t jobs_queued = 0;
  std::size_t jobs_running = 0;
  std::size_t sync_queued = 0;
  std::size_t workers = 0;
};

class Metrics {
 public:
  void request(const std::string& route, const std::string& method, int status, double seconds);
  void job_finished(const std::string& analysis, const std::string& state, double seconds);
  void shard_done() { shards_done_.fetch_add(1); }
  void jobs_purged(std::size_t n) { jobs_purged_.fetch_add(n); }
  std::atomic<long>& integrator_steps() { return integrator_steps_; }
  std::atomic<long>& motion_runs() { return motion_runs_; }
  std::string render(const Gauges& g) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, int>, unsigned long long> requests_;
  std::map<std::string, Histogram> latency_;                           // by route
  std::map<std::pair<std::string, std::string>, Histogram> job_time_;  // by analysis, state
  std::atomic<unsigned long long> shards_done_{0};
  std::atomic<unsigned long long> jobs_purged_{0};
  std::atomic<long> integrator_steps_{0};
  std::atomic<long> motion_runs_{0};
};

}  // namespace rollres::server
