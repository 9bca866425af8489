// The lock-in vehicle of tests/support/known_cases (lock_in_case) on the wire: 0.5 deg of
// cant, drag only, C_m0 = 0.02 at 30 deg (hand-calculated requirement 0.021832 m), linear
// aero, the steady tolerance on the gamma = 0 family. Header-only; shared by the threshold's
// facade and HTTP tests.
#pragma once

#include <nlohmann/json.hpp>

namespace rollres::testing {

inline nlohmann::json lock_in_case_json() {
  return nlohmann::json::parse(R"({
    "vehicle": {
      "name": "constant-conditions lock-in vehicle",
      "reference_diameter_m": 0.381,
      "fins": {"count": 4, "cant_deg": 0.5},
      "mass": {"time_s": [0, 500], "mass_kg": [400, 400], "pitch_inertia_kg_m2": [1500, 1500],
               "roll_inertia_kg_m2": [15, 15], "x_cg_m": [4, 4]},
      "aero": {"mach": [0.5, 3.0], "c_n_alpha_per_rad": [10, 10], "x_cp_m": [4.5, 4.5], "c_a": [0.3, 0.3],
               "c_mq": [-200, -200], "c_lp": [-20, -20], "c_l_delta_per_rad": [5, 5], "c_npa": [0, 0]}
    },
    "asymmetries": {"c_m0": 0.02, "c_m0_angle_deg": 30},
    "trajectory": {"time_s": [0, 500], "velocity_m_s": [500, 500], "qbar_pa": [20000, 20000], "mach": [1.5, 1.5]},
    "options": {"aero_model": "linear", "cg_tolerance": {"gamma_family_deg": [0]}}
  })");
}

}  // namespace rollres::testing
