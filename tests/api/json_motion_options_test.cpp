// The motion options (api/json_motion_options.cpp, one reader for /v1/motion and the
// ensembles of motion runs): every option out of its range is a 422 naming the option's
// pointer, in each analysis that takes them (/v1/motion under options, /v1/monte-carlo under
// options, /v1/lock-in-threshold under options.motion). The ranges are core::validate's
// (core/motion.cpp), applied once the case itself is sound.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/facade_calls.hpp"
#include "tests/support/lock_in_wire_case.hpp"

namespace rollres {
namespace {

using json = nlohmann::json;

struct BadOption {
  std::string pointer;  // below the motion options' object
  json value;
};

// Each option out of range: negative, zero where it must be positive, past its limit.
std::vector<BadOption> bad_options() {
  return {
      {"/lock_in_band", -0.05},
      {"/lock_in_band", 0.0},
      {"/lock_in_band", 0.6},
      {"/lock_in_duration_s", -10.0},
      {"/lock_in_duration_s", 0.0},
      {"/output_interval_s", -1.0},
      {"/output_interval_s", 0.0},
      {"/accuracy", -1.0},
      {"/accuracy", 0.0},
      {"/t_start_s", -100.0},
      {"/t_end_s", 1e6},
      {"/integrator/rtol", -1e-6},
      {"/integrator/atol", -1e-9},
      {"/integrator/min_step_s", -1.0},
      {"/integrator/max_step_s", -1.0},
      {"/integrator/max_steps", 0},
      {"/initial/alpha_deg", -91.0},
      {"/initial/p_deg_s", 1e6},
  };
}

// `options` with the value set at `pointer` (below it).
json with_option(json options, const BadOption& b) {
  options[json::json_pointer(b.pointer)] = b.value;
  return options;
}

void expect_all_refused(const std::string& analysis, const json& base, const std::string& options_pointer,
                        const std::vector<BadOption>& bad) {
  for (const BadOption& b : bad) {
    json body = base;
    body[json::json_pointer(options_pointer)] = with_option(body.value(json::json_pointer(options_pointer), json::object()), b);
    const json problem = testing::run_json(analysis, body, 422);
    EXPECT_TRUE(testing::has_pointer(problem, options_pointer + b.pointer))
        << analysis << " " << b.pointer << " = " << b.value.dump() << ": " << problem.dump();
  }
}

json small_window() { return {{"t_start_s", 0}, {"t_end_s", 20}}; }

TEST(MotionOptions, EveryOptionOutOfRangeIsA422InMotion) {
  json body = testing::lock_in_case_json();
  body["options"].update(small_window());
  std::vector<BadOption> bad = bad_options();
  bad.push_back({"/alpha_t_limit_deg", -5.0});
  bad.push_back({"/alpha_t_limit_deg", 120.0});
  expect_all_refused("motion", body, "/options", bad);
}

TEST(MotionOptions, EveryOptionOutOfRangeIsA422InTheMonteCarlo) {
  json body = testing::lock_in_case_json();
  body["options"]["samples"] = 4;
  body["options"]["dispersions"] = {{"mass_scale", {{"distribution", "normal"}, {"mean", 1.0}, {"sigma", 0.01}}}};
  body["options"].update(small_window());
  expect_all_refused("monte-carlo", body, "/options", bad_options());
}

TEST(MotionOptions, EveryOptionOutOfRangeIsA422InTheThreshold) {
  json body = testing::lock_in_case_json();
  body["options"]["orientations"] = 1;
  body["options"]["motion"] = small_window();
  expect_all_refused("lock-in-threshold", body, "/options/motion", bad_options());
}

}  // namespace
}  // namespace rollres
