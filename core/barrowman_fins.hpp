// Fin normal force and centre of pressure across Mach for a trapezoidal fin on a body
// (docs/physics.md §11, fins). One fin panel, its root on the body, which acts
// as a reflection plane: the panel and its image form a wing of span 2s and aspect ratio
// A = 2 s^2 / A_fin.
//
// - Subsonic, M <= 0.9: Barrowman's form of Diederich's method with Prandtl-Glauert
//   (Barrowman 1967; OpenRocket technical documentation eq. 3.40):
//     C_Na1 = 2 pi s^2 / A_ref / (1 + sqrt(1 + (beta s^2 / (A_fin cos G_c))^2)),
//   beta = sqrt(1 - M^2), G_c the mid-chord sweep; centre of pressure at the quarter of the
//   mean aerodynamic chord. At M = 1 this is slender-wing theory, pi A / 2 per fin area.
// - Supersonic, M >= M_s: linear (Ackeret) theory with tip effects. The flat plate carries
//   the base load dCp_0 = 4 alpha / beta (beta = sqrt(M^2 - 1)) times F(m), m = beta cot L_LE:
//   F = 1 for a supersonic leading edge (m >= 1), F = pi m / (2 E(sqrt(1 - m^2))) for a
//   subsonic one (E the complete elliptic integral of the second kind). Both are exact for
//   a delta wing. Inside the Mach cone from each streamwise tip's leading edge (the fin's
//   and its image's) the load falls to dCp_0 (2/pi) asin(sqrt(t)), t = beta eta / xi the
//   conical coordinate (eta from the tip, xi aft of its leading edge): Evvard's tip
//   solution, which loses half the load of the tip triangle. Chordwise integrals are in
//   closed form, the span by Gauss-Legendre between the kinks. For a rectangular wing this
//   is exactly C_La = 4/beta (1 - 1/(2 beta A)) and x_cp/c = (beta A - 0.67)/(2 beta A - 1)
//   (valid for beta A >= 1), and the centre of pressure moves aft with Mach.
//   The superposition of the two tip solutions holds while the image tip's Mach cone does
//   not reach the fin's own tip: beta >= c_t / (2 s). So M_s = max(1.2, sqrt(1 + (c_t/2s)^2)).
// - 0.9 < M < M_s: a linear blend in Mach of C_Na1 and of x_cp between the two theories,
//   flagged transonic_blend: neither holds there.
#pragma once

namespace rollres::core {

struct TrapezoidalFins {
  int count = 4;
  double root_chord_m = 0;
  double tip_chord_m = 0;
  double span_m = 0;          // s, one fin, root to tip
  double sweep_m = 0;         // x_t: root leading edge to tip leading edge, along the axis
  double root_le_x_m = 0;     // root leading edge station from the nose tip
  double body_diameter_m = 0; // body at the fins; 0: the reference diameter
  // For the drag only (core/barrowman_drag.hpp): the panel's thickness and its section.
  double thickness_m = 0;
  enum class Section { square, rounded, airfoil };
  Section section = Section::rounded;
};

enum class FinRegime { subsonic, transonic_blend, supersonic };
const char* to_string(FinRegime r);

inline constexpr double kSubsonicLimitMach = 0.9;
inline constexpr double kSupersonicMinMach = 1.2;

struct FinLift {
  FinRegime regime = FinRegime::subsonic;
  double c_n_alpha1 = 0;         // one fin normal to the crossflow, per rad, on A_ref
  double x_cp_from_root_le_m = 0;
  double cp_fraction_of_mac = 0; // (x_cp - x_MAC,LE) / MAC
};

// The planform's mean aerodynamic chord and the station of its leading edge from the root LE.
struct MeanChord {
  double length_m = 0;
  double le_x_m = 0;
  double y_m = 0;  // spanwise station from the root
};
MeanChord mean_aerodynamic_chord(const TrapezoidalFins& f);

// The Mach number from which the supersonic theory is used for this planform (M_s above).
double supersonic_from_mach(const TrapezoidalFins& f);

// Fin lift and centre of pressure at a Mach number (> = 0).
FinLift fin_lift(const TrapezoidalFins& f, double reference_area_m2, double mach);

// The theories themselves, per fin area (lift slope of the panel and its image, per rad)
// with the centre of pressure from the root leading edge.
struct PanelLoad {
  double lift_slope = 0;
  double x_cp_m = 0;
};
PanelLoad subsonic_panel(const TrapezoidalFins& f, double mach);    // mach < 1
PanelLoad supersonic_panel(const TrapezoidalFins& f, double mach);  // mach > 1

}  // namespace rollres::core
