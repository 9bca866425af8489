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
  };
  return kCatalog[static_cast<int>(code)];
}

std::string problem_json(const ApiError& e) {
  const ErrorInfo& i = info(e.code());
  nlohmann::json j = {{"type", std::string("https://rollres.dev/problems/") + i.slug},
                      {"title", i.title},
                      {"status", i.status},
                      {"detail", e.detail()}};
  if (!e.errors().empty()) {
    auto& arr = j["errors"] = nlohmann::json::array();
    for (const auto& f : e.errors()) arr.push_back({{"pointer", f.pointer}, {"detail", f.detail}});
  }
  return j.dump();
}

std::string problem_json(ErrorCode code, const std::string& detail) { return problem_json(ApiError(code, detail)); }

}  // namespace rollres::api
