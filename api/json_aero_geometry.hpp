// The wire form of vehicle.geometry (core::AeroGeometry) both ways, and of the estimated
// nonlinear tables in the form of vehicle.nonlinear. Lengths in metres, angles in degrees.
#pragma once

#include <nlohmann/json.hpp>

#include "api/json_reader.hpp"
#include "core/barrowman.hpp"

namespace rollres::api {

core::AeroGeometry read_aero_geometry(Reader& g);
json to_json(const core::AeroGeometry& g);
// {"moment_reference_x_m", "c_n": {"angle_deg", "mach", "values"}, "c_m": {...}}; only
// the tables present.
json nonlinear_to_json(const core::NonlinearAero& nl);

}  // namespace rollres::api
