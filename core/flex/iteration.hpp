// RPM-FLEXCOR iteration (docs/physics.md §6, "Iterating with RPM"): RPM gives the
// resonant state, FLEXCOR gives corrections, RPM runs again with the corrected derivatives
// and asymmetries, until the tolerance changes by less than a stated fraction. Every pass
// is reported.
//
// The tolerance by default is the c.g. tolerance of the RPM c.g.-tolerance option
// (core/cg_tolerance.hpp, DELCG: the minimum over the analysis window and the Gamma family);
// the pass after evaluates FLEXCOR at the time that set it.
//
// The rigid resonant state is the linear RPM resonant trim at p = p_res(t)
// (core::linear_steady_trim with pdot_res; w_c from d xi/dt = 0 with the lateral force of
// LoadModel::evaluate). The tolerance is measured at one time point by the roll balance
// at resonance (docs/physics.md §4, steps 2-3) evaluated with LoadModel::evaluate:
//   - cg_offset: the smallest c.g. offset dcg that holds resonance (worst orientation over
//     a family of Gamma), for the asymmetries as given;
//   - c_m0_intercept / eps_intercept: the C_m0 (or eps) magnitude, along its given
//     orientation, at which the roll balance holds with dcg = 0 (exists through induced roll).
// These single-point measures are a reconstructed stand-in (they were written before
// DELCG landed); the intercepts still use them.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/cg_tolerance_form.hpp"
#include "core/flex/aeroelastic.hpp"
#include "core/flight_condition.hpp"
#include "core/loads.hpp"

namespace rollres::core::flex {

struct ResonantState {
  double time_s = 0.0;
  double p_res_rad_s = 0.0;
  double pdot_res_rad_s2 = 0.0;
  cplx xi, w_c;
  RigidState gamma;
  FlightCondition condition;
};
// The linear RPM resonant state of the case at time t.
ResonantState linear_resonant_state(const Case& c, AeroModel model, double t, bool seed_p_res);
ResonantState linear_resonant_state(const FlightModel& fm, const Case& c, AeroModel model, double t, bool seed_p_res);

// The resonant state of the resonance / c.g.-tolerance analysis (core::resonant_state:
// the closed form for linear aerodynamics, the seed's p1/p2 point B for nonlinear), without
// the c.g. offset as DELCG takes it; w_c from d xi/dt = 0 with its lateral force.
// `message` says why not when there is no resonant trim.
struct ResonanceStateResult {
  bool ok = false;
  std::string message;
  ResonantState state;
};
ResonanceStateResult resonance_analysis_state(const Case& c, AeroModel model, double t, bool seed_p_res);

enum class RigidStateSource { linear_trim, resonance };
const char* to_string(RigidStateSource s);

// The nominal resonance time: the first trajectory time where p_ss reaches p_res (linear
// interpolation); when it never does, the time of the closest approach (reported).
struct ResonanceTime {
  double time_s = 0.0;
  bool crossed = false;
  double closest_ratio = 0.0;  // p_ss / p_res at time_s
};
ResonanceTime nominal_resonance_time(const Case& c, bool seed_p_res);

enum class ToleranceKind { delcg, cg_offset, c_m0_intercept, eps_intercept };
const char* to_string(ToleranceKind k);

struct ToleranceMeasure {
  std::optional<double> value;  // m, C_m0, or rad; none: see status/message
  double gamma_rad = 0.0;       // the orientation that set a cg_offset tolerance
  std::optional<double> time_s; // the time that set it (a trajectory-wide measure); the next
                                // pass evaluates FLEXCOR there
  std::string status;           // "ok", "no_offset_needed", "no_root", "no_intercept"
  std::string message;
};
using ToleranceFunction = std::function<ToleranceMeasure(const Case&, double time_s)>;

// DELCG over the trajectory (core::cg_tolerance with its default window, the Gamma family
// `gamma_family_rad` (empty: {0}) and the `minimum` criterion); time_s is the time that set the
// tolerance. `cancel` (not owned) stops the run within a history point (status "cancelled",
// no value).
ToleranceMeasure delcg_tolerance(const Case& c, AeroModel model, bool seed_p_res, DcgForm dcg_form = DcgForm::self_trim,
                                 const std::vector<double>& gamma_family_rad = {}, const std::atomic<bool>* cancel = nullptr);

// The single-point measure described above (cg_offset, c_m0_intercept, eps_intercept; delcg,
// which is not one, is std::invalid_argument: delcg_tolerance measures it).
ToleranceMeasure single_point_tolerance(const Case& c, AeroModel model, ToleranceKind kind, double time_s,
                                        bool seed_p_res, int gamma_family = 24);

// The magnitude (C_m0 or eps) at which the roll balance holds with dcg = 0, for the case
// that at_magnitude(mag) builds.
ToleranceMeasure magnitude_intercept(const std::function<Case(double)>& at_magnitude, AeroModel model,
                                     ToleranceKind kind, double time_s, bool seed_p_res);

// The case with a FLEXCOR correction applied to the rigid derivatives (as increments at
// every Mach point; the x_cp shift reproduces dC_ma about x_cg(t)) and asymmetries.
Case apply_correction(const Case& rigid, const FlexCorrection& fc_corr, const FlightCondition& at);

struct IterationOptions {
  // FLEXCOR passes after the rigid pass 0, at most: a cap, the iteration stops on
  // convergence_fraction (docs/physics.md §6). 3 stopped one pass short of converging on the
  // Aerobee 150 example with the c.g. offset removed, as in the contours' elastic variant
  // (changes -42%, +51%, +12%, then 0.9%).
  int max_passes = 10;
  double convergence_fraction = 0.05;  // stop when |tol_n - tol_{n-1}| <= fraction |tol_{n-1}|
  std::optional<double> time_s;    // default: the nominal resonance time
  ToleranceKind tolerance = ToleranceKind::delcg;
  bool seed_p_res = false;
  DcgForm dcg_form = DcgForm::self_trim;  // the DELCG form of the delcg tolerance (core/cg_tolerance.hpp)
  // The delcg tolerance's Gamma family (CgToleranceOptions::gamma_family_rad; empty: {0}). The
  // API gives /v1/cg-tolerance's, so that pass 0 is that analysis's rigid tolerance.
  std::vector<double> gamma_family_rad;
  // Weight of the new pass's equivalent asymmetries (dC_m0, d eps, d a_n) against the
  // previous pass's, from pass 2 on; 1 takes the new ones as they are (the seed's passes).
  double relaxation = 1.0;
  RigidStateSource rigid_state = RigidStateSource::linear_trim;
  // Set by another thread to stop soon (read before every pass; FlexModel reads its own
  // FlexOptions::cancel inside a pass): the result has status "cancelled" and the passes so
  // far. Not owned.
  const std::atomic<bool>* cancel = nullptr;
};

struct FlexPass {
  int pass = 0;                    // 0 is the rigid vehicle
  ResonantState state;             // the state FLEXCOR was evaluated at (for pass >= 1)
  FlexCorrection correction;       // empty for pass 0
  FlightCondition flex_condition;  // the rigid condition FLEXCOR was evaluated at
  ToleranceMeasure tolerance;
  std::optional<double> change_fraction;  // relative to the previous pass (tolerance, or the
                                          // resonant amplitude when a pass has no tolerance)
  double rpm_alpha_t_rad = 0.0;    // |xi| of RPM's resonant trim on `corrected`
  Case corrected;                  // the case RPM ran on in this pass
};

struct IterationResult {
  std::string status;   // converged, converged_without_tolerance, not_converged, divergence, no_tolerance, cancelled
  std::string converged_on;  // "tolerance" or "resonant_alpha_t"
  std::vector<std::string> warnings;  // e.g. a pass fell back to the linear trim
  std::string message;
  double time_s = 0.0;
  ResonanceTime resonance;
  std::vector<FlexPass> passes;
};

// `tolerance` defaults to options.tolerance's measure: delcg_tolerance with options.dcg_form and
// options.gamma_family_rad, or single_point_tolerance.
// Thread safety: reentrant; runs on the calling thread and calls `tolerance` there, once per
// pass. `flex` may be shared with other threads' iterations (FlexModel is immutable).
IterationResult iterate_rpm_flexcor(const Case& rigid, AeroModel model, const FlexModel& flex,
                                    const IterationOptions& o, ToleranceFunction tolerance = {});

// For the contour's `elastic` variant: the vehicle with the corrections of the last pass
// of the iteration applied (the rigid case when the first pass diverged), and the iteration.
struct ElasticCase {
  Case corrected;
  IterationResult iteration;
};
ElasticCase elastic_case(const Case& rigid, AeroModel model, const Structure& s, const FlexOptions& fo,
                         const IterationOptions& io);

}  // namespace rollres::core::flex
