// Cost of one dynamic-motion run (the RPM dynamic option, core/motion.hpp): a 60 s
// Aerobee-150-class sustainer flight with linear aerodynamics at the default accuracy
// (options.accuracy 1e-6: CVODE Adams at the tolerances core/motion_tolerances.hpp derives;
// ARKODE Dormand-Prince 5 and CVODE BDF beside it).
// The work-precision comparison of every method, and against scipy at equal measured error,
// is bench/bench_motion_precision.cpp.
//
// Issue 17 (fourth session): the run is integrated segment by segment between the time
// tables' points, with a restart at the burnout's jump, and the tolerances follow from the
// accuracy with a per-component atol. With the accuracy's scale from the quasi-steady peak
// (fifth session) the run takes at the default accuracy 4460 steps and 7577 RHS evaluations,
// 46.5 M instructions (Dormand-Prince 5: 1777 steps, 10686 evaluations, 32.9 M), and its
// alpha_T error is 3.6e-7 of max alpha_T (start-trim scale: 6039 steps, 65.8 M, 5.2e-9; the
// old rtol 1e-8, atol 1e-10: 5.7e-7, 35.2 M instructions). The figures below, of the earlier sessions, are at the old
// fixed tolerances.
//
// BM_ScipyLsodaReference runs, in the same command, bench/motion_reference.py: scipy's
// solve_ivp (LSODA) on the same equations, case and tolerances, re-implemented in Python.
// It reports the per-run times of both and their ratio (counter speedup), and how closely
// the two integrators agree on the final state (counter final_rel_diff).
//
//   ./build/release/bench/bench_motion
//
// Measured 2026-12-13 on the shared 2-core machine, whose speed drifts by up to 40% between
// minutes (wall times are only comparable inside one command; instruction counts are steady):
//   BM_MotionAerobee60s (default order, kernels:1): 3589 steps, 6302 RHS evaluations,
//     40.3 M instructions per run (callgrind), 3.7-5.2 ms; kernels:0 (the library's serial
//     N_Vector operations, same results to the bit) 8.3 ms in the same command (1.6x).
//     Before this session's work: 79.8 M instructions, 6.6-9.4 ms.
//   Second pass (third session): the kernels run a loop of constant trip count for the
//     motion state's length of 8, which the compiler unrolls and vectorizes (N_VLinearSum
//     66 -> 45 instructions per call, most of them now pointer loads and the coefficient
//     branches): 38.5 M -> 35.2 M instructions per run (callgrind, one run subtracted from
//     five), same results to the bit. In one command: kernels:1 4.93 ms, kernels:0 8.69 ms
//     (1.76x); scipy LSODA 499 ms, speedup counter 116.6x.
//   Also measured in the third session (scratch drivers): CVODE Adams needs 38 steps per
//     period on a pure harmonic oscillator at these tolerances, against our ~22 per period of
//     the fastest body-axis frequency (omega + p), so the step count is the method's;
//     per-component atol does not buy steps without accuracy (w_c alone at 1e-9: more
//     steps); non-rolling axes take 17% fewer steps but lose a decade in alpha_T, through
//     the absolute error of phi (~250 rad by 60 s) in the rotation back to body axes.
//   Where it went: the short-vector kernels (core/nvector_kernels.hpp) replace N_VLinearSum
//     and friends at ~190 instructions per call on 8 values with ~40 (-30 M); the asymmetry
//     phasors are computed once per case, and each input table is searched once per time
//     (-5 M). What is left: CVODE's own step logic ~13 M, its vector calls ~14 M (wrappers
//     included), the right-hand side ~10 M (1.6 k instructions per evaluation).
//   Order caps 5 and 8, and BDF: no faster (order 5 takes 10% more steps; Adams never uses
//     an order above 6 here; BDF takes 4870 steps). Tried and not kept: fused operations,
//     no root function, CVodeSetNonlinConvCoef 0.2-0.5, wider fixed-step bounds, a restart
//     at every trajectory breakpoint (3521 steps but more RHS evaluations), and switching
//     off error control on phi and the attitude (3406 steps, -5%, not worth the accuracy).
//   scipy solve_ivp LSODA, same equations and tolerances: 290-496 ms per run; the speedup
//     counter (C++ best of 20 in the same command) read 72.8x and 128.9x. Final states agree
//     to 3.5e-9 (p) and 1.1e-6 (alpha_T).
//   The 2 ms target is not met, and cannot be with CVODE at these tolerances: the steps are
//     set by the dynamics (a start in the steady trim, which removes the initial transient,
//     takes as many; rtol 1e-8 with atol 1e-9 takes 2891 steps but moves the final alpha_T by
//     1.9e-5 relative against an rtol 1e-12 reference, twenty times the default's 9.7e-7), and
//     CVODE's own work alone is ~27 M instructions for those 3589 steps, ~2.7 ms here.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench/motion_cases.hpp"
#include "core/motion.hpp"
#include "core/units.hpp"

namespace {

using namespace rollres;
using bench::aerobee_class_case;
using bench::case_json;

// method: 0 CVODE Adams, 1 ARKODE Dormand-Prince 5 (the default), 2 CVODE BDF.
core::MotionOptions bench_options(int method = 0, bool kernels = true) {
  core::MotionOptions o;
  o.t_start_s = 0.0;
  o.t_end_s = 60.0;
  o.output_interval_s = 0.1;
  if (method == 0) o.integrator.method = core::IntegratorOptions::Method::adams;
  if (method == 1) o.integrator.method = core::IntegratorOptions::Method::erk;
  if (method == 2) o.integrator.method = core::IntegratorOptions::Method::bdf;
  o.integrator.short_vector_kernels = kernels;
  return o;
}

void BM_MotionAerobee60s(benchmark::State& state) {
  const core::Case c = aerobee_class_case();
  const core::MotionOptions o = bench_options(int(state.range(0)), state.range(1) != 0);
  core::MotionResult r;
  for (auto _ : state) {
    r = core::simulate_motion(c, core::AeroModel::linear, o);
    benchmark::DoNotOptimize(r.samples.data());
  }
  state.counters["steps"] = double(r.steps);
  state.counters["rhs_evals"] = double(r.rhs_evaluations);
  state.counters["peak_alpha_t_deg"] = units::rad_to_deg(r.peak_alpha_t);
  state.counters["completed"] = r.status == core::MotionStatus::completed;
}
// Args: method (0 Adams, 1 ERK Dormand-Prince 5, the default, 2 BDF), kernels (0: the library's serial
// N_Vector operations, the in-command baseline for the short-vector kernels).
BENCHMARK(BM_MotionAerobee60s)
    ->ArgNames({"method", "kernels"})
    ->Args({0, 1})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({1, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond);

// A number after "key": in a one-line JSON text (the reference's output).
double field(const std::string& text, const std::string& key, std::size_t index = 0) {
  std::size_t at = text.find("\"" + key + "\"");
  if (at == std::string::npos) return NAN;
  at = text.find(':', at) + 1;
  if (text[text.find_first_not_of(' ', at)] == '[') {
    at = text.find('[', at) + 1;
    for (std::size_t i = 0; i < index; ++i) at = text.find(',', at) + 1;
  }
  return std::strtod(text.c_str() + at, nullptr);
}

void BM_ScipyLsodaReference(benchmark::State& state) {
  const core::Case c = aerobee_class_case();
  const core::MotionOptions o = bench_options();
  const std::string path = "/tmp/rollres_bench_motion_case.json";
  std::ofstream(path) << case_json(c, o);
  const std::string cmd = std::string("/usr/bin/python3 ") + ROLLRES_SOURCE_DIR + "/bench/motion_reference.py " + path + " 3";
  for (auto _ : state) {
    std::string out;
    if (FILE* f = popen(cmd.c_str(), "r")) {
      char buf[4096];
      while (std::fgets(buf, sizeof buf, f)) out += buf;
      pclose(f);
    }
    const double scipy_s = field(out, "per_run_s");
    if (!std::isfinite(scipy_s)) {
      state.SkipWithError(("the scipy reference failed: " + out).c_str());
      break;
    }
    // The C++ run, timed the same way (best of several).
    double cpp_s = 1e9;
    core::MotionResult r;
    for (int i = 0; i < 20; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      r = core::simulate_motion(c, core::AeroModel::linear, o);
      cpp_s = std::min(cpp_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    state.SetIterationTime(scipy_s);
    // Agreement of the two integrations at the end (relative to each component's scale).
    const double p_ref = field(out, "final", 4);
    const double xi_ref = std::hypot(field(out, "final", 0), field(out, "final", 1));
    const core::MotionSample& last = r.samples.back();
    state.counters["scipy_ms"] = 1e3 * scipy_s;
    state.counters["cpp_ms"] = 1e3 * cpp_s;
    state.counters["speedup"] = scipy_s / cpp_s;
    state.counters["scipy_nfev"] = field(out, "nfev");
    state.counters["cpp_rhs_evals"] = double(r.rhs_evaluations);
    state.counters["final_p_rel_diff"] = std::fabs(last.state.p - p_ref) / std::fabs(p_ref);
    state.counters["final_alpha_t_rel_diff"] = std::fabs(last.alpha_t - xi_ref) / xi_ref;
  }
}
BENCHMARK(BM_ScipyLsodaReference)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
