// The one error catalog: a named code maps to an HTTP status and a title, and every error
// leaves the service as RFC 9457 application/problem+json.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rollres::api {

enum class ErrorCode {
  malformed_json,     // 400
  invalid_case,       // 422
  idempotency_conflict,  // 422: the same Idempotency-Key with another body
  payload_too_large,  // 413
  not_found,          // 404
  method_not_allowed, // 405
  not_acceptable,     // 406: no representation for the Accept header
  unsupported_media,  // 415
  queue_full,         // 429
  not_ready,          // 503
  job_not_finished,   // 409: a job's result asked for before it has one
  internal,           // 500: a bug
  time_limit,         // 503: a request or job ran past its wall-clock limit
  invalid_upload,     // 422: an uploaded file (a design, a motor) cannot be read
  store_damaged,      // 500: a stored result failed its check on read
  bad_request,        // 400: the HTTP request itself (head, header, path, parameter)
  request_timeout,    // 408: the head or the body did not arrive in time
  length_required,    // 411: a body without Content-Length or chunked framing
  uri_too_long,       // 414
  headers_too_large,  // 431: the head, or its field count, over the limit
  busy,               // 503: past the connection limit, or every sync slot taken
  unauthorized,       // 401: no valid bearer token (--auth-token-file)
};

struct ErrorInfo {
  int status;
  const char* slug;   // the problem type is https://rollres.dev/problems/<slug>
  const char* title;
};
const ErrorInfo& info(ErrorCode code);

// A number outside its bounds, as read (SI), kept beside its sentence so that the boundary
// can restate both in the units the client wrote (api/units_us.cpp, Boundary::as_spelled).
struct OutOfBounds {
  double value = 0;
  double limit = 0;
  const char* relation = "<=";  // the broken rule: value `relation` limit
  const char* rule = nullptr;   // why (api/physical_limits.hpp), a sentence without numbers
};

// One offending field: a JSON Pointer into the request body and a sentence. Errors outside
// the body name their place by another member: "header" (a header's name) or "parameter"
// (a query or path parameter), in `pointer`.
struct FieldError {
  std::string pointer;
  std::string detail;
  const char* member = "pointer";  // "pointer", "header" or "parameter"
  std::optional<OutOfBounds> bounds = std::nullopt;  // set when the detail states one
};

class ApiError : public std::runtime_error {
 public:
  ApiError(ErrorCode code, std::string detail, std::vector<FieldError> errors = {})
      : std::runtime_error(detail), code_(code), detail_(std::move(detail)), errors_(std::move(errors)) {}
  ErrorCode code() const { return code_; }
  int status() const { return info(code_).status; }
  const std::string& detail() const { return detail_; }
  const std::vector<FieldError>& errors() const { return errors_; }

 private:
  ErrorCode code_;
  std::string detail_;
  std::vector<FieldError> errors_;
};

// problem+json text for an error; with a request id, a "request_id" member. Never throws.
std::string problem_json(const ApiError& e, const std::string& request_id = "");
// The generic 500 a client sees for an internal error: no internal message, only the
// request id under which the server log holds the detail.
std::string internal_problem_json(const std::string& request_id);
std::string problem_json(ErrorCode code, const std::string& detail);

}  // namespace rollres::api
