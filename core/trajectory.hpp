// Point-mass trajectory generator (docs/physics.md §8): flight in the vertical plane
// over a spherical, non-rotating Earth, thrust along the velocity (zero-lift gravity
// turn), drag from the vehicle's C_A(M), gravity g0 (r0 / (r0 + h))^2 and the US76
// atmosphere, integrated with CVODE.
//
//   dV/dt     = (T - D sgn V) / m - g sin(gamma)          D = qbar A C_A(M)
//   dgamma/dt = -(g / V - V / (r0 + h)) cos(gamma)        (0 on the rail)
//   dh/dt     = V sin(gamma)
//   ds/dt     = V cos(gamma) r0 / (r0 + h)                (downrange along the surface)
//
// On the launch rail gamma is held at the launch elevation (and V cannot go negative)
// until the path length along the rail reaches the rail length. The integration is split
// at every ignition, burnout and separation (known times, where the right-hand side
// jumps: CVODE is restarted there), and root functions find rail exit, apogee
// (dh/dt = 0 downward) and impact (h back to the launch altitude).
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/cvode.hpp"
#include "core/stages.hpp"

namespace rollres::core {

struct TrajectorySpec {
  double launch_elevation_rad = 1.5707963267948966;  // from the horizontal, (0, pi/2]
  double rail_length_m = 10.0;                       // > 0
  double launch_altitude_m = 0.0;                    // geometric, above sea level
  std::vector<Stage> stages;
  enum class End { apogee, impact };
  End end = End::apogee;
  double max_time_s = 3000.0;
  double output_interval_s = 0.5;
  // Model switches, for tests against closed forms; the defaults are the physics.
  enum class Gravity { inverse_square, constant, none };
  Gravity gravity = Gravity::inverse_square;
  bool vacuum = false;       // no atmosphere (no drag; qbar and Mach reported as 0)
  bool flat_earth = false;   // drop the V / (r0 + h) curvature term and the s scaling
  // max_steps bounds the whole flight (every segment together).
  IntegratorOptions integrator = {IntegratorOptions::Method::adams, 1e-8, 1e-8, 0.0, 0.0, 200000, 0};
  // Set by another thread to stop the generation soon (checked every step): the result so
  // far is returned with status cancelled. Not owned; not part of the wire form.
  const std::atomic<bool>* cancel = nullptr;
};

// Issues with pointers rooted at prefix ("/trajectory/generate").
Issues validate(const TrajectorySpec& s, const std::string& prefix);

struct TrajectorySample {
  double time_s = 0;
  double altitude_m = 0;
  double downrange_m = 0;
  double velocity_m_s = 0;
  double flight_path_rad = 0;
  double mach = 0;
  double qbar_pa = 0;
  double drag_n = 0;
  double gravity_m_s2 = 0;
  StageModel::Point stack;  // thrust, mass flow, mass, I, Ix, x_cg
};

struct TrajectoryEvent {
  enum class Kind { ignition, burnout, separation, rail_exit, apogee, impact };
  Kind kind = Kind::apogee;
  std::string stage;  // stage name for ignition, burnout and separation
  TrajectorySample at;
};
const char* to_string(TrajectoryEvent::Kind k);

struct TrajectoryResult {
  enum class Status { completed, time_limit, no_liftoff, integrator_failed, cancelled };
  Status status = Status::completed;
  std::string message;
  std::vector<TrajectorySample> samples;  // every output_interval_s and at every event
  std::vector<TrajectoryEvent> events;    // in time order
  long steps = 0;
  bool mach_clamped = false;     // Mach left the C_A table (edge value held)
  bool above_us76 = false;       // flew above 86 km (isothermal continuation)
};
const char* to_string(TrajectoryResult::Status s);

// Generates the trajectory. The vehicle supplies the reference area and C_A(M) (its
// aero.mach and aero.c_a); its mass and propulsion are not used (the stages are).
// Throws std::invalid_argument on a spec that does not validate.
// Thread safety: reentrant; every call owns its integrator (its own SUNContext), so
// generations may run on several threads at once. spec.cancel may be set from any thread.
TrajectoryResult generate_trajectory(const TrajectorySpec& spec, const Vehicle& vehicle);

// The generated flight as the case's tables. The trajectory table (altitude form) runs
// from rail exit to the last sample (the motion about a vehicle at rest is not defined).
// The mass and propulsion tables run from 0 and represent every jump (ignition, burnout,
// separation) as two rows kJumpWidth_s apart, since a table's times strictly increase.
inline constexpr double kJumpWidth_s = 1e-6;
Trajectory case_trajectory(const TrajectoryResult& r);
MassProperties case_mass(const TrajectorySpec& spec, const TrajectoryResult& r);
Propulsion case_propulsion(const TrajectorySpec& spec, const TrajectoryResult& r);

}  // namespace rollres::core
