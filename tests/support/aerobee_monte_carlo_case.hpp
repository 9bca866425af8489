// The Monte Carlo request of issue 15's benchmark on the wire: the Aerobee 150 example, linear
// aero, c.g. offset N(0, 4 mm) per axis, thrust misalignment N(0, 0.05 deg), mass scale
// N(1, 0.01), C_lp scale N(1, 0.05), seed 1. Header-only; shared by bench/bench_monte_carlo and
// the ensemble accuracy test, so the test checks the runs the benchmark times.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "api/dispatch.hpp"

namespace rollres::testing {

// A normal distribution, its parameters in `unit` ("_m", "_deg" or "").
inline nlohmann::json normal_distribution(double mean, double sigma, const std::string& unit = "") {
  return {{"distribution", "normal"}, {"mean" + unit, mean}, {"sigma" + unit, sigma}};
}

inline nlohmann::json aerobee_monte_carlo_request(long samples) {
  nlohmann::json c = nlohmann::json::parse(api::example("aerobee150"));
  c["options"] = {{"aero_model", "linear"},
                  {"samples", samples},
                  {"seed", 1},
                  {"dispersions",
                   {{"cg_offset",
                     {{"y", normal_distribution(0.0, 0.004, "_m")}, {"z", normal_distribution(0.0, 0.004, "_m")}}},
                    {"thrust_misalignment", {{"magnitude", normal_distribution(0.0, 0.05, "_deg")}}},
                    {"mass_scale", normal_distribution(1.0, 0.01)},
                    {"c_lp_scale", normal_distribution(1.0, 0.05)}}}};
  return c;
}

}  // namespace rollres::testing
