// Internal to api/: what every analysis implements. Each analysis lives in its own
// analysis_<name>.cpp and is listed once in registry.cpp.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/dispatch.hpp"
#include "api/errors.hpp"

namespace rollres::api {

using json = nlohmann::json;

class Analysis {
 public:
  virtual ~Analysis() = default;
  virtual AnalysisInfo info() const = 0;
  // Parses and validates the request, and returns it with every default filled in (the
  // canonical request, echoed in provenance). Throws ApiError with every offending field.
  virtual json normalize(const json& request) const = 0;
  virtual std::size_t shard_count(const json& /*normalized*/) const { return 1; }
  // The whole job's work in AnalysisInfo::work_unit, when known before it runs.
  virtual std::optional<long> work_total(const json& /*normalized*/) const { return std::nullopt; }
  virtual json run_shard(const json& normalized, std::size_t index, const RunContext& ctx) const = 0;
  // Assembles the shard results (null entries for shards not done) into the result.
  virtual json combine(const json& /*normalized*/, std::vector<json> shards, bool /*partial*/) const {
    return shards.empty() ? json::object() : std::move(shards.front());
  }
  // Optional renderings of a combined result; throw ApiError(not_acceptable) when absent.
  virtual std::string csv(const json& result) const;
  // True when the CSV is made from the shard results rather than from the combined result
  // (whose size then need not grow with the rows): the job store keeps the shards of such a
  // job after it finishes, and shard_csv() writes it (in SI) a shard at a time.
  virtual bool csv_from_shards() const { return false; }
  virtual std::unique_ptr<ShardCsv> shard_csv(const json& /*normalized*/) const {
    throw ApiError(ErrorCode::not_acceptable, info().name + " makes no CSV from its shards");
  }
  virtual std::string svg(const json& result) const;
  // A combined result asked for in US units: the fields whose unit is not in their name (an
  // envelope's design axis), converted here; units::result_to_us renames and converts the
  // fields whose name carries their unit afterwards.
  virtual void values_to_us(json& /*result*/) const {}
};

// The canonical request of normalize(): the request with its `options` replaced by the
// options used, every default filled in.
inline json canonical_request(const json& request, json options_used) {
  json out = request;
  out["options"] = std::move(options_used);
  return out;
}

// registry.cpp: every analysis, in the order of openapi.yaml.
const std::vector<std::unique_ptr<Analysis>>& registry();
const Analysis* find(std::string_view name_or_path);

}  // namespace rollres::api
