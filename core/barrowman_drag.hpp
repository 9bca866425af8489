// Zero-lift drag estimated from geometry: the axial force coefficient C_A at alpha = 0 of
// vehicle.aero.c_a (docs/physics.md §11, drag), summed by component as in Barrowman's thesis
// (1967) and the OpenRocket technical documentation (§3.4), on the reference area:
//
// - Skin friction, fully turbulent boundary layer, at the Reynolds number Re = V L / nu of
//   the body length (V = M a and nu from US76 at the given altitude):
//     C_f = 1.48e-2 (Re < 1e4),  1 / (1.50 ln Re - 5.6)^2,  or the roughness-limited
//     0.032 (R_s / L)^0.2 above Re_crit = 51 (R_s / L)^-1.039;
//   compressibility: subsonic C_f (1 - 0.1 M^2); supersonic turbulent C_f / (1 + 0.15 M^2)^0.58,
//   roughness-limited C_f / (1 + 0.18 M^2) but not below the turbulent value;
//     C_D,friction = C_f [(1 + 1/(2 f_B)) A_wet,body + (1 + 2 t / MAC) A_wet,fins] / A_ref,
//   f_B = L / d the fineness, A_wet,fins both sides of every fin.
// - Base drag 0.12 + 0.13 M^2 (M < 1), 0.25 / M (M > 1) on the base area (the body's aft
//   end). The motor's exhaust fills part of the base under thrust; the table is the coast
//   value (higher), since C_A is a function of Mach alone here.
// - Fins: the leading edge as a cylinder in cross-flow, rounded (and airfoil)
//   (1 - M^2)^-0.417 - 1 (M < 0.9), 1 - 1.785 (M - 0.9) (0.9..1), 1.214 - 0.502/M^2 + 0.1095/M^4
//   (M > 1); square: the stagnation pressure 0.85 q_stag / q; times cos^2 of the leading-edge
//   sweep. Trailing edge: the base drag (square), half of it (rounded), none (airfoil). On the
//   frontal area N t s.
// - Nose and shoulders: 0.8 sin^2 phi at the joint angle phi below M 0.8 (0 for a tangent
//   joint); from M 1.2 the cone's 2.1 sin^2 phi + 0.5 sin phi / sqrt(M^2 - 1) at the
//   nose's mean half-angle atan(R / L); a linear blend between. Boattails: the base drag of
//   their annulus, in full when l / (d_1 - d_2) < 1, none above 3, linear between.
// - Launch lugs and rail buttons (parasitic): max(1.3 - 0.3 l/d, 1) 0.85 q_stag / q on
//   pi r_o^2 - pi r_i^2 max(1 - l/d, 0); a rail button as the solid lug of its frontal area.
// Not included: other protrusions, interference drag, and the supersonic nose model is not tested against data (the
// result flags Mach numbers above 0.8).
#pragma once

#include "core/barrowman.hpp"

namespace rollres::core {

struct DragEstimate {
  double c_a = 0;  // the total, per the reference area
  double friction = 0, pressure = 0, base = 0;
  double reynolds = 0;
};

inline constexpr double kDragTestedMaxMach = 0.8;

// Needs g.length_m > 0 (throws std::invalid_argument otherwise, or on invalid geometry).
DragEstimate estimate_drag(const AeroGeometry& g, double mach, double altitude_m = 0.0);

}  // namespace rollres::core
