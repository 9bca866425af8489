// The one place for unit conversions (docs/physics.md §0).
// The core works in SI and radians; the API boundary speaks degrees and deg/s.
#pragma once

namespace rollres::units {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegPerRad = 180.0 / kPi;

constexpr double deg_to_rad(double deg) { return deg / kDegPerRad; }
constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }
// Rates: deg/s <-> rad/s.
constexpr double deg_s_to_rad_s(double deg_s) { return deg_s / kDegPerRad; }
constexpr double rad_s_to_deg_s(double rad_s) { return rad_s * kDegPerRad; }
// Rates in revolutions: rad/s -> Hz (rev/s).
constexpr double rad_s_to_hz(double rad_s) { return rad_s / (2.0 * kPi); }

// Used only to build example vehicles from published imperial figures and to report
// altitudes in feet for comparison with the seed.
inline constexpr double kMetrePerInch = 0.0254;
inline constexpr double kMetrePerFoot = 0.3048;
inline constexpr double kKgPerPound = 0.45359237;
inline constexpr double kNewtonPerPoundForce = 4.4482216152605;
constexpr double inch_to_m(double in) { return in * kMetrePerInch; }
constexpr double m_to_ft(double m) { return m / kMetrePerFoot; }

// Physical constants (docs/physics.md §8).
inline constexpr double kGasConstantAir = 287.0531;  // J/(kg K)
inline constexpr double kG0 = 9.80665;               // m/s^2
inline constexpr double kEarthRadius = 6356766.0;    // m, US76 effective radius
inline constexpr double kGammaAir = 1.4;

}  // namespace rollres::units
