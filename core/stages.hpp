// Stages of a point-mass trajectory (docs/physics.md §8): thrust tables, propellant
// flow, and the mass properties of the stack, interpolated between loaded and burnt-out
// values per stage. Everything here is an explicit function of time (the propellant flow
// depends on time only), so the trajectory's state needs no mass component.
//
// The rule for the stack (documented in openapi.yaml, TrajectoryGenerate):
// - each stage is a component of the vehicle, with its own mass properties about its own
//   c.g. (station from the vehicle's nose tip); the last stage carries the payload;
// - while a stage burns, the fraction f of its propellant consumed goes from 0 to 1 and
//   its mass, I, Ix and x_cg go linearly in f from the loaded to the burnt-out values, so
//   they are continuous across the burn;
// - a stage is dropped at its separation time: the only jump in the stack's properties;
// - the stack is the sum of the attached stages by the parallel-axis theorem:
//   m = sum m_i, x_cg = sum m_i x_i / m, I = sum (I_i + m_i (x_i - x_cg)^2), Ix = sum Ix_i.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/case.hpp"

namespace rollres::core {

// Mass properties of one stage as a component (about its own c.g.).
struct StageMass {
  double mass_kg = 0;
  double pitch_inertia_kg_m2 = 0;  // about the component's own c.g.
  double roll_inertia_kg_m2 = 0;
  double x_cg_m = 0;               // from the vehicle's nose tip
};

struct Stage {
  std::string name;
  double ignition_s = 0;                // absolute time of ignition
  std::vector<double> thrust_time_s;    // time since ignition; starts at 0; burn time = last
  std::vector<double> thrust_n;         // thrust along the axis (>= 0); no back-pressure correction with altitude
  // Propellant flow. With neither given the flow follows the thrust and consumes exactly
  // loaded - burnt_out (mdot = m_p T / total impulse). With specific_impulse_s,
  // mdot = T / (g0 Isp); with mass_flow_kg_s the flow is constant over the burn. Either
  // one fixes the propellant mass, and burnt_out.mass_kg may then be NaN (derived); when
  // both are given they must agree to 2% and the flow is scaled to consume exactly
  // loaded - burnt_out.
  std::optional<double> specific_impulse_s;
  std::optional<double> mass_flow_kg_s;
  std::optional<double> separation_s;   // absolute time the stage is dropped; none: never
  StageMass loaded, burnt_out;
  double nozzle_x_m = 0;                // nozzle throat station from the nose
};

// Issues with pointers rooted at prefix ("/trajectory/generate/stages"); pointer names
// follow the wire form (stages/i/thrust/time_s, .../loaded/mass_kg, ...).
Issues validate(const std::vector<Stage>& stages, const std::string& prefix);

// The stack as a function of time. Construct from validated stages (throws otherwise).
// Thread safety: immutable after construction; at() and the accessors may be called from
// several threads at once.
class StageModel {
 public:
  explicit StageModel(std::vector<Stage> stages);

  struct Point {
    double thrust_n = 0;
    double mass_flow_kg_s = 0;
    double mass_kg = 0;
    double pitch_inertia_kg_m2 = 0;  // about the stack's c.g.
    double roll_inertia_kg_m2 = 0;
    double x_cg_m = 0;
  };
  // The stack at t. At a discontinuity (ignition, burnout, separation) `right` selects the
  // limit from after t, otherwise the limit from before.
  Point at(double t, bool right = true) const;

  // Times where thrust or mass properties jump or stop: ignitions, burnouts, separations,
  // sorted and unique.
  const std::vector<double>& discontinuities() const { return breaks_; }
  double burnout_s(std::size_t stage) const;
  const std::vector<Stage>& stages() const { return stages_; }
  // Nozzle station of the last stage that is never dropped (for the case's propulsion).
  double sustainer_nozzle_x_m() const;

 private:
  // Fraction of stage i's propellant consumed at t (0 before ignition, 1 after burnout).
  double fraction(std::size_t i, double t) const;
  double mass_flow(std::size_t i, double t, bool right) const;
  double thrust(std::size_t i, double t, bool right) const;

  std::vector<Stage> stages_;
  std::vector<std::vector<double>> cum_impulse_;  // per stage, at thrust_time_s
  std::vector<double> total_impulse_;
  std::vector<double> prop_;                      // propellant mass per stage
  std::vector<double> breaks_;
};

}  // namespace rollres::core
