// POST /v1/cg-tolerance and `rollres run cg-tolerance`: the RPM c.g. option (DELCG,
// core/cg_tolerance.hpp). Degrees and deg/s on the wire, converted here with units.hpp.
#include <cmath>
#include <cstdio>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/json_case.hpp"
#include "api/plots.hpp"
#include "api/json_cg_tolerance.hpp"
#include "core/cg_tolerance.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

using units::deg_to_rad;
using units::rad_s_to_deg_s;
using units::rad_to_deg;

json finite(double v) { return std::isfinite(v) ? json(v) : json(); }
json deg(double rad) { return finite(rad_to_deg(rad)); }

json history_json(const core::CgToleranceResult& r, const std::vector<double>& gam) {
  json history = {{"time_s", json::array()},      {"side", json::array()},          {"p_res_deg_s", json::array()},
                  {"pdot_res_deg_s2", json::array()}, {"p_ss_deg_s", json::array()},  {"p_over_p_res", json::array()},
                  {"alpha_star_deg", json::array()}};
  json family = json::array();
  for (std::size_t j = 0; j < gam.size(); ++j) {
    json f = {{"gamma_deg", rad_to_deg(gam[j])}};
    for (const char* k : {"dcg_req_m", "status", "cg_orientation_deg", "alpha_r_deg", "phase_deg", "k1_n", "k2_n_per_m",
                          "torque_surplus_nm", "max_retarding_torque_nm", "damping_ratio", "induced_roll_nm"})
      f[k] = json::array();
    family.push_back(std::move(f));
  }
  for (const auto& pt : r.history) {
    history["time_s"].push_back(pt.time_s);
    history["side"].push_back(core::to_string(pt.side));
    history["p_res_deg_s"].push_back(finite(rad_s_to_deg_s(pt.p_res)));
    history["pdot_res_deg_s2"].push_back(finite(rad_s_to_deg_s(pt.pdot_res)));
    history["p_ss_deg_s"].push_back(finite(rad_s_to_deg_s(pt.p_ss)));
    history["p_over_p_res"].push_back(finite(pt.p_ratio));
    history["alpha_star_deg"].push_back(pt.alpha_star >= 0 ? deg(pt.alpha_star) : json());
    for (std::size_t j = 0; j < pt.family.size(); ++j) {
      const core::CgFamilyValue& v = pt.family[j];
      json& f = family[j];
      const bool trim = v.offset.status != core::CgPointStatus::no_trim;
      auto put = [&](const char* k, double x) { f[k].push_back(trim ? finite(x) : json()); };
      f["dcg_req_m"].push_back(core::holds_offset(v.offset.status) ? finite(v.offset.dcg_m) : json());
      f["status"].push_back(core::to_string(v.offset.status));
      put("cg_orientation_deg", rad_to_deg(v.offset.cg_angle_rad));
      put("alpha_r_deg", rad_to_deg(v.alpha_r));
      put("phase_deg", rad_to_deg(v.phase));
      put("k1_n", v.offset.k1);
      put("k2_n_per_m", v.offset.k2);
      put("torque_surplus_nm", v.offset.torque_surplus);
      put("max_retarding_torque_nm", v.offset.max_retarding_nm);  // null when unbounded (K2 <= 0)
      put("damping_ratio", v.offset.damping_ratio);
      put("induced_roll_nm", v.induced_roll_nm);
    }
  }
  history["family"] = std::move(family);
  return history;
}

// Whether the locked state at a minimum is an attractor (core/cg_tolerance_stability.hpp).
json lock_json(const core::CgLockStability& l) {
  const bool found = l.locked_states > 0;
  return {{"stability", core::to_string(l.status)},
          {"message", l.message},
          {"time_s", l.status == core::LockStability::unavailable ? json() : json(l.time_s)},
          {"offset_m", l.status == core::LockStability::unavailable ? json() : json(l.offset_m)},
          {"locked_states", l.locked_states},
          {"searched_p_over_p_res", l.status == core::LockStability::unavailable ? json() : json({l.searched_min, l.searched_max})},
          {"p_over_p_res", found ? json(l.p_over_p_res) : json()},
          {"alpha_t_deg", found ? json(deg(l.alpha_t_rad)) : json()},
          {"growth_rate_per_s", found ? finite(l.growth_rate_per_s) : json()}};
}

// threshold: the tolerance's locked state is an attractor; bound: it is not (or there is none).
const char* tolerance_kind(const core::CgToleranceResult& r) {
  if (r.tolerance_gamma_index >= r.stability.size()) return "unchecked";
  switch (r.stability[r.tolerance_gamma_index].status) {
    case core::LockStability::attractor: return "threshold";
    case core::LockStability::not_attractor:
    case core::LockStability::no_locked_state: return "bound";
    case core::LockStability::unavailable: break;
  }
  return "unchecked";
}

json support_json(const core::CgToleranceResult& r, const std::vector<double>& gam) {
  json out = json::array();
  for (std::size_t j = 0; j < r.support.size(); ++j) {
    const core::CgSupport& s = r.support[j];
    json counts = json::object();
    for (std::size_t k = 0; k < s.status_counts.size(); ++k)
      if (s.status_counts[k]) counts[core::to_string(static_cast<core::CgPointStatus>(k))] = s.status_counts[k];
    json run = nullptr, span = nullptr;
    if (s.holding > 0) {
      run = {{"start_s", s.run_start_s},
             {"end_s", s.run_end_s},
             {"duration_s", s.run_end_s - s.run_start_s},
             {"samples", s.run_samples},
             {"one_sided", s.run_one_sided},
             {"bounded_before_by", s.open_before ? json("window_start") : json(core::to_string(s.bounded_before))},
             {"bounded_after_by", s.open_after ? json("window_end") : json(core::to_string(s.bounded_after))}};
      span = {{"start_s", s.span_start_s},
              {"end_s", s.span_end_s},
              {"duration_s", s.span_end_s - s.span_start_s},
              {"samples", s.span_samples}};
    }
    out.push_back({{"gamma_deg", rad_to_deg(gam[j])},
                   {"samples", s.samples},
                   {"holding_offset", s.holding},
                   {"fraction", s.fraction},
                   {"status_counts", std::move(counts)},
                   {"min_dcg_m", finite(s.min_dcg_m)},
                   {"min_time_s", s.holding > 0 ? json(s.min_time_s) : json()},
                   {"min_side", core::to_string(s.min_side)},
                   {"run", std::move(run)},
                   {"span_within_10_percent", std::move(span)},
                   {"lock", j < r.stability.size() ? lock_json(r.stability[j]) : json()}});
  }
  return out;
}

json tolerance_json(const core::CgToleranceResult& r, const CgRequest& req) {
  if (r.status != core::CgStatus::ok) return nullptr;
  const auto& gam = req.options.gamma_family_rad;
  const std::size_t j = r.tolerance_gamma_index;
  const double theta_m = req.c.asymmetries.c_m0_angle_rad + gam[j];
  const core::CgSupport& s = r.support.at(j);
  json points = json::array();
  for (const auto& pt : r.refinement.points) {
    double lowest = NAN;
    for (const auto& v : pt.family)
      if (core::holds_offset(v.offset.status) && !(v.offset.dcg_m >= lowest)) lowest = v.offset.dcg_m;
    points.push_back({{"time_s", pt.time_s}, {"dcg_m", finite(lowest)}});
  }
  return {{"dcg_m", finite(r.tolerance_m)},
          {"time_s", r.tolerance_time_s},
          {"side", core::to_string(r.tolerance_side)},
          {"gamma_deg", rad_to_deg(gam[j])},
          {"cg_orientation_deg", deg(r.tolerance_cg_angle_rad)},
          {"cg_orientation_relative_deg", deg(std::remainder(r.tolerance_cg_angle_rad - theta_m, 2 * units::kPi))},
          {"point_status", core::to_string(r.tolerance_point_status)},
          {"rests_on", {{"samples_holding_offset", s.holding},
                        {"fraction_holding_offset", s.fraction},
                        {"run_samples", s.run_samples},
                        {"run_s", s.run_end_s - s.run_start_s},
                        {"run_start_s", s.run_start_s},
                        {"run_end_s", s.run_end_s},
                        {"span_samples", s.span_samples},
                        {"span_s", s.span_end_s - s.span_start_s},
                        {"span_start_s", s.span_start_s},
                        {"span_end_s", s.span_end_s}}},
          {"fragile", r.fragile},
          {"fragile_reason", r.fragile ? json(r.fragile_reason) : json()},
          {"kind", tolerance_kind(r)},
          {"lock", j < r.stability.size() ? lock_json(r.stability[j]) : json()},
          {"refinement", {{"grid_dcg_m", finite(r.refinement.grid_tolerance_m)},
                          {"passes", r.refinement.passes},
                          {"converged", r.refinement.converged},
                          {"last_change", r.refinement.last_change},
                          {"points", std::move(points)}}}};
}

json margin_json(const core::CgToleranceResult& r, const std::vector<double>& gam) {
  if (r.status != core::CgStatus::no_offset_holds_anywhere || !r.margin.found) return nullptr;
  const core::CgLockInMargin& m = r.margin;
  return {{"time_s", m.time_s},
          {"side", core::to_string(m.side)},
          {"gamma_deg", rad_to_deg(gam[m.gamma_index])},
          {"ratio", m.ratio},
          {"max_retarding_torque_nm", m.max_retarding_nm},
          {"torque_surplus_nm", m.torque_surplus_nm}};
}

json result_json(const core::CgToleranceResult& r, const CgRequest& req) {
  const auto& gam = req.options.gamma_family_rad;
  json intersections = json::array();
  for (const auto& x : r.intersections)
    intersections.push_back({{"time_s", x.time_s},
                             {"alpha_r_deg", deg(x.alpha_r)},
                             {"alpha_star_deg", deg(x.alpha_star)},
                             {"dcg_m", finite(x.dcg_m)},
                             {"family_spread_m", finite(x.family_spread_m)},
                             {"gamma_deg", rad_to_deg(gam[x.gamma_index])},
                             {"status", core::to_string(x.status)}});
  json warnings = json::array();
  for (const auto& w : core::describe_clamps(r.clamps)) warnings.push_back(w);
  const core::DcgForm form = req.options.dcg_form;
  if (form == core::DcgForm::seed_linear) warnings.push_back(std::string("dcg_form seed_linear: ") + core::describe(form));
  if (r.fragile) warnings.push_back("fragile_tolerance: " + r.fragile_reason);
  return {
      {"status", core::to_string(r.status)},
      {"message", r.message},
      {"dcg_form", {{"form", core::to_string(form)}, {"matches_dynamics", form == core::DcgForm::self_trim},
                    {"note", core::describe(form)}}},
      {"tolerance", tolerance_json(r, req)},
      {"lock_in_margin", margin_json(r, gam)},
      {"support", r.status == core::CgStatus::no_resonance ? json::array() : support_json(r, gam)},
      {"jumps_s", r.jumps_s},
      {"criterion", {{"requested", core::to_string(req.options.criterion)},
                     {"used", core::to_string(r.criterion_used)},
                     {"fell_back", r.fell_back},
                     {"message", r.criterion_message}}},
      {"crossing", {{"found", r.crossing_found},
                    {"time_s", r.crossing_found ? json(r.crossing_time_s) : json()},
                    {"closest_p_over_p_res", finite(r.closest_ratio)},
                    {"closest_time_s", r.closest_time_s}}},
      {"window", r.status == core::CgStatus::no_resonance
                     ? json()
                     : json{{"start_s", r.window_start_s}, {"end_s", r.window_end_s}}},
      {"intersections", std::move(intersections)},
      {"history", history_json(r, gam)},
      {"warnings", std::move(warnings)},
  };
}

class CgToleranceAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override {
    return {"cg-tolerance", "/v1/cg-tolerance", "required c.g. offset histories and the tolerance (RPM c.g. option)", false};
  }

  json normalize(const json& request) const override {
    json echo;
    read_cg_request(request, &echo);
    return canonical_request(request, std::move(echo));
  }

  json run_shard(const json& normalized, std::size_t, const RunContext& ctx) const override {
    CgRequest req = read_cg_request(normalized, nullptr);
    req.options.cancel = ctx.cancel;  // a cancelled job stops within a history point
    req.options.check_lock = true;    // tolerance.kind: threshold or bound
    return result_json(core::cg_tolerance(req.c, req.model, req.options), req);
  }

  // One row per history time; per family member: dcg_req, status, alpha_R, orientation.
  std::string svg(const json& result) const override { return plots::cg_tolerance_svg(result); }

  std::string csv(const json& result) const override {
    const json& h = result.at("history");
    const json& fam = h.at("family");
    std::string out = "time_s,side,p_res_deg_s,pdot_res_deg_s2,p_ss_deg_s,p_over_p_res,alpha_star_deg";
    char buf[64];
    for (const json& f : fam) {
      std::snprintf(buf, sizeof buf, "%.6g", f.at("gamma_deg").get<double>());
      const std::string g = std::string("[gamma=") + buf + "]";
      out += ",dcg_req_m" + g + ",status" + g + ",alpha_r_deg" + g + ",cg_orientation_deg" + g;
    }
    out += '\n';
    auto num = [&](const json& v) {
      out += ',';
      if (v.is_number()) {
        std::snprintf(buf, sizeof buf, "%.10g", v.get<double>());
        out += buf;
      }
    };
    const std::size_t n = h.at("time_s").size();
    for (std::size_t i = 0; i < n; ++i) {
      std::snprintf(buf, sizeof buf, "%.10g", h.at("time_s")[i].get<double>());
      out += buf;
      out += ',' + h.at("side")[i].get<std::string>();
      for (const char* c : {"p_res_deg_s", "pdot_res_deg_s2", "p_ss_deg_s", "p_over_p_res", "alpha_star_deg"})
        num(h.at(c)[i]);
      for (const json& f : fam) {
        num(f.at("dcg_req_m")[i]);
        out += ',' + f.at("status")[i].get<std::string>();
        num(f.at("alpha_r_deg")[i]);
        num(f.at("cg_orientation_deg")[i]);
      }
      out += '\n';
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<Analysis> make_cg_tolerance_analysis() { return std::make_unique<CgToleranceAnalysis>(); }

}  // namespace rollres::api
