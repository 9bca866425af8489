// POST /v1/fins/stiffness and `rollres run fins/stiffness`: torque-box stiffness with
// taper, multi-cell torsion, elastic axis, and over the trajectory the fin twist under
// load, the loss of effectiveness, the divergence dynamic pressure with its margin and a
// NACA TN 4197 flutter estimate (core/fins).
#include <cmath>
#include <cstdio>
#include <limits>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/json_case.hpp"
#include "api/json_structure.hpp"
#include "api/plots.hpp"
#include "api/trajectory_span.hpp"
#include "core/atmosphere.hpp"
#include "core/flight_condition.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

struct FinsRequest {
  core::Case c;
  FinStructure fins;
  std::vector<double> times_s;  // empty: every trajectory point
  double incidence_deg = 1.0;
};

FinsRequest read_request(const json& request, json* echo_out) {
  FinsRequest out;
  json echo = json::object();
  read_case_request(request, echo, out.c,
                    [&](Reader& o, [[maybe_unused]] bool case_ok, [[maybe_unused]] const CommonOptions& common) {
    [[maybe_unused]] Errors& errors = o.errors();
    if (auto f = read_fin_structure(request, errors, true, out.c.vehicle.reference_diameter_m)) out.fins = *f;
    out.times_s = o.numbers("times_s", 0, Range::non_negative(), 10000);
    out.incidence_deg = o.number("incidence_deg", 1.0, Range::closed(0.0, 30.0));
    if (case_ok) check_within_trajectory(errors, o.child("times_s"), out.times_s, out.c);
    echo["times_s"] = out.times_s;
    echo["incidence_deg"] = out.incidence_deg;
  });
  if (echo_out) *echo_out = std::move(echo);
  return out;
}

json finite(double v) { return std::isfinite(v) ? json(v) : json(); }

// The figures over the trajectory (every point, or times_s) and their least margins.
struct FinSeries {
  json series;
  std::size_t rows = 0;
  double min_div = 0, min_flut = 0, t_div = 0, t_flut = 0;
  std::uint32_t clamps = 0;
};

FinSeries fin_series(const FinsRequest& req, const core::fins::GeneralizedStiffness& k) {
  const FinStructure& f = req.fins;
  const core::FlightModel fm(req.c);
  const std::vector<double> times = req.times_s.empty() ? fm.trajectory_times() : req.times_s;
  json series = {{"time_s", json::array()}, {"qbar_pa", json::array()}, {"mach", json::array()},
                 {"fin_lift_slope_per_rad", json::array()}, {"effectiveness", json::array()},
                 {"roll_damping_effectiveness", json::array()}, {"tip_twist_deg", json::array()},
                 {"tip_twist_at_cant_deg", json::array()}, {"divergence_qbar_pa", json::array()},
                 {"divergence_margin", json::array()}, {"flutter_velocity_m_s", json::array()},
                 {"flutter_margin", json::array()}};
  double min_div = std::numeric_limits<double>::infinity(), min_flut = min_div, t_div = 0, t_flut = 0;
  std::uint32_t clamps = 0;
  const double cant_deg = units::rad_to_deg(req.c.vehicle.fins.cant_rad);
  for (double t : times) {
    const core::FlightCondition fc = fm.at(t);
    clamps |= fc.clamps;
    const auto aero = core::fins::estimate_fin_aero(f.planform, fc.mach);
    const auto r = core::fins::fin_static_aeroelastic(f.planform, k, aero, fc.qbar_pa);
    const double div_margin = r.can_diverge && fc.qbar_pa > 0 ? r.divergence_qbar_pa / fc.qbar_pa - 1.0
                                                              : std::numeric_limits<double>::infinity();
    // Static pressure and speed of sound: US76 at altitude, or from qbar and Mach.
    double pressure = 0, sound = 0;
    if (std::isfinite(fc.altitude_m)) {
      const core::AtmosphereState atm = core::us76(fc.altitude_m);
      pressure = atm.pressure_pa;
      sound = atm.speed_of_sound_m_s;
    } else if (fc.mach > 0) {
      pressure = 2.0 * fc.qbar_pa / (units::kGammaAir * fc.mach * fc.mach);
      sound = fc.velocity_m_s / fc.mach;
    }
    const double vf = f.shear_modulus_pa > 0 ? core::fins::flutter_velocity_tn4197(f.planform, f.shear_modulus_pa, pressure, sound)
                                             : std::numeric_limits<double>::quiet_NaN();
    const double flut_margin = fc.velocity_m_s > 0 ? vf / fc.velocity_m_s - 1.0 : std::numeric_limits<double>::infinity();
    series["time_s"].push_back(t);
    series["qbar_pa"].push_back(fc.qbar_pa);
    series["mach"].push_back(fc.mach);
    series["fin_lift_slope_per_rad"].push_back(aero.lift_slope_per_rad);
    series["effectiveness"].push_back(r.diverged ? json() : json(r.effectiveness_uniform));
    series["roll_damping_effectiveness"].push_back(r.diverged ? json() : json(r.effectiveness_roll));
    // tip_twist_per_incidence is rad per rad: the same ratio in degrees.
    series["tip_twist_deg"].push_back(r.diverged ? json() : json(r.tip_twist_per_incidence * req.incidence_deg));
    series["tip_twist_at_cant_deg"].push_back(r.diverged ? json() : json(r.tip_twist_per_incidence * cant_deg));
    series["divergence_qbar_pa"].push_back(finite(r.divergence_qbar_pa));
    series["divergence_margin"].push_back(finite(div_margin));
    series["flutter_velocity_m_s"].push_back(finite(vf));
    series["flutter_margin"].push_back(finite(flut_margin));
    if (div_margin < min_div) min_div = div_margin, t_div = t;
    if (std::isfinite(flut_margin) && flut_margin < min_flut) min_flut = flut_margin, t_flut = t;
  }
  return {std::move(series), times.size(), min_div, min_flut, t_div, t_flut, clamps};
}

class FinsStiffnessAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override {
    return {"fins/stiffness", "/v1/fins/stiffness", "fin stiffness and aeroelastic figures", false};
  }

  json normalize(const json& request) const override {
    json echo;
    read_request(request, &echo);
    return canonical_request(request, std::move(echo));
  }

  json run_shard(const json& normalized, std::size_t, const RunContext&) const override {
    const FinsRequest req = read_request(normalized, nullptr);
    const FinStructure& f = req.fins;
    const core::fins::TaperFactors tf = core::fins::taper_factors(f.box);
    const core::fins::GeneralizedStiffness k = core::fins::generalized_stiffness(f.box);
    json ea = json::array();
    for (double eta : {0.25, 0.5, 0.75, 1.0}) ea.push_back({{"eta", eta}, {"x_ea_m", core::fins::elastic_axis_m(k, eta)}});
    FinSeries fs = fin_series(req, k);
    const double min_div = fs.min_div, min_flut = fs.min_flut, t_div = fs.t_div, t_flut = fs.t_flut;
    const std::uint32_t clamps = fs.clamps;
    json warnings = json::array();
    for (const auto& w : core::describe_clamps(clamps)) warnings.push_back(w);
    warnings.push_back("fin strip aerodynamics (lift slope and chordwise centre of pressure) are estimated from the planform (reconstructed)");
    const bool diverges = std::isfinite(min_div) && min_div <= 0;
    const bool flutters = std::isfinite(min_flut) && min_flut <= 0;
    std::string status = diverges ? "divergence" : flutters ? "flutter_margin_exceeded" : "ok";
    const bool flutter_estimated = f.shear_modulus_pa > 0;
    std::string message = diverges ? "the dynamic pressure reaches the fins' divergence dynamic pressure at t = " + std::to_string(t_div) + " s"
                          : flutters ? "the velocity exceeds the TN 4197 flutter estimate at t = " + std::to_string(t_flut) + " s"
                          : flutter_estimated ? "no divergence and no flutter-estimate exceedance over the times evaluated"
                                              : "no divergence over the times evaluated; flutter was not estimated "
                                                "(vehicle.fin_structure.shear_modulus_pa is not given)";
    if (!flutter_estimated)
      warnings.push_back("no flutter estimate: vehicle.fin_structure.shear_modulus_pa is not given");
    return {
        {"status", status},
        {"message", message},
        {"torque_box",
         {{"k_tt_n_m_per_rad", k.k_tt_n_m}, {"k_bb_n_per_m", k.k_bb_n_m}, {"k_tb_n", k.k_tb_n},
          {"gj_root_n_m2", f.box.gj_root_n_m2}, {"ei_root_n_m2", f.box.ei_root_n_m2},
          {"taper", {{"r_b", tf.r_b}, {"r_h", tf.r_h}, {"p", tf.p}, {"q", tf.q}, {"r", tf.r}}}}},
        {"torsion_constant_m4", f.cells ? json(f.torsion_constant_m4) : json()},
        {"elastic_axis", {{"x_ea_tip_m", k.x_ea_tip_m}, {"points", std::move(ea)},
                          {"statically_stable_note", "the fin is statically stable when its elastic axis lies forward of its centre of pressure"}}},
        {"summary", {{"min_divergence_margin", finite(min_div)}, {"min_divergence_margin_time_s", t_div},
                     {"min_flutter_margin", finite(min_flut)}, {"min_flutter_margin_time_s", t_flut}}},
        {"rows", fs.rows},
        {"series", std::move(fs.series)},
        {"warnings", std::move(warnings)},
    };
  }

  std::string svg(const json& result) const override { return plots::fins_svg(result); }

  std::string csv(const json& result) const override {
    const json& s = result.at("series");
    static const char* cols[] = {"time_s", "qbar_pa", "mach", "fin_lift_slope_per_rad", "effectiveness",
                                 "roll_damping_effectiveness", "tip_twist_deg", "tip_twist_at_cant_deg",
                                 "divergence_qbar_pa", "divergence_margin", "flutter_velocity_m_s", "flutter_margin"};
    std::string out;
    for (std::size_t c = 0; c < std::size(cols); ++c) out += std::string(c ? "," : "") + cols[c];
    out += '\n';
    char buf[32];
    for (std::size_t i = 0; i < s.at("time_s").size(); ++i) {
      for (std::size_t c = 0; c < std::size(cols); ++c) {
        if (c) out += ',';
        const json& v = s.at(cols[c])[i];
        if (v.is_number()) {
          std::snprintf(buf, sizeof buf, "%.10g", v.get<double>());
          out += buf;
        }
      }
      out += '\n';
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<Analysis> make_fins_stiffness_analysis() { return std::make_unique<FinsStiffnessAnalysis>(); }

}  // namespace rollres::api
