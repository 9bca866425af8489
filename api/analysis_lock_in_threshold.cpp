// POST /v1/lock-in-threshold: the dynamic lock-in threshold (core/lock_in_threshold.hpp) for
// a family of c.g.-offset orientations relative to the static trim direction, beside the
// steady tolerance of /v1/cg-tolerance for the same case and options (docs/physics.md §4).
// Always a job: one shard per orientation. Each shard recomputes the steady tolerance (a
// pure function of the canonical request, as the shard must be), starts its bracket there
// and reports the steady summary; combine takes it from the first finished shard.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/json_lock_in_threshold.hpp"
#include "api/plots.hpp"
#include "core/cg_tolerance.hpp"
#include "core/lock_in_threshold.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

using units::deg_to_rad;
using units::rad_to_deg;

json finite(double v) { return std::isfinite(v) ? json(v) : json(); }
json optional_time(const std::optional<double>& t) { return t ? json(*t) : json(); }
double wrap_deg(double rad) { return rad_to_deg(std::remainder(rad, 2 * units::kPi)); }

json run_json(const core::ThresholdRun& r) {
  return {{"dcg_m", r.offset_m},
          {"status", core::to_string(r.status)},
          {"verdict", core::to_string(r.verdict)},
          {"fails", r.fails},
          {"peak_alpha_t_deg", rad_to_deg(r.peak_alpha_t_rad)},
          {"time_near_resonance_s", r.time_near_resonance_s},
          {"min_p_over_p_res", finite(r.min_ratio_after_resonance)},
          {"lock_in_start_s", optional_time(r.lock_in_start_s)},
          {"stop_s", r.stop_s},
          {"end_p_over_p_res", finite(r.end_ratio)},
          {"held_below", r.held_below},
          {"steps", r.steps},
          {"message", r.message}};
}

// The steady tolerance the search starts from and is compared with, and the time the trim
// direction is taken at (the tolerance's time, else the nominal crossing, else the start).
struct Steady {
  core::CgToleranceResult result;
  bool has_tolerance = false;  // status ok with a positive offset
  double reference_time_s = 0;
  double trim_direction_rad = 0;
};

Steady steady_of(const ThresholdRequest& req, const RunContext& ctx) {
  Steady s;
  core::CgToleranceOptions o = req.steady;
  o.cancel = ctx.cancel;
  s.result = core::cg_tolerance(req.c, req.model, o);
  s.has_tolerance = s.result.status == core::CgStatus::ok && s.result.tolerance_m > 0;
  s.reference_time_s = s.result.status == core::CgStatus::ok ? s.result.tolerance_time_s
                       : s.result.crossing_found          ? s.result.crossing_time_s
                                                          : *req.search.motion.t_start_s;
  s.trim_direction_rad = core::trim_direction(req.c, req.model, s.reference_time_s);
  return s;
}

json steady_json(const Steady& s) {
  const core::CgToleranceResult& r = s.result;
  const bool ok = r.status == core::CgStatus::ok;
  return {{"status", core::to_string(r.status)},
          {"message", r.message},
          {"tolerance_m", ok ? finite(r.tolerance_m) : json()},
          {"time_s", ok ? json(r.tolerance_time_s) : json()},
          {"cg_orientation_deg", ok ? json(rad_to_deg(r.tolerance_cg_angle_rad)) : json()},
          {"cg_orientation_relative_deg", ok ? json(wrap_deg(r.tolerance_cg_angle_rad - s.trim_direction_rad)) : json()},
          {"point_status", ok ? json(core::to_string(r.tolerance_point_status)) : json()},
          {"window", r.status == core::CgStatus::no_resonance
                         ? json()
                         : json{{"start_s", r.window_start_s}, {"end_s", r.window_end_s}}}};
}

// One orientation's search, with the comparison against the steady tolerance.
json orientation_json(const ThresholdRequest& req, const Steady& steady, std::size_t index, const RunContext& ctx) {
  core::ThresholdOptions o = req.search;
  o.motion.cancel = ctx.cancel;
  o.after_run = [&ctx] {  // /metrics and the job's progress, in runs
    ctx.add_motion_runs(1);
    ctx.add_work(1);
  };
  o.start_offset_m = req.start_offset_m.value_or(steady.has_tolerance ? steady.result.tolerance_m : o.max_offset_m / 64);
  const double relative = req.orientations_rad.at(index);
  const core::ThresholdResult t = core::lock_in_threshold(req.c, req.model, steady.trim_direction_rad + relative, o);
  ctx.add_integrator_steps(t.steps);
  const bool has_threshold = t.status == core::ThresholdStatus::found || t.status == core::ThresholdStatus::locked_at_minimum;
  json runs = json::array();
  for (const auto& r : t.runs) runs.push_back(run_json(r));
  json out = {{"index", index},
              {"orientation_deg", rad_to_deg(relative)},
              {"cg_orientation_deg", wrap_deg(t.cg_angle_rad)},
              {"status", core::to_string(t.status)},
              {"message", t.message},
              {"threshold_m", has_threshold ? finite(t.threshold_m) : json()},
              {"below_m", finite(t.below_m)},
              {"below", t.below ? run_json(*t.below) : json()},
              {"above", t.above ? run_json(*t.above) : json()},
              {"locks_without_offset", t.locks_without_offset ? json(*t.locks_without_offset) : json()},
              {"start_offset_m", o.start_offset_m},
              {"runs", std::move(runs)},
              {"run_count", t.runs.size()},
              {"max_runs", core::max_runs(o)},
              {"steps", t.steps}};
  const double tol = steady.result.tolerance_m;
  out["ratio_to_steady"] = has_threshold && steady.has_tolerance ? finite(t.threshold_m / tol) : json();
  // Below the steady tolerance (or with no steady tolerance to compare): where and why.
  if (has_threshold && t.above && (!steady.has_tolerance || t.threshold_m < tol)) {
    const core::BelowSteadyExplanation e = core::explain_below_steady(steady.result, *t.above);
    out["below_steady"] = {{"time_s", e.time_s},
                           {"in_window", e.in_window},
                           {"steady_dcg_m", e.steady_dcg_m ? json(*e.steady_dcg_m) : json()},
                           {"point_status", e.point_status},
                           {"message", e.message}};
  } else {
    out["below_steady"] = nullptr;
  }
  return out;
}

// A run that passes by its verdict while the spin ends under p_res, out of the band (a spin
// held there while the fins drive it above p_res is locked_in, docs/physics.md §2).
std::string held_below_warning(double orientation_deg, const json& run) {
  char buf[480];
  std::snprintf(buf, sizeof buf,
                "at %.4g deg from the trim direction the run at dcg = %.4g m ends at %.3g p_res, below the "
                "lock-in band: its verdict is passes_through because the fins' steady spin did not lie above "
                "p_res throughout, so the spin was left behind by resonance rather than held under it",
                orientation_deg, run.at("dcg_m").get<double>(), run.at("end_p_over_p_res").get<double>());
  return buf;
}

// The lowest threshold over the finished orientations (nullptr when none has one).
json worst_of(const std::vector<json>& orientations) {
  const json* worst = nullptr;
  for (const json& o : orientations)
    if (o.at("threshold_m").is_number() && (!worst || o.at("threshold_m").get<double>() < worst->at("threshold_m").get<double>()))
      worst = &o;
  if (!worst) return nullptr;
  return {{"index", worst->at("index")},
          {"orientation_deg", worst->at("orientation_deg")},
          {"cg_orientation_deg", worst->at("cg_orientation_deg")},
          {"threshold_m", worst->at("threshold_m")},
          {"status", worst->at("status")},
          {"ratio_to_steady", worst->at("ratio_to_steady")},
          {"below_steady", worst->at("below_steady")}};
}

// The sentence of the whole result.
std::string summary_message(const json& worst, const json& steady, std::size_t done, std::size_t total) {
  char buf[320];
  const std::string of = std::to_string(done) + " of " + std::to_string(total) + " orientations";
  if (done == 0) return "no orientation was computed (" + of + ")";
  if (worst.is_null()) return "no orientation locks in up to max_offset_m (" + of + ")";
  const double thr = worst.at("threshold_m");
  if (worst.at("ratio_to_steady").is_number()) {
    const double ratio = worst.at("ratio_to_steady");
    std::snprintf(buf, sizeof buf, "the lowest dynamic threshold is %.4g m at %.4g deg from the trim direction, %.3g times the steady tolerance %.4g m (%s)%s",
                  thr, worst.at("orientation_deg").get<double>(), ratio, steady.at("tolerance_m").get<double>(), of.c_str(),
                  ratio < 1 ? ": below it; see below_steady for where and why" : "");
  } else {
    std::snprintf(buf, sizeof buf, "the lowest dynamic threshold is %.4g m at %.4g deg from the trim direction (%s); the steady analysis gives no tolerance (%s)",
                  thr, worst.at("orientation_deg").get<double>(), of.c_str(), steady.at("status").get<std::string>().c_str());
  }
  return buf;
}

class LockInThresholdAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override {
    return {"lock-in-threshold", "/v1/lock-in-threshold",
            "the dynamic lock-in threshold: the smallest c.g. offset at which the motion locks in, per orientation, "
            "beside the steady tolerance",
            true, "runs"};
  }

  json normalize(const json& request) const override {
    json echo;
    read_threshold_request(request, &echo);
    return canonical_request(request, std::move(echo));
  }

  std::size_t shard_count(const json& normalized) const override {
    return normalized.at("options").at("orientations_deg").size();
  }

  json run_shard(const json& normalized, std::size_t index, const RunContext& ctx) const override {
    const ThresholdRequest req = read_threshold_request(normalized, nullptr);
    const Steady steady = steady_of(req, ctx);
    json out = orientation_json(req, steady, index, ctx);
    out["steady"] = steady_json(steady);
    out["reference"] = {{"time_s", steady.reference_time_s}, {"trim_direction_deg", rad_to_deg(steady.trim_direction_rad)}};
    json warnings = json::array();
    for (const auto& w : core::describe_clamps(steady.result.clamps)) warnings.push_back(w);
    for (const json& r : out.at("runs"))
      if (r.at("held_below").get<bool>())
        warnings.push_back(held_below_warning(out.at("orientation_deg").get<double>(), r));
    out["warnings"] = std::move(warnings);
    return out;
  }

  json combine(const json& normalized, std::vector<json> shards, bool partial) const override {
    std::vector<json> orientations;
    json steady, reference, warnings = json::array();
    long runs = 0, steps = 0;
    for (json& s : shards) {
      if (s.is_null()) continue;
      if (steady.is_null()) steady = s.at("steady"), reference = s.at("reference");
      for (const auto& w : s.at("warnings"))
        if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
      runs += s.at("run_count").get<long>();
      steps += s.at("steps").get<long>();
      s.erase("steady"), s.erase("reference"), s.erase("warnings");
      orientations.push_back(std::move(s));
    }
    const json worst = worst_of(orientations);
    bool conservative = true;
    for (const json& o : orientations)
      if (!o.at("below_steady").is_null()) conservative = false;
    const double given_offset = normalized.at("asymmetries").value("cg_offset_m", 0.0);
    if (given_offset != 0.0)
      warnings.push_back("the case's own c.g. offset is not used: the search sets the offset of every run");
    json out = {{"status", partial ? "partial" : "completed"},
                {"message", summary_message(worst, steady, orientations.size(), shards.size())},
                {"steady", steady},
                {"reference", reference},
                {"worst", worst},
                {"steady_is_conservative", orientations.empty() ? json() : json(conservative)},
                {"orientations", orientations},
                {"runs", runs},
                {"integrator_steps", steps},
                {"warnings", std::move(warnings)}};
    return out;
  }

  std::string svg(const json& result) const override { return plots::lock_in_threshold_svg(result); }

  // One row per orientation.
  std::string csv(const json& result) const override {
    std::string out =
        "orientation_deg,cg_orientation_deg,status,threshold_m,below_m,ratio_to_steady,runs,verdict_below,verdict_above,"
        "steady_tolerance_m\n";
    const json& steady_tol = result.at("steady").is_null() ? json() : result.at("steady").at("tolerance_m");
    char buf[64];
    auto num = [&](const json& v) {
      if (v.is_number()) {
        std::snprintf(buf, sizeof buf, "%.10g", v.get<double>());
        out += buf;
      }
    };
    for (const json& o : result.at("orientations")) {
      num(o.at("orientation_deg"));
      out += ',';
      num(o.at("cg_orientation_deg"));
      out += ',' + o.at("status").get<std::string>() + ',';
      num(o.at("threshold_m"));
      out += ',';
      num(o.at("below_m"));
      out += ',';
      num(o.at("ratio_to_steady"));
      out += ',' + std::to_string(o.at("run_count").get<long>()) + ',';
      out += o.at("below").is_null() ? "" : o.at("below").at("verdict").get<std::string>();
      out += ',';
      out += o.at("above").is_null() ? "" : o.at("above").at("verdict").get<std::string>();
      out += ',';
      num(steady_tol);
      out += '\n';
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<Analysis> make_lock_in_threshold_analysis() { return std::make_unique<LockInThresholdAnalysis>(); }

}  // namespace rollres::api
