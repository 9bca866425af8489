// `rollres health`: asks a running server's /livez (the container's HEALTHCHECK, so the
// runtime image needs no curl). Exit 0 when it answers 200, 1 otherwise.
#pragma once

#include <string>

namespace rollres::server {
// The URL /livez is asked at when none is given: 127.0.0.1 at ROLLRES_PORT (default 8080).
std::string default_health_url();
int run_health(const std::string& url, int timeout_s);
}  // namespace rollres::server
