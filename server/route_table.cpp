#include "server/route_table.hpp"

#include <algorithm>
#include <string_view>

#include "api/dispatch.hpp"

namespace rollres::server {
namespace {

// Path matching without std::regex (GCC 12's <regex> trips -Wmaybe-uninitialized under
// the asan preset).
bool matches_template(const std::string& path, const std::string& tmpl) {
  std::size_t p = 0, t = 0;
  while (p < path.size() && t < tmpl.size()) {
    if (tmpl[t] == '{') {
      const std::size_t close = tmpl.find('}', t);
      const std::size_t seg_end = std::min(path.find('/', p), path.size());
      if (seg_end == p) return false;
      p = seg_end;
      t = close + 1;
    } else if (tmpl[t++] != path[p++]) {
      return false;
    }
  }
  return p == path.size() && t == tmpl.size();
}

}  // namespace

std::string regex_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (std::string_view(".^$|()[]{}*+?\\").find(ch) != std::string_view::npos) out += '\\';
    out += ch;
  }
  return out;
}

const std::vector<RouteDef>& route_table() {
  // Never destroyed: connection threads may still read it while exit() destroys statics.
  static const auto* table = [] {
    auto* t = new std::vector<RouteDef>;
    for (const auto& a : api::analyses()) t->push_back({a.path, {"POST"}});
    t->push_back({"/v1/jobs", {"GET"}});
    t->push_back({"/v1/jobs/{id}", {"GET", "DELETE"}});
    t->push_back({"/v1/jobs/{id}/result", {"GET"}});
    t->push_back({"/v1/examples", {"GET"}});
    t->push_back({"/v1/examples/{name}", {"GET"}});
    t->push_back({"/v1/import/openrocket", {"POST"}});
    for (const char* p : {"/livez", "/readyz", "/metrics", "/openapi.yaml", "/ui"}) t->push_back({p, {"GET"}});
    return t;
  }();
  return *table;
}

const RouteDef* match_route(const std::string& path) {
  for (const auto& r : route_table())
    if (matches_template(path, r.label)) return &r;
  return nullptr;
}

std::string route_label(const std::string& path) {
  const RouteDef* r = match_route(path);
  return r ? r->label : "unmatched";
}

bool route_takes(const RouteDef& r, const std::string& method) {
  const std::string m = method == "HEAD" ? "GET" : method;
  return std::find(r.methods.begin(), r.methods.end(), m) != r.methods.end();
}

}  // namespace rollres::server
