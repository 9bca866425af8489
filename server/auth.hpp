// Optional bearer-token authentication (--auth-token-file, ROLLRES_AUTH_TOKEN_FILE): one
// token a line (blank lines and lines starting with '#' are skipped). When it is set,
// /v1/* and /metrics need `Authorization: Bearer <token>`; /livez, /readyz, /openapi.yaml
// and the static /ui page stay open. Tokens are compared through their SHA-256 digests, in
// time that depends on neither the token given nor which token matched. Immutable after
// loading: thread-safe.
#pragma once

#include <string>
#include <vector>

namespace rollres::server {

class TokenSet {
 public:
  TokenSet() = default;  // no tokens: authentication is off
  // Reads the token file. Throws std::runtime_error naming the file (and the line) when it
  // cannot be read, holds no token, or a token is not RFC 6750 b64token characters.
  static TokenSet load(const std::string& path);
  bool enabled() const { return !digests_.empty(); }
  std::size_t size() const { return digests_.size(); }
  // Whether an Authorization header value carries one of the tokens.
  bool accepts(const std::string& authorization) const;

 private:
  std::vector<std::string> digests_;  // SHA-256 of each token, hex
};

// Whether a request to `path` needs a token when authentication is on.
bool needs_token(const std::string& path);

}  // namespace rollres::server
