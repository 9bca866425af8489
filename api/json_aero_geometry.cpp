#include "api/json_aero_geometry.hpp"

#include "api/physical_limits.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

using Shape = core::NoseCone::Shape;
struct ShapeName {
  Shape shape;
  const char* name;
};
constexpr ShapeName kShapes[] = {{Shape::ogive, "ogive"},         {Shape::cone, "cone"},
                                 {Shape::ellipsoid, "ellipsoid"}, {Shape::power, "power"},
                                 {Shape::parabolic, "parabolic"}, {Shape::haack, "haack"}};

const char* shape_name(Shape s) {
  for (const auto& n : kShapes)
    if (n.shape == s) return n.name;
  return "ogive";
}

json table_to_json(const core::CoefficientTable& t) {
  json angles = json::array(), rows = json::array();
  for (double a : t.angle_rad) angles.push_back(units::rad_to_deg(a));
  const std::size_t nm = t.mach.size();
  for (std::size_t i = 0; i < t.angle_rad.size(); ++i) {
    json row = json::array();
    for (std::size_t j = 0; j < nm; ++j) row.push_back(t.values[i * nm + j]);
    rows.push_back(std::move(row));
  }
  return {{"angle_deg", std::move(angles)}, {"mach", t.mach}, {"values", std::move(rows)}};
}

}  // namespace

core::AeroGeometry read_aero_geometry(Reader& g) {
  core::AeroGeometry geo;
  geo.reference_diameter_m = g.number("reference_diameter_m", physical::reference_diameter_m());
  geo.length_m = g.number("length_m", 0.0, physical::dimension_m(0.0));
  geo.roughness_m = g.number("roughness_m", geo.roughness_m, Range::closed(0.0, 0.01));
  {
    Reader n = g.object("nose", true);
    const std::string shape = n.string("shape", "ogive", {"ogive", "cone", "ellipsoid", "power", "parabolic", "haack"});
    for (const auto& s : kShapes)
      if (shape == s.name) geo.nose.shape = s.shape;
    geo.nose.length_m = n.number("length_m", physical::dimension_m());
    geo.nose.base_diameter_m = n.number("base_diameter_m", 0.0, physical::dimension_m(0.0));
    const double default_k = geo.nose.shape == Shape::power ? 0.5 : 0.0;
    geo.nose.shape_parameter = n.number("shape_parameter", default_k, Range::closed(0.0, 1.0));
  }
  if (const json* ts = g.array("transitions", false, 32)) {
    for (std::size_t i = 0; i < ts->size(); ++i) {
      Reader t((*ts)[i], g.child("transitions") + "/" + std::to_string(i), g.errors());
      core::ConicalTransition c;
      c.x_m = t.number("x_m", physical::station_m(0.0));
      c.length_m = t.number("length_m", physical::dimension_m());
      c.fore_diameter_m = t.number("fore_diameter_m", physical::dimension_m(0.0));
      c.aft_diameter_m = t.number("aft_diameter_m", physical::dimension_m(0.0));
      geo.transitions.push_back(c);
    }
  }
  if (const json* fs = g.array("fins", false, 8)) {
    for (std::size_t i = 0; i < fs->size(); ++i) {
      Reader f((*fs)[i], g.child("fins") + "/" + std::to_string(i), g.errors());
      core::TrapezoidalFins fin;
      fin.count = static_cast<int>(f.integer("count", 4, 1, 16));
      fin.root_chord_m = f.number("root_chord_m", physical::dimension_m());
      fin.tip_chord_m = f.number("tip_chord_m", physical::dimension_m(0.0));
      fin.span_m = f.number("span_m", physical::dimension_m());
      fin.sweep_m = f.number("sweep_m", 0.0, Range::closed(-100.0, 100.0));
      fin.root_le_x_m = f.number("root_le_x_m", physical::station_m(0.0));
      fin.body_diameter_m = f.number("body_diameter_m", 0.0, physical::dimension_m(0.0));
      fin.thickness_m = f.number("thickness_m", 0.0, Range::closed(0.0, 1.0));
      const std::string section = f.string("cross_section", "rounded", {"square", "rounded", "airfoil"});
      fin.section = section == "square" ? core::TrapezoidalFins::Section::square
                    : section == "airfoil" ? core::TrapezoidalFins::Section::airfoil
                                           : core::TrapezoidalFins::Section::rounded;
      geo.fin_sets.push_back(fin);
    }
  }
  if (const json* lg = g.array("launch_guides", false, 32)) {
    for (std::size_t i = 0; i < lg->size(); ++i) {
      Reader l((*lg)[i], g.child("launch_guides") + "/" + std::to_string(i), g.errors());
      core::LaunchGuide guide;
      guide.outer_radius_m = l.number("outer_radius_m", Range::closed(1e-6, 1.0));
      guide.inner_radius_m = l.number("inner_radius_m", 0.0, Range::closed(0.0, 1.0));
      guide.length_m = l.number("length_m", Range::closed(0.0, 100.0));
      guide.count = static_cast<int>(l.integer("count", 1, 1, 64));
      if (guide.inner_radius_m >= guide.outer_radius_m)
        g.errors().add(l.child("inner_radius_m"), "must be below outer_radius_m");
      geo.launch_guides.push_back(guide);
    }
  }
  g.raw("source");
  return geo;
}

json to_json(const core::AeroGeometry& g) {
  json nose = {{"shape", shape_name(g.nose.shape)}, {"length_m", g.nose.length_m}};
  if (g.nose.base_diameter_m > 0) nose["base_diameter_m"] = g.nose.base_diameter_m;
  if (g.nose.shape == Shape::power || g.nose.shape == Shape::parabolic || g.nose.shape == Shape::haack)
    nose["shape_parameter"] = g.nose.shape_parameter;
  json out = {{"reference_diameter_m", g.reference_diameter_m}, {"nose", std::move(nose)}};
  if (g.length_m > 0) out["length_m"] = g.length_m;
  out["roughness_m"] = g.roughness_m;
  if (!g.transitions.empty()) {
    json ts = json::array();
    for (const auto& t : g.transitions)
      ts.push_back({{"x_m", t.x_m}, {"length_m", t.length_m}, {"fore_diameter_m", t.fore_diameter_m},
                    {"aft_diameter_m", t.aft_diameter_m}});
    out["transitions"] = std::move(ts);
  }
  if (!g.fin_sets.empty()) {
    json fs = json::array();
    for (const auto& f : g.fin_sets) {
      json j = {{"count", f.count},         {"root_chord_m", f.root_chord_m}, {"tip_chord_m", f.tip_chord_m},
                {"span_m", f.span_m},       {"sweep_m", f.sweep_m},           {"root_le_x_m", f.root_le_x_m}};
      if (f.body_diameter_m > 0) j["body_diameter_m"] = f.body_diameter_m;
      if (f.thickness_m > 0) j["thickness_m"] = f.thickness_m;
      j["cross_section"] = f.section == core::TrapezoidalFins::Section::square    ? "square"
                           : f.section == core::TrapezoidalFins::Section::airfoil ? "airfoil"
                                                                                  : "rounded";
      fs.push_back(std::move(j));
    }
    out["fins"] = std::move(fs);
  }
  if (!g.launch_guides.empty()) {
    json ls = json::array();
    for (const auto& l : g.launch_guides)
      ls.push_back({{"outer_radius_m", l.outer_radius_m}, {"inner_radius_m", l.inner_radius_m}, {"length_m", l.length_m}, {"count", l.count}});
    out["launch_guides"] = std::move(ls);
  }
  return out;
}

json nonlinear_to_json(const core::NonlinearAero& nl) {
  json out = {{"moment_reference_x_m", nl.moment_reference_x_m}};
  if (nl.c_n.present()) out["c_n"] = table_to_json(nl.c_n);
  if (nl.c_m.present()) out["c_m"] = table_to_json(nl.c_m);
  if (nl.c_li.present()) out["c_li"] = table_to_json(nl.c_li);
  return out;
}

}  // namespace rollres::api
