#include "server/auth.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>

#include "api/sha256.hpp"

namespace rollres::server {
namespace {

// RFC 6750 section 2.1: b64token = 1*( ALPHA / DIGIT / "-" / "." / "_" / "~" / "+" / "/" ) *"="
bool is_b64token(const std::string& t) {
  const std::size_t body = t.find_last_not_of('=');
  if (body == std::string::npos) return false;
  return std::all_of(t.begin(), t.begin() + static_cast<long>(body) + 1, [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string("-._~+/").find(c) != std::string::npos;
  });
}

// Equal-length hex digests compared without an early exit.
bool same_digest(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) diff = static_cast<unsigned char>(diff | (a[i] ^ b[i]));
  return diff == 0;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

TokenSet TokenSet::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the token file '" + path + "' (--auth-token-file)");
  TokenSet set;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string token = trim(line);
    if (token.empty() || token[0] == '#') continue;
    if (!is_b64token(token))
      throw std::runtime_error("the token file '" + path + "', line " + std::to_string(number) +
                               ", holds a token with characters a bearer token cannot have (RFC 6750 b64token)");
    set.digests_.push_back(api::sha256_hex(token));
  }
  if (set.digests_.empty())
    throw std::runtime_error("the token file '" + path + "' holds no token (--auth-token-file): nobody could call the API");
  return set;
}

bool TokenSet::accepts(const std::string& authorization) const {
  // "Bearer" is case-insensitive (RFC 9110 section 11.1), then one space and the token.
  constexpr std::size_t kScheme = 7;
  std::string scheme = authorization.substr(0, kScheme);
  for (char& c : scheme) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::string given = scheme == "bearer " ? trim(authorization.substr(kScheme)) : std::string();
  const std::string digest = api::sha256_hex(given);
  bool found = false;
  for (const std::string& d : digests_) found |= same_digest(d, digest);  // every token, always
  return found && !given.empty();
}

bool needs_token(const std::string& path) { return path.rfind("/v1/", 0) == 0 || path == "/v1" || path == "/metrics"; }

}  // namespace rollres::server
