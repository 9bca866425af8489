// The c.g.-tolerance option (the seed's DELCG; docs/physics.md §4): the lateral c.g.
// offset needed to hold steady resonance p = p_res(t) through the trajectory, with the
// orientation that retards the roll most, for a family of asymmetry orientations, and the
// tolerance by the `minimum` or the seed's `gamma_intersection` criterion.
//
// At each time: the resonant trim xi_R without the offset (linear: closed form at p_res;
// nonlinear: the seed's p1/p2 point B), the lateral force F_R and the roll moments there
// (LoadModel::evaluate), then the roll balance
//   sigma [fins + damping + induced - Ix pdot_res] - K1 dcg + K2 dcg^2 = 0,
// sigma the spin direction, K1 = max over Gamma of sigma Im(e^{-i Gamma} F_R) (the roll
// moment -Im(conj(Delta) F) of docs/physics.md §1 per unit offset, worst orientation found
// numerically), and K2 = sigma qbar A C_Na X Im(1/den) / I, the offset's own trim
// xi_Delta = X Delta / (I den) (den: the denominator of the closed form; for the seed
// method den = -K at B). At exact resonance Im(1/den) = 1/(p b), which is the spec's
// K2 = qbar A C_Na X / (I p b).
//
// Reconstructed (the seed gives the structure, not the interior), each in one place:
// - resonant_state(): for nonlinear aerodynamics the resonant spin is the seed's point B
//   and C_Na in K2 is the local radial slope there; pdot_res is the derivative of the
//   linear p_res(t) along the trajectory (CgHistory::at).
// - required_offset(): the induced roll is taken at xi_R (the offset's own trim does not
//   change sin(N phi_a)); K1 includes every lateral force at xi_R (thrust side force too).
// - The Gamma family (CgHistory): Gamma_j rotates every asymmetry (C_m0, thrust
//   misalignment, nozzle offset) about the axis relative to the fins, so that only the
//   induced terms, through sin(N phi_a), tell the members apart; the c.g. orientation
//   relative to them is searched for each.
// - alpha* (CgHistory::alpha_star): the first sign change of C_lI(alpha_T, M) above zero.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/cg_tolerance_form.hpp"
#include "core/flight_condition.hpp"
#include "core/loads.hpp"
#include "core/seed_resonance.hpp"

namespace rollres::core {

enum class CgCriterion { minimum, gamma_intersection };
const char* to_string(CgCriterion c);


struct CgToleranceOptions {
  bool seed_p_res = false;              // p_res = omega (seed) for the linear model
  std::vector<double> gamma_family_rad; // rotations of every asymmetry about the axis; empty: {0}
  CgCriterion criterion = CgCriterion::minimum;
  DcgForm dcg_form = DcgForm::self_trim;
  std::optional<double> window_start_s; // default: the nominal resonance crossing
  std::optional<double> window_end_s;   // default: the end of the trajectory
  std::vector<double> times_s;          // default: the trajectory's time points
  bool crossing_from_motion = false;    // nominal crossing from a motion run of the symmetric
                                        // vehicle (spun up from rest) instead of p_ss(t)
  double derivative_step_s = 0.01;      // central difference for pdot_res
  int orientation_samples = 16;         // worst-orientation search: samples, then golden section
  SeedOptions seed;                     // nonlinear: the p1/p2 method
};

// The resonant state at one time, without the c.g. offset.
struct ResonantState {
  bool ok = false;
  std::string message;  // why not, when !ok
  double p = 0;         // rad/s, signed (nonlinear: the spin at point B)
  double pdot = 0;      // rad/s^2
  double sigma = 1;     // spin direction
  cplx xi;              // xi_R
  cplx force_n;         // F_R, every lateral force at xi_R
  cplx den;             // the closed form's denominator (or -K at B)
  double c_n_slope = 0; // per rad
  double axial_n = 0;   // X
  RollMoments roll;     // at xi_R and p (cg_offset_nm = 0)
  std::uint32_t clamps = 0;
};

// xi_R by the closed form (linear) or the seed's method (nonlinear) for `loads` (whose
// asymmetries must not include the c.g. offset) at spin magnitude p_res_lin (linear) and
// pdot.
ResonantState resonant_state(const LoadModel& loads, const FlightCondition& fc, double sigma, double p_res,
                             double pdot, const SeedOptions& seed = {}, double alpha_hint = 0.0,
                             double hint_spread = 0.02);

enum class CgPointStatus {
  offset_required,  // dcg_req is the smallest positive root
  none_needed,      // D_t <= 0: the fins cannot drive through resonance even without an offset
  no_offset_holds,  // no real positive root: no offset can hold resonance at this time
  no_trim,          // no resonant trim at this time (see message)
};
const char* to_string(CgPointStatus s);

struct RequiredOffset {
  CgPointStatus status = CgPointStatus::no_trim;
  double dcg_m = 0;            // valid for offset_required (> 0) and none_needed (0)
  double cg_angle_rad = 0;     // worst c.g. orientation (absolute, from +y toward +z)
  double k1 = 0, k2 = 0;       // N and N/m (k2 = 0 in the seed_linear form)
  double torque_surplus = 0;   // sigma D_t, N m
};

// The worst orientation of the offset and the smallest positive root.
RequiredOffset required_offset(const ResonantState& s, const FlightCondition& fc, int orientation_samples = 16,
                               DcgForm form = DcgForm::self_trim);
// The worst orientation alone: argmax over Gamma of sigma Im(e^{-i Gamma} F).
double worst_cg_orientation(cplx force, double sigma, int samples = 16);
// The smallest positive root of K2 x^2 - K1 x + D = 0 (NaN when there is none).
double smallest_positive_root(double k2, double k1, double d);

struct CgFamilyValue {
  double gamma_rad = 0;   // the family member: every asymmetry rotated by gamma
  RequiredOffset offset;
  double alpha_r = 0;     // rad
  double phase = 0;       // arg(xi_R / e^{i theta_m}) (rad)
  double induced_roll_nm = 0;
  std::string message;    // for no_trim
};

struct CgTimePoint {
  double time_s = 0;
  double p_res = 0, pdot_res = 0;  // signed rad/s, rad/s^2 (family member 0)
  double p_ss = 0, p_ratio = 0;
  double alpha_star = -1;          // rad, where C_lI changes sign (-1: none)
  std::vector<CgFamilyValue> family;
  std::uint32_t clamps = 0;
};

struct CgIntersection {
  double time_s = 0;
  double alpha_r = 0, alpha_star = 0;
  double dcg_m = 0;          // the lowest over the family at that time (NaN when none)
  double family_spread_m = 0;  // max - min of dcg_req over the family there
  CgPointStatus status = CgPointStatus::no_trim;
  std::size_t gamma_index = 0;
};

enum class CgStatus {
  ok,               // a tolerance was found
  no_resonance,     // the spin never reaches p_res
  no_offset_holds,  // at no time in the window can an offset hold resonance
};
const char* to_string(CgStatus s);

struct CgToleranceResult {
  CgStatus status = CgStatus::ok;
  std::string message;
  bool crossing_found = false;
  double crossing_time_s = 0;
  double closest_ratio = 0, closest_time_s = 0;  // the closest approach of |p_ss|/p_res to 1
  double window_start_s = 0, window_end_s = 0;
  CgCriterion criterion_used = CgCriterion::minimum;
  bool fell_back = false;
  std::string criterion_message;
  double tolerance_m = 0;
  double tolerance_time_s = 0;
  std::size_t tolerance_gamma_index = 0;
  double tolerance_cg_angle_rad = 0;
  CgPointStatus tolerance_point_status = CgPointStatus::offset_required;
  std::vector<CgTimePoint> history;
  std::vector<CgIntersection> intersections;
  std::uint32_t clamps = 0;
};

// Throws std::invalid_argument on a window outside the trajectory or an empty/invalid grid.
CgToleranceResult cg_tolerance(const Case& c, AeroModel model, const CgToleranceOptions& options);

// One time point of the history, for benchmarks and tests: `loads` per family member
// (asymmetries rotated, without the c.g. offset).
class CgHistory {
 public:
  CgHistory(const Case& c, AeroModel model, const CgToleranceOptions& options);
  // `previous`: the point computed just before, whose alpha_R start the seed's search
  // (nonlinear); nullptr for none. With `before` (the point before that) as well, the
  // start is their linear extrapolation to t, which is closer.
  CgTimePoint at(double t, const CgTimePoint* previous = nullptr, const CgTimePoint* before = nullptr) const;
  const FlightModel& flight() const { return flight_; }

 private:
  FlightModel flight_;
  std::vector<LoadModel> members_;
  std::vector<double> gammas_;
  std::vector<double> theta_m_;
  CgToleranceOptions options_;
  double cant_ = 0;
  int fins_ = 0;
  bool nonlinear_ = false, rotation_invariant_ = false, has_c_li_ = false;
  friend CgToleranceResult cg_tolerance(const Case&, AeroModel, const CgToleranceOptions&);
  double alpha_star(const FlightCondition& fc) const;
};

}  // namespace rollres::core
