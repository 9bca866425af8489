// `rollres serve` settings: flags override environment variables override defaults.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rollres::server {

struct Config {
  std::string host = "127.0.0.1";       // ROLLRES_HOST, --host
  int port = 8080;                      // ROLLRES_PORT, --port (0: pick a free port)
  std::string data_dir = "./data";      // ROLLRES_DATA_DIR, --data-dir
  int workers = -1;                     // ROLLRES_WORKERS, --workers (-1: the core count; 0: no job shards)
  std::size_t max_body_bytes = 8u << 20;  // ROLLRES_MAX_BODY_BYTES, --max-body-bytes
  std::size_t queue_limit = 64;         // ROLLRES_QUEUE_LIMIT, --queue-limit: queued jobs before 429
  double job_wall_limit_s = 3600;       // ROLLRES_JOB_WALL_LIMIT_S, --job-wall-limit-s (summed over restarts)
  double job_retention_s = 7 * 86400;   // ROLLRES_JOB_RETENTION_S, --job-retention-s: finished jobs kept (0: forever)
  int job_max_interruptions = 3;        // ROLLRES_JOB_MAX_INTERRUPTIONS, --job-max-interruptions (0: resume for ever)
  double sync_wall_limit_s = 60;        // ROLLRES_SYNC_WALL_LIMIT_S, --sync-wall-limit-s
  int keep_alive_max = 1000;            // ROLLRES_KEEP_ALIVE_MAX, --keep-alive-max
  int read_timeout_s = 10;              // ROLLRES_READ_TIMEOUT_S, --read-timeout-s: silence within a body, a stalled reply
  // The connection layer (server/connection.hpp).
  std::size_t max_connections = 512;    // ROLLRES_MAX_CONNECTIONS, --max-connections: then a fast 503
  double header_timeout_s = 10;         // ROLLRES_HEADER_TIMEOUT_S, --header-timeout-s: the whole head
  double body_timeout_s = 60;           // ROLLRES_BODY_TIMEOUT_S, --body-timeout-s: the whole body
  double keep_alive_timeout_s = 5;      // ROLLRES_KEEP_ALIVE_TIMEOUT_S, --keep-alive-timeout-s: idle between requests
  std::size_t max_header_bytes = 16384; // ROLLRES_MAX_HEADER_BYTES, --max-header-bytes: then 431
  std::size_t max_headers = 100;        // ROLLRES_MAX_HEADERS, --max-headers: header fields, then 431
  std::size_t sync_queue_limit = 0;     // ROLLRES_SYNC_QUEUE_LIMIT, --sync-queue-limit (0: 4 per worker, at least 8)
  std::string auth_token_file;          // ROLLRES_AUTH_TOKEN_FILE, --auth-token-file: bearer tokens, one a line
  std::string access_log = "stderr";    // ROLLRES_ACCESS_LOG, --access-log: stderr, off or a file
  std::string port_file;                // ROLLRES_PORT_FILE, --port-file: write the bound port here
  // The job store and the job queue (server/jobs.hpp, server/store.hpp).
  std::string store;                    // ROLLRES_STORE, --store: sqlite:PATH or postgresql://... ("": sqlite in data_dir)
  bool init_store = false;              // ROLLRES_INIT_STORE, --init-store: accept a store file without a schema
  double drain_timeout_s = 30;          // ROLLRES_DRAIN_TIMEOUT_S, --drain-timeout-s: SIGTERM to exit
  int sync_reserved = -1;               // ROLLRES_SYNC_RESERVED_WORKERS, --sync-reserved-workers (-1: a quarter, rounded up)
  std::string replica_id;               // ROLLRES_REPLICA_ID, --replica-id ("": the host name)
  double lease_s = 10;                  // ROLLRES_LEASE_S, --lease-s: a shard's lease without renewal
  // Sentences for standard error at the start: deprecated flags that were given.
  std::vector<std::string> notes;
};

// Parses argv after "serve". Throws std::invalid_argument with a sentence on a bad value.
Config parse_config(const std::vector<std::string>& args);
std::string config_help();

// The flags parse_config() reads, for the command line's parser (server/main.cpp) to offer
// with their help and environment variable; it hands them back to parse_config as "--flag=value".
struct ConfigFlag {
  std::string flag, env, help;
  bool switch_only = false;  // takes no value (--init-store)
};
std::vector<ConfigFlag> config_flags();

}  // namespace rollres::server
