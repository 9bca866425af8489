// Physical magnitudes (issue 14, docs/service.md "Requests"): the bounds past which an
// input describes no sounding rocket. Beyond them the models' arithmetic overflows or
// underflows (a segment's G J of 1e308 made the twist stiffness infinite, 1e-308 made it
// singular), or the work they do grows with the value: the pitch frequency grows with
// sqrt(qbar), the roll damping rate with C_lp, and a motion run's step count with both
// (qbar = 2^53 Pa asked for billions of steps). One home for these bounds: the readers take
// their Ranges from here, and a 422 names the field, its value and the rule, e.g.
// "must be <= 10000000, is 9.007199255e+15: a dynamic pressure ...".
//
// The bounds are generous by orders of magnitude (the largest value any real vehicle has
// is given with each); they refuse nonsense, not unusual designs. Internal to api/.
#pragma once

#include "api/json_reader.hpp"

namespace rollres::api::physical {

// Dynamic pressure, Pa: Mach 8 at sea level is 4.5e6 Pa; sounding rockets stay under 2e6.
inline Range dynamic_pressure_pa() {
  return {0.0, 1e7, false, "a dynamic pressure above 1e7 Pa (Mach 8 at sea level is 4.5e6 Pa) is no flight"};
}

// Any aerodynamic coefficient or derivative (C_Na, C_A, C_mq, C_lp, C_l_delta, C_Np alpha,
// and the nonlinear and induced tables' values), in the conventions of docs/physics.md §0:
// slender rockets have |C_mq| of a few thousand at most, the others are tens.
inline Range aero_coefficient() {
  return {-1e5, 1e5, false, "an aerodynamic coefficient's magnitude is far below 1e5 on any airframe"};
}

// Bending and torsion stiffness E I, G J of a beam segment or a fin's torque box, N m^2:
// a 1 mm steel wire has E I = 0.01, a 10 m steel cylinder with 25 cm walls 1e14.
inline Range section_stiffness_n_m2() {
  return {1.0, 1e15, false, "a section stiffness outside 1 to 1e15 N m^2 describes no structure"};
}

// A joint's rotational spring, N m/rad: the same span as the sections it joins.
inline Range joint_stiffness_n_m_rad() {
  return {1.0, 1e15, false, "a joint stiffness outside 1 to 1e15 N m/rad describes no structure"};
}

}  // namespace rollres::api::physical
