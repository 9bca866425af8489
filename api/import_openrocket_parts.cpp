#include "api/import_openrocket_parts.hpp"

#include <algorithm>
#include <cmath>

#include "api/json_aero_geometry.hpp"
#include "api/json_trajectory.hpp"
#include "core/atmosphere.hpp"
#include "core/barrowman.hpp"
#include "core/barrowman_drag.hpp"
#include "core/format.hpp"
#include "core/trajectory.hpp"
#include "core/units.hpp"

namespace rollres::api::import_parts {
namespace {

core::RollModel roll_model(const ImportOptions& o) {
  return o.roll_model == "openrocket_like" ? core::RollModel::openrocket_like : core::RollModel::strip_theory;
}

json aero_json(const core::AeroGeometry& g, const std::vector<double>& grid, const std::vector<double>& c_a, double x_cg,
               const ImportOptions& o) {
  json aero = {{"mach", grid}, {"c_n_alpha_per_rad", json::array()}, {"x_cp_m", json::array()}, {"c_a", c_a},
               {"c_mq", json::array()}, {"c_lp", json::array()}, {"c_l_delta_per_rad", json::array()}};
  core::EstimateOptions eo;
  eo.roll_model = roll_model(o);
  eo.x_cg_m = x_cg;
  for (double m : grid) {
    const core::AeroEstimate e = core::estimate_aero(g, m, eo);
    aero["c_n_alpha_per_rad"].push_back(e.c_n_alpha);
    aero["x_cp_m"].push_back(e.x_cp_m);
    aero["c_mq"].push_back(e.c_mq);
    aero["c_lp"].push_back(e.c_lp);
    aero["c_l_delta_per_rad"].push_back(e.c_l_delta);
  }
  return aero;
}

json fins_json(const core::Fins& f) {
  return {{"count", f.count}, {"cant_deg", units::rad_to_deg(f.cant_rad)}, {"fin1_roll_deg", units::rad_to_deg(f.fin1_roll_rad)}};
}

}  // namespace

[[noreturn]] void reject(ErrorCode code, const std::string& pointer, const std::string& sentence) {
  throw ApiError(code, sentence, {{pointer, sentence}});
}

std::vector<double> mach_grid(double max_mach) {
  std::vector<double> out;
  const double top = std::max(0.3, (std::ceil(max_mach / kMachStep) + 1) * kMachStep);
  for (int i = 0; i * kMachStep <= top + 1e-9 && out.size() < kMaxMachPoints; ++i)
    out.push_back(std::round(i * kMachStep * 1e6) / 1e6);
  return out;
}

json vehicle_common(const importer::Design& d, const importer::StackGeometry& stack, const std::vector<double>& grid,
                    const std::vector<double>& c_a, double x_cg, const ImportOptions& o) {
  return {{"name", d.name.empty() ? "OpenRocket design" : d.name},
          {"reference_diameter_m", stack.geometry.reference_diameter_m},
          {"fins", fins_json(stack.fins)},
          {"aero", aero_json(stack.geometry, grid, c_a, x_cg, o)},
          {"nonlinear", nonlinear_to_json(core::estimate_nonlinear(stack.geometry, grid, core::default_nonlinear_angles_rad()))},
          {"geometry", to_json(stack.geometry)}};
}

json asymmetries_json() {
  return {{"source", "not in an OpenRocket design (it models a symmetric vehicle): every asymmetry is 0; see to_complete"},
          {"cg_offset_m", 0.0},
          {"cg_offset_angle_deg", 0.0},
          {"c_m0", 0.0},
          {"c_m0_angle_deg", 0.0},
          {"thrust_misalignment_deg", 0.0},
          {"thrust_misalignment_angle_deg", 0.0},
          {"nozzle_offset_m", 0.0},
          {"nozzle_offset_angle_deg", 0.0}};
}

json to_complete(const core::Fins& fins) {
  json out = json::array();
  auto add = [&out](const char* pointer, const std::string& why) { out.push_back({{"pointer", pointer}, {"why", why}}); };
  add("/asymmetries",
      "OpenRocket models a symmetric vehicle, so every asymmetry is 0 and no analysis finds a resonant amplification or "
      "lock-in. Give the vehicle's c.g. offset, trim moment C_m0 and thrust misalignment from its build tolerances "
      "(docs/physics.md §1); /v1/cg-tolerance gives the c.g. offset the flight allows.");
  add("/vehicle/structure",
      "OpenRocket has no structural model: /v1/flex (bending and joint slop, FLEXCOR) needs the airframe's blocks, "
      "segment stiffnesses EI and joints.");
  add("/vehicle/fin_structure", "/v1/fins/stiffness needs the fins' torsional and bending stiffness, which OpenRocket does not model.");
  if (fins.count > 0 && fins.cant_rad == 0.0)
    add("/vehicle/fins/cant_deg",
        "the design's fins have no cant, so the vehicle does not spin up and its roll rate never meets the pitch frequency; "
        "give the cant (or the roll trim) the built vehicle has.");
  add("/vehicle/aero/c_npa", "the Magnus moment is not estimated from geometry: 0.");
  add("/vehicle/nonlinear/c_li",
      "the induced aerodynamics of docs/physics.md §2 (induced roll C_lI and the induced side force and moments) are not "
      "estimated from geometry: absent.");
  return out;
}


// ---- the trajectory generated with a motor ------------------------------------------------------

namespace {

constexpr double kDefaultRail_m = 1.0;  // OpenRocket's default launch rod

// The aft-most motor mount of the stack's aft stage; the body's base when it has none.
importer::MotorMount motor_mount(const importer::Design& d, std::size_t attached, double base_x, Warnings& w) {
  importer::MotorMount out{attached - 1, base_x, 1, 0.0};
  bool found = false;
  for (const auto& m : d.mounts)
    if (m.stage == attached - 1 && (!found || m.aft_x_m > out.aft_x_m)) out = m, found = true;
  if (!found)
    w.add("no_motor_mount", "the design has no motor mount in its aft stage: the motor is placed with its aft end at the base");
  if (out.count > 1)
    w.add("cluster_of_motors", "the mount is a cluster of " + std::to_string(out.count) + ": the stage has " +
                                   std::to_string(out.count) + " of the motor file's motor, thrust and mass");
  return out;
}

core::TrajectorySpec flight_spec(const importer::Design& d, const importer::RaspMotor& motor, const importer::Simulation* cond,
                                 std::size_t attached, const importer::MotorMount& mount) {
  const core::StageMass dry = importer::stack_dry_mass(d, attached);
  core::Stage st;
  st.name = motor.designation.empty() ? "motor" : motor.designation;
  st.thrust_time_s = motor.time_s;
  for (double f : motor.thrust_n) st.thrust_n.push_back(f * mount.count);
  st.loaded = importer::with_motors(dry, mount, motor.total_kg, motor.length_m, motor.diameter_m);
  st.burnt_out = importer::with_motors(dry, mount, motor.total_kg - motor.propellant_kg, motor.length_m, motor.diameter_m);
  st.nozzle_x_m = mount.aft_x_m;
  core::TrajectorySpec spec;
  spec.stages = {st};
  spec.rail_length_m = cond && cond->rail_length_m > 0 ? cond->rail_length_m : kDefaultRail_m;
  spec.launch_elevation_rad = std::clamp(units::kPi / 2 - (cond ? std::fabs(cond->rail_angle_rad) : 0.0), 0.01, units::kPi / 2);
  spec.launch_altitude_m = cond ? std::clamp(cond->launch_altitude_m, -500.0, 10000.0) : 0.0;
  spec.output_interval_s = std::clamp(motor.burn_time_s / 30.0, 0.01, 0.5);
  spec.max_time_s = std::min(spec.max_time_s, 19000.0 * spec.output_interval_s);  // within the 20000-sample limit
  return spec;
}

double event_value(const core::TrajectoryResult& r, core::TrajectoryEvent::Kind kind, double core::TrajectorySample::*field) {
  for (const auto& e : r.events)
    if (e.kind == kind) return e.at.*field;
  return std::nan("");
}

// OpenRocket's own apogee (its optimum, had the recovery not deployed early) and burnout
// velocity, of the simulation whose conditions the flight takes.
json openrocket_flight(const importer::Simulation& s) {
  if (s.branches.empty()) return nullptr;
  const importer::FlightBranch& b = s.branches.front();
  const auto *t = b.column("Time"), *h = b.column("Altitude"), *v = b.column("Total velocity");
  if (!t || !h || !v || t->empty()) return nullptr;
  double apogee = b.optimum_altitude_m > 0 ? b.optimum_altitude_m : *std::max_element(h->begin(), h->end());
  json out = {{"simulation", s.name}, {"apogee_m", apogee}};
  if (auto it = b.events.find("burnout"); it != b.events.end() && !it->second.empty()) {
    const auto k = std::lower_bound(t->begin(), t->end(), it->second.front()) - t->begin();
    if (k < static_cast<std::ptrdiff_t>(v->size())) out["burnout_velocity_m_s"] = (*v)[k];
  }
  return out;
}

}  // namespace

GeneratedCase generated_case(const importer::Design& d, const importer::RaspMotor& motor, const importer::Simulation* cond,
                             std::size_t attached, const ImportOptions& o, Warnings& w) {
  if (attached > 1)
    reject(ErrorCode::invalid_case, "/options/stages_attached",
           "a motor file holds one motor, so the generated flight has one stage: give stages_attached=1 (the sustainer alone, "
           "from the ground), or use the design's flight data");
  const importer::StackGeometry stack = importer::stack_geometry(d, attached);
  if (!(importer::stack_dry_mass(d, attached).mass_kg > 0))
    reject(ErrorCode::invalid_upload, "/design", "the design's components have no mass (no materials or mass components): nothing to fly");
  const importer::MotorMount mount = motor_mount(d, attached, stack.geometry.length_m, w);
  const core::TrajectorySpec spec = flight_spec(d, motor, cond, attached, mount);
  const core::Stage& st = spec.stages.front();
  const double a0 = core::us76(spec.launch_altitude_m).speed_of_sound_m_s;
  const std::vector<double> grid = mach_grid(std::min(9.8, 1.1 * mount.count * motor.total_impulse_ns / st.burnt_out.mass_kg / a0));
  std::vector<double> c_a;
  for (double m : grid) c_a.push_back(core::estimate_drag(stack.geometry, m, spec.launch_altitude_m).c_a);
  if (grid.back() > core::kDragTestedMaxMach)
    w.add("drag_above_tested_mach", "the drag estimate above Mach " + core::format_number(core::kDragTestedMaxMach) +
                                        " (nose wave drag by the cone formula, a transonic blend) is not tested against data");
  if (auto issues = core::validate(spec, "/trajectory/generate"); !issues.empty())
    reject(ErrorCode::invalid_upload, "/motor", "the design with this motor is not a flyable stage: " + issues.front().detail);
  GeneratedCase g;
  g.vehicle = vehicle_common(d, stack, grid, c_a, 0.5 * (st.loaded.x_cg_m + st.burnt_out.x_cg_m), o);
  g.vehicle["source"] = {
      {"geometry", "OpenRocket design '" + d.name + "' (warnings name what is approximated or left out)"},
      {"mass, propulsion", "filled by the service from trajectory.generate: the design's component masses (materials and "
                           "shapes, with its overrides) and the motor file's motor as a solid cylinder at the mount"},
      {"aero", "rollres aero/estimate (core/barrowman.hpp, roll model " + o.roll_model + ") of `geometry` every " +
                   core::format_number(kMachStep) + " in Mach; c_a: the zero-lift drag estimate at the launch site's Reynolds number"}};
  core::Vehicle v;
  v.reference_diameter_m = stack.geometry.reference_diameter_m;
  v.aero.mach = grid;
  v.aero.c_a = c_a;
  const core::TrajectoryResult r = core::generate_trajectory(spec, v);
  if (r.status == core::TrajectoryResult::Status::no_liftoff)
    reject(ErrorCode::invalid_upload, "/motor",
           "motor " + motor.designation + " does not lift the design off: " + core::format_number(st.loaded.mass_kg, 4) +
               " kg at lift-off with a thrust peak of " + core::format_number(*std::max_element(st.thrust_n.begin(), st.thrust_n.end()), 4) + " N");
  if (r.status == core::TrajectoryResult::Status::integrator_failed) throw std::runtime_error("the generated flight failed: " + r.message);
  using K = core::TrajectoryEvent::Kind;
  g.flight = {{"trajectory", "generated"},
              {"motor", {{"designation", motor.designation}, {"manufacturer", motor.manufacturer}, {"count", mount.count},
                         {"total_impulse_ns", motor.total_impulse_ns}, {"burn_time_s", motor.burn_time_s},
                         {"propellant_kg", motor.propellant_kg}, {"total_kg", motor.total_kg}}},
              {"liftoff_mass_kg", st.loaded.mass_kg},
              {"burnout_velocity_m_s", event_value(r, K::burnout, &core::TrajectorySample::velocity_m_s)},
              {"apogee_m", event_value(r, K::apogee, &core::TrajectorySample::altitude_m) - spec.launch_altitude_m}};
  if (cond) g.flight["openrocket"] = openrocket_flight(*cond);
  g.trajectory = {{"source", "generated from the motor file '" + motor.designation + "' (" + motor.manufacturer +
                                 "): point mass, zero-lift gravity turn, no wind; launch rail, angle and site " +
                                 (cond ? "of OpenRocket simulation '" + cond->name + "'" : std::string("OpenRocket's defaults"))},
                  {"generate", trajectory_spec_json(spec)}};
  return g;
}

}  // namespace rollres::api::import_parts
