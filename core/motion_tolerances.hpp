// The integrator tolerances of a motion run from its accuracy target (issue 17):
// MotionOptions::accuracy is the target error of alpha_T(t) relative to a scale known
// before the run,
//   alpha_s = max(|xi_ss(t0, p0)|, |xi0|, |w_c0| / omega0, 1e-6 rad, max_i |xi_ss(t_i, p_i)|),
// with xi_ss the closed-form linear steady trim of the case's asymmetries (docs/physics.md
// §3), xi0, w_c0, p0 the initial state, and the last term the largest quasi-steady trim on
// the trajectory's time points t_i of the window (quasi_steady_trim_peak). The target is an
// absolute error, and so is the error test: each component is weighed against its own scale,
//   atol = c A (alpha_s, alpha_s, alpha_s W, alpha_s W, 1 rad/s, 1 rad, alpha_s, alpha_s)
// for (xi, w_c, p, phi, attitude), W = omega0 (1 rad/s without a pitch frequency), with rtol
// at the floor of its range (kDerivedRtol), not c A: a relative part would let the error grow
// with |y|, and alpha_T rises to 10-30 alpha_s in the coning after burnout (on the Aerobee
// 150 example's whole window rtol = c A missed the target 0.75-11.7x). c per method is the
// measured ratio of the global error to the tolerance (bench/bench_motion_precision), so that
// the error meets A on the benchmark cases and on the tests' known-answer, lock-in and
// whole-window cases. With tabulated nonlinear aerodynamics the error is not monotone in the
// tolerance (a step across a table's kink in angle loses the method's order; the error moves
// by 2-3x between neighbouring tolerances), so each factor is the largest at which that case
// meets A at every tighter tolerance of the sweep too (tests/core/motion_accuracy_test.cpp,
// AerobeeClassNonlinearAero). A given rtol or atol replaces its derived one.
#pragma once

#include "core/case.hpp"
#include "core/flight_condition.hpp"
#include "core/motion.hpp"

namespace rollres::core {

inline constexpr double kAlphaTScaleFloorRad = 1e-6;
inline constexpr double kMinAccuracy = 1e-12, kMaxAccuracy = 1e-2;
// The derived rtol: the floor of IntegratorOptions' range (core/ode_integrator.cpp), so that
// the absolute tolerances set the error test wherever c A scale_i is well above 1e-14 |y_i|
// (at the default accuracy with Dormand-Prince 5, for xi: alpha_s above about 1e-4 |xi|).
inline constexpr double kDerivedRtol = 1e-14;

// The factor c of a method.
double tolerance_factor(IntegratorOptions::Method m, IntegratorOptions::ErkTable t);

// The scale alpha_s of the accuracy at the start (rad): max(|xi_ss(t0, p0)|, |xi0|,
// |w_c0| / omega0, floor).
double alpha_t_scale(const FlightCondition& fc0, const Asymmetries& a, const MotionState& s0);

// The largest quasi-steady trim over the window [t0, t1] on the trajectory's time points:
//   max_i |xi_ss(t_i, p_i, pdot_i)|,  p_i = p_ss(t_i) (or p0 with the spin held),
// pdot_i the finite difference of p along the points (docs/physics.md §3): the closed-form
// trim of the quasi-steady spin, resonant amplification included. 0 without points.
double quasi_steady_trim_peak(const FlightModel& flight, double t0, double t1, const Asymmetries& a, double cant_rad,
                              const MotionState& s0, bool hold_spin);

// alpha_s = max(start scale, quasi_steady_peak_rad); provenance says which one set it.
MotionTolerances derive_tolerances(double accuracy, const MotionIntegratorOptions& o, const FlightCondition& fc0,
                                   const Asymmetries& a, const MotionState& s0, double quasi_steady_peak_rad = 0.0);

// The integrator's options: o's method and limits with the tolerances t.
IntegratorOptions integrator_options(const MotionIntegratorOptions& o, const MotionTolerances& t);

}  // namespace rollres::core
