#include "core/barrowman_fins.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/units.hpp"

namespace rollres::core {

const char* to_string(FinRegime r) {
  switch (r) {
    case FinRegime::subsonic: return "subsonic";
    case FinRegime::transonic_blend: return "transonic_blend";
    case FinRegime::supersonic: return "supersonic";
  }
  return "?";
}

namespace {

double fin_area(const TrapezoidalFins& f) { return 0.5 * (f.root_chord_m + f.tip_chord_m) * f.span_m; }

// Chordwise integrals of the tip loss 1 - (2/pi) asin(sqrt(a/xi)) over [x1, x2] (xi >= a > 0):
// the lost length and its first moment in xi (closed forms; d/dxi of G and H give
// asin(sqrt(a/xi)) and xi asin(sqrt(a/xi))).
struct Loss {
  double length = 0, moment = 0;
};
Loss tip_loss(double a, double x1, double x2) {
  x1 = std::max(x1, a);
  if (!(x2 > x1) || !(a > 0)) return {};
  auto asn = [a](double xi) { return std::asin(std::sqrt(std::min(1.0, a / xi))); };
  auto G = [&](double xi) { return xi * asn(xi) + std::sqrt(a * (xi - a)); };
  auto H = [&](double xi) {
    const double r = std::sqrt(xi - a);
    return 0.5 * xi * xi * asn(xi) + 0.25 * std::sqrt(a) * (2.0 / 3.0 * r * r * r + 2.0 * a * r);
  };
  const double two_over_pi = 2.0 / units::kPi;
  Loss l;
  l.length = (x2 - x1) - two_over_pi * (G(x2) - G(x1));
  l.moment = 0.5 * (x2 * x2 - x1 * x1) - two_over_pi * (H(x2) - H(x1));
  return l;
}

// 16-point Gauss-Legendre on [-1, 1] (nodes and weights of the positive half).
constexpr std::array<double, 8> kGaussX = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                                           0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                                           0.9445750230732326, 0.9894009349916499};
constexpr std::array<double, 8> kGaussW = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                           0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                           0.0622535239386479, 0.0271524594117541};

// Supersonic base-load factor F(m) (header comment), m = beta cot(L_LE).
double leading_edge_factor(double beta, double tan_le) {
  const double t = std::fabs(tan_le);
  if (!(t > 0)) return 1.0;
  const double m = beta / t;
  if (m >= 1.0) return 1.0;
  return units::kPi * m / (2.0 * std::comp_ellint_2(std::sqrt(1.0 - m * m)));
}

}  // namespace

MeanChord mean_aerodynamic_chord(const TrapezoidalFins& f) {
  const double a = f.root_chord_m, b = f.tip_chord_m;
  MeanChord m;
  m.length_m = 2.0 / 3.0 * (a + b - a * b / (a + b));
  m.y_m = f.span_m * (a + 2.0 * b) / (3.0 * (a + b));
  m.le_x_m = f.sweep_m * m.y_m / f.span_m;
  return m;
}

double supersonic_from_mach(const TrapezoidalFins& f) {
  const double beta_v = f.tip_chord_m / (2.0 * f.span_m);
  return std::max(kSupersonicMinMach, std::sqrt(1.0 + beta_v * beta_v));
}

PanelLoad subsonic_panel(const TrapezoidalFins& f, double mach) {
  const double a = f.root_chord_m, b = f.tip_chord_m, s = f.span_m;
  const double area = fin_area(f);
  const double beta = std::sqrt(std::max(0.0, 1.0 - mach * mach));
  // cos G_c = s / l_m, with l_m the mid-chord line's length.
  const double l_mid = std::hypot(s, f.sweep_m + 0.5 * b - 0.5 * a);
  const double ratio = beta * s * s / (area * s / l_mid);
  PanelLoad p;
  p.lift_slope = 2.0 * units::kPi * s * s / area / (1.0 + std::sqrt(1.0 + ratio * ratio));
  const MeanChord mac = mean_aerodynamic_chord(f);
  p.x_cp_m = mac.le_x_m + 0.25 * mac.length_m;
  return p;
}

PanelLoad supersonic_panel(const TrapezoidalFins& f, double mach) {
  const double beta = std::sqrt(mach * mach - 1.0);
  const double cr = f.root_chord_m, ct = f.tip_chord_m, s = f.span_m, xt = f.sweep_m;
  const double base = 4.0 / beta * leading_edge_factor(beta, xt / s);
  // Strip at y (0 = root): LE x_le = xt y/s, TE x_te = x_le + c(y). The tip LE is at
  // (xt, s), its image's at (xt, -s); xi = x - xt. Per strip: full load c(y) minus the
  // two tip losses; lift and its moment about the root LE.
  auto strip = [&](double y, double& lift, double& moment) {
    const double c = cr + (ct - cr) * y / s;
    const double x_le = xt * y / s, x_te = x_le + c;
    lift = c;
    moment = 0.5 * (x_te * x_te - x_le * x_le);
    for (double eta : {s - y, s + y}) {
      const Loss l = tip_loss(beta * eta, x_le - xt, x_te - xt);
      lift -= l.length;
      moment -= l.moment + xt * l.length;
    }
  };
  // Kinks in y where a tip's Mach line meets the trailing edge: beta eta = x_te - xt.
  // x_te - xt = ct + (cr - ct - xt) (1 - y/s) ... written per tip as a linear equation in y.
  std::array<double, 4> cuts = {0.0, s, 0.0, 0.0};
  std::size_t n_cuts = 2;
  const double g = (cr - ct - xt) / s;  // x_te - xt = ct + g (s - y)
  {  // own tip: beta (s - y) = ct + g (s - y)
    const double k = beta - g;
    if (std::fabs(k) > 1e-12) {
      const double eta = ct / k;
      if (eta > 0 && eta < s) cuts[n_cuts++] = s - eta;
    }
  }
  {  // image tip: beta (s + y) = ct + g (s - y)  ->  y (beta + g) = ct + g s - beta s
    const double k = beta + g;
    if (std::fabs(k) > 1e-12) {
      const double y = (ct + g * s - beta * s) / k;
      if (y > 0 && y < s) cuts[n_cuts++] = y;
    }
  }
  std::sort(cuts.begin(), cuts.begin() + n_cuts);
  double lift = 0, moment = 0;
  for (std::size_t k = 0; k + 1 < n_cuts; ++k) {
    const double y0 = cuts[k], y1 = cuts[k + 1], half = 0.5 * (y1 - y0);
    if (!(half > 0)) continue;
    // y = mid + half (3t - t^3)/2: dy/dt vanishes at both ends, which smooths the
    // sqrt(eta) behaviour at the tip and at the kinks.
    for (std::size_t i = 0; i < 2 * kGaussX.size(); ++i) {
      const double t = i < kGaussX.size() ? -kGaussX[i] : kGaussX[i - kGaussX.size()];
      const double w = kGaussW[i % kGaussX.size()] * half * 1.5 * (1.0 - t * t);
      double l = 0, m = 0;
      strip(y0 + half * (1.0 + 0.5 * (3.0 * t - t * t * t)), l, m);
      lift += w * l;
      moment += w * m;
    }
  }
  PanelLoad p;
  p.lift_slope = base * lift / fin_area(f);
  p.x_cp_m = moment / lift;
  return p;
}

FinLift fin_lift(const TrapezoidalFins& f, double reference_area_m2, double mach) {
  const double area = fin_area(f);
  const double m_s = supersonic_from_mach(f);
  PanelLoad p;
  FinLift out;
  if (mach <= kSubsonicLimitMach) {
    out.regime = FinRegime::subsonic;
    p = subsonic_panel(f, mach);
  } else if (mach >= m_s) {
    out.regime = FinRegime::supersonic;
    p = supersonic_panel(f, mach);
  } else {
    out.regime = FinRegime::transonic_blend;
    const PanelLoad lo = subsonic_panel(f, kSubsonicLimitMach), hi = supersonic_panel(f, m_s);
    const double w = (mach - kSubsonicLimitMach) / (m_s - kSubsonicLimitMach);
    p.lift_slope = (1.0 - w) * lo.lift_slope + w * hi.lift_slope;
    p.x_cp_m = (1.0 - w) * lo.x_cp_m + w * hi.x_cp_m;
  }
  out.c_n_alpha1 = p.lift_slope * area / reference_area_m2;
  out.x_cp_from_root_le_m = p.x_cp_m;
  const MeanChord mac = mean_aerodynamic_chord(f);
  out.cp_fraction_of_mac = (p.x_cp_m - mac.le_x_m) / mac.length_m;
  return out;
}

}  // namespace rollres::core
