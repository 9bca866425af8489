// libFuzzer target for the server's own parsers: the Accept, Content-Type and Prefer
// headers, the integer query parameters and the command-line flags. Each must return (an
// answer within its stated range) or, for the flags, throw std::invalid_argument with a
// sentence; anything else is a bug.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "server/config.hpp"
#include "server/http_negotiation.hpp"
#include "server/parse_integer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)rollres::server::negotiate(text);
  (void)rollres::server::json_content_type(text);
  (void)rollres::server::prefers_async(text);
  if (const auto x = rollres::server::parse_integer(text, -1000, 1000); x && (*x < -1000 || *x > 1000)) std::abort();
  // The flags: one argument per line (a last line without its newline counts, an empty one not).
  std::vector<std::string> args;
  for (std::size_t from = 0; from < text.size();) {
    const std::size_t at = std::min(text.find('\n', from), text.size());
    if (at < text.size() || at > from) args.push_back(text.substr(from, at - from));
    from = at + 1;
  }
  try {
    (void)rollres::server::parse_config(args);
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).empty()) std::abort();  // a refusal says why
  }
  return 0;
}
