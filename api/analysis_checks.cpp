// POST /v1/checks: a design check. The request is a case (vehicle, asymmetries, trajectory,
// common options) plus `criteria` and optional per-analysis members under `analyses`.
// One shard per analysis the criteria need; each shard runs that analysis through the
// facade (plan, then shard_value and combined_value: run_shard and combine without the JSON
// text between them), as the server would; combine() evaluates
// every criterion against its analysis's result (api/checks_criteria.cpp).
#include <algorithm>
#include <set>
#include <sstream>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/checks.hpp"
#include "api/facade_values.hpp"
#include "api/json_case.hpp"
#include "api/json_envelope.hpp"
#include "api/json_flex_options.hpp"
#include "api/units_us.hpp"

namespace rollres::api {
namespace {

constexpr std::size_t kMaxCriteria = 100;

// Reads one criterion with its defaults filled in.
json read_criterion(Reader& r) {
  json c = json::object();
  const std::string kind =
      r.string("kind", "", {"max_alpha_t", "no_lock_in", "cg_tolerance_margin", "flex_cg_tolerance_margin",
                            "fin_divergence_margin", "max_lock_in_probability", "envelope_margin"});
  if (!r.has("kind")) r.errors().add(r.child("kind"), "is required");
  const std::optional<std::string> name = r.optional_string("name", 200);
  c["kind"] = kind;
  std::ostringstream label;
  if (kind == "max_alpha_t") {
    const double limit = r.number("max_alpha_t_deg", Range::above_to(0.0, 90.0));
    const std::optional<double> from = r.optional_number("from_s");
    const std::optional<double> to = r.optional_number("to_s");
    if (from && to && !(*to > *from)) r.errors().add(r.child("to_s"), "must be greater than from_s");
    c["max_alpha_t_deg"] = limit;
    c["from_s"] = from ? json(*from) : json();
    c["to_s"] = to ? json(*to) : json();
    label << "peak alpha_T <= " << limit << " deg";
    if (from || to) {
      label << " for t in [";
      if (from) label << *from; else label << "start";
      label << ", ";
      if (to) label << *to; else label << "end";
      label << "] s";
    }
  } else if (kind == "no_lock_in") {
    label << "no roll lock-in";
  } else if (kind == "cg_tolerance_margin") {
    const double expected = r.number("expected_cg_offset_m", Range::positive());
    const double factor = r.number("min_margin_factor", 1.0, Range::closed(1.0, 1e6));
    c["expected_cg_offset_m"] = expected;
    c["min_margin_factor"] = factor;
    label << "c.g. tolerance >= " << factor << " x expected offset " << expected << " m";
  } else if (kind == "flex_cg_tolerance_margin") {
    const double expected = r.number("expected_cg_offset_m", Range::positive());
    const double factor = r.number("min_margin_factor", 1.0, Range::closed(1.0, 1e6));
    c["expected_cg_offset_m"] = expected;
    c["min_margin_factor"] = factor;
    c["pass"] = r.has("pass") ? json(r.integer("pass", 1, 0, kMaxFlexPasses)) : json();
    label << "flexible-vehicle c.g. tolerance";
    if (c["pass"].is_number()) label << " (pass " << c["pass"].get<long>() << ")";
    label << " >= " << factor << " x expected offset " << expected << " m";
  } else if (kind == "max_lock_in_probability") {
    const double max_p = r.number("max_probability", Range::closed(0.0, 1.0));
    const double confidence = r.number("confidence", 0.95, {core::Bound{0.5, 1.0, false, true}});
    c["max_probability"] = max_p;
    c["confidence"] = confidence;
    label << "lock-in probability <= " << max_p << " at " << confidence * 100 << "% confidence (Monte Carlo)";
  } else if (kind == "fin_divergence_margin") {
    const double margin = r.number("min_margin", 0.5, Range::closed(0.0, 1e6));
    c["min_margin"] = margin;
    label << "fin divergence margin q_div/qbar - 1 >= " << margin;
  } else if (kind == "envelope_margin") {
    // The envelope (design and criterion) is given under analyses/envelope.
    const double fraction = r.number("min_margin_fraction", Range::closed(0.0, 1.0));
    c["min_margin_fraction"] = fraction;
    label << "flown value at least " << 100 * fraction << "% inside the envelope's limit";
  }
  c["name"] = name ? *name : label.str();
  c["analysis"] = kind.empty() ? "" : checks::analysis_for(kind);
  return c;
}

// A flex_cg_tolerance_margin reads /v1/flex's RPM-FLEXCOR iteration in metres: the check's flex
// request iterates (options.iterate; false is an error), with a tolerance in metres (delcg or
// cg_offset), and, when the design sets no max_passes and every such criterion names a pass,
// stops at the latest pass named.
void flex_defaults(json& out, Errors& errors) {
  long latest = -1;
  bool all_named = true, any = false;
  for (const auto& c : out.at("criteria")) {
    if (c.value("kind", std::string()) != "flex_cg_tolerance_margin") continue;
    any = true;
    const auto pass = c.find("pass");
    if (pass != c.end() && pass->is_number()) latest = std::max(latest, pass->get<long>());
    else all_named = false;
  }
  if (!any) return;
  json& options = out["analyses"]["flex"]["options"];
  if (options.is_null()) options = json::object();
  if (!options.is_object()) return;  // "must be an object": the flex normalize says so
  if (options.contains("iterate") && options["iterate"] != true)
    errors.add("/analyses/flex/options/iterate", "must be true: flex_cg_tolerance_margin reads the RPM-FLEXCOR iteration");
  options["iterate"] = true;
  if (options.contains("tolerance") && options["tolerance"] != "auto" && options["tolerance"] != "delcg" && options["tolerance"] != "cg_offset")
    errors.add("/analyses/flex/options/tolerance",
               "must be \"delcg\" or \"cg_offset\" (a tolerance in metres) for flex_cg_tolerance_margin, is " + options["tolerance"].dump());
  if (all_named && !options.contains("max_passes")) options["max_passes"] = std::max(1L, latest);
}

// The analyses the criteria need, in registry order (the shard order).
std::vector<std::string> needed_analyses(const json& normalized) {
  std::set<std::string> want;
  for (const auto& c : normalized.at("criteria")) want.insert(c.at("analysis").get<std::string>());
  std::vector<std::string> out;
  for (const auto& a : analyses())
    if (want.count(a.name)) out.push_back(a.name);
  return out;
}

// The request for one analysis: the case, the common options under the analysis's own,
// and the analysis's extra members from `analyses/<name>`.
json sub_request(const json& design, const std::string& name) {
  json req = json::object();
  for (const char* k : {"vehicle", "asymmetries", "trajectory"})
    if (design.contains(k)) req[k] = design[k];
  json options = design.value("options", json::object());
  if (design.contains("analyses") && design["analyses"].contains(name)) {
    for (const auto& [k, v] : design["analyses"][name].items()) {
      if (k == "options") {
        for (const auto& [ok, ov] : v.items()) options[ok] = ov;
      } else {
        req[k] = v;
      }
    }
  }
  options.erase("plots");  // the check's own option: the analyses it runs need no plots
  req["options"] = options;
  return req;
}

// An error pointer of a sub-request, moved to where the field is in the design.
std::string design_pointer(const std::string& p, const json& design, const std::string& name) {
  const std::string base = "/analyses/" + escape_pointer(name);
  const json* extra = design.contains("analyses") && design["analyses"].contains(name) ? &design["analyses"][name] : nullptr;
  const std::size_t end = p.find('/', 1);
  const std::string first = p.substr(1, end == std::string::npos ? std::string::npos : end - 1);
  if (first == "options" && end != std::string::npos) {
    const std::size_t e2 = p.find('/', end + 1);
    const std::string key = p.substr(end + 1, e2 == std::string::npos ? std::string::npos : e2 - end - 1);
    if (extra && extra->contains("options") && (*extra)["options"].contains(key)) return base + p;
    return p;
  }
  if (extra && extra->contains(first)) return base + p;
  return p;
}

class ChecksAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override {
    return {"checks", "/v1/checks", "design checks: criteria in, pass or fail with figures out", false};
  }

  json normalize(const json& request) const override {
    Errors errors;
    json out = json::object();
    {
      Reader root(request, "", errors);
      const core::Case c = read_case(root);
      json echo = json::object();
      {
        Reader o = root.object("options");
        read_common_options(o, c, echo);
      }
      out["options"] = echo;
      json criteria = json::array();
      if (const json* list = root.array("criteria", true, kMaxCriteria)) {
        if (list->empty()) errors.add("/criteria", "must list at least one criterion");
        for (std::size_t i = 0; i < list->size(); ++i) {
          Reader r((*list)[i], "/criteria/" + std::to_string(i), errors);
          if (r.ok()) criteria.push_back(read_criterion(r));
        }
      }
      out["criteria"] = criteria;
      json extras = json::object();
      if (const json* a = root.raw("analyses")) {
        if (!a->is_object()) {
          errors.add("/analyses", "must be an object");
        } else {
          for (const auto& [k, v] : a->items()) {
            const std::string p = "/analyses/" + escape_pointer(k);
            if (!find(k) || k == "checks") errors.add(p, "is not an analysis a criterion can use");
            else if (!v.is_object()) errors.add(p, "must be an object");
            else if (v.contains("vehicle") || v.contains("asymmetries") || v.contains("trajectory"))
              errors.add(p, "holds the analysis's own members; the case parts are given once, at the top");
            else extras[k] = v;
          }
        }
      }
      for (const char* k : {"vehicle", "asymmetries", "trajectory"})
        if (request.is_object() && request.contains(k)) out[k] = request[k];
      out["analyses"] = extras;
      flex_defaults(out, errors);
    }
    errors.throw_if_any("the design has invalid fields");

    // Each needed analysis validates its own request now, so that a bad design is a 422
    // before anything runs.
    json used = json::object();
    for (const std::string& name : needed_analyses(out)) {
      if (out["analyses"].contains(name)) used[name] = out["analyses"][name];
      try {
        find(name)->normalize(sub_request(out, name));
      } catch (const ApiError& e) {
        if (e.code() != ErrorCode::invalid_case) throw;
        for (const FieldError& f : e.errors())
          errors.add(design_pointer(f.pointer, out, name), f.detail + " (for " + name + ")");
        if (e.errors().empty()) errors.add("/analyses/" + escape_pointer(name), e.detail());
      }
    }
    for (const auto& [k, v] : out["analyses"].items())
      if (!used.contains(k)) errors.add("/analyses/" + escape_pointer(k), "no criterion uses " + k);
    errors.throw_if_any("the design has invalid fields");
    out["analyses"] = used;
    return out;
  }

  std::size_t shard_count(const json& normalized) const override { return needed_analyses(normalized).size(); }

  json run_shard(const json& normalized, std::size_t index, const RunContext& ctx) const override {
    const std::string name = needed_analyses(normalized).at(index);
    json out = {{"analysis", name}};
    try {
      const Plan p = api::plan(name, sub_request(normalized, name).dump());
      std::vector<json> results(p.shards);
      bool partial = false;
      RunContext sub;
      sub.cancel = ctx.cancel;
      sub.integrator_steps = ctx.integrator_steps;
      sub.motion_runs = ctx.motion_runs;
      for (std::size_t i = 0; i < p.shards; ++i) {
        if (ctx.cancel && ctx.cancel->load()) {
          partial = true;
          break;
        }
        results[i] = api::shard_value(p, i, sub);
      }
      out["http_status"] = 200;
      out["result"] = api::combined_value(p, std::move(results), partial, false);
    } catch (const ApiError& e) {
      out["http_status"] = e.status();
      out["problem"] = json::parse(problem_json(e));
    }
    return out;
  }

  json combine(const json& normalized, std::vector<json> shards, bool partial) const override {
    const std::vector<std::string> names = needed_analyses(normalized);
    json summary = json::object();
    for (std::size_t i = 0; i < names.size(); ++i) {
      const json& s = i < shards.size() ? shards[i] : json();
      json a = {{"http_status", s.is_null() ? json() : s.value("http_status", json())}};
      if (s.contains("result")) {
        const json& r = s["result"];
        a["status"] = r.value("status", json());
        a["message"] = r.value("message", json());
        a["request_sha256"] = r.contains("provenance") ? r["provenance"].value("request_sha256", json()) : json();
      } else if (s.contains("problem")) {
        a["status"] = "unavailable";
        a["message"] = s["problem"].value("detail", std::string());
      } else {
        a["status"] = "not_run";
        a["message"] = "the check was cancelled before this analysis ran";
      }
      summary[names[i]] = a;
    }
    json criteria = json::array();
    int passed = 0, failed = 0, unavailable = 0;
    for (const json& c : normalized.at("criteria")) {
      const std::string name = c.at("analysis").get<std::string>();
      const auto it = std::find(names.begin(), names.end(), name);
      const json& s = shards.at(static_cast<std::size_t>(it - names.begin()));
      std::string reason;
      const json* result = nullptr;
      if (s.is_null()) {
        reason = name + " did not run (the check was cancelled)";
      } else if (!s.contains("result")) {
        reason = name + " answered " + std::to_string(s.value("http_status", 0)) + ": " +
                 s["problem"].value("detail", std::string("no detail"));
      } else if (s["result"].contains("provenance") && s["result"]["provenance"].value("partial", false)) {
        reason = name + " was cancelled; its partial result cannot decide the criterion";
      } else {
        result = &s["result"];
      }
      json e = checks::evaluate(c, result, reason);
      const std::string st = e.at("status");
      (st == "pass" ? passed : st == "fail" ? failed : unavailable) += 1;
      criteria.push_back(std::move(e));
    }
    const bool ok = failed == 0 && unavailable == 0 && !partial;
    std::ostringstream msg;
    msg << passed << " of " << criteria.size() << " criteria passed";
    if (failed) msg << ", " << failed << " failed";
    if (unavailable) msg << ", " << unavailable << " unavailable";
    if (!ok) {
      msg << ":";
      bool first = true;
      for (const auto& c : criteria)
        if (c["status"] != "pass") {
          msg << (first ? " " : "; ") << c["name"].get<std::string>() << " (" << c["status"].get<std::string>() << ")";
          first = false;
        }
    }
    msg << ".";
    return {{"status", ok ? "passed" : "failed"},
            {"passed", ok},
            {"message", msg.str()},
            {"counts", {{"pass", passed}, {"fail", failed}, {"unavailable", unavailable}}},
            {"criteria", criteria},
            {"analyses", summary}};
  }

  // An envelope_margin's flown value and limits are values of its design variable.
  void values_to_us(json& result) const override {
    if (!result.contains("criteria") || !result["criteria"].is_array()) return;
    for (json& c : result["criteria"])
      if (c.is_object() && c.value("kind", json()) == "envelope_margin" && c.contains("figures")) {
        envelope::margin_figures_to_us(c["figures"]);
        if (c["figures"].contains("flown_value")) {  // the sentence in US units, the variable as the result spells it
          json f = c["figures"];
          if (f["variable"].is_string()) f["variable"] = units::named_us_spelling(f["variable"].get<std::string>());
          c["message"] = checks::envelope_margin_message(f);
        }
      }
  }

  // One row per criterion.
  std::string csv(const json& result) const override {
    auto field = [](std::string s) {
      if (s.find_first_of(",\"\n") == std::string::npos) return s;
      std::string q = "\"";
      for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      return q + "\"";
    };
    std::ostringstream o;
    o << "name,kind,analysis,status,message,figures\n";
    for (const auto& c : result.at("criteria"))
      o << field(c.value("name", "")) << "," << c.value("kind", "") << "," << c.value("analysis", "") << ","
        << c.value("status", "") << "," << field(c.value("message", "")) << ","
        << field(c.value("figures", json::object()).dump()) << "\n";
    return o.str();
  }
};

}  // namespace

std::unique_ptr<Analysis> make_checks_analysis() { return std::make_unique<ChecksAnalysis>(); }

}  // namespace rollres::api
