// POST /v1/aero/estimate: Barrowman C_Na and x_cp, strip-theory C_ld and C_lp, a
// quasi-steady C_mq, across Mach (core/barrowman.hpp gives the sources and the validity).
#include <cmath>
#include <sstream>

#include "api/analysis.hpp"
#include "api/analysis_factories.hpp"
#include "api/plots.hpp"
#include "api/json_reader.hpp"
#include "core/barrowman.hpp"
#include "core/table.hpp"

namespace rollres::api {
namespace {

const std::vector<double> kDefaultMach = {0.0, 0.3, 0.6, 0.8, 0.9, 1.1, 1.3, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0};

core::AeroGeometry read_geometry(Reader& g) {
  core::AeroGeometry geo;
  geo.reference_diameter_m = g.number("reference_diameter_m", Range::positive());
  {
    Reader n = g.object("nose", true);
    geo.nose.shape = n.string("shape", "ogive", {"ogive", "cone"}) == "cone" ? core::NoseCone::Shape::cone
                                                                             : core::NoseCone::Shape::ogive;
    geo.nose.length_m = n.number("length_m", Range::positive());
    geo.nose.base_diameter_m = n.number("base_diameter_m", 0.0, Range::non_negative());
  }
  if (const json* ts = g.array("transitions", false, 32)) {
    for (std::size_t i = 0; i < ts->size(); ++i) {
      Reader t((*ts)[i], g.child("transitions") + "/" + std::to_string(i), g.errors());
      core::ConicalTransition c;
      c.x_m = t.number("x_m", Range::non_negative());
      c.length_m = t.number("length_m", Range::positive());
      c.fore_diameter_m = t.number("fore_diameter_m", Range::non_negative());
      c.aft_diameter_m = t.number("aft_diameter_m", Range::non_negative());
      geo.transitions.push_back(c);
    }
  }
  if (const json* fs = g.array("fins", false, 8)) {
    for (std::size_t i = 0; i < fs->size(); ++i) {
      Reader f((*fs)[i], g.child("fins") + "/" + std::to_string(i), g.errors());
      core::TrapezoidalFins fin;
      fin.count = static_cast<int>(f.integer("count", 4, 1, 16));
      fin.root_chord_m = f.number("root_chord_m", Range::positive());
      fin.tip_chord_m = f.number("tip_chord_m", Range::non_negative());
      fin.span_m = f.number("span_m", Range::positive());
      fin.sweep_m = f.number("sweep_m", 0.0, Range::closed(-100.0, 100.0));
      fin.root_le_x_m = f.number("root_le_x_m", Range::non_negative());
      fin.body_diameter_m = f.number("body_diameter_m", 0.0, Range::non_negative());
      geo.fin_sets.push_back(fin);
    }
  }
  g.raw("source");
  return geo;
}

struct Parsed {
  core::AeroGeometry geometry;
  std::vector<double> mach;
  double x_cg_m = -1.0;
  json options_echo;
  std::string geometry_pointer = "/geometry";
};

Parsed parse(const json& request) {
  Errors errors;
  Parsed p;
  {
    Reader root(request, "", errors);
    if (root.has("vehicle") && !root.has("geometry")) {
      // A whole case (e.g. an example): its vehicle.geometry; the rest is not used here.
      p.geometry_pointer = "/vehicle/geometry";
      Reader v = root.object("vehicle");
      {
        Reader g = v.object("geometry", true);
        p.geometry = read_geometry(g);
      }
      if (v.ok())
        for (const auto& item : request.at("vehicle").items()) v.raw(item.key().c_str());
      root.raw("asymmetries");
      root.raw("trajectory");
    } else {
      Reader g = root.object("geometry", true);
      p.geometry = read_geometry(g);
    }
    Reader o = root.object("options");
    o.raw("aero_model");  // common case options: accepted, not used by the estimate
    o.raw("p_res_form");
    p.mach = o.has("mach") ? o.numbers("mach", 1, Range::closed(0.0, 10.0), 200) : kDefaultMach;
    o.raw("mach");
    if (auto e = core::check_abscissa(p.mach); !e.empty() && !p.mach.empty())
      for (std::size_t i = 1; i < p.mach.size(); ++i)
        if (!(p.mach[i] > p.mach[i - 1])) {
          errors.add("/options/mach/" + std::to_string(i), "must be strictly increasing: " + std::to_string(p.mach[i]) +
                                                                " follows " + std::to_string(p.mach[i - 1]));
          break;
        }
    if (auto cg = o.optional_number("x_cg_m", Range::non_negative())) p.x_cg_m = *cg;
    p.options_echo = {{"mach", p.mach}};
    if (p.x_cg_m >= 0) p.options_echo["x_cg_m"] = p.x_cg_m;
    root.finish();
    if (errors.empty())
      for (const auto& i : core::validate(p.geometry, p.geometry_pointer)) errors.add(i.pointer, i.detail);
  }
  errors.throw_if_any();
  return p;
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
    if (p.x_cg_m >= 0) aero["c_mq"] = json::array();
    bool transonic = false;
    for (double m : p.mach) {
      const core::AeroEstimate e = core::estimate_aero(p.geometry, m, p.x_cg_m);
      transonic = transonic || e.regime == core::AeroEstimate::Regime::transonic_blend;
      json comps = json::array();
      for (const auto& c : e.components) comps.push_back({{"name", c.name}, {"c_n_alpha_per_rad", c.c_n_alpha}, {"x_cp_m", c.x_cp_m}});
      json j = {{"mach", m},
                {"regime", core::to_string(e.regime)},
                {"c_n_alpha_per_rad", e.c_n_alpha},
                {"x_cp_m", e.x_cp_m},
                {"c_l_delta_per_rad", e.c_l_delta},
                {"c_lp", e.c_lp},
                {"c_mq", std::isnan(e.c_mq) ? json(nullptr) : json(e.c_mq)},
                {"components", std::move(comps)}};
      estimates.push_back(std::move(j));
      aero["mach"].push_back(m);
      aero["c_n_alpha_per_rad"].push_back(e.c_n_alpha);
      aero["x_cp_m"].push_back(e.x_cp_m);
      aero["c_l_delta_per_rad"].push_back(e.c_l_delta);
      aero["c_lp"].push_back(e.c_lp);
      if (p.x_cg_m >= 0) aero["c_mq"].push_back(e.c_mq);
    }
    json out;
    out["status"] = "estimated";
    out["message"] = "Barrowman estimate at " + std::to_string(p.mach.size()) + " Mach numbers";
    out["estimates"] = std::move(estimates);
    out["aero"] = std::move(aero);  // columns in the wire form of vehicle.aero
    out["validity"] = {{"subsonic_max_mach", core::kSubsonicLimitMach}, {"supersonic_min_mach", core::kSupersonicFromMach}};
    out["notes"] = core::aero_estimate_notes();
    json warnings = json::array();
    if (transonic)
      warnings.push_back("some Mach numbers lie between " + std::to_string(core::kSubsonicLimitMach) + " and " +
                         std::to_string(core::kSupersonicFromMach) +
                         ": the fin terms there are a linear blend of the subsonic and supersonic theories (regime transonic_blend)");
    if (p.x_cg_m < 0) warnings.push_back("options.x_cg_m not given: C_mq is not estimated");
    out["warnings"] = std::move(warnings);
    return out;
  }

  // One row per Mach number: the totals, then each component's C_Na and x_cp.
  std::string svg(const json& result) const override { return plots::aero_estimate_svg(result); }

  std::string csv(const json& result) const override {
    std::ostringstream out;
    out.precision(10);
    const json& est = result.at("estimates");
    out << "mach,regime,c_n_alpha_per_rad,x_cp_m,c_l_delta_per_rad,c_lp,c_mq";
    if (!est.empty())
      for (const auto& c : est[0].at("components"))
        out << "," << c.at("name").get<std::string>() << " c_n_alpha_per_rad," << c.at("name").get<std::string>() << " x_cp_m";
    out << "\n";
    for (const auto& e : est) {
      out << e.at("mach").get<double>() << "," << e.at("regime").get<std::string>() << "," << e.at("c_n_alpha_per_rad").get<double>()
          << "," << e.at("x_cp_m").get<double>() << "," << e.at("c_l_delta_per_rad").get<double>() << ","
          << e.at("c_lp").get<double>() << ",";
      if (!e.at("c_mq").is_null()) out << e.at("c_mq").get<double>();
      for (const auto& c : e.at("components")) out << "," << c.at("c_n_alpha_per_rad").get<double>() << "," << c.at("x_cp_m").get<double>();
      out << "\n";
    }
    return out.str();
  }
};

}  // namespace

std::unique_ptr<Analysis> make_aero_estimate_analysis() { return std::make_unique<AeroEstimateAnalysis>(); }

}  // namespace rollres::api
