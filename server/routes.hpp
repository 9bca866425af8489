// The HTTP surface: parses requests, negotiates formats and dispatches to the api facade
// (analyses) or to the job manager. No physics here; every error leaves as problem+json.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "server/auth.hpp"
#include "server/config.hpp"
#include "server/connection.hpp"
#include "server/jobs.hpp"
#include "server/metrics.hpp"

namespace rollres::server {

struct ExampleInfo {
  std::string name;
  std::vector<std::string> analyses;  // the analyses that accept it as it is
};

struct ServerState {
  const Config& config;
  Store& store;
  JobManager& jobs;
  Metrics& metrics;
  std::vector<ExampleInfo> examples;
  std::atomic<bool> ready{false};     // store open, workers running, not draining
  std::atomic<bool> draining{false};      // SIGTERM: new analysis requests get 503
  std::atomic<bool> stop_waiting{false};  // the drain's grace is over: running requests stop
  // Analysis requests handed to a worker and not finished (validation and synchronous
  // runs), at most sync_queue_limit; shared with the worker tasks, which may outlive a
  // waiter that gave up.
  std::shared_ptr<std::atomic<std::size_t>> sync_in_flight = std::make_shared<std::atomic<std::size_t>>(0);
  std::size_t sync_queue_limit = 8;
  TokenSet tokens{};  // --auth-token-file; empty: no authentication
};

// Which analyses accept each bundled example (validated once, at start).
std::vector<ExampleInfo> survey_examples();

// The connection limits of a configuration.
ConnectionLimits connection_limits(const Config& c);

// Sets every route on `svr`, and its access log and metrics.
void install_routes(HttpServer& svr, ServerState& state);

// Runs `work` on a worker, never on the connection thread, and writes its reply; past
// --sync-wall-limit-s the caller gets a 503 time_limit problem and `work`'s context is
// cancelled. The analyses' synchronous path and the importer (server/import_route.cpp).
void run_on_worker(ServerState& state, std::function<api::Reply(const api::RunContext&)> work, httplib::Response& res);

}  // namespace rollres::server
