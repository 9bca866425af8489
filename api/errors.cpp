#include "api/errors.hpp"

#include <nlohmann/json.hpp>

namespace rollres::api {

const ErrorInfo& info(ErrorCode code) {
  static const ErrorInfo kCatalog[] = {
      {400, "malformed-json", "The request body is not valid JSON"},
      {422, "invalid-case", "The request is valid JSON but not a valid case"},
      {422, "idempotency-conflict", "The Idempotency-Key was used with a different request"},
      {413, "payload-too-large", "The request is larger than the service accepts"},
      {404, "not-found", "No such resource"},
      {405, "method-not-allowed", "The resource does not support this method"},
      {406, "not-acceptable", "No representation matches the Accept header"},
      {415, "unsupported-media-type", "The request body's media type is not accepted here"},
      {429, "queue-full", "The job queue is full; retry later"},
      {503, "not-ready", "The service is not ready"},
      {409, "job-not-finished", "The job has no result yet"},
      {500, "internal", "Internal error"},
      {503, "time-limit", "The computation ran past its wall-clock limit"},
      {422, "invalid-upload", "An uploaded file cannot be read as a design or a motor"},
      {500, "stored-result-damaged", "The stored result is damaged"},
      {400, "bad-request", "The HTTP request is not valid"},
      {408, "request-timeout", "The request did not arrive in time"},
      {411, "length-required", "The request body needs a length"},
      {414, "uri-too-long", "The request target is longer than the service accepts"},
      {431, "headers-too-large", "The request headers are larger than the service accepts"},
      {503, "busy", "The service is at its capacity; retry shortly"},
      {401, "unauthorized", "A valid bearer token is required"},
  };
  return kCatalog[static_cast<int>(code)];
}

std::string problem_json(const ApiError& e, const std::string& request_id) {
  // Rendering never throws: a detail or pointer with invalid UTF-8 (which no reader should
  // let through) is written with U+FFFD rather than failing the reply that reports it.
  try {
    const ErrorInfo& i = info(e.code());
    nlohmann::json j = {{"type", std::string("https://rollres.dev/problems/") + i.slug},
                        {"title", i.title},
                        {"status", i.status},
                        {"detail", e.detail()}};
    if (!e.errors().empty()) {
      auto& arr = j["errors"] = nlohmann::json::array();
      for (const auto& f : e.errors()) arr.push_back({{f.member, f.pointer}, {"detail", f.detail}});
    }
    if (!request_id.empty()) j["request_id"] = request_id;
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  } catch (...) {
    return R"({"type":"https://rollres.dev/problems/internal","title":"Internal error","status":500,"detail":"the error could not be rendered"})";
  }
}

std::string internal_problem_json(const std::string& request_id) {
  return problem_json(ApiError(ErrorCode::internal, "the service failed to answer this request; the server log explains it under request id " + request_id), request_id);
}

std::string problem_json(ErrorCode code, const std::string& detail) { return problem_json(ApiError(code, detail)); }

}  // namespace rollres::api
