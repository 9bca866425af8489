// The HTTP surface: parses requests, negotiates formats and dispatches to the api facade
// (analyses) or to the job manager. No physics here; every error leaves as problem+json.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "server/config.hpp"
#include "server/jobs.hpp"
#include "server/metrics.hpp"

namespace httplib {
class Server;
struct Response;
}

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
  std::atomic<bool> ready{false};  // store open, workers running, not draining
};

// Which analyses accept each bundled example (validated once, at start).
std::vector<ExampleInfo> survey_examples();

// Sets limits, timeouts and every route on `svr`.
void install_routes(httplib::Server& svr, ServerState& state);

// Runs `work` on a worker, never on the connection thread, and writes its reply; past
// --sync-wall-limit-s the caller gets a 503 time_limit problem and `work`'s context is
// cancelled. The analyses' synchronous path and the importer (server/import_route.cpp).
void run_on_worker(ServerState& state, std::function<api::Reply(const api::RunContext&)> work, httplib::Response& res);

}  // namespace rollres::server
