#include "core/barrowman.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/format.hpp"
#include "core/units.hpp"

namespace rollres::core {

const char* to_string(RollModel m) { return m == RollModel::strip_theory ? "strip_theory" : "openrocket_like"; }
const char* to_string(Interference i) { return i == Interference::slender_body ? "slender_body" : "barrowman"; }

double fin_body_interference(double tau, Interference model) {
  if (model == Interference::barrowman) return 1.0 + tau;
  return (1.0 + tau) * (1.0 + tau);  // K_W(B) + K_B(W)
}

namespace {

std::string num(double v) { return format_number(v, 8); }

double or_reference(double d, double ref) { return d > 0 ? d : ref; }

}  // namespace

double nose_radius(const NoseCone& n, double radius, double x) {
  const double L = n.length_m, u = std::clamp(x / L, 0.0, 1.0), k = n.shape_parameter;
  switch (n.shape) {
    case NoseCone::Shape::cone: return radius * u;
    case NoseCone::Shape::ogive: {
      const double rho = (radius * radius + L * L) / (2.0 * radius);
      return std::sqrt(std::max(0.0, rho * rho - (L - x) * (L - x))) + radius - rho;
    }
    case NoseCone::Shape::ellipsoid: return radius * std::sqrt(std::max(0.0, u * (2.0 - u)));
    case NoseCone::Shape::power: return radius * std::pow(u, k);
    case NoseCone::Shape::parabolic: return radius * (2.0 * u - k * u * u) / (2.0 - k);
    case NoseCone::Shape::haack: {
      const double th = std::acos(1.0 - 2.0 * u);
      const double st = std::sin(th);
      return radius / std::sqrt(units::kPi) * std::sqrt(std::max(0.0, th - std::sin(2.0 * th) / 2.0 + k * st * st * st));
    }
  }
  return radius;
}

namespace {

// Integrals of the nose profile by Simpson's rule on 128 panels: volume int pi r^2 dx,
// side area int 2 r dx and its first moment int 2 r x dx. The profiles are smooth except
// at the tip (sqrt-like for the ellipsoid and haack shapes), where 128 panels keep the
// volume to about 1e-5.
struct NoseIntegrals {
  double volume = 0, side_area = 0, side_moment = 0;
};
NoseIntegrals nose_integrals(const NoseCone& n, double radius) {
  constexpr int kPanels = 128;
  const double h = n.length_m / kPanels;
  NoseIntegrals out;
  for (int i = 0; i <= kPanels; ++i) {
    const double w = (i == 0 || i == kPanels) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double x = i * h, r = nose_radius(n, radius, x);
    out.volume += w * units::kPi * r * r;
    out.side_area += w * 2.0 * r;
    out.side_moment += w * 2.0 * r * x;
  }
  out.volume *= h / 3.0;
  out.side_area *= h / 3.0;
  out.side_moment *= h / 3.0;
  return out;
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

// The 2-D section lift slope per rad of the openrocket_like roll damping.
double section_slope(const TrapezoidalFins& f, double mach) {
  const double m_s = supersonic_from_mach(f);
  auto sub = [](double m) { return 2.0 * units::kPi / std::sqrt(1.0 - m * m); };
  auto sup = [](double m) { return 4.0 / std::sqrt(m * m - 1.0); };
  if (mach <= kSubsonicLimitMach) return sub(mach);
  if (mach >= m_s) return sup(mach);
  const double w = (mach - kSubsonicLimitMach) / (m_s - kSubsonicLimitMach);
  return (1.0 - w) * sub(kSubsonicLimitMach) + w * sup(m_s);
}

void validate_nose(const NoseCone& n, const std::string& pre, Issues& out) {
  if (!std::isfinite(n.length_m) || !(n.length_m > 0)) out.push_back({pre + "/length_m", "must be > 0, is " + num(n.length_m)});
  if (!std::isfinite(n.base_diameter_m) || n.base_diameter_m < 0)
    out.push_back({pre + "/base_diameter_m", "must be >= 0, is " + num(n.base_diameter_m)});
  const double k = n.shape_parameter;
  auto range = [&](double lo, double hi, bool open_lo) {
    if (!std::isfinite(k) || (open_lo ? !(k > lo) : !(k >= lo)) || !(k <= hi))
      out.push_back({pre + "/shape_parameter", "must be in " + std::string(open_lo ? "(" : "[") + num(lo) + ", " + num(hi) +
                                                   "] for this shape, is " + num(k)});
  };
  if (n.shape == NoseCone::Shape::power) range(0.0, 1.0, true);
  if (n.shape == NoseCone::Shape::parabolic) range(0.0, 1.0, false);
  if (n.shape == NoseCone::Shape::haack) range(0.0, 1.0 / 3.0, false);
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
  non_negative(g.length_m, pre + "/length_m");
  validate_nose(g.nose, pre + "/nose", out);
  if (g.length_m > 0 && g.nose.length_m > g.length_m)
    out.push_back({pre + "/length_m", "is shorter than the nose (" + num(g.nose.length_m) + " m)"});
  for (std::size_t i = 0; i < g.transitions.size(); ++i) {
    const auto& t = g.transitions[i];
    const std::string p = pre + "/transitions/" + std::to_string(i);
    non_negative(t.x_m, p + "/x_m");
    positive(t.length_m, p + "/length_m");
    non_negative(t.fore_diameter_m, p + "/fore_diameter_m");
    non_negative(t.aft_diameter_m, p + "/aft_diameter_m");
    if (t.fore_diameter_m == t.aft_diameter_m && std::isfinite(t.aft_diameter_m))
      out.push_back({p + "/aft_diameter_m", "equals fore_diameter_m: a transition changes the diameter"});
    if (g.length_m > 0 && t.x_m + t.length_m > g.length_m * (1.0 + 1e-9))
      out.push_back({p + "/length_m", "ends at " + num(t.x_m + t.length_m) + " m, aft of the body's length_m"});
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

double supersonic_from_mach(const AeroGeometry& g) {
  double m = kSupersonicMinMach;
  for (const auto& f : g.fin_sets) m = std::max(m, supersonic_from_mach(f));
  return m;
}

AeroEstimate estimate_aero(const AeroGeometry& g, double mach, double x_cg_m) {
  EstimateOptions o;
  o.x_cg_m = x_cg_m;
  return estimate_aero(g, mach, o);
}

AeroEstimate estimate_aero(const AeroGeometry& g, double mach, const EstimateOptions& options) {
  if (auto issues = validate(g, ""); !issues.empty())
    throw std::invalid_argument("estimate_aero: " + issues.front().pointer + " " + issues.front().detail);
  if (!(mach >= 0 && std::isfinite(mach))) throw std::invalid_argument("estimate_aero: Mach must be >= 0");
  const double d = g.reference_diameter_m;
  const double area = units::kPi * d * d / 4.0;
  AeroEstimate e;
  e.mach = mach;
  e.regime = mach <= kSubsonicLimitMach           ? AeroEstimate::Regime::subsonic
             : mach >= supersonic_from_mach(g)     ? AeroEstimate::Regime::supersonic
                                                   : AeroEstimate::Regime::transonic_blend;

  // Bodies of revolution: C_Na = 2 (A_aft - A_fore) / A_ref at x + (L A_aft - V)/(A_aft - A_fore).
  const double r_nose = 0.5 * or_reference(g.nose.base_diameter_m, d);
  const NoseIntegrals ni = nose_integrals(g.nose, r_nose);
  const double a_nose = units::kPi * r_nose * r_nose;
  e.components.push_back({"nose", ComponentEstimate::Kind::body, 2.0 * a_nose / area, g.nose.length_m - ni.volume / a_nose, 0.0});
  for (std::size_t i = 0; i < g.transitions.size(); ++i) {
    const auto& t = g.transitions[i];
    const double r0 = 0.5 * t.fore_diameter_m, r1 = 0.5 * t.aft_diameter_m;
    const double a0 = units::kPi * r0 * r0, a1 = units::kPi * r1 * r1;
    const double volume = units::kPi * t.length_m * (r0 * r0 + r0 * r1 + r1 * r1) / 3.0;  // frustum
    e.components.push_back({"transition " + std::to_string(i + 1), ComponentEstimate::Kind::body, 2.0 * (a1 - a0) / area,
                            t.x_m + (t.length_m * a1 - volume) / (a1 - a0), 0.0});
  }
  double cld = 0, clp = 0;
  for (std::size_t i = 0; i < g.fin_sets.size(); ++i) {
    const auto& f = g.fin_sets[i];
    const double radius = 0.5 * or_reference(f.body_diameter_m, d);
    const FinLift lift = fin_lift(f, area, mach);
    const double tau = radius / (f.span_m + radius);
    const double interference = 1.0 + tau;  // Barrowman's K_T(B): the roll forcing of openrocket_like
    e.components.push_back({"fins " + std::to_string(i + 1), ComponentEstimate::Kind::fins,
                            fin_body_interference(tau, options.interference) * 0.5 * f.count * lift.c_n_alpha1,
                            f.root_le_x_m + lift.x_cp_from_root_le_m, lift.cp_fraction_of_mac});
    // Strip theory for roll (header comment): a = C_Na1 A / A_fin, or the 2-D slope.
    const SpanIntegrals si = span_integrals(f, radius);
    const double a_fin = lift.c_n_alpha1 * area / si.c;
    const bool peer = options.roll_model == RollModel::openrocket_like;
    const double a_damp = peer ? section_slope(f, mach) : a_fin;
    cld += f.count * (peer ? interference : 1.0) * a_fin * si.cr / (area * d);
    clp += -2.0 * f.count * a_damp * si.cr2 / (area * d * d);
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
  if (options.x_cg_m >= 0) {
    double cmq = 0;
    for (const auto& c : e.components) cmq -= c.c_n_alpha * std::pow((c.x_cp_m - options.x_cg_m) / d, 2);
    e.c_mq = cmq;
  }
  return e;
}

BodyPlanform body_planform(const AeroGeometry& g) {
  if (!(g.length_m > 0)) throw std::invalid_argument("body_planform: the body's length_m is not given");
  const double d = g.reference_diameter_m;
  const double r_nose = 0.5 * or_reference(g.nose.base_diameter_m, d);
  const NoseIntegrals ni = nose_integrals(g.nose, r_nose);
  double area = ni.side_area, moment = ni.side_moment;
  // Aft of the nose: cylinders of the current diameter, and conical transitions, in order.
  std::vector<ConicalTransition> ts = g.transitions;
  std::sort(ts.begin(), ts.end(), [](const auto& a, const auto& b) { return a.x_m < b.x_m; });
  double x = g.nose.length_m, r = r_nose;
  auto cylinder = [&](double to) {
    if (to > x) {
      area += 2.0 * r * (to - x);
      moment += r * (to * to - x * x);
      x = to;
    }
  };
  for (const auto& t : ts) {
    cylinder(std::max(x, t.x_m));
    const double x0 = std::max(x, t.x_m), x1 = t.x_m + t.length_m;
    if (x1 > x0) {  // 2 r(x) linear from r0 to r1 over [t.x, x1]: trapezoid and its centroid
      const double r0 = 0.5 * t.fore_diameter_m, r1 = 0.5 * t.aft_diameter_m, L = x1 - x0;
      area += (r0 + r1) * L;
      moment += (r0 + r1) * L * (x0 + L * (r0 + 2.0 * r1) / (3.0 * (r0 + r1)));
    }
    x = std::max(x, x1);
    r = 0.5 * t.aft_diameter_m;
  }
  cylinder(g.length_m);
  return {area, moment / area};
}

NormalForce normal_force(const AeroEstimate& e, const BodyPlanform& body, double reference_area_m2, double alpha) {
  double c_n = 0, moment = 0;
  const double sa = std::sin(alpha);
  for (const auto& c : e.components) {
    const double cn = c.c_n_alpha * (c.kind == ComponentEstimate::Kind::fins ? alpha : sa);
    c_n += cn;
    moment += cn * c.x_cp_m;
  }
  const double lift = kBodyLiftK * body.area_m2 / reference_area_m2 * sa * sa;
  c_n += lift;
  moment += lift * body.centroid_x_m;
  // At alpha = 0 the centre of pressure is the linear one (the limit of the ratio).
  return {c_n, c_n > 0 ? moment / c_n : e.x_cp_m};
}

std::vector<double> default_nonlinear_angles_rad() {
  std::vector<double> out;
  for (double deg : {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0, 25.0, 30.0})
    out.push_back(units::deg_to_rad(deg));
  return out;
}

NonlinearAero estimate_nonlinear(const AeroGeometry& g, const std::vector<double>& mach,
                                 const std::vector<double>& angle_rad, const EstimateOptions& options) {
  const double d = g.reference_diameter_m, area = units::kPi * d * d / 4.0;
  const BodyPlanform body = body_planform(g);
  NonlinearAero nl;
  nl.moment_reference_x_m = 0.0;
  nl.c_n.angle_rad = nl.c_m.angle_rad = angle_rad;
  nl.c_n.mach = nl.c_m.mach = mach;
  nl.c_n.values.assign(angle_rad.size() * mach.size(), 0.0);
  nl.c_m.values = nl.c_n.values;
  for (std::size_t j = 0; j < mach.size(); ++j) {
    const AeroEstimate e = estimate_aero(g, mach[j], options);
    for (std::size_t i = 0; i < angle_rad.size(); ++i) {
      const NormalForce n = normal_force(e, body, area, angle_rad[i]);
      nl.c_n.values[i * mach.size() + j] = n.c_n;
      nl.c_m.values[i * mach.size() + j] = -n.c_n * (n.x_cp_m - nl.moment_reference_x_m) / d;  // nose-up positive
    }
  }
  return nl;
}

double induced_roll(const InducedRollShape& s, double alpha_rad) {
  const double u = alpha_rad / s.alpha_star_rad;
  return 4.0 * s.peak * u * (1.0 - u);
}

CoefficientTable induced_roll_table(const InducedRollShape& s, const std::vector<double>& mach,
                                    const std::vector<double>& angle_rad) {
  CoefficientTable t;
  t.mach = mach;
  t.angle_rad = angle_rad;
  const double top = angle_rad.empty() ? 0.0 : angle_rad.back();
  for (double knot : {0.5 * s.alpha_star_rad, s.alpha_star_rad}) {
    const bool near = std::any_of(angle_rad.begin(), angle_rad.end(),
                                  [&](double a) { return std::fabs(a - knot) <= 1e-12 * s.alpha_star_rad; });
    if (!near && knot < top) t.angle_rad.push_back(knot);
  }
  std::sort(t.angle_rad.begin(), t.angle_rad.end());
  for (double a : t.angle_rad) t.values.insert(t.values.end(), mach.size(), induced_roll(s, a));
  return t;
}

std::vector<std::string> aero_estimate_notes() {
  return {
      "C_Na and x_cp of the body: slender-body theory as in Barrowman, The Practical Calculation of the Aerodynamic "
      "Characteristics of Slender Finned Vehicles (M.S. thesis, 1967): C_Na = 2 (A_aft - A_fore)/A_ref at "
      "x + (L A_aft - V)/(A_aft - A_fore); Mach independent. Fin-body interference, tau = R/(s + R): barrowman "
      "(default) K_T(B) = 1 + tau on the fins alone (as OpenRocket); slender_body K_W(B) + K_B(W) = (1 + tau)^2 of "
      "slender-body theory (Pitts, Nielsen and Kaattari, NACA Report 1307), the fins' lift with its carry-over onto the body.",
      "Fin C_Na and centre of pressure: subsonic (M <= 0.9) Barrowman/Diederich with Prandtl-Glauert, at the quarter "
      "of the mean aerodynamic chord; supersonic linear theory with the tip Mach-cone loss (Evvard), exact for a "
      "rectangular wing, from M_s = max(1.2, sqrt(1 + (c_t/2s)^2)); a linear blend between, flagged transonic_blend.",
      "C_ld and C_lp: strip theory along the fin span. roll_model strip_theory (default) uses the fin's own lift slope "
      "in forcing and damping, so p_ss = V delta int c r dr / int c r^2 dr; openrocket_like uses K_T(B) on the forcing "
      "and the 2-D section slope in the damping (OpenRocket technical documentation sec. 3.3); the body's own roll "
      "damping is neglected.",
      "C_mq (per q d / V): quasi-steady component sum -sum C_Na,i ((x_cp,i - x_cg)/d)^2; no body lift, no downwash "
      "lag; reported only when x_cg_m is given.",
      "Nonlinear tables (when the body's length_m is given): C_N = sum C_Na,body sin(alpha) + C_Na,fins alpha + "
      "1.1 A_plan/A_ref sin^2(alpha) at the planform centroid (Galejs' body lift, as in OpenRocket); C_m about the "
      "nose tip.",
      "c_a (when length_m is given): zero-lift drag by component as in Barrowman's thesis and the OpenRocket technical "
      "documentation sec. 3.4: turbulent or roughness-limited skin friction at the body's Reynolds number (US76 at "
      "options.altitude_m), base drag 0.12 + 0.13 M^2 (0.25/M supersonic) in coast, fin leading and trailing edges, "
      "nose and shoulder joints, launch guides; tested against OpenRocket's stored drag up to M 0.7.",
  };
}

}  // namespace rollres::core
