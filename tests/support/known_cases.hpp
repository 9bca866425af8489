// Known-answer problems reused across solvers (Drake style): a vehicle at constant flight
// conditions, so that closed forms of docs/physics.md §9 apply.
#pragma once

#include "core/case.hpp"

namespace rollres::testing {

struct ConstantConditions {
  double time_span_s = 2000.0;
  double velocity_m_s = 500.0;
  double qbar_pa = 20000.0;
  double mach = 1.5;
  double mass_kg = 400.0;
  double pitch_inertia_kg_m2 = 1500.0;
  double roll_inertia_kg_m2 = 15.0;
  double x_cg_m = 4.0;
  double diameter_m = 0.381;
  double c_n_alpha = 10.0;   // per rad
  double x_cp_m = 4.5;       // 0.5 m aft of the c.g.
  double c_a = 0.3;
  double c_mq = -200.0;
  double c_lp = -20.0;
  double c_l_delta = 5.0;
  double c_npa = 0.0;
  double thrust_n = 0.0;
  double mass_flow_kg_s = 0.0;
  double nozzle_x_m = 7.5;
  double cant_deg = 0.15;
  int fins = 4;
  core::Asymmetries asymmetries{};  // the case's asymmetries (none by default)
};

// A trim asymmetry alone: C_m0 at theta_m = c_m0_angle_rad, no other asymmetry.
core::Asymmetries trim_asymmetry(double c_m0, double c_m0_angle_rad);

// X >> 0, a thrust far above the drag (docs/physics.md §4): 2 deg of cant, 20 kN of thrust
// (the drag is ~0.7 kN), C_mq = -2000 and C_m0 = 0.002 at 0.8 rad: K2 > 0 and the most
// retarding moment K1^2 / (4 K2) stays below D_t, so the requirement's quadratic has no real
// root at any time and no offset holds (tests/core/cg_validity_test.cpp, steady_dynamics_test.cpp).
ConstantConditions thrust_far_above_drag();

// A complete case at constant conditions (trajectory in the qbar/Mach form).
core::Case constant_case(const ConstantConditions& c = {});

// The linear aerodynamics of `c` written as nonlinear tables (C_N(alpha) = C_Na alpha, C_m
// about the nose), angles 0..max_angle_deg, so that the nonlinear model must reproduce the
// linear one exactly (docs/physics.md §2).
void add_linear_tables_as_nonlinear(core::Case& cs, const ConstantConditions& c, double max_angle_deg = 40.0);

// A softening restoring moment about the c.g.:
//   C_m,cg(alpha) = C_ma [(1 - w) alpha + w alpha_s tanh(alpha / alpha_s)]
// (tabulated every step_deg up to max_angle_deg), C_N(alpha) = C_Na alpha. The secant
// frequency falls from omega towards omega sqrt(1 - w): omega_s^2 = omega^2 (1 - w + w tanh(x)/x).
void add_softening_moment(core::Case& cs, const ConstantConditions& c, double alpha_s_rad, double w = 1.0,
                          double max_angle_deg = 40.0, double step_deg = 0.1);

// The lock-in problem (docs/physics.md §4, tests/core/motion_test.cpp): constant
// conditions with 0.5 deg of fin cant (p_ss about twice p_res), drag only (X < 0, no
// thrust, so the requirement's quadratic has one positive root), C_m0 = 0.02 at
// theta_m = 30 deg and no c.g. offset yet (put it at Gamma = theta_m, the worst
// orientation). The hand-calculated requirement is 0.021832 m; released from the steady
// resonant state, 20% above it stays locked in and 20% below breaks out to p_ss.
core::Case lock_in_case();

}  // namespace rollres::testing
