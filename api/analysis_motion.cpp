// POST /v1/motion and `rollres run motion`: the RPM dynamic option (core/motion.hpp).
// Options on the wire are in degrees and deg/s; this file converts them (units.hpp) and
// converts the result back.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/json_case.hpp"
#include "api/json_motion_options.hpp"
#include "api/plots.hpp"
#include "core/motion.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

using units::rad_to_deg;

struct MotionRequest {
  core::Case c;
  core::AeroModel model = core::AeroModel::linear;
  core::MotionOptions options;
};

// Reads the request, fills `echo` with the options used (every default filled in), and
// throws ApiError(invalid_case) naming every offending field.
MotionRequest read_request(const json& request, json* echo_out) {
  MotionRequest out;
  json echo = json::object();
  read_case_request(request, echo, out.c, [&](Reader& o, bool case_ok, const CommonOptions& common) {
    out.model = common.aero_model;
    out.options = read_motion_options(o, out.c, case_ok, common, echo);
  });
  if (echo_out) *echo_out = std::move(echo);
  return out;
}

// A number for the wire: non-finite becomes null.
json finite(double v) { return std::isfinite(v) ? json(v) : json(); }

// The time-history columns, in order: name and value of a sample.
struct Column {
  const char* name;
  double (*get)(const core::MotionSample&);
};
const Column kColumns[] = {
    {"time_s", [](const core::MotionSample& s) { return s.time_s; }},
    {"alpha_deg", [](const core::MotionSample& s) { return rad_to_deg(s.alpha()); }},
    {"beta_deg", [](const core::MotionSample& s) { return rad_to_deg(s.beta()); }},
    {"alpha_t_deg", [](const core::MotionSample& s) { return rad_to_deg(s.alpha_t); }},
    {"p_deg_s", [](const core::MotionSample& s) { return units::rad_s_to_deg_s(s.state.p); }},
    {"q_deg_s", [](const core::MotionSample& s) { return units::rad_s_to_deg_s(s.q()); }},
    {"r_deg_s", [](const core::MotionSample& s) { return units::rad_s_to_deg_s(s.r()); }},
    {"phi_deg", [](const core::MotionSample& s) { return rad_to_deg(s.state.phi); }},
    {"omega_deg_s", [](const core::MotionSample& s) { return units::rad_s_to_deg_s(s.omega); }},
    {"p_res_deg_s", [](const core::MotionSample& s) { return units::rad_s_to_deg_s(s.p_res); }},
    {"p_over_p_res", [](const core::MotionSample& s) { return s.p_over_p_res; }},
    {"theta_nr_deg", [](const core::MotionSample& s) { return rad_to_deg(s.state.attitude_nr.real()); }},
    {"psi_nr_deg", [](const core::MotionSample& s) { return rad_to_deg(s.state.attitude_nr.imag()); }},
    {"roll_fins_nm", [](const core::MotionSample& s) { return s.roll.fins_nm; }},
    {"roll_damping_nm", [](const core::MotionSample& s) { return s.roll.damping_nm; }},
    {"roll_cg_offset_nm", [](const core::MotionSample& s) { return s.roll.cg_offset_nm; }},
    {"roll_induced_nm", [](const core::MotionSample& s) { return s.roll.induced_nm; }},
};

json optional_time(const std::optional<double>& t) { return t ? json(*t) : json(); }

// What the integrator used (provenance of the tolerances) and what it cost.
json integrator_json(const core::MotionResult& r, const core::MotionOptions& o) {
  const core::MotionTolerances& t = r.tolerances;
  json out = {{"method", core::to_string(o.integrator.method)}};
  if (o.integrator.method == core::IntegratorOptions::Method::erk) out["erk_table"] = core::to_string(o.integrator.erk_table);
  out["accuracy"] = t.accuracy;
  out["alpha_t_scale_deg"] = rad_to_deg(t.alpha_t_scale_rad);
  out["alpha_t_scale_from"] = t.alpha_t_scale_from;
  out["rate_scale_rad_s"] = t.rate_scale_rad_s;
  out["rtol"] = t.rtol;
  out["rtol_from"] = t.rtol_given ? "options" : "accuracy";
  out["atol"] = {{"xi_rad", t.atol[0]},  {"w_c_rad_s", t.atol[2]},     {"p_rad_s", t.atol[4]},
                 {"phi_rad", t.atol[5]}, {"attitude_rad", t.atol[6]}};
  out["atol_from"] = t.atol_given ? "options" : "accuracy";
  out["segments"] = r.segments;
  out["steps"] = r.steps;
  out["rhs_evaluations"] = r.rhs_evaluations;
  return out;
}

json result_json(const core::MotionResult& r, const core::MotionOptions& o) {
  json series = json::object();
  for (const Column& c : kColumns) {
    json col = json::array();
    for (const auto& s : r.samples) col.push_back(finite(c.get(s)));
    series[c.name] = std::move(col);
  }
  json events = json::array();
  for (const auto& s : r.samples) events.push_back(core::event_names(s.events));
  series["event"] = std::move(events);

  const core::LockInSummary& li = r.lock_in;
  json intervals = json::array();
  for (const auto& b : li.intervals)
    intervals.push_back({{"enter_s", b.enter_s}, {"exit_s", b.exit_s}, {"resonant", b.resonant},
                         {"open_at_start", b.open_at_start}, {"open_at_end", b.open_at_end}});
  const core::MotionSample& last = r.samples.back();
  json summary = {
      {"verdict", core::to_string(li.verdict)},
      {"verdict_message", li.message},
      {"lock_in_cause", li.cause == core::LockInCause::none ? json(nullptr) : json(core::to_string(li.cause))},
      {"lock_in_start_s", optional_time(li.lock_in_start_s)},
      {"min_p_over_p_res_after_resonance", finite(li.min_ratio_after_resonance)},
      {"resonance_crossings_s", li.crossings_s},
      {"time_near_resonance_s", li.time_near_resonance_s},
      {"longest_time_near_resonance_s", li.longest_interval_s},
      {"near_resonance_intervals", std::move(intervals)},
      {"lock_in_band", o.lock_in_band},
      {"breakout_time_s", optional_time(li.breakout_time_s)},
      {"peak_alpha_t_deg", rad_to_deg(r.peak_alpha_t)},
      {"peak_alpha_t_time_s", r.peak_alpha_t_time_s},
      {"closest_p_over_p_res", finite(li.closest_ratio)},
      {"final", {{"time_s", last.time_s},
                 {"p_deg_s", units::rad_s_to_deg_s(last.state.p)},
                 {"p_over_p_res", finite(last.p_over_p_res)},
                 {"alpha_t_deg", rad_to_deg(last.alpha_t)}}},
  };
  json warnings = json::array();
  for (const auto& w : core::describe_clamps(r.clamps)) warnings.push_back(w);
  return {
      {"status", core::to_string(r.status)},
      {"message", r.message},
      {"window", {{"t_start_s", r.t_start_s}, {"t_end_s", r.t_end_s}, {"t_stop_s", r.t_stop_s}}},
      {"summary", std::move(summary)},
      {"integrator", integrator_json(r, o)},
      {"rows", r.samples.size()},
      {"series", std::move(series)},
      {"warnings", std::move(warnings)},
  };
}

class MotionAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override {
    return {"motion", "/v1/motion", "dynamic motion about a trajectory (RPM dynamic option)", false};
  }

  json normalize(const json& request) const override {
    json echo;
    read_request(request, &echo);
    return canonical_request(request, std::move(echo));
  }

  json run_shard(const json& normalized, std::size_t, const RunContext& ctx) const override {
    MotionRequest req = read_request(normalized, nullptr);
    req.options.cancel = ctx.cancel;  // a cancelled job stops within a step
    const core::MotionResult r = core::simulate_motion(req.c, req.model, req.options);
    ctx.add_integrator_steps(r.steps);
    ctx.add_motion_runs(1);
    return result_json(r, req.options);
  }

  std::string svg(const json& result) const override { return plots::motion_svg(result); }

  // One row per sample; the columns of `series`, the event names last.
  std::string csv(const json& result) const override {
    const json& s = result.at("series");
    std::string out;
    for (const Column& c : kColumns) out += std::string(c.name) + ",";
    out += "event\n";
    const std::size_t n = s.at("time_s").size();
    char buf[32];
    for (std::size_t i = 0; i < n; ++i) {
      for (const Column& c : kColumns) {
        const json& v = s.at(c.name)[i];
        if (v.is_number()) {
          std::snprintf(buf, sizeof buf, "%.10g", v.get<double>());
          out += buf;
        }
        out += ',';
      }
      out += s.at("event")[i].get<std::string>();
      out += '\n';
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<Analysis> make_motion_analysis() { return std::make_unique<MotionAnalysis>(); }

}  // namespace rollres::api
