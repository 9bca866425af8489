// The plots of each analysis: functions from a combined result (JSON) to SVG text, built
// on api/render_svg. Each analysis's svg() override is one line calling its function here.
// Internal to api/.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace rollres::api::plots {

using json = nlohmann::json;

// Motion: the alpha-beta locus, the inertial attitude locus, alpha_T(t), and p with p_res
// against time; resonance crossings and the peak marked.
std::string motion_svg(const json& result);

// Resonance: the response curve alpha_T(p) (when the request asked for one), p/p_res and
// the steady trim amplitude against time.
std::string resonance_svg(const json& result);

// c.g. tolerance: the dcg_req(t) family, one curve per Gamma, with the tolerance, the nominal
// crossing and the window marked; |p_ss|/p_res against time.
std::string cg_tolerance_svg(const json& result);

// Contours: the allowable dcg against the asymmetry magnitude, one curve per model variant,
// with the intercepts marked and the motion verification runs as points by verdict.
std::string contours_svg(const json& result);

// FLEXCOR: the lowest pitch bending mode shapes, the steady aeroelastic deflection at the
// resonant state, and the tolerance per RPM-FLEXCOR pass when the request iterated.
std::string flex_svg(const json& result);

// Fin stiffness: the fin's lift and roll-damping effectiveness, the tip twist, and the
// divergence and flutter margins against time, the least margins marked.
std::string fins_svg(const json& result);

// Lock-in threshold: the dynamic threshold (and the largest passing offset) against the
// offset orientation relative to the trim direction, with the steady tolerance as a line.
std::string lock_in_threshold_svg(const json& result);

// Trajectory: altitude and downrange, Mach, dynamic pressure, thrust and drag against time,
// the flight events marked.
std::string trajectory_svg(const json& result);

// Aero estimate: C_Na and x_cp (total and per component), C_ld and C_lp against Mach, the
// transonic blend's edges marked.
std::string aero_estimate_svg(const json& result);

// Monte Carlo: the lock-in probability and its interval against the sample count, the
// histogram of peak alpha_T, the drivers' rank correlations, and the samples over the two
// strongest drivers by outcome.
std::string monte_carlo_svg(const json& result);

}  // namespace rollres::api::plots
