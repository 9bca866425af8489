#include "server/cli_health.hpp"

#include <httplib.h>

#include <cstdlib>
#include <iostream>

namespace rollres::server {

std::string default_health_url() {
  const char* port = std::getenv("ROLLRES_PORT");
  return std::string("http://127.0.0.1:") + (port && *port ? port : "8080") + "/livez";
}

int run_health(const std::string& url, int timeout_s) {
  const std::size_t scheme = url.find("://");
  const std::size_t path_at = url.find('/', scheme == std::string::npos ? 0 : scheme + 3);
  const std::string origin = url.substr(0, path_at), path = path_at == std::string::npos ? "/livez" : url.substr(path_at);
  httplib::Client cli(origin);
  cli.set_connection_timeout(timeout_s);
  cli.set_read_timeout(timeout_s);
  const auto r = cli.Get(path);
  if (!r) {
    std::cerr << "rollres health: no answer from " << url << " (" << httplib::to_string(r.error()) << ")\n";
    return 1;
  }
  if (r->status != 200) {
    std::cerr << "rollres health: " << url << " answered " << r->status << "\n";
    return 1;
  }
  std::cout << r->body << (r->body.empty() || r->body.back() != '\n' ? "\n" : "");
  return 0;
}

}  // namespace rollres::server
