// Physical magnitudes (issue 14, docs/service.md "Requests"): the bounds past which an
// input describes no sounding rocket. Beyond them the models' arithmetic overflows or
// underflows (a segment's G J of 1e308 made the twist stiffness infinite, 1e-308 made it
// singular), or the work they do grows with the value: the pitch frequency grows with
// sqrt(qbar), the roll damping rate with C_lp, and a motion run's step count with both
// (qbar = 2^53 Pa asked for billions of steps). One home for these bounds: the readers take
// their Ranges from here (openapi.yaml states them too, compared by tests/api/bounds_test.cpp),
// and a 422 names the field, its value and the rule, e.g. "must be <= 10000000, is
// 9.007199255e+15: no flight has a dynamic pressure above this (...)". A rule's sentence
// holds no dimensional figure: the bound and the value are the figures, and a US case is told
// both in the unit its field is written in (api/units_us.cpp, Boundary::as_spelled).
//
// The bounds are generous by orders of magnitude (the largest value any real vehicle has
// is given with each); they refuse nonsense, not unusual designs. Internal to api/.
#pragma once

#include "api/json_reader.hpp"

namespace rollres::api::physical {

// Dynamic pressure, Pa: Mach 8 at sea level is 4.5e6 Pa; sounding rockets stay under 2e6.
inline Range dynamic_pressure_pa() {
  return Range::closed(0.0, 1e7).because("no flight has a dynamic pressure above this (Mach 8 at sea level has 45% of it)");
}

// Any aerodynamic coefficient or derivative (C_Na, C_A, C_mq, C_lp, C_l_delta, C_Np alpha,
// and the nonlinear and induced tables' values), in the conventions of docs/physics.md §0:
// slender rockets have |C_mq| of a few thousand at most, the others are tens.
inline Range aero_coefficient() {
  return Range::closed(-1e5, 1e5).because("an aerodynamic coefficient's magnitude is far below 1e5 on any airframe");
}

// Bending and torsion stiffness E I, G J of a beam segment or a fin's torque box, N m^2:
// a 1 mm steel wire has E I = 0.01, a 10 m steel cylinder with 25 cm walls 1e14.
inline Range section_stiffness_n_m2() {
  return Range::closed(1.0, 1e15).because("a section stiffness outside these bounds describes no structure");
}

// A joint's rotational spring, N m/rad: the same span as the sections it joins.
inline Range joint_stiffness_n_m_rad() {
  return Range::closed(1.0, 1e15).because("a joint stiffness outside these bounds describes no structure");
}

// A station along the body from the datum (x_cg_m, x_cp_m, nozzle_x_m, root_le_x_m, ...), m;
// `lo` is 0 where the reader measures from the nose. Beyond 1 km a moment arm times a
// force overflowed (x_cp_m = 1e308 gave a non-finite rate scale).
inline Range station_m(double lo = -1e3) {
  return Range::closed(lo, 1e3).because("a station this far from the datum lies on no sounding rocket (the Saturn V was a ninth of that long)");
}

// A part's dimension (chord, span, length, width, depth, thickness), m. `lo` is 0 for the
// ones that may vanish (a pointed fin's tip chord), else 10 um: a fin span of 1e-308 m made
// its derivatives non-finite, one of 1e308 m overflowed them.
inline Range dimension_m(double lo = 1e-5) {
  return Range::closed(lo, 1e3).because("a part's dimension beyond these bounds describes no rocket part");
}

// The reference diameter and area (the aerodynamic coefficients' reference), m and m^2: a
// sounding rocket is 1 mm to 100 m across (a 1e-300 m diameter made flex's corrections NaN).
inline Range reference_diameter_m() {
  return Range::closed(1e-3, 100.0).because("a reference diameter outside these bounds is no sounding rocket's");
}
inline Range reference_area_m2() {
  return Range::closed(1e-6, 1e4).because("a reference area outside these bounds is no sounding rocket's");
}

// A motor's thrust, N: the Saturn V's first stage gave 3.5e7 N; 1e308 N overflowed the
// trajectory's mass flow.
inline Range thrust_n(double lo = 0.0, bool lo_open = false) {
  return Range{core::Bound{lo, 1e8, lo_open, false}}.because("a thrust above this is no sounding rocket's (the Saturn V's first stage gave a third of it)");
}

}  // namespace rollres::api::physical
