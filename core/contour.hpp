// Tolerance contours (docs/physics.md §5): the allowable c.g. offset against an
// asymmetry magnitude, per model variant, with the intercept at dcg = 0 and its change
// between variants. The per-point tolerance comes from the c.g.-tolerance analysis; this
// file only assembles and reads the curve.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rollres::core {

enum class SweepParameter { c_m0, thrust_misalignment };

struct ContourPoint {
  double magnitude = 0;              // C_m0, or eps (rad)
  std::optional<double> dcg_allow_m; // none: no offset can hold resonance / no resonance
  double time_s = 0;                 // the time that set the tolerance
  double gamma_rad = 0;              // the orientation that set it
  std::string status;                // the c.g.-tolerance status at this magnitude
};

struct Contour {
  std::string variant;  // rigid_linear, rigid_nonlinear, elastic
  std::vector<ContourPoint> points;  // increasing magnitude
};

// The magnitude where the allowable offset falls to zero, by linear interpolation between
// a point with dcg > 0 and the next with dcg <= 0; none when the curve does not reach zero
// inside the sweep. A magnitude without a value (no offset can hold resonance there, or no
// resonance) is not a zero: no steady lock-in exists at any offset, the allowable is unbounded.
std::optional<double> intercept(const Contour& c);

// 100 (x_variant - x_reference) / x_reference; none when either intercept is missing.
std::optional<double> percent_change(std::optional<double> variant, std::optional<double> reference);

// An evenly spaced grid of `count` magnitudes from `from` to `to` (count >= 2).
std::vector<double> magnitude_grid(double from, double to, int count);

}  // namespace rollres::core
