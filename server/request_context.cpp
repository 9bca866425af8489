#include "server/request_context.hpp"

#include <random>

namespace rollres::server {

RequestContext& this_request() {
  thread_local RequestContext context;
  return context;
}

void begin_request(std::string id) {
  RequestContext& c = this_request();
  c = RequestContext();
  c.id = std::move(id);
  c.start = std::chrono::steady_clock::now();
}

std::string new_request_id() {
  thread_local std::mt19937_64 engine{(static_cast<std::uint64_t>(std::random_device()()) << 32) ^ std::random_device()()};
  static const char* hex = "0123456789abcdef";
  std::string id(32, '0');
  for (int half = 0; half < 2; ++half) {
    const std::uint64_t r = engine();
    for (int k = 0; k < 16; ++k) id[static_cast<std::size_t>(half * 16 + k)] = hex[(r >> (4 * k)) & 0xF];
  }
  return id;
}

bool valid_request_id(const std::string& id) {
  if (id.empty() || id.size() > 128) return false;
  for (char c : id)
    if (c <= 0x20 || c >= 0x7F) return false;
  return true;
}

}  // namespace rollres::server
