// The one error catalog: a named code maps to an HTTP status and a title, and every error
// leaves the service as RFC 9457 application/problem+json.
#pragma once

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
};

struct ErrorInfo {
  int status;
  const char* slug;   // the problem type is https://rollres.dev/problems/<slug>
  const char* title;
};
const ErrorInfo& info(ErrorCode code);

// One offending field: a JSON Pointer into the request and a sentence.
struct FieldError {
  std::string pointer;
  std::string detail;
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

// problem+json text for an error.
std::string problem_json(const ApiError& e);
std::string problem_json(ErrorCode code, const std::string& detail);

}  // namespace rollres::api
