#include "server/worker.hpp"

#include <signal.h>
#include <unistd.h>

#include <iostream>

#include "server/metrics.hpp"
#include "server/stop_signals.hpp"
#include "server/store.hpp"

namespace rollres::server {

JobOptions job_options(const Config& c, bool serve) {
  JobOptions o;
  o.workers = static_cast<std::size_t>(std::max(0, c.workers));
  if (!serve) o.sync_reserved = 0;
  else if (c.sync_reserved >= 0) o.sync_reserved = static_cast<std::size_t>(c.sync_reserved);
  else o.sync_reserved = o.workers >= 2 ? (o.workers + 3) / 4 : 0;  // a quarter, rounded up
  o.queue_limit = c.queue_limit;
  o.job_wall_limit_s = c.job_wall_limit_s;
  o.retention_s = c.job_retention_s;
  o.max_interruptions = c.job_max_interruptions;
  o.lease_s = c.lease_s;
  o.label_metrics = is_postgres_spec(c.store);
  o.replica = c.replica_id;
  if (o.replica.empty()) {
    char host[256] = {};
    o.replica = ::gethostname(host, sizeof host - 1) == 0 && host[0] ? host : "rollres";
  }
  return o;
}

int run_worker(const std::vector<std::string>& args) {
  Config config;
  try {
    config = parse_config(args);
  } catch (const std::invalid_argument& e) {
    std::cerr << "rollres worker: " << e.what() << "\n";
    return 2;
  }
  if (!is_postgres_spec(config.store)) {
    std::cerr << "rollres worker: --store must name a PostgreSQL store (postgresql://...), which replicas share; an "
                 "SQLite store belongs to the one `rollres serve` that opened it\n";
    return 2;
  }
  if (config.workers == 0) {
    std::cerr << "rollres worker: --workers must be at least 1\n";
    return 2;
  }
  const sigset_t stop_signals = block_stop_signals();  // before any thread starts
  for (const std::string& note : config.notes) std::cerr << "rollres worker: " << note << "\n";

  std::unique_ptr<Store> store;
  try {
    store = open_store({config.store, config.data_dir, config.init_store});
  } catch (const std::exception& e) {
    std::cerr << "rollres worker: " << e.what() << "\n";
    return 1;
  }
  Metrics metrics;
  const JobOptions options = job_options(config, false);
  JobManager jobs(*store, metrics, options);
  jobs.start();
  std::cerr << "rollres worker: " << options.replica << " running shards on " << options.workers
            << " workers (store " << store->describe() << ")\n";
  int sig = 0;
  while (sig != SIGTERM && sig != SIGINT) sigwait(&stop_signals, &sig);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(config.drain_timeout_s * 1e3));
  const bool clean = jobs.drain(deadline);
  std::cerr << "rollres worker: stopped on " << (sig == SIGTERM ? "SIGTERM" : "SIGINT")
            << "; unfinished shards resume on any replica\n";
  if (!clean) std::_Exit(0);
  return 0;
}

}  // namespace rollres::server
