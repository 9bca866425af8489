#include "core/atmosphere.hpp"

#include <array>
#include <cmath>

#include "core/units.hpp"

namespace rollres::core {
namespace {

struct Layer {
  double base_h_m;   // geopotential altitude of the layer base
  double base_t_k;   // molecular-scale temperature at the base
  double lapse_k_m;  // dT/dH
  double base_p_pa;  // filled in by integrating from sea level
};

constexpr double kGmr = units::kG0 / units::kGasConstantAir;  // g0 / R, K/m

// Pressure at geopotential altitude h within a layer (hydrostatic, ideal gas).
double layer_pressure(const Layer& l, double h) {
  const double dh = h - l.base_h_m;
  if (l.lapse_k_m == 0.0) return l.base_p_pa * std::exp(-kGmr * dh / l.base_t_k);
  const double t = l.base_t_k + l.lapse_k_m * dh;
  return l.base_p_pa * std::pow(l.base_t_k / t, kGmr / l.lapse_k_m);
}

// US76 table 4: layer bases and lapse rates; base pressures integrated once.
const std::array<Layer, 8>& layers() {
  static const std::array<Layer, 8> table = [] {
    std::array<Layer, 8> l{{{0.0, 288.15, -0.0065, 101325.0},
                            {11000.0, 0.0, 0.0, 0.0},
                            {20000.0, 0.0, 0.0010, 0.0},
                            {32000.0, 0.0, 0.0028, 0.0},
                            {47000.0, 0.0, 0.0, 0.0},
                            {51000.0, 0.0, -0.0028, 0.0},
                            {71000.0, 0.0, -0.0020, 0.0},
                            {84852.0, 0.0, 0.0, 0.0}}};  // top of the model (86 km geometric)
    for (std::size_t i = 1; i < l.size(); ++i) {
      const double dh = l[i].base_h_m - l[i - 1].base_h_m;
      l[i].base_t_k = l[i - 1].base_t_k + l[i - 1].lapse_k_m * dh;
      l[i].base_p_pa = layer_pressure(l[i - 1], l[i].base_h_m);
    }
    return l;
  }();
  return table;
}

}  // namespace

std::vector<double> us76_kink_altitudes_m() {
  std::vector<double> z;
  const auto& l = layers();
  for (std::size_t i = 1; i < l.size(); ++i)  // Z = r0 H / (r0 - H)
    z.push_back(units::kEarthRadius * l[i].base_h_m / (units::kEarthRadius - l[i].base_h_m));
  return z;
}

double geopotential_altitude_m(double z) { return units::kEarthRadius * z / (units::kEarthRadius + z); }

AtmosphereState us76(double z) {
  AtmosphereState s;
  s.below_us76 = z < -5000.0;
  const double h = geopotential_altitude_m(z);
  const auto& l = layers();
  std::size_t i = 0;
  while (i + 1 < l.size() && h >= l[i + 1].base_h_m) ++i;
  s.above_us76 = i == l.size() - 1;  // the isothermal continuation above 86 km
  const Layer& layer = l[i];
  s.temperature_k = layer.base_t_k + layer.lapse_k_m * (h - layer.base_h_m);
  s.pressure_pa = layer_pressure(layer, h);
  s.density_kg_m3 = s.pressure_pa / (units::kGasConstantAir * s.temperature_k);
  s.speed_of_sound_m_s = std::sqrt(units::kGammaAir * units::kGasConstantAir * s.temperature_k);
  return s;
}

}  // namespace rollres::core
