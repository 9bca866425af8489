// Equilibrium resonance along a trajectory (docs/physics.md §3): at each time point the
// pitch frequency, the resonant spin, the quasi-steady spin, and the steady trim at a held
// spin: the closed form for linear aerodynamics; Newton with continuation in p (every
// root) and the seed's p1/p2 peak for nonlinear and induced aerodynamics.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/flight_condition.hpp"
#include "core/loads.hpp"
#include "core/response_curve.hpp"
#include "core/seed_resonance.hpp"
#include "core/steady_state.hpp"

namespace rollres::core {

enum class SpinSchedule {
  resonance,    // p = p_res(t) in the direction of the fin-driven spin, pdot = dp_res/dt
  steady_roll,  // p = p_ss(t), pdot = dp_ss/dt
};

struct ResonanceOptions {
  bool seed_p_res = false;           // p_res = omega (seed) instead of omega / sqrt(1 - k)
  SpinSchedule spin = SpinSchedule::resonance;
  bool exact = true;                 // nonlinear: Newton + continuation (every root)
  bool seed_method = true;           // nonlinear: the seed's p1/p2 point B
  double derivative_step_s = 0.01;   // central difference for pdot along the trajectory
  double sweep_end_ratio = 1.6;      // continuation from p = 0 to this times max(|p|, p_res)
  ContinuationOptions continuation;  // p_start / p_end are set per point
  NewtonOptions newton;
  SeedOptions seed;
};

enum class PointStatus {
  ok,
  no_aerodynamics,      // qbar or V is zero at this time
  statically_unstable,  // omega^2 <= 0
  not_converged,        // Newton or the continuation failed; see message
};
const char* to_string(PointStatus s);

struct ResonancePoint {
  double time_s = 0;
  PointStatus status = PointStatus::ok;
  std::string message;
  double omega = 0;       // rad/s
  double p_res = 0;       // rad/s (magnitude)
  double p_ss = 0;        // rad/s, signed (NaN without roll damping)
  double p_ratio = 0;     // |p_ss| / p_res
  double p = 0;           // rad/s, the held spin (signed)
  double pdot = 0;        // rad/s^2
  double alpha_st = 0;    // rad, |xi_st|
  cplx xi_st;             // static trim: (C_m0/|C_ma|) e^{i theta_m}; without C_m0, the p = 0 trim
  cplx xi_ss;             // the steady trim at p (linear: closed form; nonlinear: first root)
  double phase = 0;       // arg(xi_ss / xi_st), rad
  double amplification = 0;  // |xi_ss| / alpha_st (NaN when alpha_st = 0)
  // Nonlinear only.
  bool nonlinear = false;
  // Every steady trim at p found by continuation: from p = 0 (branch 0, 1, ... at each fold)
  // and, when that curve does not reach the end of the sweep, from the end back towards
  // p = 0 (branch -1, -2, ...).
  std::vector<SteadyRoot> roots;
  std::vector<Fold> folds;
  bool has_peak = false;
  double peak_p = 0;
  cplx peak_xi;
  CurveStatus curve_status = CurveStatus::complete;
  bool has_seed = false;
  SeedResonance seed;
  std::uint32_t clamps = 0;
};

// The fixed part of an analysis: the interpolated flight, and the loads with the case's
// asymmetries.
// Thread safety: immutable after construction, every method const with no mutable state:
// one ResonanceModel may be shared by threads (resonance_at takes it by const reference).
class ResonanceModel {
 public:
  ResonanceModel(const Case& c, AeroModel model);
  const FlightModel& flight() const { return flight_; }
  const LoadModel& loads() const { return loads_; }
  double cant_rad() const { return cant_; }
  // Spin direction: the sign of the fin-driven spin p_ss (positive when there is none).
  double spin_sign(const FlightCondition& fc) const;
  // p at t for the schedule, and its derivative along the trajectory.
  void spin_at(double t, const ResonanceOptions& o, double& p, double& pdot) const;

 private:
  FlightModel flight_;
  LoadModel loads_;
  double cant_ = 0;
};

ResonancePoint resonance_at(const ResonanceModel& m, double t, const ResonanceOptions& o);

// The response curve alpha_T(p) at one time (continuation from p = 0).
struct ResponseCurveAt {
  double time_s = 0, p_end = 0, omega = 0, p_res = 0;
  cplx xi_st;
  ResponseCurve curve;
  PointStatus status = PointStatus::ok;
  std::string message;
};
ResponseCurveAt response_curve_at(const ResonanceModel& m, double t, double p_end_ratio, const ResonanceOptions& o);

}  // namespace rollres::core
