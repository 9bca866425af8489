// A small complete case in the wire format (JSON), for tests that go through the facade or
// the HTTP API: constant mass properties and aerodynamics, a climbing trajectory.
#pragma once

#include <nlohmann/json.hpp>

namespace rollres::testing {

inline nlohmann::json minimal_wire_case() {
  return nlohmann::json::parse(R"({
    "vehicle": {
      "reference_diameter_m": 0.381,
      "fins": {"count": 4, "cant_deg": 0.15},
      "mass": {"time_s": [0, 100], "mass_kg": [400, 400], "pitch_inertia_kg_m2": [1500, 1500],
               "roll_inertia_kg_m2": [15, 15], "x_cg_m": [4, 4]},
      "aero": {"mach": [0.5, 3], "c_n_alpha_per_rad": [10, 10], "x_cp_m": [4.5, 4.5],
               "c_a": [0.3, 0.3], "c_mq": [-200, -200], "c_lp": [-20, -20], "c_l_delta_per_rad": [5, 5]}
    },
    "asymmetries": {"c_m0": 0.001},
    "trajectory": {"time_s": [0, 100], "altitude_m": [10000, 20000], "velocity_m_s": [500, 700]}
  })");
}

// The fin structure of tests/api/flex_api_test (fins_case), for /v1/fins/stiffness.
inline nlohmann::json with_fin_structure(nlohmann::json c) {
  c["vehicle"]["fin_structure"] = nlohmann::json::parse(R"({
    "root_chord_m": 0.99, "tip_chord_m": 0.69, "span_m": 0.41, "sweep_m": 0.3, "root_thickness_m": 0.012,
    "elastic_axis_chord_fraction": 0.4, "shear_modulus_pa": 2.6e10,
    "torque_box": {"root_width_m": 0.3, "tip_width_m": 0.3, "root_depth_m": 0.012, "tip_depth_m": 0.012,
                   "gj_root_n_m2": 4000, "ei_root_n_m2": 12000}
  })");
  return c;
}

// A body of /v1/aero/estimate: an ogive nose and one trapezoidal fin set.
inline nlohmann::json aero_estimate_wire_body() {
  return nlohmann::json::parse(R"({
    "geometry": {"reference_diameter_m": 0.2, "nose": {"shape": "ogive", "length_m": 0.6},
                 "fins": [{"count": 4, "root_chord_m": 0.3, "tip_chord_m": 0.1, "span_m": 0.2, "sweep_m": 0.1,
                           "root_le_x_m": 2.5}]},
    "options": {"mach": [0.5, 1.5]}
  })");
}

// A case for /v1/trajectory with a generated trajectory: one constant-thrust stage to apogee.
inline nlohmann::json generated_trajectory_wire_case() {
  return nlohmann::json::parse(R"({
    "vehicle": {"reference_diameter_m": 0.2,
                "aero": {"mach": [0, 2], "c_n_alpha_per_rad": [10, 10], "x_cp_m": [2, 2], "c_a": [0.5, 0.5]}},
    "trajectory": {"generate": {
      "launch_elevation_deg": 85, "rail_length_m": 10, "end": "apogee", "output_interval_s": 1,
      "stages": [{"name": "motor", "ignition_s": 0, "thrust_n": 20000, "burn_time_s": 5, "specific_impulse_s": 200,
                  "loaded": {"mass_kg": 300, "pitch_inertia_kg_m2": 400, "roll_inertia_kg_m2": 5, "x_cg_m": 3},
                  "burnt_out": {"mass_kg": 250, "pitch_inertia_kg_m2": 350, "roll_inertia_kg_m2": 4, "x_cg_m": 2.8},
                  "nozzle_x_m": 5}]}}
  })");
}

}  // namespace rollres::testing
