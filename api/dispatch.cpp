#include "api/dispatch.hpp"

#include <cmath>
#include <optional>

#include "api/analysis.hpp"
#include "api/examples_data.hpp"
#include "api/facade_values.hpp"
#include "api/json_reader.hpp"
#include "api/render_raster.hpp"
#include "api/sha256.hpp"
#include "api/units_us.hpp"

namespace rollres::api {

std::string version() { return ROLLRES_VERSION; }

namespace {

const Analysis& require(std::string_view name) {
  const Analysis* a = find(name);
  if (!a) throw ApiError(ErrorCode::not_found, "no analysis named '" + std::string(name) + "'");
  return *a;
}

Reply error_reply(const ApiError& e) { return {e.status(), "application/problem+json", problem_json(e)}; }

// The pointer of the first non-finite number in a result, or nullopt. Results nest a few
// levels; the walk is bounded by the depth they have.
std::optional<std::string> first_non_finite(const json& j, const std::string& at = "") {
  if (j.is_number_float()) {
    if (!std::isfinite(j.get<double>())) return at.empty() ? std::string("/") : at;
    return std::nullopt;
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (auto p = first_non_finite(*it, at + "/" + escape_pointer(it.key()))) return p;
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      if (auto p = first_non_finite(j[i], at + "/" + std::to_string(i))) return p;
  }
  return std::nullopt;
}

// The one rule for results (docs/service.md): a result with a non-finite number is never
// "ok" under any analysis's status. Its status becomes "non_finite" with a sentence naming
// the first such number; JSON shows those numbers as null.
void refuse_non_finite(json& result, json& warnings) {
  const auto where = first_non_finite(result);
  if (!where) return;
  const std::string sentence =
      "the computation gave a non-finite number at " + *where +
      " (shown as null): an input is outside what the model can represent; check the magnitudes of lengths, "
      "masses and stiffnesses";
  if (result.contains("status")) result["status_computed"] = result["status"];
  result["status"] = "non_finite";
  result["message"] = sentence;
  if (warnings.is_null()) warnings = json::array();
  if (warnings.is_array()) warnings.push_back(sentence);
}

// The canonical request as the analysis reads it: options.units, which only the output
// conversion uses, removed.
json analysis_request(const std::string& canonical) {
  json r = json::parse(canonical);
  if (r.contains("options") && r["options"].is_object()) r["options"].erase("units");
  return r;
}

Units units_of(const json& options) {
  return options.is_object() && options.value("units", std::string("si")) == "us" ? Units::us : Units::si;
}

}  // namespace

Plan plan(std::string_view analysis, std::string_view body) {
  const Analysis& a = require(analysis);
  json request = parse_request(body);
  const units::Boundary boundary = units::case_to_si(request);  // once, at the boundary
  json normalized;
  try {
    normalized = a.normalize(request);
  } catch (const ApiError& e) {
    throw boundary.as_spelled(e);
  }
  if (boundary.output == units::System::us) normalized["options"]["units"] = "us";
  Plan p;
  p.analysis = a.info().name;
  p.canonical_request = normalized.dump();
  p.request_sha256 = sha256_hex(p.canonical_request);
  p.shards = a.shard_count(normalized);
  p.work_unit = a.info().work_unit;
  if (!p.work_unit.empty()) p.work_total = a.work_total(normalized);
  return p;
}

json shard_value(const Plan& p, std::size_t index, const RunContext& ctx) {
  const Analysis& a = require(p.analysis);
  if (index >= p.shards) throw std::out_of_range("shard index past the plan");
  json shard = a.run_shard(analysis_request(p.canonical_request), index, ctx);
  if (shard.is_object()) {  // before the text form, which writes a non-finite number as null
    json warnings = shard.contains("warnings") ? shard["warnings"] : json();
    refuse_non_finite(shard, warnings);
    if (!warnings.is_null()) shard["warnings"] = std::move(warnings);
  }
  return shard;
}

std::string run_shard(const Plan& p, std::size_t index, const RunContext& ctx) { return shard_value(p, index, ctx).dump(); }

Reply render(std::string_view analysis, const std::string& result_json, Format format) {
  try {
    const Analysis& a = require(analysis);
    if (format == Format::json) return {200, "application/json", result_json};
    const json result = json::parse(result_json);
    if (format == Format::csv) return {200, "text/csv; charset=utf-8", a.csv(result)};
    if (format == Format::png) return {200, "image/png", raster::png_from_svg(a.svg(result))};
    if (format == Format::pdf) return {200, "application/pdf", raster::pdf_from_svg(a.svg(result))};
    return {200, "image/svg+xml", a.svg(result)};
  } catch (const ApiError& e) {
    return error_reply(e);
  }
}

bool csv_from_shards(std::string_view analysis) { return require(analysis).csv_from_shards(); }

namespace {

// A writer's lines in US units (units::CsvToUs): its header renamed, its rows converted.
class UsShardCsv final : public ShardCsv {
 public:
  explicit UsShardCsv(std::unique_ptr<ShardCsv> si) : si_(std::move(si)) {}
  std::string header() override { return to_us_.lines(si_->header()); }
  std::string rows(const std::string& shard_result) override { return to_us_.lines(si_->rows(shard_result)); }

 private:
  std::unique_ptr<ShardCsv> si_;
  units::CsvToUs to_us_;
};

}  // namespace

std::unique_ptr<ShardCsv> shards_csv_writer(const Plan& p, Units to) {
  std::unique_ptr<ShardCsv> si = require(p.analysis).shard_csv(analysis_request(p.canonical_request));
  if (to == Units::si) return si;
  return std::make_unique<UsShardCsv>(std::move(si));
}

Reply shards_csv(const Plan& p, const std::vector<std::string>& shard_results) {
  try {
    const std::unique_ptr<ShardCsv> w = shards_csv_writer(p, Units::si);
    std::string csv = w->header();
    for (const std::string& text : shard_results)
      if (!text.empty()) csv += w->rows(text);
    return {200, "text/csv; charset=utf-8", std::move(csv)};
  } catch (const ApiError& e) {
    return error_reply(e);
  }
}

json combined_value(const Plan& p, std::vector<json> shards, bool partial, bool embed_plots) {
  const Analysis& a = require(p.analysis);
  const json normalized = json::parse(p.canonical_request);
  json result = a.combine(analysis_request(p.canonical_request), std::move(shards), partial);
  json warnings = json::array();
  if (result.contains("warnings")) {
    warnings = std::move(result["warnings"]);
    result.erase("warnings");
  }
  if (result.is_object()) refuse_non_finite(result, warnings);
  result["provenance"] = {
      {"service", "rollres"},
      {"service_version", version()},
      {"analysis", p.analysis},
      {"case_name", normalized.value("/vehicle/name"_json_pointer, normalized.value("name", std::string()))},
      {"request_sha256", p.request_sha256},
      {"model_variant", normalized.value("/options/aero_model"_json_pointer, std::string("linear"))},
      {"options", normalized.value("options", json::object())},
      {"warnings", warnings},
      {"partial", partial},
  };
  // options.plots: the SVG plots embedded in the JSON result (docs/service.md: "or a `plots` member").
  if (embed_plots && normalized.value("/options/plots"_json_pointer, false)) {
    try {
      result["plots"] = {{"svg", a.svg(result)}};
    } catch (const ApiError& e) {
      result["provenance"]["warnings"].push_back("plots: " + e.detail());
    }
  }
  return result;
}

Reply combine(const Plan& p, const std::vector<std::string>& shard_results, Format format, bool partial) {
  if (format == Format::csv && require(p.analysis).csv_from_shards()) return shards_csv(p, shard_results);
  std::vector<json> shards;
  shards.reserve(shard_results.size());
  for (const auto& s : shard_results) shards.push_back(s.empty() ? json() : json::parse(s));
  return render(p.analysis, combined_value(p, std::move(shards), partial, format == Format::json).dump(), format);
}

Reply run(std::string_view analysis, std::string_view body, Format format, const RunContext& ctx,
          std::optional<Units> units) {
  try {
    const Plan p = plan(analysis, body);
    std::vector<std::string> results(p.shards);
    bool partial = false;
    for (std::size_t i = 0; i < p.shards; ++i) {
      if (ctx.cancel && ctx.cancel->load()) {
        partial = true;
        break;
      }
      results[i] = run_shard(p, i, ctx);
      if (ctx.progress) ctx.progress(i + 1, p.shards);
    }
    return in_units(combine(p, results, format, partial), units.value_or(result_units(p)));
  } catch (const ApiError& e) {
    return error_reply(e);
  } catch (const std::exception& e) {
    // A bug: the detail is for the caller's log (the server shows its client only a request id).
    return error_reply(ApiError(ErrorCode::internal, std::string(analysis) + ": " + e.what()));
  }
}

std::optional<Units> parse_accept_units(std::string_view value) {
  std::string v(value);
  v.erase(0, v.find_first_not_of(" \t"));
  v.erase(v.find_last_not_of(" \t") + 1);
  if (v.empty()) return std::nullopt;
  const std::optional<units::System> s = units::parse(v);
  if (!s) throw ApiError(ErrorCode::not_acceptable, "Accept-Units must be si or us, not '" + v.substr(0, 40) + "'");
  return *s == units::System::us ? Units::us : Units::si;
}

Units result_units(const Plan& plan) { return units_of(json::parse(plan.canonical_request).value("options", json())); }

Units result_units(std::string_view result_json) {
  const json r = json::parse(result_json, nullptr, false);
  if (!r.is_object()) return Units::si;
  return units_of(r.value("/provenance/options"_json_pointer, json()));
}

Reply in_units(Reply reply, Units to) {
  if (to == Units::si || reply.status != 200) return reply;
  if (reply.content_type.rfind("application/json", 0) == 0) {
    json r = json::parse(reply.body);
    if (const Analysis* a = find(r.value("/provenance/analysis"_json_pointer, std::string()))) a->values_to_us(r);
    units::result_to_us(r);
    if (r.contains("provenance") && r["provenance"].is_object()) r["provenance"]["units"] = "us";
    reply.body = r.dump();
  } else if (reply.content_type.rfind("text/csv", 0) == 0) {
    reply.body = units::csv_to_us(reply.body);
  }
  return reply;
}

std::vector<std::string> example_names() {
  std::vector<std::string> out;
  for (const auto& e : embedded_examples()) out.emplace_back(e.name);
  return out;
}

std::string example(std::string_view name) {
  for (const auto& e : embedded_examples())
    if (e.name == name) return std::string(e.text);
  throw ApiError(ErrorCode::not_found, "no example named '" + std::string(name) + "'");
}

}  // namespace rollres::api
