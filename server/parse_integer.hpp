// The whole of `text` as a decimal integer within [lo, hi], or nothing (empty, trailing
// characters, out of range). Shared by the command-line flags and the query parameters.
#pragma once

#include <optional>
#include <string>

namespace rollres::server {

inline std::optional<long> parse_integer(const std::string& text, long lo, long hi) {
  std::size_t used = 0;
  long x = 0;
  try {
    x = std::stol(text, &used);
  } catch (...) {
    return std::nullopt;
  }
  if (text.empty() || used != text.size() || x < lo || x > hi) return std::nullopt;
  return x;
}

}  // namespace rollres::server
