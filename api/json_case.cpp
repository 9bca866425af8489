#include "api/json_case.hpp"

#include "api/json_aero_estimate.hpp"
#include "api/json_aero_geometry.hpp"
#include "api/json_structure.hpp"
#include "api/json_trajectory.hpp"
#include "api/physical_limits.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

std::vector<double> degrees(std::vector<double> v) {
  for (double& x : v) x = units::deg_to_rad(x);
  return v;
}

core::CoefficientTable read_table2d(Reader& parent, const char* key) {
  core::CoefficientTable t;
  if (!parent.has(key)) {
    parent.raw(key);
    return t;
  }
  Reader r = parent.object(key);
  t.angle_rad = degrees(r.numbers("angle_deg", 1, Range::closed(0.0, 180.0)));
  t.mach = r.numbers("mach", 1, Range::non_negative());
  const json* rows = r.array("values", true);
  if (rows) {
    if (rows->size() != t.angle_rad.size() && !t.angle_rad.empty())
      r.errors().add(r.child("values"), "needs one row per angle: " + std::to_string(t.angle_rad.size()) +
                                            " rows, has " + std::to_string(rows->size()));
    for (std::size_t i = 0; i < rows->size(); ++i) {
      const std::string p = r.child("values") + "/" + std::to_string(i);
      const json& row = (*rows)[i];
      if (!row.is_array() || row.size() != t.mach.size()) {
        r.errors().add(p, "must be an array of one value per Mach number (" + std::to_string(t.mach.size()) + ")");
        break;
      }
      for (std::size_t j = 0; j < row.size(); ++j) {
        double x = 0.0;
        if (!r.check_number(row[j], p + "/" + std::to_string(j), physical::aero_coefficient(), &x)) return t;
        t.values.push_back(x);
      }
    }
  }
  return t;
}

// The parts only some analyses use (flex's structure, the fins' structure, the estimate's
// geometry) are checked whatever the analysis, by their own readers: a case is valid or
// not, not valid for one analysis and not for another. An analysis that reads a part again
// reports each broken rule once (Errors::throw_if_any).
void read_other_parts(Reader& vehicle, double reference_diameter_m) {
  Errors& errors = vehicle.errors();
  if (const json* s = vehicle.raw("structure")) read_structure({{"vehicle", {{"structure", *s}}}}, errors, false);
  if (const json* f = vehicle.raw("fin_structure"))
    read_fin_structure({{"vehicle", {{"fin_structure", *f}}}}, errors, false, reference_diameter_m);
  if (vehicle.has("geometry")) {
    Reader g = vehicle.object("geometry");
    const std::size_t before = errors.list().size();
    const core::AeroGeometry geometry = read_aero_geometry(g);
    if (errors.list().size() == before) add_issues(errors, core::validate(geometry, g.pointer()));
  } else {
    vehicle.raw("geometry");
  }
}

}  // namespace

void add_issues(Errors& errors, const core::Issues& issues) {
  for (const auto& i : issues) errors.add(i.pointer, i.detail);
}

core::Vehicle read_vehicle(Reader& r) { return read_vehicle(r, false); }

core::Vehicle read_vehicle(Reader& r, bool stack_generated) {
  core::Vehicle v;
  if (auto n = r.optional_string("name")) v.name = *n;
  v.reference_diameter_m = r.number("reference_diameter_m", physical::reference_diameter_m());
  v.reference_area_m2 = r.optional_number("reference_area_m2", physical::reference_area_m2());
  {
    Reader f = r.object("fins");
    v.fins.count = static_cast<int>(f.integer("count", 4, 0, 16));
    v.fins.cant_rad = units::deg_to_rad(f.number("cant_deg", 0.0, Range::closed(-10.0, 10.0)));
    v.fins.fin1_roll_rad = units::deg_to_rad(f.number("fin1_roll_deg", 0.0, Range::closed(-360.0, 360.0)));
  }
  if (stack_generated) {
    for (const char* key : {"mass", "propulsion"})
      if (r.raw(key))
        r.errors().add(r.child(key), "is filled from trajectory/generate (the stages); remove it, or give the trajectory as a table");
  } else {
    Reader m = r.object("mass", true);
    v.mass.time_s = m.numbers("time_s");
    v.mass.mass_kg = m.numbers("mass_kg");
    v.mass.pitch_inertia_kg_m2 = m.numbers("pitch_inertia_kg_m2");
    v.mass.roll_inertia_kg_m2 = m.numbers("roll_inertia_kg_m2");
    v.mass.x_cg_m = m.numbers("x_cg_m", 1, physical::station_m(0.0));
  }
  if (stack_generated) {
    // filled from the stages
  } else if (r.has("propulsion")) {
    Reader p = r.object("propulsion");
    v.propulsion.time_s = p.numbers("time_s");
    v.propulsion.thrust_n = p.numbers("thrust_n", 1, physical::thrust_n());
    v.propulsion.mass_flow_kg_s = p.numbers("mass_flow_kg_s");
    v.propulsion.nozzle_x_m = p.number("nozzle_x_m", physical::station_m(0.0));
  } else {
    r.raw("propulsion");
    v.propulsion.nozzle_x_m = 0.0;
  }
  bool estimated_tables = false;
  Reader a = r.object("aero", true);
  if (a.has("estimate")) {
    estimated_tables = read_estimated_aero(a, r, v);  // the columns and body lift from vehicle.geometry
  } else {
    v.aero.mach = a.numbers("mach");
    const std::size_t n = v.aero.mach.size();
    v.aero.c_n_alpha = a.numbers("c_n_alpha_per_rad", 1, physical::aero_coefficient());
    v.aero.x_cp_m = a.numbers("x_cp_m", 1, physical::station_m(0.0));
    auto optional_column = [&](const char* key) {
      std::vector<double> c = a.numbers(key, 0, physical::aero_coefficient());
      if (c.empty() && !a.has(key)) c.assign(n, 0.0);
      return c;
    };
    v.aero.c_a = optional_column("c_a");
    v.aero.c_mq = optional_column("c_mq");
    v.aero.c_lp = optional_column("c_lp");
    v.aero.c_l_delta = optional_column("c_l_delta_per_rad");
    v.aero.c_npa = optional_column("c_npa");
  }
  a.finish();
  if (r.has("nonlinear")) {
    Reader nl = r.object("nonlinear");
    core::NonlinearAero user;
    core::NonlinearAero& into = estimated_tables ? user : v.nonlinear;  // beside estimated tables: api/json_aero_estimate.hpp
    into.moment_reference_x_m = nl.number("moment_reference_x_m", 0.0, physical::station_m(0.0));
    into.c_n = read_table2d(nl, "c_n");
    into.c_m = read_table2d(nl, "c_m");
    into.c_xi = read_table2d(nl, "c_xi");
    into.c_ni = read_table2d(nl, "c_ni");
    into.c_yi = read_table2d(nl, "c_yi");
    into.c_mi = read_table2d(nl, "c_mi");
    into.c_nyi = read_table2d(nl, "c_nyi");
    into.c_li = read_table2d(nl, "c_li");
    if (estimated_tables) merge_nonlinear(user, nl, v);
  } else {
    r.raw("nonlinear");
  }
  read_other_parts(r, v.reference_diameter_m);
  r.raw("source");  // free-form provenance
  return v;
}

core::Asymmetries read_asymmetries(Reader& r) {
  core::Asymmetries a;
  const Range angle = Range::closed(-720.0, 720.0);
  a.cg_offset_m = r.number("cg_offset_m", 0.0, Range::closed(0.0, 1.0));
  a.cg_offset_angle_rad = units::deg_to_rad(r.number("cg_offset_angle_deg", 0.0, angle));
  a.c_m0 = r.number("c_m0", 0.0, Range::closed(-1.0, 1.0));
  a.c_m0_angle_rad = units::deg_to_rad(r.number("c_m0_angle_deg", 0.0, angle));
  a.thrust_misalignment_rad = units::deg_to_rad(r.number("thrust_misalignment_deg", 0.0, Range::closed(0.0, 10.0)));
  a.thrust_misalignment_angle_rad = units::deg_to_rad(r.number("thrust_misalignment_angle_deg", 0.0, angle));
  a.nozzle_offset_m = r.number("nozzle_offset_m", 0.0, Range::closed(0.0, 1.0));
  a.nozzle_offset_angle_rad = units::deg_to_rad(r.number("nozzle_offset_angle_deg", 0.0, angle));
  r.raw("source");
  return a;
}

core::Trajectory read_trajectory(Reader& r) { return read_trajectory(r, nullptr); }

core::Trajectory read_trajectory(Reader& r, std::optional<core::TrajectorySpec>* generate) {
  core::Trajectory t;
  if (r.has("generate")) {
    if (!generate) {
      r.raw("generate");
      r.errors().add(r.child("generate"), "is not accepted here; give the trajectory as a table");
      return t;
    }
    for (const char* key : {"time_s", "velocity_m_s", "altitude_m", "qbar_pa", "mach"})
      if (r.raw(key)) r.errors().add(r.child(key), "cannot be given with generate");
    Reader g = r.object("generate");
    *generate = read_trajectory_spec(g);
    r.raw("source");
    return t;
  }
  t.time_s = r.numbers("time_s", 2);
  t.velocity_m_s = r.numbers("velocity_m_s");
  t.altitude_m = r.numbers("altitude_m", 0);
  t.qbar_pa = r.numbers("qbar_pa", 0, physical::dynamic_pressure_pa());
  t.mach = r.numbers("mach", 0);
  r.raw("source");
  return t;
}

core::Case read_case(Reader& root) {
  core::Case c;
  const std::size_t before = root.errors().list().size();
  std::optional<core::TrajectorySpec> generate;
  {
    Reader t = root.object("trajectory", true);
    c.trajectory = read_trajectory(t, &generate);
  }
  {
    Reader v = root.object("vehicle", true);
    c.vehicle = read_vehicle(v, generate.has_value());
  }
  {
    Reader a = root.object("asymmetries");
    c.asymmetries = read_asymmetries(a);
  }
  // Physical rules only once the shapes are right: otherwise the same field is reported twice.
  if (root.errors().list().size() != before) return c;
  if (generate) {
    apply_generated_trajectory(*generate, c, root.errors());
    if (root.errors().list().size() != before) return c;
    refine_estimated_pitch_damping(*root.raw("vehicle"), c.vehicle);  // aero.estimate's c_mq about the generated c.g.
  }
  add_issues(root.errors(), core::validate(c));
  return c;
}

CommonOptions read_common_options(Reader& o, const core::Case& c, json& echo) {
  CommonOptions out;
  const std::string model = o.string("aero_model", "auto", {"auto", "linear", "nonlinear"});
  const bool tables = c.vehicle.nonlinear.any_present();
  out.aero_model = (model == "nonlinear" || (model == "auto" && tables)) ? core::AeroModel::nonlinear
                                                                          : core::AeroModel::linear;
  if (model == "nonlinear" && !tables)
    o.errors().add(o.child("aero_model"), "is \"nonlinear\" but the vehicle has no nonlinear or induced tables");
  out.seed_p_res = o.string("p_res_form", "exact", {"exact", "seed"}) == "seed";
  echo["aero_model"] = out.aero_model == core::AeroModel::nonlinear ? "nonlinear" : "linear";
  echo["p_res_form"] = out.seed_p_res ? "seed" : "exact";
  out.plots = o.boolean("plots", false);
  if (out.plots) echo["plots"] = true;
  return out;
}

}  // namespace rollres::api
