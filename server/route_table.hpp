// The served routes as templates: their labels for /metrics and the access log, which
// methods each takes (404 versus 405), and httplib's regex text for them.
#pragma once

#include <string>
#include <vector>

namespace rollres::server {

struct RouteDef {
  std::string label;  // a template: "{...}" segments match any one non-empty segment
  std::vector<std::string> methods;
};

const std::vector<RouteDef>& route_table();
// The route whose template matches `path` (no query), or nullptr.
const RouteDef* match_route(const std::string& path);
// match_route's label, or "unmatched".
std::string route_label(const std::string& path);
bool route_takes(const RouteDef& r, const std::string& method);  // HEAD counts as GET
// `s` as a regex that matches exactly it (httplib takes patterns as regex text).
std::string regex_escape(const std::string& s);

}  // namespace rollres::server
