// US Standard Atmosphere 1976 by geometric altitude (docs/physics.md §8).
#pragma once

#include <vector>

namespace rollres::core {

struct AtmosphereState {
  double temperature_k = 0.0;   // molecular-scale temperature (US76 T_M; equal to the kinetic
                                // temperature to 2e-4 below 86 km)
  double pressure_pa = 0.0;
  double density_kg_m3 = 0.0;
  double speed_of_sound_m_s = 0.0;
  bool above_us76 = false;      // altitude above 86 km: isothermal continuation, see below
  bool below_us76 = false;      // altitude below -5 km: the first layer is continued
};

// The seven geopotential layers of US76 up to 86 km geometric (84.852 km geopotential),
// with base pressures integrated from sea level in closed form. Above 86 km the model is
// continued as an isothermal layer at the 86 km temperature with gravity falling as
// 1/r^2 (hydrostatic in geopotential altitude). This is not US76's upper atmosphere: its
// density is within 2% of US76 at 90 km and 10% at 100 km (tested), where qbar is about
// 1 Pa at 1 km/s, which is why it suffices for roll resonance.
AtmosphereState us76(double geometric_altitude_m);

// The geometric altitudes where the lapse rate changes: the bases of the layers above the
// first and the top of the model (86 km), ascending. Density, speed of sound and Mach have
// kinks there (core/motion_breakpoints.hpp stops the integrator at their crossings).
std::vector<double> us76_kink_altitudes_m();

// Geopotential altitude for a geometric altitude (r0 Z / (r0 + Z)).
double geopotential_altitude_m(double geometric_altitude_m);

}  // namespace rollres::core
