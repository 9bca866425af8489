// The benchmark cases of the motion option, shared by bench/bench_motion*.cpp and the
// accuracy tests (tests/core/motion_accuracy_test.cpp).
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/motion.hpp"
#include "core/units.hpp"

namespace rollres::bench {

// An Aerobee-150-class vehicle (docs/physics.md §10: 15 in diameter, about 303 in long,
// four fins; sustainer about 4,100 lbf for about 52 s, propellant about 1,074 lb, dry
// about 278 lb; C_Na about 0.31/deg subsonic, 0.42 at M 1.5, 0.26 at M 4, 0.22 at M 6).
// Inertias, C_mq, C_lp, C_ld and the trajectory are synthesized for the benchmark.
inline core::Case aerobee_class_case() {
  core::Case c;
  core::Vehicle& v = c.vehicle;
  v.name = "Aerobee-150-class benchmark vehicle (synthesized)";
  v.reference_diameter_m = units::inch_to_m(15.0);
  v.fins = {4, units::deg_to_rad(0.15), 0.0};
  const double m0 = 126.0 + 487.0, m1 = 126.0;  // kg, loaded sustainer and burnt out
  v.mass.time_s = {0.0, 52.0, 60.0};
  v.mass.mass_kg = {m0, m1, m1};
  v.mass.pitch_inertia_kg_m2 = {3000.0, 800.0, 800.0};
  v.mass.roll_inertia_kg_m2 = {11.0, 3.0, 3.0};
  v.mass.x_cg_m = {4.3, 3.7, 3.7};
  v.propulsion.time_s = {0.0, 52.0};
  v.propulsion.thrust_n = {18240.0, 18240.0};
  v.propulsion.mass_flow_kg_s = {487.0 / 52.0, 487.0 / 52.0};
  v.propulsion.nozzle_x_m = 7.7;
  const double per_deg = units::kDegPerRad;
  v.aero.mach = {0.5, 1.5, 4.0, 6.0};
  v.aero.c_n_alpha = {0.31 * per_deg, 0.42 * per_deg, 0.26 * per_deg, 0.22 * per_deg};
  v.aero.x_cp_m = {5.4, 5.6, 5.5, 5.4};
  v.aero.c_a = {0.40, 0.60, 0.35, 0.30};
  v.aero.c_mq = {-400.0, -350.0, -250.0, -200.0};
  v.aero.c_lp = {-18.0, -15.0, -10.0, -8.0};
  v.aero.c_l_delta = {6.0, 5.0, 3.5, 3.0};
  v.aero.c_npa = {0.0, 0.0, 0.0, 0.0};
  c.asymmetries.c_m0 = 0.001;
  c.asymmetries.c_m0_angle_rad = units::deg_to_rad(20.0);
  c.asymmetries.cg_offset_m = 0.002;
  c.asymmetries.cg_offset_angle_rad = units::deg_to_rad(20.0);
  c.asymmetries.thrust_misalignment_rad = units::deg_to_rad(0.05);
  c.asymmetries.thrust_misalignment_angle_rad = units::deg_to_rad(-60.0);
  // Near-vertical sustainer climb after a 2.5 s boost: altitude and velocity every 5 s.
  c.trajectory.time_s = {0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55, 60};
  c.trajectory.velocity_m_s = {200, 330, 460, 590, 720, 860, 1000, 1140, 1290, 1440, 1600, 1620, 1570};
  c.trajectory.altitude_m = {300, 1600, 3600, 6200, 9500, 13400, 18000, 23400, 29400, 36200, 43800, 51800, 59800};
  return c;
}

// The same vehicle with nonlinear principal aerodynamics: per body plane
//   C_N(a, M) = C_Na(M) a (1 + 20 a^2),  C_m(a, M) = -C_N(a, M) (x_cp(M) - x_ref) / d
// about x_ref = 4.0 m, tabulated every 0.5 deg to 20 deg at the linear table's Mach
// numbers (so the tables interpolate linearly in angle: kinks every 0.5 deg).
inline core::Case aerobee_class_nonlinear_case() {
  core::Case c = aerobee_class_case();
  core::Vehicle& v = c.vehicle;
  core::NonlinearAero& nl = v.nonlinear;
  const double x_ref = 4.0, d = v.reference_diameter_m;
  nl.moment_reference_x_m = x_ref;
  std::vector<double> angles;
  for (int i = 0; i <= 40; ++i) angles.push_back(units::deg_to_rad(0.5 * i));
  nl.c_n = {angles, v.aero.mach, {}};
  nl.c_m = {angles, v.aero.mach, {}};
  for (const double a : angles)
    for (std::size_t j = 0; j < v.aero.mach.size(); ++j) {
      const double cn = v.aero.c_n_alpha[j] * a * (1.0 + 20.0 * a * a);
      nl.c_n.values.push_back(cn);
      nl.c_m.values.push_back(-cn * (v.aero.x_cp_m[j] - x_ref) / d);
    }
  return c;
}

// The case as flat tables for the Python reference.
// extra: more fields ("\"key\": value, ..."), written before the closing brace.
inline std::string case_json(const core::Case& c, const core::MotionOptions& o, const std::string& extra = "") {
  std::ostringstream s;
  s.precision(17);
  auto arr = [&](const char* k, const std::vector<double>& v) {
    s << '"' << k << "\": [";
    for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
    s << "], ";
  };
  auto num = [&](const char* k, double v) { s << '"' << k << "\": " << v << ", "; };
  const core::Vehicle& v = c.vehicle;
  const core::Asymmetries& a = c.asymmetries;
  s << "{";
  arr("time_s", c.trajectory.time_s);
  arr("altitude_m", c.trajectory.altitude_m);
  arr("velocity_m_s", c.trajectory.velocity_m_s);
  arr("mass_time_s", v.mass.time_s);
  arr("mass_kg", v.mass.mass_kg);
  arr("pitch_inertia_kg_m2", v.mass.pitch_inertia_kg_m2);
  arr("roll_inertia_kg_m2", v.mass.roll_inertia_kg_m2);
  arr("x_cg_m", v.mass.x_cg_m);
  arr("prop_time_s", v.propulsion.time_s);
  arr("thrust_n", v.propulsion.thrust_n);
  arr("mass_flow_kg_s", v.propulsion.mass_flow_kg_s);
  num("nozzle_x_m", v.propulsion.nozzle_x_m);
  arr("aero_mach", v.aero.mach);
  arr("c_n_alpha", v.aero.c_n_alpha);
  arr("x_cp_m", v.aero.x_cp_m);
  arr("c_a", v.aero.c_a);
  arr("c_mq", v.aero.c_mq);
  arr("c_lp", v.aero.c_lp);
  arr("c_l_delta", v.aero.c_l_delta);
  arr("c_npa", v.aero.c_npa);
  num("diameter_m", v.reference_diameter_m);
  num("cant_rad", v.fins.cant_rad);
  num("t_start_s", *o.t_start_s);
  num("t_end_s", *o.t_end_s);
  num("output_interval_s", o.output_interval_s);
  num("rtol", o.integrator.rtol.value_or(1e-8));
  num("atol", o.integrator.atol.value_or(1e-10));
  s << "\"asym\": {\"cg_offset_m\": " << a.cg_offset_m << ", \"cg_offset_angle_rad\": " << a.cg_offset_angle_rad
    << ", \"c_m0\": " << a.c_m0 << ", \"c_m0_angle_rad\": " << a.c_m0_angle_rad
    << ", \"thrust_misalignment_rad\": " << a.thrust_misalignment_rad
    << ", \"thrust_misalignment_angle_rad\": " << a.thrust_misalignment_angle_rad
    << ", \"nozzle_offset_m\": " << a.nozzle_offset_m << ", \"nozzle_offset_angle_rad\": " << a.nozzle_offset_angle_rad
    << "}";
  const core::NonlinearAero& nl = v.nonlinear;
  if (nl.c_n.present()) {
    s << ", \"nonlinear\": {";
    arr("angle_rad", nl.c_n.angle_rad);
    arr("mach", nl.c_n.mach);
    arr("c_n", nl.c_n.values);
    arr("c_m", nl.c_m.values);
    s << "\"moment_reference_x_m\": " << nl.moment_reference_x_m << "}";
  }
  if (!extra.empty()) s << ", " << extra;
  s << "}";
  return s.str();
}

}  // namespace rollres::bench
