#include "api/json_trajectory.hpp"

#include <cmath>

#include "api/physical_limits.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

core::StageMass read_stage_mass(Reader& parent, const char* key, bool mass_optional) {
  core::StageMass m;
  Reader r = parent.object(key, true);
  if (mass_optional && !r.has("mass_kg")) {
    r.raw("mass_kg");
    m.mass_kg = std::nan("");
  } else {
    m.mass_kg = r.number("mass_kg", Range::positive());
  }
  m.pitch_inertia_kg_m2 = r.number("pitch_inertia_kg_m2", Range::positive());
  m.roll_inertia_kg_m2 = r.number("roll_inertia_kg_m2", Range::positive());
  m.x_cg_m = r.number("x_cg_m", physical::station_m(0.0));
  return m;
}

core::Stage read_stage(Reader& r, std::size_t index) {
  core::Stage s;
  s.name = r.optional_string("name", 80).value_or("stage " + std::to_string(index + 1));
  s.ignition_s = r.number("ignition_s", 0.0, Range::closed(0.0, 10000.0));
  if (r.has("thrust")) {
    Reader t = r.object("thrust");
    s.thrust_time_s = t.numbers("time_s", 2, Range::non_negative());
    s.thrust_n = t.numbers("thrust_n", 2, physical::thrust_n());
    if (r.has("thrust_n")) r.errors().add(r.child("thrust_n"), "give thrust_n with burn_time_s, or a thrust table, not both");
    if (r.has("burn_time_s")) r.errors().add(r.child("burn_time_s"), "give burn_time_s with thrust_n, or a thrust table, not both");
    r.raw("thrust_n");
    r.raw("burn_time_s");
  } else {
    r.raw("thrust");
    const double thrust = r.number("thrust_n", physical::thrust_n(0.0, true));  // a constant-thrust stage must push
    const double burn = r.number("burn_time_s", Range::positive());
    s.thrust_time_s = {0.0, burn};
    s.thrust_n = {thrust, thrust};
  }
  s.specific_impulse_s = r.optional_number("specific_impulse_s", Range::positive());
  s.mass_flow_kg_s = r.optional_number("mass_flow_kg_s", Range::positive());
  s.separation_s = r.optional_number("separation_s", Range::non_negative());
  const bool derivable = s.specific_impulse_s.has_value() || s.mass_flow_kg_s.has_value();
  s.loaded = read_stage_mass(r, "loaded", false);
  s.burnt_out = read_stage_mass(r, "burnt_out", derivable);
  s.nozzle_x_m = r.number("nozzle_x_m", physical::station_m(0.0));
  return s;
}

}  // namespace

core::TrajectorySpec read_trajectory_spec(Reader& g) {
  core::TrajectorySpec s;
  s.launch_elevation_rad = units::deg_to_rad(g.number("launch_elevation_deg", 90.0, {0.0, 90.0, true}));
  s.rail_length_m = g.number("rail_length_m", 10.0, {0.0, 1000.0, true});
  s.launch_altitude_m = g.number("launch_altitude_m", 0.0, Range::closed(-500.0, 10000.0));
  s.end = g.string("end", "apogee", {"apogee", "impact"}) == "impact" ? core::TrajectorySpec::End::impact
                                                                       : core::TrajectorySpec::End::apogee;
  s.max_time_s = g.number("max_time_s", 3000.0, {0.0, 20000.0, true});
  s.output_interval_s = g.number("output_interval_s", 0.5, Range::closed(1e-3, 100.0));
  s.integrator.rtol = g.number("rtol", 1e-8, Range::closed(1e-12, 1e-3));
  s.integrator.atol = g.number("atol", 1e-8, Range::closed(1e-14, 1.0));
  {
    Reader m = g.object("model");
    const std::string gravity = m.string("gravity", "inverse_square", {"inverse_square", "constant", "none"});
    s.gravity = gravity == "constant" ? core::TrajectorySpec::Gravity::constant
                : gravity == "none"   ? core::TrajectorySpec::Gravity::none
                                      : core::TrajectorySpec::Gravity::inverse_square;
    s.vacuum = m.string("atmosphere", "us76", {"us76", "vacuum"}) == "vacuum";
    s.flat_earth = m.string("earth", "spherical", {"spherical", "flat"}) == "flat";
  }
  if (const json* stages = g.array("stages", true, 8)) {
    if (stages->empty()) g.errors().add(g.child("stages"), "needs at least one stage");
    for (std::size_t i = 0; i < stages->size(); ++i) {
      Reader st((*stages)[i], g.child("stages") + "/" + std::to_string(i), g.errors());
      s.stages.push_back(read_stage(st, i));
    }
  }
  return s;
}

json trajectory_spec_json(const core::TrajectorySpec& s) {
  json stages = json::array();
  for (const auto& st : s.stages) {
    auto mass = [](const core::StageMass& m) {
      json j = {{"pitch_inertia_kg_m2", m.pitch_inertia_kg_m2}, {"roll_inertia_kg_m2", m.roll_inertia_kg_m2}, {"x_cg_m", m.x_cg_m}};
      if (!std::isnan(m.mass_kg)) j["mass_kg"] = m.mass_kg;
      return j;
    };
    json j = {{"name", st.name},
              {"ignition_s", st.ignition_s},
              {"thrust", {{"time_s", st.thrust_time_s}, {"thrust_n", st.thrust_n}}},
              {"loaded", mass(st.loaded)},
              {"burnt_out", mass(st.burnt_out)},
              {"nozzle_x_m", st.nozzle_x_m}};
    if (st.specific_impulse_s) j["specific_impulse_s"] = *st.specific_impulse_s;
    if (st.mass_flow_kg_s) j["mass_flow_kg_s"] = *st.mass_flow_kg_s;
    if (st.separation_s) j["separation_s"] = *st.separation_s;
    stages.push_back(std::move(j));
  }
  using G = core::TrajectorySpec::Gravity;
  return {{"launch_elevation_deg", units::rad_to_deg(s.launch_elevation_rad)},
          {"rail_length_m", s.rail_length_m},
          {"launch_altitude_m", s.launch_altitude_m},
          {"end", s.end == core::TrajectorySpec::End::impact ? "impact" : "apogee"},
          {"max_time_s", s.max_time_s},
          {"output_interval_s", s.output_interval_s},
          {"rtol", s.integrator.rtol},
          {"atol", s.integrator.atol},
          {"model",
           {{"gravity", s.gravity == G::constant ? "constant" : s.gravity == G::none ? "none" : "inverse_square"},
            {"atmosphere", s.vacuum ? "vacuum" : "us76"},
            {"earth", s.flat_earth ? "flat" : "spherical"}}},
          {"stages", std::move(stages)}};
}

void apply_generated_trajectory(const core::TrajectorySpec& spec, core::Case& c, Errors& errors,
                                const std::string& pointer) {
  const std::size_t before = errors.list().size();
  for (const auto& i : core::validate(spec, pointer)) errors.add(i.pointer, i.detail);
  // The vehicle's own rules, except the tables the generator fills.
  for (const auto& i : core::validate(c.vehicle)) {
    if (i.pointer.rfind("/vehicle/mass", 0) == 0 || i.pointer.rfind("/vehicle/propulsion", 0) == 0) continue;
    errors.add(i.pointer, i.detail);
  }
  if (errors.list().size() != before) return;
  const core::TrajectoryResult r = core::generate_trajectory(spec, c.vehicle);
  if (r.status == core::TrajectoryResult::Status::no_liftoff ||
      r.status == core::TrajectoryResult::Status::integrator_failed ||
      r.status == core::TrajectoryResult::Status::cancelled) {
    errors.add(pointer, std::string("cannot serve as the case's trajectory (") + core::to_string(r.status) + "): " + r.message);
    return;
  }
  c.trajectory = core::case_trajectory(r);
  c.vehicle.mass = core::case_mass(spec, r);
  c.vehicle.propulsion = core::case_propulsion(spec, r);
  if (c.trajectory.time_s.size() < 2) {
    errors.add(pointer, "the generated flight has fewer than 2 samples after rail exit; lower output_interval_s");
    return;
  }
  // Rules the stack breaks (e.g. roll inertia not below pitch inertia) belong to the stages.
  for (const auto& i : core::validate(c.vehicle)) {
    if (i.pointer.rfind("/vehicle/mass", 0) == 0 || i.pointer.rfind("/vehicle/propulsion", 0) == 0)
      errors.add(pointer + "/stages", "the stack built from the stages breaks a rule (" + i.pointer + " at the generated table): " + i.detail);
  }
}

}  // namespace rollres::api
