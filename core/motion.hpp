// The RPM dynamic option (docs/physics.md §2): the body-axis roll-pitch-yaw motion
// integrated about a predetermined trajectory.
//
// Drake style, three separate parts:
//   - MotionState: (xi, w_c, p, phi, theta_nr + i psi_nr) and its packing into 8 reals;
//   - MotionModel: the right-hand side, built on LoadModel::evaluate (the forces are never
//     re-derived here);
//   - simulate_motion: drives an OdeIntegrator (core/ode_integrator.hpp: CVODE Adams or
//     BDF, ARKODE ERK) one internal step at a time, segment by segment between the time
//     tables' points, samples its dense output, refines the events (peak alpha_T, resonance
//     crossings, the alpha_T limit) and runs the lock-in diagnostics (core/lock_in.hpp).
//     The tolerances follow from MotionOptions::accuracy (core/motion_tolerances.hpp).
#pragma once

#include <atomic>
#include <complex>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/ode_integrator.hpp"
#include "core/flight_condition.hpp"
#include "core/loads.hpp"
#include "core/lock_in.hpp"
#include "core/units.hpp"

namespace rollres::core {

// The integrated state (docs/physics.md §2). Packed as
// y = (Re xi, Im xi, Re w_c, Im w_c, p, phi, theta_nr, psi_nr).
struct MotionState {
  static constexpr int kSize = 8;
  cplx xi;        // beta + i alpha (rad)
  cplx w_c;       // -r + i q (rad/s)
  double p = 0;   // roll rate (rad/s)
  double phi = 0; // roll angle (rad)
  cplx attitude_nr;  // theta_nr + i psi_nr: non-rolling (inertial) attitude, small angles (rad)

  void pack(double* y) const;
  static MotionState unpack(const double* y);
};

// The right-hand side of docs/physics.md §2:
//   d xi/dt  = w_c - i p xi + F_lat/(m V) - (X/(m V)) xi
//   d w_c/dt = i M_c/I - i (1 - k) p w_c
//   dp/dt    = L / Ix            (0 with hold_spin)
//   dphi/dt  = p
//   d(theta_nr + i psi_nr)/dt = (q + i r) e^{i phi},  q + i r = -i w_c
//
// Thread safety: not thread-safe, although its methods are const. derivatives(), condition()
// and loads() update mutable per-run caches (the clamp bits, the last flight condition and
// the flight tables' cursor) without
// synchronization: one MotionModel belongs to one integration on one thread. The
// FlightModel and LoadModel it refers to may be shared by models on other threads.
class MotionModel {
 public:
  // Keeps references: flight and loads must outlive the model.
  MotionModel(const FlightModel& flight, const LoadModel& loads, bool hold_spin);

  void derivatives(double t, const double* y, double* ydot) const;
  // The same, given roll_turn = e^{i phi} of y (a caller that has it saves its sine and cosine).
  void derivatives(double t, const double* y, double* ydot, cplx roll_turn) const;
  // The flight condition and loads at (t, y), for sampling.
  FlightCondition condition(double t) const { return flight_.at(t, Limit::after, &cursor_); }
  Loads loads(const FlightCondition& fc, const MotionState& s) const;

  // Table clamps met by any evaluation so far (ClampBit).
  std::uint32_t clamps() const { return clamps_; }
  bool hold_spin() const { return hold_spin_; }

  // The flight condition of the last derivatives evaluation, when it was at time t (else
  // nullptr). CVODE's Adams corrector ends a step with an evaluation at the new time, so
  // the driver reuses it at the step's end.
  const FlightCondition* last_condition(double t) const { return t == last_.time_s ? &last_ : nullptr; }

 private:
  const FlightModel& flight_;
  const LoadModel& loads_;
  bool hold_spin_;
  mutable std::uint32_t clamps_ = 0;
  mutable FlightCondition last_{std::numeric_limits<double>::quiet_NaN()};
  mutable FlightModel::Cursor cursor_;
};

enum class StartMode {
  given,            // the initial state below
  steady_resonant,  // p = sign(p_ss) p_res(t0); xi = linear_steady_trim at that p; w_c = (i p + a) xi - f
};

struct InitialState {
  StartMode start = StartMode::given;
  double alpha_rad = 0.0;   // initial angle of attack
  double beta_rad = 0.0;    // initial sideslip
  double q_rad_s = 0.0;     // pitch rate
  double r_rad_s = 0.0;     // yaw rate
  double p_rad_s = 0.0;     // roll rate (ignored by steady_resonant)
  double phi_rad = 0.0;     // roll angle
};

inline constexpr double kDefaultAlphaTLimitDeg = 30.0;
inline constexpr double kDefaultAccuracy = 1e-6;

// The integrator of a motion run: IntegratorOptions' method and limits, with tolerances
// that follow from MotionOptions::accuracy unless given here (core/motion_tolerances.hpp).
struct MotionIntegratorOptions {
  // The default: the fastest method that meets the default accuracy on every case of
  // bench/bench_motion_precision (README, "Motion: accuracy and integrators").
  IntegratorOptions::Method method = IntegratorOptions::Method::erk;
  IntegratorOptions::ErkTable erk_table = IntegratorOptions::ErkTable::dormand_prince_5;
  std::optional<double> rtol;  // given: used as is; else derived from the accuracy
  std::optional<double> atol;  // given: every component; else per component from the accuracy
  double min_step_s = 0.0;     // 0: no minimum
  double max_step_s = 0.0;     // 0: no maximum
  long max_steps = 5'000'000;  // over the whole run
  int max_order = 0;           // CVODE only; 0: its default
  bool short_vector_kernels = true;  // core/nvector_kernels.hpp (false: the library's, for benchmarks)
  // Each segment integrated in the coordinates that move slower, body or non-rolling axes
  // (docs/physics.md §2, "Integration"), when the loads are smooth in the angles; false: the
  // body axes throughout (the tests' second path to the same motion, and benchmarks).
  bool nonrolling_segments = true;
};

// The tolerances a run used, and where they came from (provenance).
struct MotionTolerances {
  double accuracy = kDefaultAccuracy;  // target error of alpha_T(t), relative to alpha_t_scale_rad
  double alpha_t_scale_rad = 0;        // known before the run (motion_tolerances.hpp)
  const char* alpha_t_scale_from = "start";  // "start" (trim, initial motion or floor) | "quasi_steady_peak"
  double rate_scale_rad_s = 0;         // the pitch frequency that scales w_c's tolerance
  double rtol = 0;
  double atol[MotionState::kSize] = {};  // per component, in MotionState's packing order
  bool rtol_given = false, atol_given = false;
};

struct MotionOptions {
  std::optional<double> t_start_s;     // default: the trajectory's first time
  std::optional<double> t_end_s;       // default: the trajectory's last time
  double output_interval_s = 0.1;      // sampling interval of the time histories
  InitialState initial;
  bool hold_spin = false;              // dp/dt = 0 (the spec 9.1 steady-trim check)
  double alpha_t_limit_rad = units::deg_to_rad(kDefaultAlphaTLimitDeg);  // a root function stops the run; > 0
  // Target error of alpha_T(t) relative to its scale (the closed-form trim at the start, or
  // the initial motion; core/motion_tolerances.hpp), from which rtol and atol follow.
  double accuracy = kDefaultAccuracy;
  MotionIntegratorOptions integrator;
  double lock_in_duration_s = 10.0;    // locked_in after this long within the band
  double lock_in_band = 0.05;          // |p|/p_res within 1 +- band counts as "at resonance"
  bool seed_p_res = false;             // p_res = omega (seed) instead of omega/sqrt(1-k)
  // Set by another thread to stop the run soon (checked every step); the result so far is
  // returned with status cancelled. Not owned.
  const std::atomic<bool>* cancel = nullptr;
  // Limits (openapi.yaml states them).
  std::size_t max_output_rows = 200000;  // the output grid may not exceed this many rows
  double max_simulated_time_s = 3600.0;  // t_end - t_start
};

// Every broken rule of the options against the flight (its time span, and a resonant
// state at t_start for steady_resonant), with pointers rooted at `prefix` (the API's
// "/options"; names follow the wire form).
Issues validate(const MotionOptions& o, const FlightModel& flight, const std::string& prefix = "/options");

// One output row (SI, radians).
struct MotionSample {
  // Why a row is there besides the grid (a bit mask: one row can be several events).
  enum Event : unsigned { none = 0, peak_alpha_t = 1u, resonance_crossing = 2u, stop = 4u };
  double time_s = 0;
  MotionState state;
  double alpha_t = 0;      // |xi|
  double omega = 0;        // aerodynamic pitch frequency (rad/s)
  double p_res = 0;        // resonant spin (rad/s)
  double p_over_p_res = 0; // p / p_res (NaN when p_res = 0)
  RollMoments roll;        // roll moment by source (N m)
  unsigned events = none;  // Event bits
  bool on_grid = false;    // a row of the output_interval grid
  bool is(Event e) const { return (events & e) != 0; }
  double alpha() const { return state.xi.imag(); }
  double beta() const { return state.xi.real(); }
  double q() const { return state.w_c.imag(); }
  double r() const { return -state.w_c.real(); }
};
// The event names of a row, joined by '+' ("" for none): peak_alpha_t, resonance_crossing, stop.
std::string event_names(unsigned events);

enum class MotionStatus {
  completed,             // reached the end of the window
  alpha_limit_exceeded,  // alpha_T reached alpha_t_limit
  integrator_failed,     // the integrator could not continue (see message)
  cancelled,             // MotionOptions::cancel was set; the result is partial
};
const char* to_string(MotionStatus s);

struct MotionResult {
  MotionStatus status = MotionStatus::completed;
  std::string message;       // a sentence: why the run stopped
  double t_start_s = 0, t_stop_s = 0, t_end_s = 0;
  std::vector<MotionSample> samples;  // the grid, the events and the stop point, by time
  LockInSummary lock_in;
  double peak_alpha_t = 0, peak_alpha_t_time_s = 0;
  long steps = 0, rhs_evaluations = 0;
  std::uint32_t clamps = 0;  // ClampBit; describe_clamps() gives the warnings
  MotionTolerances tolerances;  // what the integrator used
  int segments = 1;             // integrated pieces: breakpoints of the time tables + 1
};

// Integrates the case. Throws std::invalid_argument when the options do not validate.
MotionResult simulate_motion(const Case& c, AeroModel model, const MotionOptions& options);

// The steady resonant start of StartMode::steady_resonant at the condition fc (linear trim):
// p = sigma p_res with sigma the sign of p_ss (the spin's direction, as /v1/resonance and
// /v1/cg-tolerance take it), and the trim at spin rate pdot (sigma dp_res/dt along the
// trajectory for a released spin, 0 with the spin held).
MotionState steady_resonant_state(const FlightCondition& fc, const Asymmetries& a, bool seed_p_res,
                                  double spin_sign = 1.0, double pdot = 0.0);

}  // namespace rollres::core
