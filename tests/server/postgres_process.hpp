// A real PostgreSQL for the tests, started by the tests: Debian's `postgresql` package
// (binaries in /usr/lib/postgresql/15/bin, or ROLLRES_PG_BINDIR), initdb into a temporary
// directory as an unprivileged user when running as root, listening on a free loopback
// port with trust authentication for the role `rollres`. A missing PostgreSQL is a test
// failure with the reason, never a skip. Header-only, like server_process.hpp.
#pragma once

#include <arpa/inet.h>
#include <libpq-fe.h>
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/server/server_process.hpp"

namespace rollres::testing {

inline int free_loopback_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0)
    throw std::runtime_error("cannot find a free loopback port");
  ::close(fd);
  return ntohs(a.sin_port);
}

class PostgresProcess {
 public:
  PostgresProcess() : port_(free_loopback_port()) {
    const char* env = std::getenv("ROLLRES_PG_BINDIR");
    bindir_ = env && *env ? env : "/usr/lib/postgresql/15/bin";
    if (!std::filesystem::exists(bindir_ + "/initdb") || !std::filesystem::exists(bindir_ + "/pg_ctl"))
      throw std::runtime_error("PostgreSQL is not installed: no initdb and pg_ctl in " + bindir_ +
                               " (scripts/install-deps.sh installs Debian's postgresql package; ROLLRES_PG_BINDIR "
                               "names another directory). The PostgreSQL tests cannot run without it.");
    if (::geteuid() == 0) {
      // initdb refuses root: run as the package's `postgres` user, or nobody.
      const passwd* pw = ::getpwnam("postgres");
      if (!pw) pw = ::getpwnam("nobody");
      if (!pw) throw std::runtime_error("running as root and neither 'postgres' nor 'nobody' exists for initdb");
      uid_ = pw->pw_uid;
      gid_ = pw->pw_gid;
      std::filesystem::permissions(dir_.path(), std::filesystem::perms::owner_all);
      if (::chown(dir_.path().c_str(), uid_, gid_) != 0) throw std::runtime_error("cannot chown " + dir_.path());
    }
    run({bindir_ + "/initdb", "-D", data(), "-A", "trust", "-U", "rollres", "--no-sync", "-E", "UTF8",
         "--locale=C"});
    start();
  }
  ~PostgresProcess() {
    if (running_) {
      try {
        run({bindir_ + "/pg_ctl", "-D", data(), "-m", "immediate", "-w", "stop"}, false);
      } catch (...) {
      }
    }
  }
  PostgresProcess(const PostgresProcess&) = delete;
  PostgresProcess& operator=(const PostgresProcess&) = delete;

  // Starts the server (again, on the same port and data) and waits until it accepts connections.
  void start() {
    run({bindir_ + "/pg_ctl", "-D", data(), "-l", dir_ / "postgres.log", "-w", "-t", "60", "-o",
         "-p " + std::to_string(port_) + " -k " + dir_.path() +
             " -c listen_addresses=127.0.0.1 -c fsync=off -c synchronous_commit=off -c full_page_writes=off "
             "-c max_connections=200",
         "start"});
    running_ = true;
  }
  // A fast shutdown: clients are disconnected, the data stays.
  void stop() {
    run({bindir_ + "/pg_ctl", "-D", data(), "-m", "fast", "-w", "stop"});
    running_ = false;
  }

  int port() const { return port_; }
  std::string uri(const std::string& database) const {
    return "postgresql://rollres@127.0.0.1:" + std::to_string(port_) + "/" + database;
  }
  // A new, empty database for one test; returns its URI.
  std::string fresh_database() {
    static std::atomic<int> counter{0};
    const std::string name = "t" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
    sql("postgres", "CREATE DATABASE " + name);
    return uri(name);
  }
  // Runs SQL on `database`; returns the first column of every row. Throws with the message.
  std::vector<std::string> sql(const std::string& database, const std::string& text) const {
    PGconn* c = PQconnectdb(uri(database).c_str());
    if (PQstatus(c) != CONNECTION_OK) {
      const std::string why = PQerrorMessage(c);
      PQfinish(c);
      throw std::runtime_error("cannot connect to the test PostgreSQL: " + why);
    }
    PGresult* r = PQexec(c, text.c_str());
    const ExecStatusType st = PQresultStatus(r);
    std::vector<std::string> out;
    if (st == PGRES_TUPLES_OK)
      for (int i = 0; i < PQntuples(r); ++i) out.push_back(PQgetvalue(r, i, 0));
    const std::string why = PQresultErrorMessage(r);
    PQclear(r);
    PQfinish(c);
    if (st != PGRES_TUPLES_OK && st != PGRES_COMMAND_OK) throw std::runtime_error("SQL failed: " + why + text);
    return out;
  }
  // The database name of a URI made by uri().
  static std::string database_of(const std::string& uri) { return uri.substr(uri.rfind('/') + 1); }

 private:
  std::string data() const { return dir_ / "data"; }

  // Runs a PostgreSQL program as the unprivileged user; throws with its output on failure.
  void run(const std::vector<std::string>& args, bool check = true) const {
    const std::string log = dir_ / "tool.log";
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (uid_ != 0) {
        if (::setgid(gid_) != 0 || ::setuid(uid_) != 0) std::_Exit(126);
      }
      if (FILE* f = std::freopen(log.c_str(), "a", stdout)) (void)f;
      ::dup2(::fileno(stdout), 2);
      std::vector<char*> argv;
      std::vector<std::string> copy = args;
      for (auto& a : copy) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      std::_Exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (check && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
      throw std::runtime_error(args[0] + " failed (status " + std::to_string(status) + "): " + read_text(log) +
                               read_text(dir_ / "postgres.log"));
  }

  TempDir dir_;
  std::string bindir_;
  int port_;
  uid_t uid_ = 0;
  gid_t gid_ = 0;
  bool running_ = false;
};

// One PostgreSQL per test program, started on first use and stopped at exit.
inline PostgresProcess& shared_postgres() {
  static std::unique_ptr<PostgresProcess> pg = std::make_unique<PostgresProcess>();
  return *pg;
}

}  // namespace rollres::testing
