// POST /v1/aero/estimate: Barrowman C_Na and x_cp, strip-theory C_ld and C_lp, a
// quasi-steady C_mq, across Mach (core/barrowman.hpp gives the sources and the validity).
#include <cmath>
#include <optional>
#include <sstream>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/json_aero_estimate.hpp"
#include "api/json_aero_geometry.hpp"
#include "api/json_case.hpp"
#include "api/plots.hpp"
#include "api/json_reader.hpp"
#include "core/barrowman.hpp"
#include "core/barrowman_drag.hpp"
#include "core/table.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {


struct Parsed {
  core::AeroGeometry geometry;
  std::vector<double> mach;
  core::EstimateOptions options;
  bool nonlinear = false;             // tables requested (or defaulted on with length_m)
  std::vector<double> angles_rad;     // of the tables
  double altitude_m = 0;              // of the drag's Reynolds number
  std::optional<core::InducedRollShape> induced;  // options.induced_roll
  json options_echo;
  std::string geometry_pointer = "/geometry";
};

void read_mach(Reader& o, Parsed& p, Errors& errors) {
  p.mach = o.has("mach") ? o.numbers("mach", 1, Range::closed(0.0, 10.0), 200) : default_estimate_mach();
  o.raw("mach");
  for (std::size_t i = 1; i < p.mach.size(); ++i)
    if (!(p.mach[i] > p.mach[i - 1])) {
      errors.add("/options/mach/" + std::to_string(i),
                 "must be strictly increasing: " + std::to_string(p.mach[i]) + " follows " + std::to_string(p.mach[i - 1]));
      break;
    }
}

void read_nonlinear_options(Reader& o, Parsed& p, Errors& errors) {
  const std::string mode = o.string("nonlinear", "auto", {"auto", "on", "off"});
  p.nonlinear = mode == "on" || (mode == "auto" && p.geometry.length_m > 0);
  if (mode == "on" && !(p.geometry.length_m > 0))
    errors.add("/options/nonlinear", "is \"on\" but " + p.geometry_pointer + "/length_m (the body length, for body lift) is not given");
  p.angles_rad = read_table_angles(o);
  p.options_echo["nonlinear"] = p.nonlinear ? "on" : "off";
  if (p.nonlinear) {
    json a = json::array();
    for (double r : p.angles_rad) a.push_back(units::rad_to_deg(r));
    p.options_echo["angles_deg"] = std::move(a);
  }
}

Parsed parse(const json& request) {
  Errors errors;
  Parsed p;
  {
    Reader root(request, "", errors);
    if (root.has("vehicle") && !root.has("geometry")) {
      // A whole case (e.g. an example): its vehicle.geometry. The rest is not used here but
      // is checked all the same (json_case.hpp): a case is valid whatever the analysis.
      p.geometry_pointer = "/vehicle/geometry";
      read_case(root);
      const json& v = request.at("vehicle");
      if (v.is_object() && v.contains("geometry")) {
        Reader g(v.at("geometry"), p.geometry_pointer, errors);
        p.geometry = read_aero_geometry(g);
      } else {
        errors.add(p.geometry_pointer, "is required: the estimate works from the vehicle's geometry");
      }
    } else {
      Reader g = root.object("geometry", true);
      p.geometry = read_aero_geometry(g);
    }
    Reader o = root.object("options");
    o.raw("aero_model");  // common case options: accepted, not used by the estimate
    o.raw("p_res_form");
    read_mach(o, p, errors);
    p.options_echo = {{"mach", p.mach}};
    if (auto cg = o.optional_number("x_cg_m", Range::non_negative())) {
      p.options.x_cg_m = *cg;
      p.options_echo["x_cg_m"] = *cg;
    }
    p.options.roll_model = read_roll_model(o);
    p.options_echo["roll_model"] = core::to_string(p.options.roll_model);
    p.options.interference = read_interference(o);
    p.options_echo["interference"] = core::to_string(p.options.interference);
    p.altitude_m = o.number("altitude_m", 0.0, Range::closed(-5000.0, 100000.0));
    p.options_echo["altitude_m"] = p.altitude_m;
    read_nonlinear_options(o, p, errors);
    p.induced = read_induced_roll(o);
    if (p.induced) {
      p.options_echo["induced_roll"] = {{"alpha_star_deg", units::rad_to_deg(p.induced->alpha_star_rad)}, {"c_li_peak", p.induced->peak}};
      if (!p.options_echo.contains("angles_deg")) {
        json a = json::array();
        for (double r : p.angles_rad) a.push_back(units::rad_to_deg(r));
        p.options_echo["angles_deg"] = std::move(a);
      }
    }
    root.finish();
    if (errors.empty())
      for (const auto& i : core::validate(p.geometry, p.geometry_pointer)) errors.add(i.pointer, i.detail);
  }
  errors.throw_if_any();
  return p;
}

json component_json(const core::ComponentEstimate& c) {
  json j = {{"name", c.name}, {"c_n_alpha_per_rad", c.c_n_alpha}, {"x_cp_m", c.x_cp_m}};
  if (c.kind == core::ComponentEstimate::Kind::fins) j["cp_fraction_of_mac"] = c.cp_fraction_of_mac;
  return j;
}

class AeroEstimateAnalysis final : public Analysis {
 public:
  AnalysisInfo info() const override {
    return {"aero/estimate", "/v1/aero/estimate", "aerodynamic derivatives estimated from geometry (Barrowman)", false};
  }

  json normalize(const json& request) const override {
    Parsed p = parse(request);
    return canonical_request(request, p.options_echo);
  }

  json run_shard(const json& normalized, std::size_t, const RunContext&) const override {
    const Parsed p = parse(normalized);
    json estimates = json::array();
    json aero = {{"mach", json::array()}, {"c_n_alpha_per_rad", json::array()}, {"x_cp_m", json::array()},
                 {"c_l_delta_per_rad", json::array()}, {"c_lp", json::array()}};
    const bool with_cg = p.options.x_cg_m >= 0;
    if (with_cg) aero["c_mq"] = json::array();
    const bool with_drag = p.geometry.length_m > 0;
    if (with_drag) aero["c_a"] = json::array();
    bool transonic = false;
    for (double m : p.mach) {
      const core::AeroEstimate e = core::estimate_aero(p.geometry, m, p.options);
      transonic = transonic || e.regime == core::AeroEstimate::Regime::transonic_blend;
      json comps = json::array();
      for (const auto& c : e.components) comps.push_back(component_json(c));
      estimates.push_back({{"mach", m},
                           {"regime", core::to_string(e.regime)},
                           {"c_n_alpha_per_rad", e.c_n_alpha},
                           {"x_cp_m", e.x_cp_m},
                           {"c_l_delta_per_rad", e.c_l_delta},
                           {"c_lp", e.c_lp},
                           {"c_mq", std::isnan(e.c_mq) ? json(nullptr) : json(e.c_mq)},
                           {"components", std::move(comps)}});
      if (with_drag) {
        const core::DragEstimate dr = core::estimate_drag(p.geometry, m, p.altitude_m);
        estimates.back()["c_a"] = dr.c_a;
        estimates.back()["drag"] = {{"friction", dr.friction}, {"pressure", dr.pressure}, {"base", dr.base}, {"reynolds", dr.reynolds}};
        aero["c_a"].push_back(dr.c_a);
      }
      aero["mach"].push_back(m);
      aero["c_n_alpha_per_rad"].push_back(e.c_n_alpha);
      aero["x_cp_m"].push_back(e.x_cp_m);
      aero["c_l_delta_per_rad"].push_back(e.c_l_delta);
      aero["c_lp"].push_back(e.c_lp);
      if (with_cg) aero["c_mq"].push_back(e.c_mq);
    }
    json out;
    out["status"] = "estimated";
    out["message"] = "Barrowman estimate at " + std::to_string(p.mach.size()) + " Mach numbers";
    out["estimates"] = std::move(estimates);
    out["aero"] = std::move(aero);  // columns in the wire form of vehicle.aero
    json warnings = json::array();
    core::NonlinearAero nl;
    if (p.nonlinear) {
      const core::BodyPlanform body = core::body_planform(p.geometry);
      nl = core::estimate_nonlinear(p.geometry, p.mach, p.angles_rad, p.options);
      out["body_planform"] = {{"area_m2", body.area_m2}, {"centroid_x_m", body.centroid_x_m}};
    } else {
      warnings.push_back(p.geometry_pointer + "/length_m not given: no nonlinear C_N / C_m tables and no drag c_a (body lift and skin friction need the body length)");
    }
    if (p.induced) {
      nl.c_li = core::induced_roll_table(*p.induced, p.mach, p.angles_rad);
      warnings.push_back("induced roll c_li is the seed's shape from options.induced_roll (4 c_li_peak (a/a*)(1 - a/a*)), not an "
                         "estimate from geometry; the other induced tables are absent");
    } else {
      warnings.push_back("induced aerodynamics (C_lI and the other induced tables) are not estimated from geometry: absent "
                         "(options.induced_roll gives c_li in the seed's shape from its vortex parameters)");
    }
    if (nl.any_present()) out["nonlinear"] = nonlinear_to_json(nl);
    out["validity"] = {{"subsonic_max_mach", core::kSubsonicLimitMach},
                       {"supersonic_min_mach", core::supersonic_from_mach(p.geometry)}};
    out["notes"] = core::aero_estimate_notes();
    if (transonic)
      warnings.push_back("some Mach numbers lie between " + std::to_string(core::kSubsonicLimitMach) + " and " +
                         std::to_string(core::supersonic_from_mach(p.geometry)) +
                         ": the fin terms there are a linear blend of the subsonic and supersonic theories (regime transonic_blend)");
    if (!with_cg) warnings.push_back("options.x_cg_m not given: C_mq is not estimated");
    if (with_drag && p.mach.back() > core::kDragTestedMaxMach)
      warnings.push_back("the drag c_a above Mach " + std::to_string(core::kDragTestedMaxMach) +
                         " (nose wave drag by the cone formula, transonic blend) is not tested against data");
    out["warnings"] = std::move(warnings);
    return out;
  }

  // One row per Mach number: the totals, then each component's C_Na and x_cp.
  std::string svg(const json& result) const override { return plots::aero_estimate_svg(result); }

  std::string csv(const json& result) const override {
    std::ostringstream out;
    out.precision(10);
    const json& est = result.at("estimates");
    out << "mach,regime,c_n_alpha_per_rad,x_cp_m,c_l_delta_per_rad,c_lp,c_mq,c_a";
    if (!est.empty())
      for (const auto& c : est[0].at("components"))
        out << "," << c.at("name").get<std::string>() << " c_n_alpha_per_rad," << c.at("name").get<std::string>() << " x_cp_m";
    out << "\n";
    for (const auto& e : est) {
      out << e.at("mach").get<double>() << "," << e.at("regime").get<std::string>() << "," << e.at("c_n_alpha_per_rad").get<double>()
          << "," << e.at("x_cp_m").get<double>() << "," << e.at("c_l_delta_per_rad").get<double>() << ","
          << e.at("c_lp").get<double>() << ",";
      if (!e.at("c_mq").is_null()) out << e.at("c_mq").get<double>();
      out << ",";
      if (e.contains("c_a")) out << e.at("c_a").get<double>();
      for (const auto& c : e.at("components")) out << "," << c.at("c_n_alpha_per_rad").get<double>() << "," << c.at("x_cp_m").get<double>();
      out << "\n";
    }
    return out.str();
  }
};

}  // namespace

std::unique_ptr<Analysis> make_aero_estimate_analysis() { return std::make_unique<AeroEstimateAnalysis>(); }

}  // namespace rollres::api
