// The answers the ensembles read from a motion run (the verdict, the time near resonance,
// where the run stopped: POST /v1/monte-carlo, /v1/envelope) and its alpha_T(t), on the
// Aerobee 150 example's whole window (to apogee, 246 s), linear aero, with the Monte Carlo's
// motion options as its request reader fills them in, for the nominal case and the first
// dispersed samples of the benchmark's dispersions (bench/bench_monte_carlo.cpp), against a
// tight reference by a second path: CVODE Adams at rtol 1e-12 / atol 1e-14 in the body axes
// throughout (no non-rolling segments, docs/physics.md §2 "Integration"). The default run
// gives the same status and verdict, the time near resonance and the stop within A times the
// window, and meets its accuracy contract, max |alpha_T - alpha_T,ref| <= A min(alpha_s,
// max alpha_T,ref) on a 0.1 s grid, although alpha_T grows to 10-30 alpha_s in the coning
// after burnout (the error test is absolute, and the run stops at the burnout's jump, the
// atmosphere's layers and the Mach table's points: core/motion_tolerances.hpp,
// core/motion_breakpoints.hpp). The same tight run with non-rolling segments meets it too
// (the change of coordinates is exact).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "api/dispatch.hpp"
#include "api/json_monte_carlo.hpp"
#include "core/monte_carlo.hpp"
#include "core/motion.hpp"
#include "tests/support/aerobee_monte_carlo_case.hpp"
#include "tests/support/motion_compare.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;
namespace mc = core::mc;

// bench/bench_monte_carlo.cpp's request.
MonteCarloRequest aerobee_request(long samples) {
  return read_monte_carlo_request(testing::aerobee_monte_carlo_request(samples), nullptr);
}

// The nominal case, then samples 0 .. n - 1.
std::vector<core::Case> nominal_and_samples(const MonteCarloRequest& r, long n) {
  std::vector<core::Case> out{r.c};
  const std::vector<mc::Input> in = mc::inputs(r.dispersions, r.c.vehicle.fins.count);
  mc::UnitSampler sampler(r.sampling, r.seed, in.size());
  for (long i = 0; i < n; ++i)
    out.push_back(mc::apply(r.c, r.dispersions, mc::sample_values(in, sampler, static_cast<std::uint64_t>(i))));
  return out;
}

// max |alpha_T - alpha_T,ref| over the grid rows both runs reached.
double alpha_t_error(const core::MotionResult& a, const core::MotionResult& ref) {
  return testing::alpha_t_difference(a, ref).max_rad;
}

double max_alpha_t(const core::MotionResult& r) {
  double m = 0;
  for (const auto& s : r.samples)
    if (s.on_grid) m = std::max(m, s.alpha_t);
  return m;
}

TEST(EnsembleMotionAccuracy, AerobeeWholeWindowMeetsTheAccuracyAndKeepsTheVerdictOfABodyAxesReference) {
  const MonteCarloRequest r = aerobee_request(6);
  ASSERT_EQ(r.model, core::AeroModel::linear);
  core::MotionOptions o = r.motion;
  o.output_interval_s = 0.1;  // the grid of the comparison (the steps do not depend on it)
  core::MotionOptions ref_o = o;
  ref_o.integrator.method = core::IntegratorOptions::Method::adams;
  ref_o.integrator.rtol = 1e-12;
  ref_o.integrator.atol = 1e-14;
  ref_o.integrator.nonrolling_segments = false;
  int k = -1;
  for (const core::Case& c : nominal_and_samples(r, 6)) {
    ++k;
    const core::MotionResult got = core::simulate_motion(c, r.model, o);
    const core::MotionResult ref = core::simulate_motion(c, r.model, ref_o);
    core::MotionOptions tight_nr = ref_o;
    tight_nr.integrator.nonrolling_segments = true;
    const core::MotionResult second = core::simulate_motion(c, r.model, tight_nr);
    const double a = got.tolerances.accuracy;
    const double target = a * std::min(got.tolerances.alpha_t_scale_rad, max_alpha_t(ref));
    const double err = alpha_t_error(got, ref);
    const double window = ref.t_end_s - ref.t_start_s;
    const double err_nr = alpha_t_error(second, ref);
    std::printf("  case %d: %s, %s; err/target %.3f (tight, non-rolling: %.3f), peak %.6g rad (ref %.6g), near resonance %.9g s (ref %.9g), "
                "stop %.9g s (ref %.9g); steps %ld (ref %ld)\n",
                k, core::to_string(got.status), core::to_string(got.lock_in.verdict), err / target, err_nr / target, got.peak_alpha_t,
                ref.peak_alpha_t, got.lock_in.time_near_resonance_s, ref.lock_in.time_near_resonance_s, got.t_stop_s,
                ref.t_stop_s, got.steps, ref.steps);
    EXPECT_LE(err, target) << k;
    EXPECT_EQ(got.status, ref.status) << k;
    EXPECT_EQ(got.lock_in.verdict, ref.lock_in.verdict) << k;
    EXPECT_LE(err_nr, target) << k;
    EXPECT_LE(std::fabs(got.lock_in.time_near_resonance_s - ref.lock_in.time_near_resonance_s), a * window) << k;
    EXPECT_LE(std::fabs(got.t_stop_s - ref.t_stop_s), a * window) << k;
  }
}

}  // namespace
}  // namespace rollres::api
