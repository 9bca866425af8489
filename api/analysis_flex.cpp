// POST /v1/flex and `rollres run flex`: FLEXCOR elastic corrections at resonance
// (core/flex), optionally iterated with RPM. Degrees and deg/s on the wire, converted here.
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/json_case.hpp"
#include "api/json_cg_tolerance.hpp"
#include "api/json_flex_options.hpp"
#include "api/json_structure.hpp"
#include "api/plots.hpp"
#include "api/trajectory_span.hpp"
#include "core/fins/fin_aeroelastic.hpp"
#include "core/flex/iteration.hpp"
#include "core/format.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

using core::flex::cplx;
using units::rad_to_deg;

struct FlexRequest {
  core::Case c;
  core::flex::Structure structure;
  core::AeroModel model = core::AeroModel::linear;
  core::flex::FlexOptions flex;
  core::flex::IterationOptions iteration;
  bool iterate = false;
  int shapes_reported = 4;
};

FlexRequest read_request(const json& request, json* echo_out) {
  FlexRequest out;
  json echo = json::object();
  read_case_request(request, echo, out.c,
                    [&](Reader& o, [[maybe_unused]] bool case_ok, [[maybe_unused]] const CommonOptions& common) {
    [[maybe_unused]] Errors& errors = o.errors();
    if (auto s = read_structure(request, errors, true)) out.structure = *s;
    out.model = common.aero_model;
    auto& f = out.flex;
    if (auto fins = read_fin_structure(request, errors, false, out.c.vehicle.reference_diameter_m)) f.fins = fin_coupling(*fins);
    read_flex_model_options(o, f, echo);
    out.iterate = o.boolean("iterate", false);
    auto& it = out.iteration;
    it.seed_p_res = common.seed_p_res;
    read_flex_pass_options(o, it, echo);
    it.time_s = o.optional_number("time_s");
    it.rigid_state = o.string("rigid_state", "linear_trim", {"linear_trim", "resonance"}) == "resonance"
                         ? core::flex::RigidStateSource::resonance
                         : core::flex::RigidStateSource::linear_trim;
    const std::string tol = o.string("tolerance", "auto", {"auto", "delcg", "cg_offset", "c_m0_intercept", "eps_intercept"});
    it.tolerance = tol == "cg_offset"        ? core::flex::ToleranceKind::cg_offset
                   : tol == "c_m0_intercept" ? core::flex::ToleranceKind::c_m0_intercept
                   : tol == "eps_intercept"  ? core::flex::ToleranceKind::eps_intercept
                                             : core::flex::ToleranceKind::delcg;
    it.dcg_form = read_dcg_form(o, echo);  // the delcg tolerance's form and family (api/json_cg_tolerance.hpp)
    it.gamma_family_rad = read_gamma_family(o, out.c, echo);
    out.shapes_reported = static_cast<int>(o.integer("shapes_reported", out.shapes_reported, 0, 50));
    if (case_ok && !out.structure.segments.empty())
      check_flex_mesh(out.structure, f, out.c.vehicle.reference_diameter_m, out.c.vehicle.propulsion.nozzle_x_m, errors,
                      o.child("min_elements"));
    if (case_ok && it.time_s) check_within_trajectory(errors, o.child("time_s"), *it.time_s, out.c);
    echo["iterate"] = out.iterate;
    echo["time_s"] = it.time_s ? json(*it.time_s) : json();
    echo["rigid_state"] = core::flex::to_string(it.rigid_state);
    echo["tolerance"] = core::flex::to_string(it.tolerance);
    echo["shapes_reported"] = out.shapes_reported;
  });
  if (echo_out) *echo_out = std::move(echo);
  return out;
}

json finite(double v) { return std::isfinite(v) ? json(v) : json(); }
json polar_json(cplx z, const char* mag_key, const char* angle_key, double scale = 1.0) {
  return {{mag_key, std::abs(z) * scale}, {angle_key, std::abs(z) > 0 ? rad_to_deg(std::arg(z)) : 0.0}};
}

json modes_json(const core::flex::PlaneModes& pm, int shapes) {
  json arr = json::array();
  const auto& m = pm.modes;
  for (std::size_t i = 0; i < m.omega_rad_s.size(); ++i) {
    json e = {{"omega_rad_s", m.omega_rad_s[i]},
              {"frequency_hz", units::rad_s_to_hz(m.omega_rad_s[i])},
              {"generalized_mass_kg", m.generalized_mass[i]}};
    if (static_cast<int>(i) < shapes) {
      json u = json::array();
      for (int s = 0; s < static_cast<int>(pm.beam.station_m.size()); ++s)
        u.push_back(m.shapes(pm.beam.w_dof[s], static_cast<Eigen::Index>(i)));
      e["deflection"] = std::move(u);
    }
    arr.push_back(std::move(e));
  }
  return arr;
}

json state_json(const core::flex::ResonantState& s) {
  return {{"time_s", s.time_s},
          {"p_res_deg_s", units::rad_s_to_deg_s(s.p_res_rad_s)},
          {"alpha_deg", rad_to_deg(s.gamma.alpha_rad)},
          {"beta_deg", rad_to_deg(s.gamma.beta_rad)},
          {"alpha_t_deg", rad_to_deg(std::abs(s.xi))},
          {"p_deg_s", units::rad_s_to_deg_s(s.gamma.p_rad_s)},
          {"q_deg_s", units::rad_s_to_deg_s(s.gamma.q_rad_s)},
          {"r_deg_s", units::rad_s_to_deg_s(s.gamma.r_rad_s)},
          {"qbar_pa", s.condition.qbar_pa},
          {"mach", s.condition.mach}};
}

json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(std::move(row));
  }
  return rows;
}

json correction_json(const core::flex::FlexCorrection& k, const core::flex::FlexModel& fm, const core::FlightCondition& fc) {
  json j = {{"status", core::flex::to_string(k.status)},
            {"message", k.message.empty() ? "the steady aeroelastic solution exists at this state" : k.message},
            {"critical_qbar_pa", finite(k.critical_qbar_pa)},
            {"critical_p_deg_s", finite(units::rad_s_to_deg_s(k.critical_p_rad_s))},
            {"critical_thrust_n", finite(k.critical_thrust_n)},
            {"qbar_margin", finite(k.critical_qbar_pa / fc.qbar_pa - 1.0)}};
  if (k.status == core::flex::FlexStatus::divergence) return j;
  j["rows"] = {"X_n", "Y_n", "Z_n", "L_nm", "M_nm", "N_nm"};
  j["columns"] = {"alpha_rad", "minus_beta_rad", "p_rad_s", "q_rad_s", "r_rad_s"};
  j["f_e_inv_a"] = matrix_json(k.fea);
  j["f_e_inv_c"] = matrix_json(k.fec);
  const double cma = fc.c_m_alpha_cg();
  auto rel = [](double d, double base) { return base != 0 ? json(d / base) : json(); };
  j["derivatives"] = {{"d_c_n_alpha_per_rad", k.d_c_n_alpha}, {"d_c_m_alpha_per_rad", k.d_c_m_alpha},
                      {"d_c_mq", k.d_c_mq},                   {"d_c_a", k.d_c_a},
                      {"d_c_l_delta_per_rad", k.d_c_l_delta}, {"d_c_lp", k.d_c_lp}};
  j["relative"] = {{"c_n_alpha", rel(k.d_c_n_alpha, fc.c_n_alpha)}, {"c_m_alpha", rel(k.d_c_m_alpha, cma)},
                   {"c_mq", rel(k.d_c_mq, fc.c_mq)},               {"c_a", rel(k.d_c_a, fc.c_a)},
                   {"c_l_delta", rel(k.d_c_l_delta, fc.c_l_delta)}, {"c_lp", rel(k.d_c_lp, fc.c_lp)}};
  json eq = polar_json(k.d_c_m0, "d_c_m0", "d_c_m0_angle_deg");
  eq.update(polar_json(k.d_eps, "d_thrust_misalignment_deg", "d_thrust_misalignment_angle_deg", units::kDegPerRad));
  eq.update(polar_json(k.d_nozzle_offset_m, "d_nozzle_offset_m", "d_nozzle_offset_angle_deg"));
  j["equivalent_asymmetries"] = std::move(eq);
  json joints = json::array();
  const auto& s = fm.structure();
  for (std::size_t i = 0; i < s.joints.size(); ++i)
    joints.push_back({{"name", s.joints[i].name},
                      {"x_m", s.joints[i].x_m},
                      {"bending_moment_nm", std::abs(k.joint_moment_nm[i])},
                      {"bending_moment_angle_deg", rad_to_deg(std::arg(k.joint_moment_nm[i]))},
                      {"kink_deg", rad_to_deg(std::abs(k.kink_rad[i]))},
                      {"kink_angle_deg", std::abs(k.kink_rad[i]) > 0 ? rad_to_deg(std::arg(k.kink_rad[i])) : 0.0}});
  j["slop"] = {{"iterations", k.slop_iterations}, {"joints", std::move(joints)}};
  json v = json::array(), w = json::array();
  for (const cplx& u : k.deflection_m) v.push_back(u.real()), w.push_back(u.imag());
  j["deflection"] = {{"station_m", k.station_m}, {"v_m", std::move(v)}, {"w_m", std::move(w)}};
  j["axial_load"] = {{"x_m", k.axial_x_m}, {"compression_n", k.axial_compression_n}};
  if (k.fins)
    j["fins"] = {{"applied", k.fins->applied},
                 {"lift_effectiveness", k.fins->lift},
                 {"roll_damping_effectiveness", k.fins->roll},
                 {"divergence_qbar_pa", finite(k.fins->divergence_qbar_pa)},
                 {"fin_lump_x_m", k.fin_x_m},
                 {"fin_lump_c_n_alpha_per_rad", k.fin_c_n_alpha}};
  return j;
}

json passes_json(const core::flex::IterationResult& it) {
  json arr = json::array();
  for (const auto& p : it.passes) {
    json e = {{"pass", p.pass},
              {"tolerance", finite(p.tolerance.value.value_or(std::numeric_limits<double>::quiet_NaN()))},
              {"tolerance_status", p.tolerance.status},
              {"tolerance_message", p.tolerance.message},
              {"change_fraction", p.change_fraction ? json(*p.change_fraction) : json()},
              {"rpm_alpha_t_deg", rad_to_deg(p.rpm_alpha_t_rad)},
              {"state", state_json(p.state)}};
    if (p.pass > 0) {
      const auto& k = p.correction;
      e["flex_status"] = core::flex::to_string(k.status);
      e["d_c_n_alpha_per_rad"] = k.d_c_n_alpha;
      e["d_c_m_alpha_per_rad"] = k.d_c_m_alpha;
      e["d_c_mq"] = k.d_c_mq;
      e["d_c_a"] = k.d_c_a;
      e.update(polar_json(k.d_c_m0, "d_c_m0", "d_c_m0_angle_deg"));
      e.update(polar_json(k.d_eps, "d_thrust_misalignment_deg", "d_thrust_misalignment_angle_deg", units::kDegPerRad));
      const auto& a = p.corrected.asymmetries;
      e["corrected_asymmetries"] = {{"c_m0", a.c_m0},
                                    {"c_m0_angle_deg", rad_to_deg(a.c_m0_angle_rad)},
                                    {"thrust_misalignment_deg", rad_to_deg(a.thrust_misalignment_rad)},
                                    {"nozzle_offset_m", a.nozzle_offset_m}};
    }
    arr.push_back(std::move(e));
  }
  return arr;
}

// RPM's resonant state at t, from the requested source (the linear trim, with a warning, when
// the resonance analysis finds no trim).
core::flex::ResonantState rigid_state(const FlexRequest& req, double t, json& warnings) {
  if (req.iteration.rigid_state == core::flex::RigidStateSource::resonance) {
    const auto r = core::flex::resonance_analysis_state(req.c, req.model, t, req.iteration.seed_p_res);
    if (r.ok) return r.state;
    warnings.push_back("the resonance analysis found no resonant trim (" + r.message + "); the linear trim was used");
  }
  return core::flex::linear_resonant_state(req.c, req.model, t, req.iteration.seed_p_res);
}

// What the user should know about the model behind the corrections.
void model_warnings(const FlexRequest& req, const core::flex::FlexModel& fm, const core::flex::FlexCorrection& k,
                    const core::flex::ResonantState& state, json& warnings) {
  if (k.fins && !k.fins->applied) warnings.push_back(k.fins->message + "; dC_ld and dC_lp left at zero");
  const auto& rp = fm.plane(core::flex::Plane::pitch).modes.rigid;
  if (std::fabs(rp.mass_kg - state.condition.mass_kg) > 0.05 * state.condition.mass_kg)
    warnings.push_back("the structure's mass (" + std::to_string(rp.mass_kg) + " kg) differs by more than 5% from the vehicle's at t (" +
                       std::to_string(state.condition.mass_kg) + " kg)");
  if (fm.default_distribution())
    warnings.push_back("no normal_force_distribution given: C_Na is split into a nose lump and a fin lump (reconstructed)");
  if (const double contrast = core::flex::stiffness_contrast(req.structure, fm.plane(core::flex::Plane::pitch).beam);
      contrast > 1e6)
    warnings.push_back("the stiffest elastic element (EI / length) is " + core::format_number(contrast, 3) +
                       " times the softest joint spring: round-off in the stiffness matrix may cost the lowest modes "
                       "their accuracy; declare very stiff segments rigid (segments[].rigid) or use fewer elements");
  for (const auto& w : core::describe_clamps(state.condition.clamps)) warnings.push_back(w);
}

// The rigid properties, the bending modes of both planes and the twist modes.
json all_modes_json(const FlexRequest& req, const core::flex::FlexModel& fm) {
  const auto& rp = fm.plane(core::flex::Plane::pitch).modes.rigid;
  core::flex::TwistModes tw;
  try {
    tw = core::flex::twist_modes(req.structure, req.flex.beam, 6);
  } catch (const std::runtime_error& e) {  // as for the bending modes (run_shard)
    throw ApiError(ErrorCode::invalid_case, "the structure has no twist modes", {{"/vehicle/structure", e.what()}});
  }
  json twist = json::array();
  for (std::size_t i = 0; i < tw.omega_rad_s.size(); ++i)
    twist.push_back({{"omega_rad_s", tw.omega_rad_s[i]}, {"frequency_hz", units::rad_s_to_hz(tw.omega_rad_s[i])},
                     {"generalized_inertia_kg_m2", tw.generalized_inertia[i]}});
  return {{"rigid", {{"mass_kg", rp.mass_kg}, {"x_cg_m", rp.x_cg_m}, {"pitch_inertia_kg_m2", rp.pitch_inertia_kg_m2}}},
          {"station_m", fm.plane(core::flex::Plane::pitch).beam.station_m},
          {"pitch", modes_json(fm.plane(core::flex::Plane::pitch), req.shapes_reported)},
          {"yaw", modes_json(fm.plane(core::flex::Plane::yaw), req.shapes_reported)},
          {"twist", std::move(twist)}};
}

json iteration_json(const core::flex::IterationResult& it, core::flex::ToleranceKind kind) {
  using core::flex::ToleranceKind;
  const char* units = kind == ToleranceKind::cg_offset || kind == ToleranceKind::delcg ? "m"
                      : kind == ToleranceKind::c_m0_intercept                          ? "c_m0"
                                                                                       : "rad";
  return {{"status", it.status},
          {"message", it.message},
          {"converged_on", it.converged_on},
          {"tolerance", core::flex::to_string(kind)},
          {"tolerance_units", units},
          {"time_s", it.time_s},
          {"passes", passes_json(it)}};
}

class FlexAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override { return {"flex", "/v1/flex", "FLEXCOR elastic corrections", false}; }

  json normalize(const json& request) const override {
    json echo;
    read_request(request, &echo);
    return canonical_request(request, std::move(echo));
  }

  json run_shard(const json& normalized, std::size_t, const RunContext& ctx) const override {
    FlexRequest req = read_request(normalized, nullptr);
    req.flex.cancel = ctx.cancel;  // a cancelled job or an abandoned request stops between eigensolutions
    req.iteration.cancel = ctx.cancel;
    json warnings = json::array();
    std::optional<core::flex::FlexModel> built;
    try {
      built.emplace(req.structure, req.flex, req.c.vehicle.reference_diameter_m, req.c.vehicle.propulsion.nozzle_x_m);
    } catch (const std::runtime_error& e) {  // a structure the modes cannot be built for
      throw ApiError(ErrorCode::invalid_case, "the structure has no free-free modes", {{"/vehicle/structure", e.what()}});
    }
    const core::flex::FlexModel& fm = *built;
    if (fm.cancelled()) return cancelled_result("while the modes were built");
    const auto res = core::flex::nominal_resonance_time(req.c, req.iteration.seed_p_res);
    const double t = req.iteration.time_s ? *req.iteration.time_s : res.time_s;
    if (!req.iteration.time_s && !res.crossed)
      warnings.push_back("the spin p_ss never reaches p_res; FLEXCOR is evaluated at the closest approach (p_ss/p_res = " +
                         std::to_string(res.closest_ratio) + ")");
    const core::flex::ResonantState state = rigid_state(req, t, warnings);
    core::flex::FlexCorrection k = fm.correct(state.condition, req.c.asymmetries, state.gamma);
    if (k.status == core::flex::FlexStatus::cancelled) return cancelled_result("in the correction at the resonant state");
    model_warnings(req, fm, k, state, warnings);
    if (ctx.cancel && ctx.cancel->load()) return cancelled_result("after the correction at the resonant state");
    json result = {
        {"status", core::flex::to_string(k.status)},
        {"message", k.message.empty() ? "elastic corrections at the resonant state" : k.message},
        {"resonance", {{"time_s", t}, {"crossed", res.crossed}, {"closest_p_ss_over_p_res", res.closest_ratio}}},
        {"rigid_state", state_json(state)},
        {"modes", all_modes_json(req, fm)},
        {"correction", correction_json(k, fm, state.condition)},
    };
    if (req.iterate) {
      const core::flex::IterationResult it = core::flex::iterate_rpm_flexcor(req.c, req.model, fm, req.iteration);
      if (it.status == "cancelled") return cancelled_result("in the RPM-FLEXCOR iteration: " + it.message);
      for (const auto& w : it.warnings) warnings.push_back(w);
      if (req.iteration.tolerance == core::flex::ToleranceKind::delcg && req.iteration.dcg_form == core::DcgForm::seed_linear)
        warnings.push_back(std::string("dcg_form seed_linear: ") + core::describe(req.iteration.dcg_form));
      result["iteration"] = iteration_json(it, req.iteration.tolerance);
    }
    result["warnings"] = std::move(warnings);
    return result;
  }

  std::string svg(const json& result) const override { return plots::flex_svg(result); }

 private:
  // A cancelled run keeps nothing worth returning (a job discards a cancelled shard; an
  // abandoned synchronous request has no reader): the outcome only.
  // `where` says where the flag was seen.
  static json cancelled_result(const std::string& where) {
    return {{"status", "cancelled"}, {"message", "the FLEXCOR run was cancelled " + where}, {"warnings", json::array()}};
  }

 public:

  // The solved deflection, one row per node: station_m, v_m, w_m.
  std::string csv(const json& result) const override {
    if (!result.contains("correction"))
      throw ApiError(ErrorCode::not_acceptable, "no deflection to render: " + result.value("message", std::string()));
    const json& c = result.at("correction");
    if (!c.contains("deflection"))
      throw ApiError(ErrorCode::not_acceptable, "no deflection to render: " + c.value("message", std::string()));
    const json& d = c.at("deflection");
    std::string out = "station_m,v_m,w_m\n";
    char buf[96];
    for (std::size_t i = 0; i < d.at("station_m").size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.10g,%.10g,%.10g\n", d["station_m"][i].get<double>(), d["v_m"][i].get<double>(),
                    d["w_m"][i].get<double>());
      out += buf;
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<Analysis> make_flex_analysis() { return std::make_unique<FlexAnalysis>(); }

}  // namespace rollres::api
