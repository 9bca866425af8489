#include "core/barrowman.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/format.hpp"
#include "core/units.hpp"

namespace rollres::core {

const char* to_string(AeroEstimate::Regime r) {
  switch (r) {
    case AeroEstimate::Regime::subsonic: return "subsonic";
    case AeroEstimate::Regime::transonic_blend: return "transonic_blend";
    case AeroEstimate::Regime::supersonic: return "supersonic";
  }
  return "?";
}

namespace {

std::string num(double v) { return format_number(v, 8); }

double or_reference(double d, double ref) { return d > 0 ? d : ref; }

// Single-fin normal-force slope per rad on the reference area, for a fin normal to the
// crossflow (so that N fins give N/2 times this; Barrowman 1967, OpenRocket 3.2.2).
double single_fin_c_n_alpha(const TrapezoidalFins& f, double area_ref, double d_ref, double mach) {
  const double a = f.root_chord_m, b = f.tip_chord_m, s = f.span_m;
  const double fin_area = 0.5 * (a + b) * s;
  auto subsonic = [&](double m) {
    const double beta = std::sqrt(1.0 - m * m);
    const double l_mid = std::hypot(s, f.sweep_m + 0.5 * b - 0.5 * a);  // mid-chord line length
    const double ratio = 2.0 * beta * l_mid / (a + b);
    return 8.0 * (s / d_ref) * (s / d_ref) / (1.0 + std::sqrt(1.0 + ratio * ratio));
  };
  auto supersonic = [&](double m) { return 4.0 / std::sqrt(m * m - 1.0) * fin_area / area_ref; };  // Ackeret
  if (mach <= kSubsonicLimitMach) return subsonic(mach);
  if (mach >= kSupersonicFromMach) return supersonic(mach);
  const double w = (mach - kSubsonicLimitMach) / (kSupersonicFromMach - kSubsonicLimitMach);
  return (1.0 - w) * subsonic(kSubsonicLimitMach) + w * supersonic(kSupersonicFromMach);
}

// Spanwise integrals of the chord, c(y) = c_r + (c_t - c_r) y / s at radius r = R + y:
// int c dr, int c r dr, int c r^2 dr. Simpson's rule is exact for these cubics.
struct SpanIntegrals {
  double c = 0, cr = 0, cr2 = 0;
};
SpanIntegrals span_integrals(const TrapezoidalFins& f, double body_radius) {
  SpanIntegrals out;
  const double s = f.span_m;
  const double ys[3] = {0.0, 0.5 * s, s};
  const double w[3] = {1.0, 4.0, 1.0};
  for (int i = 0; i < 3; ++i) {
    const double c = f.root_chord_m + (f.tip_chord_m - f.root_chord_m) * ys[i] / s;
    const double r = body_radius + ys[i];
    out.c += w[i] * c;
    out.cr += w[i] * c * r;
    out.cr2 += w[i] * c * r * r;
  }
  out.c *= s / 6.0;
  out.cr *= s / 6.0;
  out.cr2 *= s / 6.0;
  return out;
}

}  // namespace

Issues validate(const AeroGeometry& g, const std::string& pre) {
  Issues out;
  auto positive = [&](double v, const std::string& p) {
    if (!std::isfinite(v) || !(v > 0)) out.push_back({p, "must be > 0, is " + num(v)});
  };
  auto non_negative = [&](double v, const std::string& p) {
    if (!std::isfinite(v) || v < 0) out.push_back({p, "must be >= 0, is " + num(v)});
  };
  positive(g.reference_diameter_m, pre + "/reference_diameter_m");
  positive(g.nose.length_m, pre + "/nose/length_m");
  non_negative(g.nose.base_diameter_m, pre + "/nose/base_diameter_m");
  for (std::size_t i = 0; i < g.transitions.size(); ++i) {
    const auto& t = g.transitions[i];
    const std::string p = pre + "/transitions/" + std::to_string(i);
    non_negative(t.x_m, p + "/x_m");
    positive(t.length_m, p + "/length_m");
    non_negative(t.fore_diameter_m, p + "/fore_diameter_m");
    non_negative(t.aft_diameter_m, p + "/aft_diameter_m");
    if (t.fore_diameter_m == t.aft_diameter_m && std::isfinite(t.aft_diameter_m))
      out.push_back({p + "/aft_diameter_m", "equals fore_diameter_m: a transition changes the diameter"});
  }
  for (std::size_t i = 0; i < g.fin_sets.size(); ++i) {
    const auto& f = g.fin_sets[i];
    const std::string p = pre + "/fins/" + std::to_string(i);
    if (f.count < 1 || f.count > 16) out.push_back({p + "/count", "must be between 1 and 16"});
    positive(f.root_chord_m, p + "/root_chord_m");
    non_negative(f.tip_chord_m, p + "/tip_chord_m");
    positive(f.span_m, p + "/span_m");
    if (!std::isfinite(f.sweep_m)) out.push_back({p + "/sweep_m", "must be a finite number"});
    non_negative(f.root_le_x_m, p + "/root_le_x_m");
    non_negative(f.body_diameter_m, p + "/body_diameter_m");
  }
  return out;
}

AeroEstimate estimate_aero(const AeroGeometry& g, double mach, double x_cg_m) {
  if (auto issues = validate(g, ""); !issues.empty())
    throw std::invalid_argument("estimate_aero: " + issues.front().pointer + " " + issues.front().detail);
  if (!(mach >= 0 && std::isfinite(mach))) throw std::invalid_argument("estimate_aero: Mach must be >= 0");
  const double d = g.reference_diameter_m;
  const double area = units::kPi * d * d / 4.0;
  AeroEstimate e;
  e.mach = mach;
  e.regime = mach <= kSubsonicLimitMach    ? AeroEstimate::Regime::subsonic
             : mach >= kSupersonicFromMach ? AeroEstimate::Regime::supersonic
                                           : AeroEstimate::Regime::transonic_blend;

  // Nose: C_Na = 2 (d_base/d)^2; x_cp at 2/3 L (cone) or 0.466 L (tangent ogive).
  const double dn = or_reference(g.nose.base_diameter_m, d) / d;
  e.components.push_back({"nose", 2.0 * dn * dn,
                          (g.nose.shape == NoseCone::Shape::cone ? 2.0 / 3.0 : 0.466) * g.nose.length_m});
  for (std::size_t i = 0; i < g.transitions.size(); ++i) {
    const auto& t = g.transitions[i];
    const double df = t.fore_diameter_m / d, da = t.aft_diameter_m / d;
    const double q = t.fore_diameter_m / t.aft_diameter_m;
    // Barrowman's centroid term; the limit as d_fore -> 0 is 2 (a cone).
    const double shape = t.aft_diameter_m > 0 ? 1.0 + (1.0 - q) / (1.0 - q * q) : 1.0;
    e.components.push_back({"transition " + std::to_string(i + 1), 2.0 * (da * da - df * df),
                            t.x_m + t.length_m / 3.0 * shape});
  }
  double cld = 0, clp = 0;
  for (std::size_t i = 0; i < g.fin_sets.size(); ++i) {
    const auto& f = g.fin_sets[i];
    const double radius = 0.5 * or_reference(f.body_diameter_m, d);
    const double a = f.root_chord_m, b = f.tip_chord_m;
    const double cna1 = single_fin_c_n_alpha(f, area, d, mach);
    const double interference = 1.0 + radius / (f.span_m + radius);  // K_fb
    const double x_cp = f.root_le_x_m + f.sweep_m * (a + 2.0 * b) / (3.0 * (a + b)) + (a + b - a * b / (a + b)) / 6.0;
    e.components.push_back({"fins " + std::to_string(i + 1), interference * 0.5 * f.count * cna1, x_cp});
    // Strip theory for roll, with a_eff = C_Na1 A / A_fin.
    const SpanIntegrals si = span_integrals(f, radius);
    const double a_eff = cna1 * area / si.c;
    cld += f.count * a_eff * si.cr / (area * d);
    clp += -2.0 * f.count * a_eff * si.cr2 / (area * d * d);
  }
  double sum = 0, moment = 0;
  for (const auto& c : e.components) {
    sum += c.c_n_alpha;
    moment += c.c_n_alpha * c.x_cp_m;
  }
  e.c_n_alpha = sum;
  e.x_cp_m = moment / sum;
  e.c_l_delta = cld;
  e.c_lp = clp;
  e.c_mq = std::numeric_limits<double>::quiet_NaN();
  if (x_cg_m >= 0) {
    double cmq = 0;
    for (const auto& c : e.components) cmq -= c.c_n_alpha * std::pow((c.x_cp_m - x_cg_m) / d, 2);
    e.c_mq = cmq;
  }
  return e;
}

std::vector<std::string> aero_estimate_notes() {
  return {
      "C_Na and x_cp: Barrowman, The Practical Calculation of the Aerodynamic Characteristics of Slender Finned "
      "Vehicles (M.S. thesis, Catholic University of America, 1967) and Barrowman & Barrowman, NARAM-8 (1966): "
      "subsonic, small angle of attack; body lift neglected; nose and transition terms are Mach independent.",
      "Fin compressibility: beta = sqrt(1 - M^2) inside Barrowman's fin formula for M <= 0.9 (Prandtl-Glauert form, "
      "OpenRocket technical documentation sec. 3.2.2); Ackeret 4/sqrt(M^2 - 1) per fin area for M >= 1.5 "
      "(first-order supersonic, no tip loss); 0.9 < M < 1.5 is a linear blend flagged transonic_blend, where "
      "neither theory holds.",
      "C_ld and C_lp: strip theory along the fin span with the sectional lift slope scaled to the single-fin C_Na "
      "(OpenRocket technical documentation sec. 3.2.2, roll forcing and roll damping); no fin-body interference on "
      "roll; the body's own roll damping is neglected.",
      "C_mq (per q d / V): quasi-steady component sum -sum C_Na,i ((x_cp,i - x_cg)/d)^2; no body lift, no downwash "
      "lag; reported only when x_cg_m is given.",
  };
}

}  // namespace rollres::core
