// The `trajectory.generate` wire form (openapi.yaml TrajectoryGenerate) to
// core::TrajectorySpec, and the rule by which a generated trajectory stands in for the
// case's trajectory table:
// - with `trajectory: {"generate": {...}}` the vehicle gives no `mass` and no
//   `propulsion` (422 if it does): both are filled from the stages, and the trajectory
//   table (altitude form) is the generated flight from rail exit to the end event;
// - the vehicle's reference area and aero.c_a (against aero.mach) give the drag.
// Internal to api/.
#pragma once

#include <optional>

#include "api/json_reader.hpp"
#include "core/case.hpp"
#include "core/trajectory.hpp"

namespace rollres::api {

// Reads the members of a `generate` object (pointer e.g. "/trajectory/generate").
core::TrajectorySpec read_trajectory_spec(Reader& g);
// Writes the spec back with every default filled in (degrees at the boundary).
json trajectory_spec_json(const core::TrajectorySpec& s);

// Runs the generator for a case and fills c.trajectory, c.vehicle.mass and
// c.vehicle.propulsion. A flight that cannot serve as a trajectory (no lift-off, failed
// integration, or cancelled through spec.cancel) is reported as an error at `pointer`.
// Stack-table issues are reported against the stages.
void apply_generated_trajectory(const core::TrajectorySpec& spec, core::Case& c, Errors& errors,
                                const std::string& pointer = "/trajectory/generate");

}  // namespace rollres::api
