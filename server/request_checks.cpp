#include "server/request_checks.hpp"

#include <algorithm>

#include "api/errors.hpp"
#include "api/utf8.hpp"

namespace rollres::server {

using api::ApiError;
using api::ErrorCode;

void check_path(const std::string& path) {
  if (const auto bad = api::first_invalid_utf8(path))
    throw ApiError(ErrorCode::bad_request,
                   "the path is not valid UTF-8 (byte " + std::to_string(*bad) + " once percent-decoded)",
                   {{"path", "is not valid UTF-8", "parameter"}});
  if (std::any_of(path.begin(), path.end(), [](char c) { return (c >= 0 && c < 0x20) || c == 0x7F; }))
    throw ApiError(ErrorCode::bad_request, "the path holds a control character once percent-decoded",
                   {{"path", "holds a control character", "parameter"}});
}

void check_idempotency_key(const std::string& key) {
  if (key.size() > kMaxIdempotencyKey)
    throw ApiError(ErrorCode::bad_request,
                   "the Idempotency-Key header has " + std::to_string(key.size()) + " characters; the limit is " +
                       std::to_string(kMaxIdempotencyKey),
                   {{"Idempotency-Key", "is longer than 200 characters", "header"}});
  if (!std::all_of(key.begin(), key.end(), [](char c) { return c > 0x20 && c < 0x7F; }))
    throw ApiError(ErrorCode::bad_request,
                   "the Idempotency-Key header must be visible ASCII characters (no spaces or control characters)",
                   {{"Idempotency-Key", "must be visible ASCII", "header"}});
}

bool is_job_id(const std::string& id) {
  return id.size() == 32 && std::all_of(id.begin(), id.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

std::optional<api::Units> accept_units(const std::string& value) {
  try {
    return api::parse_accept_units(value);
  } catch (const api::ApiError&) {
    throw api::ApiError(api::ErrorCode::not_acceptable,
                        "Accept-Units is '" + api::printable(value.substr(0, 40)) + "'; it must be si or us",
                        {{"Accept-Units", "must be si or us", "header"}});
  }
}

}  // namespace rollres::server
