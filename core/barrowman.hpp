// Aerodynamic derivatives estimated from geometry (docs/physics.md §11):
// the Barrowman method for the body's normal force and centre of pressure, a subsonic /
// transonic / supersonic fin lift and fin centre of pressure with tip effects
// (core/barrowman_fins.hpp), strip theory for fin cant and roll damping under two roll
// models, a quasi-steady component sum for pitch damping, and nonlinear C_N / C_m tables
// with body lift.
//
// Sources and validity (also returned in AeroEstimate notes, aero_estimate_notes()):
// - Nose, transitions, fin-body interference: J. S. Barrowman, "The Practical Calculation
//   of the Aerodynamic Characteristics of Slender Finned Vehicles", M.S. thesis, Catholic
//   University of America, 1967, and J. S. and J. A. Barrowman, NARAM-8, 1966. Slender-body
//   theory for a body of revolution: C_Na = 2 (A_aft - A_fore) / A_ref, acting at
//   x_cp = x + (L A_aft - V) / (A_aft - A_fore), V the component's volume (a cone gives
//   2/3 L; a tangent ogive of fineness 5, 0.466 L as Barrowman tabulates). Mach independent.
//   Fin-body interference (EstimateOptions::interference), tau = R / (s + R):
//   barrowman (default): K_T(B) = 1 + tau on the fins alone, no carry-over (Barrowman 1967,
//     and OpenRocket: the spec's worked example and the OpenRocket comparisons hold with it);
//   slender_body: the fins in the presence of the body K_W(B) and the lift they carry over
//     onto the body K_B(W) of slender-body theory (W. C. Pitts, J. N. Nielsen and
//     G. E. Kaattari, NACA Report 1307, 1957), summed as (1 + tau)^2, the carry-over acting
//     at the fins' centre of pressure: the component build-up of missile aerodynamics. An
//     option, not the default: docs/physics.md §11 gives what it does on the Aerobee 150.
// - Fins: core/barrowman_fins.hpp (subsonic Barrowman/Diederich with Prandtl-Glauert;
//   supersonic linear theory with the tip Mach-cone loss; a transonic blend between).
// - Roll (docs/physics.md §11, roll models): strip theory along the fin span. Per strip at
//   radius r with chord c(r) and section lift slope a: C_ld = N K_f a_f int c r dr / (A d),
//   C_lp = -2 N a_d int c r^2 dr / (A d^2).
//   strip_theory: a_f = a_d = C_Na1 A / A_fin (the fin's own 3-D slope) and K_f = 1, so
//     p_ss = -2 V C_ld delta / (d C_lp) = V delta int c r dr / int c r^2 dr, independent of
//     the lift slope (the classical result).
//   openrocket_like: a_f = C_Na1 A / A_fin with K_f = K_T(B) (forcing), and a_d the 2-D
//     section slope (2 pi / sqrt(1 - M^2) subsonic, 4 / sqrt(M^2 - 1) supersonic) for the
//     damping, as OpenRocket (technical documentation sec. 3.3) and a 6-DOF peer do.
// - Pitch damping C_mq (per q d / V): quasi-steady, each component's normal force at the
//   local incidence q (x_cg - x_cp,i) / V: C_mq = -sum_i C_Na,i ((x_cp,i - x_cg)/d)^2.
// - Body lift (nonlinear tables): C_N,body = K A_plan / A_ref sin^2 alpha acting at the
//   planform centroid, K = 1.1 (Galejs; OpenRocket technical documentation sec. 3.2.1);
//   the potential terms go as C_Na sin alpha (bodies) and C_Na alpha (fins).
#pragma once

#include <string>
#include <vector>

#include "core/barrowman_fins.hpp"
#include "core/case.hpp"

namespace rollres::core {

struct NoseCone {
  // ogive: tangent ogive. power: r = R u^k; parabolic: r = R (2u - k u^2)/(2 - k);
  // haack: Sears-Haack series with C = k (0: von Karman); u = x / L.
  enum class Shape { cone, ogive, ellipsoid, power, parabolic, haack };
  Shape shape = Shape::ogive;
  double length_m = 0;
  double base_diameter_m = 0;  // 0: the reference diameter
  double shape_parameter = 0;  // k of power (0 < k <= 1), parabolic (0..1), haack (0..1/3)
};

// The nose's radius at x from its tip (0 <= x <= length_m) for the base radius given.
double nose_radius(const NoseCone& n, double base_radius_m, double x_m);

struct ConicalTransition {  // shoulder (d_aft > d_fore) or boattail (d_aft < d_fore)
  double x_m = 0;           // station of its fore end from the nose tip
  double length_m = 0;
  double fore_diameter_m = 0;
  double aft_diameter_m = 0;
};

// A launch lug or rail button beside the body, for the drag only (core/barrowman_drag.hpp).
struct LaunchGuide {
  double outer_radius_m = 0;
  double inner_radius_m = 0;  // 0: solid (a rail button, as the lug of its frontal area)
  double length_m = 0;
  int count = 1;
};

struct AeroGeometry {
  double reference_diameter_m = 0;
  double length_m = 0;  // body length, nose tip to base; 0: not given (no body lift, no drag)
  double roughness_m = 60e-6;  // surface roughness height, for the skin friction (core/barrowman_drag.hpp)
  NoseCone nose;
  std::vector<ConicalTransition> transitions;
  std::vector<TrapezoidalFins> fin_sets;  // usually one
  std::vector<LaunchGuide> launch_guides;
};

// Issues with pointers into the wire form rooted at prefix ("/geometry").
Issues validate(const AeroGeometry& g, const std::string& prefix);

enum class RollModel { strip_theory, openrocket_like };
const char* to_string(RollModel m);

enum class Interference { slender_body, barrowman };
const char* to_string(Interference i);
// The factor on the fins-alone normal force (header comment), tau = R / (s + R).
double fin_body_interference(double tau, Interference model);

struct EstimateOptions {
  RollModel roll_model = RollModel::strip_theory;  // docs/physics.md §11: chosen by evidence
  Interference interference = Interference::barrowman;     // docs/physics.md §11
  double x_cg_m = -1.0;                            // < 0: no C_mq
};

struct ComponentEstimate {
  enum class Kind { body, fins };
  std::string name;     // "nose", "transition 1", "fins 1"
  Kind kind = Kind::body;
  double c_n_alpha = 0; // per rad, on the reference area
  double x_cp_m = 0;
  double cp_fraction_of_mac = 0;  // fins: (x_cp - x_MAC,LE) / MAC; 0 for bodies
};

struct AeroEstimate {
  using Regime = FinRegime;
  double mach = 0;
  Regime regime = Regime::subsonic;
  double c_n_alpha = 0;    // per rad
  double x_cp_m = 0;
  double c_l_delta = 0;    // per rad of fin cant (positive: positive cant gives positive roll)
  double c_lp = 0;         // per (p d / 2V), negative
  double c_mq = 0;         // per (q d / V), negative; NaN without a c.g.
  std::vector<ComponentEstimate> components;
};

// The estimate at one Mach number. Throws std::invalid_argument on invalid geometry.
AeroEstimate estimate_aero(const AeroGeometry& g, double mach, const EstimateOptions& options);
AeroEstimate estimate_aero(const AeroGeometry& g, double mach, double x_cg_m = -1.0);

// The Mach number from which every fin set is in its supersonic regime (1.2 without fins).
double supersonic_from_mach(const AeroGeometry& g);

// The body's side-view (planform) area and its centroid station; needs length_m > 0.
struct BodyPlanform {
  double area_m2 = 0;
  double centroid_x_m = 0;
};
BodyPlanform body_planform(const AeroGeometry& g);
inline constexpr double kBodyLiftK = 1.1;

// Normal force and centre of pressure at angle of attack alpha (0 <= alpha < pi/2) from
// the components of an estimate at that Mach, with body lift (header comment).
struct NormalForce {
  double c_n = 0;
  double x_cp_m = 0;
};
NormalForce normal_force(const AeroEstimate& e, const BodyPlanform& body, double reference_area_m2, double alpha_rad);

// C_N(alpha, M) and C_m(alpha, M) about the nose tip (moment_reference_x_m = 0), in the
// form of a case's vehicle.nonlinear. Angles in radians, from 0, strictly increasing.
// Of the options, the interference model matters (not the roll model or the c.g.).
NonlinearAero estimate_nonlinear(const AeroGeometry& g, const std::vector<double>& mach,
                                 const std::vector<double>& angle_rad, const EstimateOptions& options = {});
// The default angles of those tables: 0..30 deg.
std::vector<double> default_nonlinear_angles_rad();

// The seed's induced-roll shape (docs/physics.md §2 and §11), C_lI(alpha_T, M) sin(N phi_a), from
// its two vortex parameters, not from geometry: C_lI = 4 peak (a/a*)(1 - a/a*), zero at 0 and at
// alpha* (where the fin-vortex roll changes sign, the seed's alpha*), the peak at a*/2, negative
// beyond alpha*; no Mach dependence. Tabulated on angle_rad (from 0, increasing) with alpha*/2
// and alpha* added as knots, so that the table's linear interpolation keeps the zero and the peak.
struct InducedRollShape {
  double alpha_star_rad = 0;  // > 0
  double peak = 0;            // C_lI at alpha*/2, either sign
};
double induced_roll(const InducedRollShape& s, double alpha_rad);
CoefficientTable induced_roll_table(const InducedRollShape& s, const std::vector<double>& mach,
                                    const std::vector<double>& angle_rad);

// The sources and validity statements, one sentence each (for results).
std::vector<std::string> aero_estimate_notes();

}  // namespace rollres::core
