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
// K2 = qbar A C_Na X / (I p b). The seed's linear form (DcgForm::seed_linear) takes K2 = 0.
//
// Validity (docs/physics.md §4, step 3): a point whose steady solution does not hold is
// reported with a named status and never sets a tolerance: the resonant trim beyond
// max_trim_rad (linear) or beyond the nonlinear tables' angle range (trim_out_of_range), a
// damping denominator p b + pdot within near_singular_fraction of zero or past it, the spin's
// rate of change overwhelming the damping (near_singular), or a
// point within discontinuity_guard_s of a jump in thrust or mass (discontinuity). Each side
// of a jump is evaluated one-sidedly (Side::before, Side::after), with pdot_res taken on that
// side only.
//
// The tolerance says what it rests on (CgSupport, per orientation): the samples that hold an
// offset (count, fraction, and the run of valid ones around the minimum), and the span around
// the minimum where dcg_req stays within 10% of it. The grid is refined around the
// minimizing time until the tolerance changes by less than refine_change; fragile_tolerance
// is raised when the run holds fewer than 3 samples or rests on one side of a discontinuity. When no valid time holds an offset the outcome is
// no_offset_holds_anywhere, with the lock-in margin: the largest retarding torque any offset
// can give, K1^2 / (4 K2), against the surplus D_t, at its closest approach.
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

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/cg_tolerance_form.hpp"
#include "core/flight_condition.hpp"
#include "core/loads.hpp"
#include "core/seed_resonance.hpp"
#include "core/units.hpp"

namespace rollres::core {

enum class CgCriterion { minimum, gamma_intersection };
const char* to_string(CgCriterion c);


// The check of the locked state at the minimizing time (core/cg_tolerance_stability.hpp).
struct LockStabilityOptions {
  double offset_factor = 1.1;       // the offset checked, x dcg_req
  double p_min = 0.8, p_max = 1.2;  // the band searched for locked states, x p_res
  int p_steps = 80;                 // bracketing steps over the band
};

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
  double derivative_step_s = 0.01;      // central difference for pdot_res (one-sided at jumps)
  int orientation_samples = 16;         // worst-orientation search: samples, then golden section
  SeedOptions seed;                     // nonlinear: the p1/p2 method
  // Validity guards (off only to measure what they cost, bench/bench_cg_tolerance).
  bool validity_guards = true;
  double max_trim_rad = units::deg_to_rad(15.0);  // linear resonant trim bound (trim_out_of_range)
  double near_singular_fraction = 0.1;  // near_singular: (p b + pdot) / (p b) below this (near zero, or past it)
  double discontinuity_guard_s = 0.05;  // discontinuity: within this of a jump (at least the derivative step)
  // Refinement of the grid around the minimizing time (criterion minimum).
  bool refine = true;
  double refine_change = 0.01;          // until the tolerance changes by less than this fraction
  int refine_max_passes = 30;
  // Set: stop soon (read before each history, refinement or meeting point, and by the
  // motion run of crossing_from_motion); the result is CgStatus::cancelled. Not owned.
  const std::atomic<bool>* cancel = nullptr;
  // Whether each orientation's minimum is a threshold or only a bound (criterion minimum):
  // about as much work again as the history (the /v1/cg-tolerance analysis sets it; the
  // contours and the RPM-FLEXCOR iteration, which report no kind, leave it off).
  bool check_lock = false;
  LockStabilityOptions lock_check;
};

// Which side of a jump a time point is evaluated on (docs/physics.md §4 validity).
enum class Side { two_sided, before, after };
const char* to_string(Side s);

// Whether the locked state at a minimum is an attractor (core/cg_tolerance_stability.hpp).
enum class LockStability {
  attractor,        // a locked state within the band is stable: the tolerance is a threshold
  not_attractor,    // locked states exist but none is stable: the tolerance is only a bound
  no_locked_state,  // no locked state within the band at factor x dcg_req
  unavailable,      // no offset to check (none needed, or none holds), or cancelled
};
const char* to_string(LockStability s);


struct CgLockStability {
  LockStability status = LockStability::unavailable;
  std::string message;
  double time_s = 0;
  Side side = Side::two_sided;
  double offset_m = 0;          // factor x dcg_req
  double cg_angle_rad = 0;
  double p_over_p_res = 0;      // of the locked state reported (the stable one nearest p_res, else the nearest)
  double alpha_t_rad = 0;       // its trim
  double growth_rate_per_s = 0; // its largest eigenvalue real part (< 0: attractor)
  int locked_states = 0;        // found within the band
  double searched_min = 1, searched_max = 1;  // x p_res: the part of the band where the trim was found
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
  double damping_pb = 0;  // p b (nonlinear: p b - nu at B), 1/s^2; -Im(den) = p b + pdot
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
  offset_required,    // dcg_req is the smallest positive root
  none_needed,        // D_t <= 0: the fins cannot drive through resonance even without an offset
  no_offset_holds,    // no real positive root: no offset can hold resonance at this time
  no_trim,            // no resonant trim at this time (see message)
  trim_out_of_range,  // validity: the resonant trim is beyond the bound (max_trim_rad, or the tables' range)
  near_singular,      // validity: the damping denominator p b + pdot is near zero
  discontinuity,      // validity: within discontinuity_guard_s of a jump in thrust or mass
};
const char* to_string(CgPointStatus s);
// offset_required or none_needed: the point can set a tolerance.
bool holds_offset(CgPointStatus s);
// A validity guard set the point aside.
bool guarded(CgPointStatus s);

struct RequiredOffset {
  CgPointStatus status = CgPointStatus::no_trim;
  double dcg_m = 0;            // valid for offset_required (> 0) and none_needed (0); NaN otherwise
  double cg_angle_rad = 0;     // worst c.g. orientation (absolute, from +y toward +z)
  double k1 = 0, k2 = 0;       // N and N/m (k2 = 0 in the seed_linear form)
  double torque_surplus = 0;   // sigma D_t, N m
  // The largest retarding torque any offset can give, K1^2 / (4 K2) (N m); +inf when K2 <= 0
  // (the retarding torque grows without bound).
  double max_retarding_nm = 0;
  double damping_ratio = 1;    // (p b + pdot) / (p b)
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
  double p_res = 0;       // signed rad/s, the resonant spin (nonlinear: at point B)
  std::string message;    // for no_trim
  std::uint32_t clamps = 0;
};

struct CgTimePoint {
  double time_s = 0;
  Side side = Side::two_sided;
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
  ok,                        // a tolerance was found
  no_resonance,              // the spin never reaches p_res
  no_offset_holds_anywhere,  // at no valid time in the window can an offset hold resonance
  cancelled,                 // CgToleranceOptions::cancel was set: no tolerance, the history so far is kept
};
const char* to_string(CgStatus s);

// What one orientation's minimum rests on, over the history (docs/physics.md §4).
struct CgSupport {
  std::size_t samples = 0;     // history points
  std::size_t holding = 0;     // valid points that hold an offset (offset_required, none_needed)
  double fraction = 0;         // holding / samples
  std::vector<std::size_t> status_counts;  // per CgPointStatus, indexed by its value
  double min_dcg_m = 0;        // NaN when no point holds an offset
  double min_time_s = 0;
  Side min_side = Side::two_sided;
  // The run: the contiguous valid points around the minimum that hold an offset (what the
  // tolerance rests on), not crossing from one side of a jump to the other.
  std::size_t run_samples = 0;
  double run_start_s = 0, run_end_s = 0;
  bool run_one_sided = false;  // the run holds a point evaluated on one side of a jump, or ends at
                               // a point set aside as a discontinuity
  CgPointStatus bounded_before = CgPointStatus::no_trim, bounded_after = CgPointStatus::no_trim;
  bool open_before = true, open_after = true;  // the run reaches the window's edge
  // The span: the part of the run where dcg_req stays within 10% of the minimum.
  std::size_t span_samples = 0;
  double span_start_s = 0, span_end_s = 0;
};

// The refinement of the grid around the minimizing time.
struct CgRefinement {
  int passes = 0;
  bool converged = false;      // the last pass changed the tolerance by less than refine_change
  double last_change = 0;      // relative
  double grid_tolerance_m = 0; // the minimum on the history's grid, before refinement
  std::vector<CgTimePoint> points;  // every point evaluated, in order
};

// The lock-in margin when no valid time holds an offset: at the closest approach, the largest
// retarding torque any offset can give against the surplus (ratio < 1: none holds).
struct CgLockInMargin {
  bool found = false;          // some valid point had a finite K1^2/(4 K2) and D_t > 0
  double time_s = 0;
  Side side = Side::two_sided;
  std::size_t gamma_index = 0;
  double ratio = 0;            // max_retarding / D_t, the largest over valid points
  double max_retarding_nm = 0, torque_surplus_nm = 0;
};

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
  Side tolerance_side = Side::two_sided;
  std::size_t tolerance_gamma_index = 0;
  double tolerance_cg_angle_rad = 0;
  CgPointStatus tolerance_point_status = CgPointStatus::offset_required;
  bool fragile = false;           // fragile_tolerance
  std::string fragile_reason;
  std::vector<double> jumps_s;    // the jumps in thrust or mass inside the window
  std::vector<CgTimePoint> history;
  std::vector<CgSupport> support;  // per family member
  CgRefinement refinement;
  CgLockInMargin margin;           // for no_offset_holds_anywhere
  std::vector<CgIntersection> intersections;
  std::vector<CgLockStability> stability;  // per family member, at its minimum (check_lock)
  std::uint32_t clamps = 0;
};

// Throws std::invalid_argument on a window outside the trajectory or an empty/invalid grid.
CgToleranceResult cg_tolerance(const Case& c, AeroModel model, const CgToleranceOptions& options);

// One time point of the history, for benchmarks and tests: `loads` per family member
// (asymmetries rotated, without the c.g. offset).
// Thread safety: immutable after construction; at() and the accessors are const and touch no
// mutable state (FlightModel and LoadModel state the same), so one CgHistory may be shared by
// threads that evaluate different times.
class CgHistory {
 public:
  CgHistory(const Case& c, AeroModel model, const CgToleranceOptions& options);
  // `previous`: the point computed just before, whose alpha_R start the seed's search
  // (nonlinear); nullptr for none. With `before` (the point before that) as well, the
  // start is their linear extrapolation to t, which is closer. `side`: at a jump, the
  // one-sided evaluation (the condition and pdot_res from that side only).
  CgTimePoint at(double t, const CgTimePoint* previous = nullptr, const CgTimePoint* before = nullptr,
                 Side side = Side::two_sided) const;
  const FlightModel& flight() const { return flight_; }
  // The distance from a jump within which a two-sided point is a discontinuity.
  double discontinuity_guard_s() const;
  const CgToleranceOptions& options() const { return options_; }
  bool has_induced_roll() const { return has_c_li_; }

 private:
  FlightModel flight_;
  std::vector<LoadModel> members_;
  std::vector<double> gammas_;
  std::vector<double> theta_m_;
  CgToleranceOptions options_;
  double cant_ = 0;
  int fins_ = 0;
  bool nonlinear_ = false, rotation_invariant_ = false, has_c_li_ = false;
  double trim_bound_rad_ = 0;  // trim_out_of_range above this
  double alpha_star(const FlightCondition& fc) const;
  double pdot_res(double t, double sigma, Side side) const;
  CgFamilyValue member_value(std::size_t j, const FlightCondition& fc, double sigma, double p_res, double pdot,
                             const CgTimePoint& pt, const CgTimePoint* previous, const CgTimePoint* before) const;
  void apply_guards(RequiredOffset& o, double alpha_r, double t, Side side) const;
};

}  // namespace rollres::core
