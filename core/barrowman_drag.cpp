#include "core/barrowman_drag.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/atmosphere.hpp"
#include "core/units.hpp"

namespace rollres::core {
namespace {

constexpr double kSupersonicNoseMach = 1.2;

// Kinematic viscosity by Sutherland's law at the US76 state.
double kinematic_viscosity(const AtmosphereState& a) {
  const double t = a.temperature_k;
  const double mu = 1.458e-6 * t * std::sqrt(t) / (t + 110.4);
  return mu / a.density_kg_m3;
}

double skin_friction(double re, double roughness_ratio, double mach) {
  const double turbulent = re < 1e4 ? 1.48e-2 : 1.0 / std::pow(1.50 * std::log(re) - 5.6, 2);
  const double re_crit = 51.0 * std::pow(roughness_ratio, -1.039);
  const double rough = 0.032 * std::pow(roughness_ratio, 0.2);
  if (mach < 1.0) return (re > re_crit ? rough : turbulent) * (1.0 - 0.1 * mach * mach);
  const double turbulent_c = turbulent / std::pow(1.0 + 0.15 * mach * mach, 0.58);
  if (re <= re_crit) return turbulent_c;
  return std::max(rough / (1.0 + 0.18 * mach * mach), turbulent_c);
}

double base_drag(double mach) { return mach < 1.0 ? 0.12 + 0.13 * mach * mach : 0.25 / mach; }

double stagnation_drag(double mach) {
  const double m2 = mach * mach;
  const double q = mach <= 1.0 ? 1.0 + m2 / 4.0 + m2 * m2 / 40.0 : 1.84 - 0.76 / m2 + 0.166 / (m2 * m2) + 0.035 / (m2 * m2 * m2);
  return 0.85 * q;
}

double rounded_leading_edge(double mach) {
  if (mach < 0.9) return std::pow(1.0 - mach * mach, -0.417) - 1.0;
  if (mach < 1.0) return 1.0 - 1.785 * (mach - 0.9);
  return 1.214 - 0.502 / (mach * mach) + 0.1095 / std::pow(mach, 4);
}

// Pressure drag of a forebody with joint angle phi (subsonic) and mean half-angle phi_mean
// (supersonic), per its own frontal area.
double forebody_pressure(double phi_joint, double phi_mean, double mach) {
  auto subsonic = [&] { return 0.8 * std::pow(std::sin(phi_joint), 2); };
  auto cone = [&](double m) {
    const double s = std::sin(phi_mean);
    return 2.1 * s * s + 0.5 * s / std::sqrt(m * m - 1.0);
  };
  if (mach <= kDragTestedMaxMach) return subsonic();
  if (mach >= kSupersonicNoseMach) return cone(mach);
  const double w = (mach - kDragTestedMaxMach) / (kSupersonicNoseMach - kDragTestedMaxMach);
  return (1.0 - w) * subsonic() + w * cone(kSupersonicNoseMach);
}

// The body aft of the nose as frustums (cylinders where r0 == r1), nose base to length_m.
struct Frustum {
  double x0, x1, r0, r1;
};
std::vector<Frustum> afterbody(const AeroGeometry& g, double r_nose) {
  std::vector<ConicalTransition> ts = g.transitions;
  std::sort(ts.begin(), ts.end(), [](const auto& a, const auto& b) { return a.x_m < b.x_m; });
  std::vector<Frustum> out;
  double x = g.nose.length_m, r = r_nose;
  for (const auto& t : ts) {
    if (t.x_m > x) out.push_back({x, t.x_m, r, r});
    out.push_back({std::max(x, t.x_m), t.x_m + t.length_m, 0.5 * t.fore_diameter_m, 0.5 * t.aft_diameter_m});
    x = t.x_m + t.length_m;
    r = 0.5 * t.aft_diameter_m;
  }
  if (g.length_m > x) out.push_back({x, g.length_m, r, r});
  return out;
}

struct NoseShape {
  double wetted_m2 = 0, joint_angle = 0, mean_angle = 0;
};
NoseShape nose_shape(const NoseCone& n, double r) {
  constexpr int kPanels = 256;
  const double h = n.length_m / kPanels;
  NoseShape out;
  double prev = nose_radius(n, r, 0.0);
  for (int i = 1; i <= kPanels; ++i) {
    const double cur = nose_radius(n, r, i * h);
    out.wetted_m2 += units::kPi * (prev + cur) * std::hypot(h, cur - prev);
    prev = cur;
  }
  const double dx = n.length_m * 1e-4;
  out.joint_angle = std::atan(std::max(0.0, r - nose_radius(n, r, n.length_m - dx)) / dx);
  out.mean_angle = std::atan(r / n.length_m);
  return out;
}

struct FinDrag {
  double wetted_term = 0, pressure = 0;  // (1 + 2t/MAC) A_wet; C_D * frontal area
};
FinDrag fin_drag(const TrapezoidalFins& f, double mach) {
  FinDrag out;
  const double planform = 0.5 * (f.root_chord_m + f.tip_chord_m) * f.span_m;
  const MeanChord mac = mean_aerodynamic_chord(f);
  out.wetted_term = (1.0 + 2.0 * f.thickness_m / mac.length_m) * 2.0 * f.count * planform;
  if (!(f.thickness_m > 0)) return out;
  const double sweep = std::atan2(f.sweep_m, f.span_m);
  const double le_normal = f.section == TrapezoidalFins::Section::square ? stagnation_drag(mach) : rounded_leading_edge(mach);
  const double te = f.section == TrapezoidalFins::Section::square    ? base_drag(mach)
                    : f.section == TrapezoidalFins::Section::rounded ? 0.5 * base_drag(mach)
                                                                     : 0.0;
  out.pressure = (le_normal * std::pow(std::cos(sweep), 2) + te) * f.count * f.thickness_m * f.span_m;
  return out;
}

}  // namespace

DragEstimate estimate_drag(const AeroGeometry& g, double mach, double altitude_m) {
  if (auto issues = validate(g, ""); !issues.empty())
    throw std::invalid_argument("estimate_drag: " + issues.front().pointer + " " + issues.front().detail);
  if (!(g.length_m > 0)) throw std::invalid_argument("estimate_drag: the body's length_m is not given");
  if (!(mach >= 0 && std::isfinite(mach))) throw std::invalid_argument("estimate_drag: Mach must be >= 0");
  const double d = g.reference_diameter_m, area = units::kPi * d * d / 4.0;
  const double r_nose = 0.5 * (g.nose.base_diameter_m > 0 ? g.nose.base_diameter_m : d);
  const AtmosphereState air = us76(altitude_m);
  DragEstimate e;
  e.reynolds = mach * air.speed_of_sound_m_s * g.length_m / kinematic_viscosity(air);

  const NoseShape nose = nose_shape(g.nose, r_nose);
  double wet_body = nose.wetted_m2, r_max = r_nose;
  e.pressure = forebody_pressure(nose.joint_angle, nose.mean_angle, mach) * units::kPi * r_nose * r_nose / area;
  double r_end = r_nose;
  for (const Frustum& p : afterbody(g, r_nose)) {
    const double len = p.x1 - p.x0;
    wet_body += units::kPi * (p.r0 + p.r1) * std::hypot(len, p.r1 - p.r0);
    r_max = std::max({r_max, p.r0, p.r1});
    r_end = p.r1;
    const double annulus = units::kPi * std::fabs(p.r1 * p.r1 - p.r0 * p.r0) / area;
    if (p.r1 > p.r0) {  // shoulder: a forebody on its annulus
      const double phi = std::atan2(p.r1 - p.r0, len);
      e.pressure += forebody_pressure(phi, phi, mach) * annulus;
    } else if (p.r1 < p.r0) {  // boattail
      const double gamma = len / (2.0 * (p.r0 - p.r1));
      e.pressure += base_drag(mach) * std::clamp((3.0 - gamma) / 2.0, 0.0, 1.0) * annulus;
    }
  }
  double wet_fins = 0;
  for (const auto& f : g.fin_sets) {
    const FinDrag fd = fin_drag(f, mach);
    wet_fins += fd.wetted_term;
    e.pressure += fd.pressure / area;
  }
  for (const LaunchGuide& lg : g.launch_guides) {  // parasitic: a blunt cylinder, the bore open when short
    const double dia = 2.0 * lg.outer_radius_m;
    if (!(dia > 0)) continue;
    const double open = std::max(1.0 - lg.length_m / dia, 0.0);
    const double frontal = units::kPi * (lg.outer_radius_m * lg.outer_radius_m - lg.inner_radius_m * lg.inner_radius_m * open);
    e.pressure += std::max(1.3 - 0.3 * lg.length_m / dia, 1.0) * stagnation_drag(mach) * frontal * lg.count / area;
  }
  const double fineness = g.length_m / (2.0 * r_max);
  const double cf = skin_friction(e.reynolds, std::max(g.roughness_m, 1e-9) / g.length_m, mach);
  e.friction = cf * ((1.0 + 1.0 / (2.0 * fineness)) * wet_body + wet_fins) / area;
  e.base = base_drag(mach) * units::kPi * r_end * r_end / area;
  e.c_a = e.friction + e.pressure + e.base;
  return e;
}

}  // namespace rollres::core
