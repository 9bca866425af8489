// The case model shared by every analysis: vehicle, asymmetries, trajectory.
// Plain structs in SI units and radians (docs/physics.md §0). Each part has a
// validate() that lists every broken rule; the paths it reports are JSON Pointers into
// the wire form of the case (api/ names fields the same, with angles in degrees).
//
// Thread safety: plain values. A const Case may be read from several threads at once;
// the validate() functions are reentrant.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/rule.hpp"
#include "core/table.hpp"

namespace rollres::core {


// Mass properties against time (loaded to burnt out, all stages of the flight).
struct MassProperties {
  std::vector<double> time_s;
  std::vector<double> mass_kg;
  std::vector<double> pitch_inertia_kg_m2;  // I, about the c.g. (pitch = yaw)
  std::vector<double> roll_inertia_kg_m2;   // Ix
  std::vector<double> x_cg_m;               // c.g. station from the nose, positive aft
};

// Thrust and mass flow against time; empty means unpowered.
struct Propulsion {
  std::vector<double> time_s;
  std::vector<double> thrust_n;
  std::vector<double> mass_flow_kg_s;  // propellant mass flow (positive), for jet damping
  double nozzle_x_m = 0.0;             // nozzle throat station from the nose
};

// Aerodynamic tables. The linear derivatives are tables against Mach; the optional
// nonlinear and induced tables are 2-D in (angle, Mach), angle in radians.
struct LinearAero {
  std::vector<double> mach;
  std::vector<double> c_n_alpha;   // C_Na per rad (> 0)
  std::vector<double> x_cp_m;      // centre of pressure from the nose
  std::vector<double> c_a;         // axial force coefficient, positive aft
  std::vector<double> c_mq;        // pitch damping per (q d / V), negative is damped
  std::vector<double> c_lp;        // roll damping per (p d / 2V), negative is damped
  std::vector<double> c_l_delta;   // roll moment per rad of fin cant
  std::vector<double> c_npa;       // Magnus moment per (p d / V) per rad
};

// A 2-D coefficient table c(angle_rad, mach); empty when absent.
struct CoefficientTable {
  std::vector<double> angle_rad;
  std::vector<double> mach;
  std::vector<double> values;  // row-major by angle: values[i_angle * n_mach + i_mach]
  bool present() const { return !angle_rad.empty(); }
};

// Nonlinear principal terms per body plane (odd in the angle; tables start at 0) and the
// induced terms of docs/physics.md §2, in the total angle of attack alpha_T.
struct NonlinearAero {
  CoefficientTable c_n;   // C_N(alpha, M): replaces c_n_alpha * alpha when present
  CoefficientTable c_m;   // C_m(alpha, M) about moment_reference_x_m, nose-up positive
  double moment_reference_x_m = 0.0;
  CoefficientTable c_xi;  // induced axial,       * sin(N phi_a / 2)
  CoefficientTable c_ni;  // induced normal,      * sin(N phi_a / 2), in the crossflow plane
  CoefficientTable c_yi;  // induced side force,  * sin(N phi_a), normal to the crossflow plane
  CoefficientTable c_mi;  // induced pitch,       * sin(N phi_a / 2), in the crossflow plane
  CoefficientTable c_nyi; // induced yaw (C_nI),  * sin(N phi_a), out of the crossflow plane
  CoefficientTable c_li;  // induced roll (C_lI), * sin(N phi_a)
  bool any_present() const {
    return c_n.present() || c_m.present() || c_xi.present() || c_ni.present() || c_yi.present() ||
           c_mi.present() || c_nyi.present() || c_li.present();
  }
};

struct Fins {
  int count = 4;            // N
  double cant_rad = 0.0;    // delta, all fins alike
  double fin1_roll_rad = 0.0;  // roll angle of fin 1 from +y toward +z
};

struct Vehicle {
  std::string name;
  double reference_diameter_m = 0.0;
  std::optional<double> reference_area_m2;  // default pi d^2 / 4
  Fins fins;
  MassProperties mass;
  Propulsion propulsion;
  LinearAero aero;
  NonlinearAero nonlinear;

  double reference_area() const;
};

// The asymmetries of docs/physics.md §1, fixed in the body. Orientations are roll
// angles from +y toward +z. Fin cant is part of Fins.
struct Asymmetries {
  double cg_offset_m = 0.0;                 // dcg
  double cg_offset_angle_rad = 0.0;         // Gamma
  double c_m0 = 0.0;                        // aerodynamic trim moment coefficient
  double c_m0_angle_rad = 0.0;              // theta_m, direction of the static trim
  double thrust_misalignment_rad = 0.0;     // eps
  double thrust_misalignment_angle_rad = 0.0;  // theta_e
  double nozzle_offset_m = 0.0;             // a_n
  double nozzle_offset_angle_rad = 0.0;     // theta_n
};

// Flight path against time: altitude and velocity (qbar and Mach from US76), or qbar,
// Mach and velocity given directly.
struct Trajectory {
  std::vector<double> time_s;
  std::vector<double> altitude_m;   // form A
  std::vector<double> velocity_m_s; // both forms
  std::vector<double> qbar_pa;      // form B
  std::vector<double> mach;         // form B
  bool has_altitude() const { return !altitude_m.empty(); }
};

struct Case {
  Vehicle vehicle;
  Asymmetries asymmetries;
  Trajectory trajectory;
};

// Validation: every rule broken, with pointers rooted at `prefix` (e.g. "/vehicle").
Issues validate(const Vehicle& v, const std::string& prefix = "/vehicle");
Issues validate(const Asymmetries& a, const std::string& prefix = "/asymmetries");
Issues validate(const Trajectory& t, const std::string& prefix = "/trajectory");
Issues validate(const Case& c);

}  // namespace rollres::core
