#include "server/serve.hpp"

#include <httplib.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "server/config.hpp"
#include "server/jobs.hpp"
#include "server/log.hpp"
#include "server/routes.hpp"
#include "server/stop_signals.hpp"
#include "server/store.hpp"
#include "server/worker.hpp"

namespace rollres::server {
namespace {

using steady = std::chrono::steady_clock;

// After SIGTERM, synchronous requests already running may finish this long (within
// --drain-timeout-s); then their waiters stop and their computations are cancelled.
constexpr auto kSyncGrace = std::chrono::seconds(5);

class StartError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The data directory must be a writable directory (created when missing), used by one
// server at a time: an exclusive lock on <dir>/rollres.lock, held for the process's life.
int claim_data_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw StartError("the data directory '" + dir + "' exists and is not a directory");
  } else if (!fs::create_directories(dir, ec) && ec) {
    throw StartError("cannot create the data directory '" + dir + "': " + ec.message());
  }
  if (::access(dir.c_str(), R_OK | W_OK | X_OK) != 0)
    throw StartError("the data directory '" + dir + "' is not readable and writable: " + std::strerror(errno));
  const std::string lock_path = (fs::path(dir) / "rollres.lock").string();
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw StartError("cannot create '" + lock_path + "': " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw StartError("another rollres serve is using the data directory '" + dir + "'");
  }
  return fd;
}

void write_port_file(const std::string& path, int port) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << port << "\n";
    if (!out) throw StartError("cannot write the port file '" + path + "'");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);  // atomic: a reader never sees a partial number
  if (ec) throw StartError("cannot write the port file '" + path + "': " + ec.message());
}

// What the process holds from its start to its exit. The data directory's lock goes last,
// after the store has closed.
struct Resources {
  struct DirLock {
    int fd = -1;
    ~DirLock() {
      if (fd >= 0) ::close(fd);
    }
  } lock;
  std::unique_ptr<Store> store;
  TokenSet tokens;
};

// An SQLite store is this process's alone: the data directory's lock says so. A PostgreSQL
// store is shared by every replica. Then the logs and the bearer tokens. Throws.
void open_resources(const Config& config, Resources& r) {
  if (!is_postgres_spec(config.store)) r.lock.fd = claim_data_dir(config.data_dir);
  r.store = open_store({config.store, config.data_dir, config.init_store});
  configure_logs(config.access_log);
  if (!config.auth_token_file.empty()) r.tokens = TokenSet::load(config.auth_token_file);
}

// Binds the port (0: any free one) and writes --port-file. Returns the port; throws
// StartError naming the port.
int bind_port(HttpServer& svr, const Config& config) {
  const int port = svr.bind_listener(config.host, config.port);
  if (port <= 0) {
    const int err = errno;
    throw StartError("cannot listen on " + config.host + " port " + std::to_string(config.port) + ": " +
                     (err == EADDRINUSE ? "the port is in use by another process"
                      : err             ? std::strerror(err)
                                        : "bind failed"));
  }
  if (!config.port_file.empty()) write_port_file(config.port_file, port);
  return port;
}

const char* signal_name(int sig) { return sig == SIGTERM ? "SIGTERM" : "SIGINT"; }

// The drain after SIGTERM or SIGINT, within --drain-timeout-s: not ready from the start, no
// new shards, the listener stops accepting; synchronous requests already running may finish
// within kSyncGrace; then the job manager lets running shards finish or checkpoints them by
// the deadline. Returns once the job manager has stopped cleanly; the listener then returns
// when its connections have closed. Whatever still runs at the deadline (a computation that
// ignores cancellation, on a worker or a connection), the process exits 0 then.
void drain(const Config& config, ServerState& state, HttpServer& svr, const std::atomic<bool>& finished, int sig) {
  const auto deadline = steady::now() + std::chrono::milliseconds(static_cast<long>(config.drain_timeout_s * 1e3));
  std::ostringstream text;
  text << "rollres serve: stopped on " << signal_name(sig) << " at the drain deadline (--drain-timeout-s "
       << config.drain_timeout_s << ") with work still running; unfinished jobs resume at the next start\n";
  const std::string late = text.str();
  std::thread([deadline, late] {
    std::this_thread::sleep_until(deadline);
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, late.data(), late.size());
    std::_Exit(0);
  }).detach();
  state.ready = false;
  state.draining = true;
  state.jobs.begin_drain();
  // A signal just before listen_after_bind() starts: stop() would be a no-op then.
  while (!svr.is_running() && !finished.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  svr.stop_serving();
  const auto until = std::min(deadline, steady::now() + kSyncGrace);
  while (!finished.load() && steady::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  state.stop_waiting = true;
  if (!state.jobs.drain(deadline)) {  // shards that ignored cancellation: checkpointed, still running
    std::cerr << late;
    std::_Exit(0);
  }
}

// Serves until the listener stops: on SIGTERM or SIGINT (taken here, blocked in every other
// thread), after a drain. Returns the signal, or 0 when the listener stopped without one.
int serve_until_signal(const sigset_t& stop_signals, const Config& config, ServerState& state, HttpServer& svr,
                       bool& served) {
  std::atomic<bool> finished{false};
  std::atomic<int> caught{0};
  std::thread signals([&] {
    const timespec tick{0, 200 * 1000 * 1000};
    while (!finished.load()) {
      const int sig = sigtimedwait(&stop_signals, nullptr, &tick);
      if (sig == SIGTERM || sig == SIGINT) {
        caught = sig;
        return drain(config, state, svr, finished, sig);
      }
    }
  });
  served = svr.listen_after_bind();  // returns once stop() was called
  finished = true;
  signals.join();
  return caught.load();
}

}  // namespace

int run_serve(const std::vector<std::string>& args) {
  Config config;
  try {
    config = parse_config(args);
  } catch (const std::invalid_argument& e) {
    std::cerr << "rollres serve: " << e.what() << "\n";
    return 2;
  }
  const sigset_t stop_signals = block_stop_signals();  // before any thread starts
  for (const std::string& note : config.notes) std::cerr << "rollres serve: " << note << "\n";

  Resources res;
  try {
    open_resources(config, res);
  } catch (const std::exception& e) {
    std::cerr << "rollres serve: " << e.what() << "\n";
    return 1;
  }
  Metrics metrics;
  const JobOptions job_opts = job_options(config, true);
  JobManager jobs(*res.store, metrics, job_opts);
  ServerState state{config, *res.store, jobs, metrics, survey_examples()};
  state.sync_queue_limit = config.sync_queue_limit;
  state.tokens = std::move(res.tokens);
  HttpServer svr(connection_limits(config));
  install_routes(svr, state);
  int port = 0;
  try {
    port = bind_port(svr, config);
  } catch (const std::exception& e) {
    std::cerr << "rollres serve: " << e.what() << "\n";
    return 1;
  }

  jobs.start();
  state.ready = true;
  std::cerr << "rollres serve: " << job_opts.replica << " listening on http://" << config.host << ":" << port << " ("
            << config.workers << " workers, " << job_opts.sync_reserved << " reserved for synchronous requests, store "
            << res.store->describe()
            << (state.tokens.enabled() ? ", bearer tokens: " + std::to_string(state.tokens.size()) : std::string())
            << ")\n";
  bool served = false;
  const int caught = serve_until_signal(stop_signals, config, state, svr, served);
  state.ready = false;
  jobs.shutdown(std::chrono::seconds(5));  // a no-op after a drain
  if (caught != 0) {
    std::cerr << "rollres serve: stopped on " << signal_name(caught) << "; unfinished jobs resume at the next start\n";
    return 0;
  }
  if (!served) std::cerr << "rollres serve: the listener failed\n";
  return served ? 0 : 1;
}

}  // namespace rollres::server
