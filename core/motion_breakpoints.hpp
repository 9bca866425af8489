// The planned stops of a motion run (docs/physics.md §2, "Integration"): every time, known
// before the run, where the right-hand side has a kink or a jump, so that no step of the
// integrator straddles one (a step across a kink loses the method's order, and its error
// is not what the error test estimates).
//   - the points of the time tables (trajectory, mass, propulsion): kinks of the
//     interpolated inputs;
//   - the jumps of thrust or mass properties (FlightModel::jumps: burnout, staging,
//     ignition): the right-hand side is discontinuous there;
//   - with an altitude trajectory, the crossings of US76's layer bases (11, 20, 32, 47, 51,
//     71 km geopotential and the top of the model at 86 km geometric), where the lapse rate
//     changes: kinks of density, speed of sound and Mach;
//   - the crossings of the coefficient tables' Mach points (linear aero, and the nonlinear
//     tables present), where the coefficients have kinks (refined by the Illinois method on
//     FlightModel::at(t).mach, core/roots.hpp).
// Every crossing is found on the trajectory's own segments, where altitude is linear in time
// (exact) and Mach is smooth between the layer crossings (a sign change at the ends of a
// piece; a Mach point touched and left within one piece, without a sign change, is missed).
#pragma once

#include <vector>

#include "core/case.hpp"
#include "core/flight_condition.hpp"

namespace rollres::core {

struct Breakpoint {
  double t = 0;
  bool discontinuous = false;  // the right-hand side jumps (else only a derivative does)
};

// The breakpoints strictly inside (t0, t1), sorted by time, one per time.
std::vector<Breakpoint> plan_breakpoints(const Case& c, const FlightModel& flight, double t0, double t1);

}  // namespace rollres::core
