// The vehicle and trajectory interpolated at time t (docs/physics.md §0 and §2):
// every scalar the loads need, in SI, linear in time between table points.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/case.hpp"
#include "core/table.hpp"

namespace rollres::core {

// Which table lookups left their range (and were clamped) — one bit per table.
enum ClampBit : std::uint32_t {
  kClampTrajectory = 1u << 0,
  kClampMass = 1u << 1,
  kClampPropulsion = 1u << 2,
  kClampAeroMach = 1u << 3,
  kClampNonlinearAngle = 1u << 4,
  kClampNonlinearMach = 1u << 5,
  kClampAtmosphere = 1u << 6,  // altitude above 86 km: US76 continued isothermally
};
// One sentence per set bit, for result warnings.
std::vector<std::string> describe_clamps(std::uint32_t bits);

struct FlightCondition {
  double time_s = 0;
  // Trajectory and atmosphere.
  double velocity_m_s = 0;
  double qbar_pa = 0;
  double mach = 0;
  double altitude_m = 0;  // NaN when the trajectory was given as qbar and Mach
  // Mass properties.
  double mass_kg = 0;
  double pitch_inertia_kg_m2 = 0;  // I
  double roll_inertia_kg_m2 = 0;   // Ix
  double x_cg_m = 0;
  // Propulsion.
  double thrust_n = 0;
  double mass_flow_kg_s = 0;
  double nozzle_arm_m = 0;         // r_e = x_nozzle - x_cg, positive aft of the c.g.
  // Linear aerodynamics at this Mach.
  double c_n_alpha = 0, x_cp_m = 0, c_a = 0, c_mq = 0, c_lp = 0, c_l_delta = 0, c_npa = 0;
  // Geometry.
  double diameter_m = 0, area_m2 = 0;
  std::uint32_t clamps = 0;

  double k() const { return roll_inertia_kg_m2 / pitch_inertia_kg_m2; }
  // C_ma about the c.g.: -C_Na (x_cp - x_cg) / d.
  double c_m_alpha_cg() const { return -c_n_alpha * (x_cp_m - x_cg_m) / diameter_m; }
  // omega^2 = -qbar A d C_ma / I  (rad^2/s^2); negative when statically unstable.
  double omega_squared() const { return -qbar_pa * area_m2 * diameter_m * c_m_alpha_cg() / pitch_inertia_kg_m2; }
  double omega() const;  // sqrt(max(omega^2, 0))
  // p_res = omega / sqrt(1 - k) (exact), or omega (the seed's approximation).
  double p_res(bool seed_form = false) const;
  // Axial force on the axis, linear part: X = T - qbar A C_A.
  double axial_force_n() const { return thrust_n - qbar_pa * area_m2 * c_a; }
  // Steady roll rate of the symmetric vehicle: p_ss = -2 V C_ld delta / (d C_lp).
  double p_ss(double cant_rad) const;
  // r0^2 = r_e^2 - I/m (seed glossary), for jet damping -mdot r0^2 (q + i r).
  double jet_radius_squared() const { return nozzle_arm_m * nozzle_arm_m - pitch_inertia_kg_m2 / mass_kg; }
};

// Which side of a jump in thrust or mass properties to take at its time.
enum class Limit { after, before };

// Jumps in thrust or mass properties (burnout, staging, ignition): a segment of the mass or
// propulsion table no wider than kMaxJumpWidth_s (1 ms) and at most kJumpNarrowness times its
// neighbours (the generated tables write a jump as two rows 1e-6 s apart), or an end of the
// propulsion table with thrust or flow on that lies strictly inside the trajectory (the
// motor is off past its ends).
inline constexpr double kMaxJumpWidth_s = 1e-3;
inline constexpr double kJumpNarrowness = 0.01;

// Builds the interpolants once; at(t) is cheap and thread-safe.
class FlightModel {
 public:
  // Throws std::invalid_argument on a case that does not validate (call validate first).
  explicit FlightModel(const Case& c);

  // The table cells of a caller's last lookup, the hint of its next (Grid::locate with a
  // hint): a run's lookups move forward in small steps, so they seldom search. One per
  // caller (it is written by at); any value gives the same conditions.
  struct Cursor {
    std::size_t trajectory = 0, mass = 0, propulsion = 0, mach = 0;
  };

  // The condition at t. At a jump (and inside its narrow segment) `side` picks the limit:
  // `after` (the default) is the state after the event, as the trajectory reports it at
  // the event's time (at burnout, thrust 0); `before` the limit from before.
  FlightCondition at(double t, Limit side = Limit::after) const;
  // The same condition, the tables searched from *cursor's cells (updated).
  FlightCondition at(double t, Limit side, Cursor* cursor) const;
  // The same, written into *out (every field): a caller that keeps its last condition
  // (MotionModel, once per right-hand-side evaluation) neither builds nor copies one.
  void at(double t, Limit side, Cursor* cursor, FlightCondition* out) const;
  // The times of the jumps strictly inside (t_begin, t_end), sorted and unique (a jump
  // written as a narrow segment is at its first row).
  const std::vector<double>& jumps() const { return jump_times_; }
  // The time span where every time table is defined (the trajectory's, within which
  // mass and propulsion are clamped and reported).
  double t_begin() const { return t_begin_; }
  double t_end() const { return t_end_; }
  // Time points of the trajectory table, for analyses evaluated "at every point".
  const std::vector<double>& trajectory_times() const { return trajectory_.x(); }

 private:
  // One table per input table, its columns in this order (absent ones read 0):
  // trajectory (V, altitude, -) or (V, qbar, Mach); mass (m, I, Ix, x_cg); propulsion
  // (thrust, mass flow; empty without thrust); aero (C_Na, x_cp, C_A, C_mq, C_lp, C_ld, C_Npa).
  ColumnTable trajectory_, mass_, propulsion_, aero_;
  bool altitude_form_ = true;
  double nozzle_x_m_ = 0;
  double diameter_m_ = 0, area_m2_ = 0;
  double t_begin_ = 0, t_end_ = 0;
  // Jump segments [left, right] of the mass and propulsion tables (table abscissae).
  std::vector<std::pair<double, double>> mass_jumps_, propulsion_jumps_;
  bool off_before_front_ = false, off_after_back_ = false;  // the propulsion table's ends are jumps
  std::vector<double> jump_times_;
  void find_jumps();
};

}  // namespace rollres::core
