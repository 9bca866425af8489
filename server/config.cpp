#include "server/config.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <optional>
#include <thread>

#include "server/parse_integer.hpp"

namespace rollres::server {
namespace {

struct Field {
  const char* flag;
  const char* env;
  const char* help;
  void (*set)(Config&, const std::string&);
  bool switch_only = false;  // a switch: no value on the command line ("1" from the environment)
};

long to_long(const std::string& name, const std::string& v, long lo, long hi) {
  const std::optional<long> x = parse_integer(v, lo, hi);
  if (!x)
    throw std::invalid_argument(name + " = '" + v + "': must be an integer from " + std::to_string(lo) + " to " +
                                std::to_string(hi));
  return *x;
}

double to_double(const std::string& name, const std::string& v, double lo, double hi) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (...) {
    used = 0;
  }
  if (used != v.size() || v.empty() || !(x >= lo && x <= hi))
    throw std::invalid_argument(name + " = '" + v + "': must be a number from " + std::to_string(lo) + " to " +
                                std::to_string(hi));
  return x;
}

const Field kFields[] = {
    {"--host", "ROLLRES_HOST", "listen address (default 127.0.0.1)", [](Config& c, const std::string& v) { c.host = v; }},
    {"--port", "ROLLRES_PORT", "listen port, 0 for any free port (default 8080)",
     [](Config& c, const std::string& v) { c.port = int(to_long("port", v, 0, 65535)); }},
    {"--data-dir", "ROLLRES_DATA_DIR", "job store directory (default ./data)",
     [](Config& c, const std::string& v) { c.data_dir = v; }},
    {"--workers", "ROLLRES_WORKERS",
     "analysis worker threads (default: the core count); 0 runs no job shards (an API-only replica: synchronous "
     "requests get one thread)",
     [](Config& c, const std::string& v) { c.workers = int(to_long("workers", v, 0, 256)); }},
    {"--http-threads", "ROLLRES_HTTP_THREADS",
     "deprecated and ignored: each connection has its own thread, up to --max-connections",
     [](Config& c, const std::string& v) {
       (void)to_long("http-threads", v, 1, 256);
       const std::string note = "--http-threads (ROLLRES_HTTP_THREADS) is deprecated and ignored: each connection "
                                "has its own thread, up to --max-connections (default 512)";
       if (std::find(c.notes.begin(), c.notes.end(), note) == c.notes.end()) c.notes.push_back(note);
     }},
    {"--max-body-bytes", "ROLLRES_MAX_BODY_BYTES", "largest request body (default 8388608)",
     [](Config& c, const std::string& v) { c.max_body_bytes = std::size_t(to_long("max-body-bytes", v, 1024, 1L << 30)); }},
    {"--queue-limit", "ROLLRES_QUEUE_LIMIT", "queued jobs before 429 (default 64)",
     [](Config& c, const std::string& v) { c.queue_limit = std::size_t(to_long("queue-limit", v, 1, 100000)); }},
    {"--job-wall-limit-s", "ROLLRES_JOB_WALL_LIMIT_S", "wall-clock limit per job, summed over restarts (default 3600)",
     [](Config& c, const std::string& v) { c.job_wall_limit_s = to_double("job-wall-limit-s", v, 1, 86400 * 7); }},
    {"--job-retention-s", "ROLLRES_JOB_RETENTION_S",
     "how long finished jobs and their results are kept, 0 for ever (default 604800, 7 days)",
     [](Config& c, const std::string& v) { c.job_retention_s = to_double("job-retention-s", v, 0, 86400.0 * 3660); }},
    {"--job-max-interruptions", "ROLLRES_JOB_MAX_INTERRUPTIONS",
     "a job that was running when the server died this many times fails instead of resuming again, 0 for never "
     "(default 3)",
     [](Config& c, const std::string& v) {
       c.job_max_interruptions = int(to_long("job-max-interruptions", v, 0, 1000000));
     }},
    {"--sync-wall-limit-s", "ROLLRES_SYNC_WALL_LIMIT_S", "wall-clock limit of a synchronous request (default 60)",
     [](Config& c, const std::string& v) { c.sync_wall_limit_s = to_double("sync-wall-limit-s", v, 1, 3600); }},
    {"--keep-alive-max", "ROLLRES_KEEP_ALIVE_MAX", "requests per keep-alive connection (default 1000)",
     [](Config& c, const std::string& v) { c.keep_alive_max = int(to_long("keep-alive-max", v, 1, 1000000)); }},
    {"--read-timeout-s", "ROLLRES_READ_TIMEOUT_S",
     "longest silence within a request body, and longest stall of a reply (default 10)",
     [](Config& c, const std::string& v) { c.read_timeout_s = int(to_long("read-timeout-s", v, 1, 3600)); }},
    {"--max-connections", "ROLLRES_MAX_CONNECTIONS",
     "open connections served at once; past it a new connection gets 503 with Retry-After (default 512)",
     [](Config& c, const std::string& v) { c.max_connections = std::size_t(to_long("max-connections", v, 1, 100000)); }},
    {"--header-timeout-s", "ROLLRES_HEADER_TIMEOUT_S", "time for a whole request head to arrive, then 408 (default 10)",
     [](Config& c, const std::string& v) { c.header_timeout_s = to_double("header-timeout-s", v, 0.1, 3600); }},
    {"--body-timeout-s", "ROLLRES_BODY_TIMEOUT_S", "time for a whole request body to arrive, then 408 (default 60)",
     [](Config& c, const std::string& v) { c.body_timeout_s = to_double("body-timeout-s", v, 0.1, 3600); }},
    {"--keep-alive-timeout-s", "ROLLRES_KEEP_ALIVE_TIMEOUT_S",
     "how long an idle keep-alive connection stays open (default 5)",
     [](Config& c, const std::string& v) { c.keep_alive_timeout_s = to_double("keep-alive-timeout-s", v, 0.1, 3600); }},
    {"--max-header-bytes", "ROLLRES_MAX_HEADER_BYTES", "largest request head, then 431 (default 16384)",
     [](Config& c, const std::string& v) { c.max_header_bytes = std::size_t(to_long("max-header-bytes", v, 1024, 1L << 20)); }},
    {"--max-headers", "ROLLRES_MAX_HEADERS", "most header fields in a request, then 431 (default 100)",
     [](Config& c, const std::string& v) { c.max_headers = std::size_t(to_long("max-headers", v, 1, 10000)); }},
    {"--sync-queue-limit", "ROLLRES_SYNC_QUEUE_LIMIT",
     "analysis requests waiting on or running on a worker, then 503 with Retry-After (default: 4 per worker, at least 8)",
     [](Config& c, const std::string& v) { c.sync_queue_limit = std::size_t(to_long("sync-queue-limit", v, 1, 100000)); }},
    {"--auth-token-file", "ROLLRES_AUTH_TOKEN_FILE",
     "bearer tokens, one a line: /v1/* and /metrics then need 'Authorization: Bearer <token>' (default: no auth)",
     [](Config& c, const std::string& v) { c.auth_token_file = v; }},
    {"--access-log", "ROLLRES_ACCESS_LOG", "where the JSON-lines access log goes: stderr, off, or a file (default stderr)",
     [](Config& c, const std::string& v) { c.access_log = v; }},
    {"--port-file", "ROLLRES_PORT_FILE", "write the bound port to this file once listening",
     [](Config& c, const std::string& v) { c.port_file = v; }},
    {"--store", "ROLLRES_STORE",
     "the job store: sqlite:PATH (default sqlite:<data-dir>/rollres.db) or postgresql://user@host:port/db, which "
     "any number of replicas share",
     [](Config& c, const std::string& v) { c.store = v; }},
    {"--init-store", "ROLLRES_INIT_STORE", "accept a store file that exists but holds no schema, and create one",
     [](Config& c, const std::string& v) { c.init_store = v != "0"; }, true},
    {"--drain-timeout-s", "ROLLRES_DRAIN_TIMEOUT_S",
     "after SIGTERM, running shards may finish this long; the rest are checkpointed and resume (default 30)",
     [](Config& c, const std::string& v) { c.drain_timeout_s = to_double("drain-timeout-s", v, 0.5, 3600); }},
    {"--sync-reserved-workers", "ROLLRES_SYNC_RESERVED_WORKERS",
     "workers that job shards may not use, kept for synchronous requests (default: a quarter, rounded up; 0 with "
     "one worker)",
     [](Config& c, const std::string& v) { c.sync_reserved = int(to_long("sync-reserved-workers", v, 0, 256)); }},
    {"--replica-id", "ROLLRES_REPLICA_ID", "this replica's name in /metrics and the logs (default: the host name)",
     [](Config& c, const std::string& v) { c.replica_id = v; }},
    {"--lease-s", "ROLLRES_LEASE_S",
     "a running shard's lease: a replica that dies loses its shards to the others after this long (default 10)",
     [](Config& c, const std::string& v) { c.lease_s = to_double("lease-s", v, 1, 600); }},
};

}  // namespace

Config parse_config(const std::vector<std::string>& args) {
  Config c;
  for (const Field& f : kFields)
    if (const char* v = std::getenv(f.env); v && *v) f.set(c, v);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const Field* match = nullptr;
    std::string value;
    for (const Field& f : kFields) {
      const std::string flag = f.flag;
      if (args[i] == flag && f.switch_only) {
        match = &f;
        value = "1";
        break;
      }
      if (args[i] == flag) {
        if (i + 1 >= args.size()) throw std::invalid_argument(flag + " needs a value");
        match = &f;
        value = args[++i];
        break;
      }
      if (args[i].rfind(flag + "=", 0) == 0) {
        match = &f;
        value = args[i].substr(flag.size() + 1);
        break;
      }
    }
    if (!match) throw std::invalid_argument("unknown option '" + args[i] + "' (see rollres --help)");
    match->set(c, value);
  }
  if (c.workers < 0) c.workers = std::max(1, int(std::thread::hardware_concurrency()));
  if (c.sync_queue_limit == 0) c.sync_queue_limit = std::max<std::size_t>(8, 4 * static_cast<std::size_t>(c.workers));
  return c;
}

std::string config_help() {
  std::string out;
  for (const Field& f : kFields) out += std::string("  ") + f.flag + " (env " + f.env + "): " + f.help + "\n";
  return out;
}

std::vector<ConfigFlag> config_flags() {
  std::vector<ConfigFlag> out;
  for (const Field& f : kFields) out.push_back({f.flag, f.env, f.help, f.switch_only});
  return out;
}

}  // namespace rollres::server
