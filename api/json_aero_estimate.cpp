#include "api/json_aero_estimate.hpp"

#include <cmath>

#include "api/json_aero_geometry.hpp"
#include "api/physical_limits.hpp"
#include "core/barrowman_drag.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

constexpr const char* kEstimated[] = {"c_n_alpha_per_rad", "x_cp_m", "c_l_delta_per_rad", "c_lp", "c_mq"};

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// The linear columns of the estimate on the grid (c_mq about x_cg).
void fill_columns(const core::AeroGeometry& g, core::EstimateOptions o, double x_cg, core::LinearAero& a) {
  o.x_cg_m = x_cg;
  a.c_n_alpha.clear(), a.x_cp_m.clear(), a.c_l_delta.clear(), a.c_lp.clear(), a.c_mq.clear();
  for (double m : a.mach) {
    const core::AeroEstimate e = core::estimate_aero(g, m, o);
    a.c_n_alpha.push_back(e.c_n_alpha);
    a.x_cp_m.push_back(e.x_cp_m);
    a.c_l_delta.push_back(e.c_l_delta);
    a.c_lp.push_back(e.c_lp);
    a.c_mq.push_back(e.c_mq);
  }
}

// The vehicle's reference must be the geometry's: the coefficients are on its area.
void check_reference(const core::AeroGeometry& g, const core::Vehicle& v, Reader& vehicle) {
  if (std::fabs(g.reference_diameter_m - v.reference_diameter_m) > 1e-9 * v.reference_diameter_m)
    vehicle.errors().add(vehicle.child("geometry") + "/reference_diameter_m",
                         "must equal vehicle/reference_diameter_m with aero.estimate (the coefficients are on its area)");
  if (v.reference_area_m2 &&
      std::fabs(*v.reference_area_m2 - units::kPi * v.reference_diameter_m * v.reference_diameter_m / 4) > 1e-9 * *v.reference_area_m2)
    vehicle.errors().add(vehicle.child("reference_area_m2"),
                         "must be pi d^2 / 4 with aero.estimate (the estimate's coefficients are on that area), or absent");
}

}  // namespace

const std::vector<double>& default_estimate_mach() {
  // Never destroyed (read by workers, which may run while exit() destroys statics).
  static const auto* grid = new std::vector<double>{0.0, 0.3, 0.6, 0.8, 0.9, 1.1, 1.3, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0};
  return *grid;
}

core::RollModel read_roll_model(Reader& o) {
  return o.string("roll_model", "strip_theory", {"strip_theory", "openrocket_like"}) == "openrocket_like"
             ? core::RollModel::openrocket_like
             : core::RollModel::strip_theory;
}

core::Interference read_interference(Reader& o) {
  return o.string("interference", "barrowman", {"barrowman", "slender_body"}) == "slender_body" ? core::Interference::slender_body
                                                                                             : core::Interference::barrowman;
}

core::EstimateOptions read_estimate_model(Reader& o) {
  core::EstimateOptions model;
  model.roll_model = read_roll_model(o);
  model.interference = read_interference(o);
  return model;
}

std::optional<core::InducedRollShape> read_induced_roll(Reader& o) {
  if (!o.has("induced_roll")) return std::nullopt;
  Reader r = o.object("induced_roll");
  if (!r.ok()) return std::nullopt;
  core::InducedRollShape s;
  s.alpha_star_rad = units::deg_to_rad(r.number("alpha_star_deg", Range::closed(0.1, 89.0)));
  s.peak = r.number("c_li_peak", Range::closed(-1.0, 1.0));
  r.finish();
  return s;
}

std::vector<double> read_table_angles(Reader& o) {
  const std::vector<double> deg = o.numbers("angles_deg", 0, Range::closed(0.0, 89.0), 100);
  if (deg.empty()) return core::default_nonlinear_angles_rad();
  if (deg.front() != 0.0) o.errors().add(o.child("angles_deg") + "/0", "must be 0: the tables start at alpha = 0");
  for (std::size_t i = 1; i < deg.size(); ++i)
    if (!(deg[i] > deg[i - 1])) {
      o.errors().add(o.child("angles_deg") + "/" + std::to_string(i), "must be strictly increasing");
      break;
    }
  std::vector<double> rad;
  for (double d : deg) rad.push_back(units::deg_to_rad(d));
  return rad;
}

bool read_estimated_aero(Reader& a, Reader& vehicle, core::Vehicle& v) {
  const std::size_t before = a.errors().list().size();
  Reader est = a.object("estimate");
  const core::EstimateOptions model = read_estimate_model(est);
  const std::optional<double> x_cg = est.optional_number("x_cg_m", Range::non_negative());
  const double altitude = est.number("altitude_m", 0.0, Range::closed(-5000.0, 100000.0));
  const std::string mode = est.string("nonlinear", "auto", {"auto", "on", "off"});
  const std::vector<double> angles = read_table_angles(est);
  const std::optional<core::InducedRollShape> induced = read_induced_roll(est);
  est.finish();
  v.aero.mach = a.has("mach") ? a.numbers("mach", 1, Range::closed(0.0, 10.0), 200) : default_estimate_mach();
  for (const char* key : kEstimated)
    if (a.raw(key)) a.errors().add(a.child(key), "is estimated from vehicle/geometry (aero/estimate): remove it, or remove estimate");
  for (const char* key : {"c_a", "c_npa"})
    if (a.has(key) && !a.has("mach")) a.errors().add(a.child(key), "needs aero/mach, the grid it is given on");
  v.aero.c_a = a.numbers("c_a", 0, physical::aero_coefficient());
  v.aero.c_npa = a.numbers("c_npa", 0, physical::aero_coefficient());
  if (v.aero.c_npa.empty()) v.aero.c_npa.assign(v.aero.mach.size(), 0.0);
  core::AeroGeometry g;
  {
    Reader gr = vehicle.object("geometry", true);
    if (gr.ok()) g = read_aero_geometry(gr);
  }
  if (a.errors().list().size() != before) return false;
  const core::Issues issues = core::validate(g, vehicle.child("geometry"));
  for (const auto& i : issues) a.errors().add(i.pointer, i.detail);
  for (std::size_t i = 1; i < v.aero.mach.size(); ++i)
    if (!(v.aero.mach[i] > v.aero.mach[i - 1])) {
      a.errors().add(a.child("mach") + "/" + std::to_string(i), "must be strictly increasing");
      return false;
    }
  if (mode == "on" && !(g.length_m > 0))
    a.errors().add(a.child("estimate") + "/nonlinear", "is \"on\" but vehicle/geometry/length_m (for body lift) is not given");
  check_reference(g, v, vehicle);
  if (a.errors().list().size() != before) return false;
  fill_columns(g, model, x_cg ? *x_cg : (v.mass.x_cg_m.empty() ? 0.5 * g.length_m : mean(v.mass.x_cg_m)), v.aero);
  if (v.aero.c_a.empty()) {
    for (double m : v.aero.mach) v.aero.c_a.push_back(g.length_m > 0 ? core::estimate_drag(g, m, altitude).c_a : 0.0);
  }
  const bool tables = mode == "on" || (mode == "auto" && g.length_m > 0);
  if (tables) {
    const core::NonlinearAero nl = core::estimate_nonlinear(g, v.aero.mach, angles, model);
    v.nonlinear.c_n = nl.c_n;
    v.nonlinear.c_m = nl.c_m;
    v.nonlinear.moment_reference_x_m = nl.moment_reference_x_m;
  }
  if (induced) v.nonlinear.c_li = core::induced_roll_table(*induced, v.aero.mach, angles);
  return tables || induced.has_value();
}

void merge_nonlinear(const core::NonlinearAero& user, Reader& nl, core::Vehicle& v) {
  const bool estimated_c_m = v.nonlinear.c_m.present();
  if (estimated_c_m) {
    for (const char* key : {"c_n", "c_m"})
      if (nl.has(key)) nl.errors().add(nl.child(key), "is estimated from vehicle/geometry (aero/estimate/nonlinear); remove it, or set that to \"off\"");
    if (nl.has("moment_reference_x_m") && user.moment_reference_x_m != 0.0)
      nl.errors().add(nl.child("moment_reference_x_m"), "is 0, the nose tip, for the estimated c_m");
  } else {
    v.nonlinear.c_n = user.c_n;
    v.nonlinear.c_m = user.c_m;
    v.nonlinear.moment_reference_x_m = user.moment_reference_x_m;
  }
  if (v.nonlinear.c_li.present()) {
    if (nl.has("c_li")) nl.errors().add(nl.child("c_li"), "is estimated from aero/estimate/induced_roll; remove one of them");
  } else {
    v.nonlinear.c_li = user.c_li;
  }
  v.nonlinear.c_xi = user.c_xi;
  v.nonlinear.c_ni = user.c_ni;
  v.nonlinear.c_yi = user.c_yi;
  v.nonlinear.c_mi = user.c_mi;
  v.nonlinear.c_nyi = user.c_nyi;
}

void refine_estimated_pitch_damping(const json& vehicle, core::Vehicle& v) {
  const json* est = vehicle.contains("aero") && vehicle["aero"].is_object() && vehicle["aero"].contains("estimate")
                        ? &vehicle["aero"]["estimate"]
                        : nullptr;
  if (!est || !est->is_object() || est->contains("x_cg_m") || v.mass.x_cg_m.empty() || !vehicle.contains("geometry")) return;
  Errors ignored;  // read and validated before
  core::AeroGeometry g;
  {
    Reader gr(vehicle["geometry"], "/vehicle/geometry", ignored);
    g = read_aero_geometry(gr);
  }
  core::EstimateOptions model;
  {
    Reader er(*est, "/vehicle/aero/estimate", ignored);
    model = read_estimate_model(er);
  }
  if (!ignored.empty() || !core::validate(g, "").empty()) return;
  core::LinearAero columns = v.aero;
  fill_columns(g, model, mean(v.mass.x_cg_m), columns);
  v.aero.c_mq = columns.c_mq;
}

}  // namespace rollres::api
