// The checks on what a request names outside its body: the path, the headers the routes
// read, and the ids in the path. Each throws ApiError(bad_request) naming the header or
// parameter, so that nothing that is not valid text reaches a reply, a log or the store.
// Pure; the fuzz target drives them through the whole request path.
#pragma once

#include <optional>
#include <string>

#include "api/dispatch.hpp"

namespace rollres::server {

inline constexpr std::size_t kMaxIdempotencyKey = 200;

// The decoded path: valid UTF-8 without control characters.
void check_path(const std::string& path);
// Idempotency-Key: 1 to 200 visible ASCII characters (empty: none given).
void check_idempotency_key(const std::string& key);
// A job id in a path is 32 lowercase hex digits; anything else names no job (a 404 that
// need not ask the store).
bool is_job_id(const std::string& id);
// Accept-Units: si or us (any case), nullopt when absent; else ApiError(not_acceptable)
// naming the header.
std::optional<api::Units> accept_units(const std::string& value);

}  // namespace rollres::server
