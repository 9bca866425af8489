#include "server/serve.hpp"

#include <httplib.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <pthread.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "server/config.hpp"
#include "server/jobs.hpp"
#include "server/log.hpp"
#include "server/routes.hpp"
#include "server/store.hpp"
#include "server/worker.hpp"

namespace rollres::server {
namespace {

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

}  // namespace

int run_serve(const std::vector<std::string>& args) {
  Config config;
  try {
    config = parse_config(args);
  } catch (const std::invalid_argument& e) {
    std::cerr << "rollres serve: " << e.what() << "\n";
    return 2;
  }

  // SIGTERM and SIGINT are taken by one thread (sigwait); every other thread, created
  // after this, inherits the mask.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  ::signal(SIGPIPE, SIG_IGN);

  int lock_fd = -1;
  std::unique_ptr<Store> store;
  try {
    // An SQLite store is this process's alone: the data directory's lock says so. A
    // PostgreSQL store is shared by every replica.
    if (!is_postgres_spec(config.store)) lock_fd = claim_data_dir(config.data_dir);
    store = open_store({config.store, config.data_dir, config.init_store});
  } catch (const std::exception& e) {
    std::cerr << "rollres serve: " << e.what() << "\n";
    return 1;
  }

  TokenSet tokens;
  try {
    configure_logs(config.access_log);
    if (!config.auth_token_file.empty()) tokens = TokenSet::load(config.auth_token_file);
  } catch (const std::exception& e) {
    std::cerr << "rollres serve: " << e.what() << "\n";
    return 1;
  }

  Metrics metrics;
  const JobOptions job_opts = job_options(config, true);
  JobManager jobs(*store, metrics, job_opts);
  ServerState state{config, *store, jobs, metrics, survey_examples()};
  state.sync_queue_limit = config.sync_queue_limit;
  state.tokens = std::move(tokens);
  HttpServer svr(connection_limits(config));
  // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, with which a second server binds
  // the same port and the kernel splits the requests between two stores.
  svr.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  install_routes(svr, state);

  int port = config.port;
  errno = 0;
  if (port == 0) {
    port = svr.bind_to_any_port(config.host);
    if (port < 0) port = -1;
  } else if (!svr.bind_to_port(config.host, port)) {
    port = -1;
  }
  if (port <= 0) {
    const int err = errno;
    std::cerr << "rollres serve: cannot listen on " << config.host << " port " << config.port << ": "
              << (err == EADDRINUSE ? "the port is in use by another process" : err ? std::strerror(err) : "bind failed")
              << "\n";
    return 1;
  }
  try {
    if (!config.port_file.empty()) write_port_file(config.port_file, port);
  } catch (const std::exception& e) {
    std::cerr << "rollres serve: " << e.what() << "\n";
    return 1;
  }

  jobs.start();
  state.ready = true;
  std::cerr << "rollres serve: " << job_opts.replica << " listening on http://" << config.host << ":" << port << " ("
            << config.workers << " workers, " << job_opts.sync_reserved << " reserved for synchronous requests, store "
            << store->describe()
            << (state.tokens.enabled() ? ", bearer tokens: " + std::to_string(state.tokens.size()) : std::string())
            << ")\n";

  std::atomic<bool> finished{false};
  std::atomic<int> caught{0};
  std::thread signals([&] {
    const timespec tick{0, 200 * 1000 * 1000};
    while (!finished.load()) {
      const int sig = sigtimedwait(&stop_signals, nullptr, &tick);
      if (sig == SIGTERM || sig == SIGINT) {
        caught = sig;
        // The drain (--drain-timeout-s): not ready from now on, no new shards, running ones
        // finish or are checkpointed by the deadline, and the process exits 0 by then.
        const auto deadline = std::chrono::steady_clock::now() +
                              std::chrono::milliseconds(static_cast<long>(config.drain_timeout_s * 1e3));
        state.ready = false;
        state.draining = true;
        jobs.begin_drain();
        // A signal just before listen_after_bind() starts: stop() would be a no-op then.
        while (!svr.is_running() && !finished.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
        svr.stop_serving();
        // Synchronous requests already running may finish within the grace; then they stop.
        const auto until = std::min(deadline, std::chrono::steady_clock::now() + kSyncGrace);
        while (!finished.load() && std::chrono::steady_clock::now() < until)
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
        state.stop_waiting = true;
        const bool clean = jobs.drain(deadline);
        // The listener waits for its connection threads; one may wait for a synchronous
        // computation that ignores cancellation.
        while (!finished.load() && std::chrono::steady_clock::now() < deadline)
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        if (!clean || !finished.load()) {
          std::cerr << "rollres serve: stopped on " << (sig == SIGTERM ? "SIGTERM" : "SIGINT")
                    << " at the drain deadline (--drain-timeout-s " << config.drain_timeout_s
                    << ") with work still running; unfinished jobs resume at the next start\n";
          std::_Exit(0);
        }
        return;
      }
    }
  });

  const bool served = svr.listen_after_bind();  // returns once stop() was called
  finished = true;
  signals.join();
  state.ready = false;
  jobs.shutdown(std::chrono::seconds(5));  // a no-op after a drain
  if (caught.load() != 0) {
    std::cerr << "rollres serve: stopped on " << (caught.load() == SIGTERM ? "SIGTERM" : "SIGINT")
              << "; unfinished jobs resume at the next start\n";
    if (lock_fd >= 0) ::close(lock_fd);
    return 0;
  }
  if (lock_fd >= 0) ::close(lock_fd);
  if (!served) std::cerr << "rollres serve: the listener failed\n";
  return served ? 0 : 1;
}

}  // namespace rollres::server
