#include "core/seed_resonance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/linear_trim.hpp"
#include "core/roots.hpp"

namespace rollres::core {

const char* to_string(SeedStatus s) {
  switch (s) {
    case SeedStatus::ok: return "ok";
    case SeedStatus::no_aerodynamics: return "no_aerodynamics";
    case SeedStatus::statically_unstable: return "statically_unstable";
    case SeedStatus::negative_damping: return "negative_damping";
    case SeedStatus::no_forcing: return "no_forcing";
    case SeedStatus::no_intersection: return "no_intersection";
  }
  return "unknown";
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kRefineIterations = 100;  // the crossing's refinement (its tolerance: SeedOptions::tolerance)
// The seed's stepping: down by 1/4 at most 60 times to a start with p1 < p2, then up by
// SeedOptions::step_factor (the cap is never reached before alpha_max: the ratio's excess over
// 1, at least 2e-4, doubles each step).
constexpr double kDownRatio = 0.25;
constexpr int kDownSteps = 60;
constexpr int kUpSteps = 2100;

// p1 and p2 (magnitudes) and the pieces of K at one alpha_T.
struct Step {
  double s1 = kNaN, s2 = kNaN;
  double omega2 = 0, nu = 0, big_b = 0, a = 0, c_n_slope = 0, forcing = 0;
};

class SeedProblem {
 public:
  SeedProblem(const LoadModel& loads, const FlightCondition& fc, double pdot, double sigma, SeedOptions::Assembly mode)
      : loads_(loads), fc_(fc), pdot_(pdot), sigma_(sigma), mode_(mode), t_(linear_trim_terms(fc, loads.asymmetries())) {
    mach_ = loads.mach_brackets(fc.mach);
    qa_ = fc.qbar_pa * fc.area_m2;
    mv_ = fc.mass_kg * fc.velocity_m_s;
    ip_ = fc.pitch_inertia_kg_m2;
    const double d = fc.diameter_m;
    magnus_ = qa_ * d * d * fc.c_npa / (ip_ * fc.velocity_m_s);  // Mp, per unit p
    if (mode_ != SeedOptions::Assembly::trusted) m_ref_ = loads.evaluate(fc, {cplx(0.0), cplx(0.0), 0.0}).moment_nm;
    delta_cg_ = std::polar(loads.asymmetries().cg_offset_m, loads.asymmetries().cg_offset_angle_rad);
    const cplx a = t_.m0 + cplx(0.0, t_.m_q) * t_.f, bf = (1.0 - t_.k) * t_.f;
    norm_a_ = std::norm(a);
    norm_bf_ = std::norm(bf);
    re_abf_ = std::real(std::conj(a) * bf);
  }

  cplx forcing_at(double p) const { return t_.m0 + ((1.0 - t_.k) * p + cplx(0.0, t_.m_q)) * t_.f; }
  const LinearTrimTerms& terms() const { return t_; }
  // Fixes the trim direction u and checks, at alpha_check, that the coefficient assembly
  // below reproduces LoadModel::evaluate; if it does not, every step uses evaluate.
  void set_direction(cplx u, double kappa, double alpha_check) {
    u_ = u;
    kappa_ = kappa;
    phase_ = loads_.induced_phase(std::arg(u) - loads_.fins().fin1_roll_rad);
    if (mode_ != SeedOptions::Assembly::verify) {
      fast_ = mode_ == SeedOptions::Assembly::trusted;
      return;
    }
    const cplx xi = alpha_check * u_;
    const Loads l = loads_.evaluate(fc_, {xi, cplx(0.0), 0.0});
    double axial = 0;
    LoadModel::PlaneCoefficients pa, pb;
    const cplx m = assembled_moment(alpha_check, axial, pa, pb);
    const cplx ref = l.moment_nm - m_ref_;
    fast_ = std::abs(m - ref) <= 1e-9 * std::abs(ref) && std::fabs(axial - l.axial_n) <= 1e-9 * std::fabs(l.axial_n) + 1e-12;
  }
  cplx direction() const { return u_; }
  bool fast() const { return fast_; }

  Step at(double alpha) {
    ++evaluations;
    Step st;
    const cplx xi = alpha * u_;
    double axial = 0;
    LoadModel::PlaneCoefficients pa, pb;
    cplx moment;  // aerodynamic moment at xi without the asymmetry moment
    if (fast_) {
      moment = assembled_moment(alpha, axial, pa, pb);
    } else {
      const Loads l = loads_.evaluate(fc_, {xi, cplx(0.0), 0.0});
      clamps |= l.clamps;
      moment = l.moment_nm - m_ref_;
      axial = l.axial_n;
      pa = loads_.plane(fc_, xi.imag(), mach_, &clamps);
      pb = loads_.plane(fc_, xi.real(), mach_, &clamps);
    }
    const cplx z = moment * std::conj(u_) / (ip_ * alpha);  // M/(I xi) = i omega_s^2 + nu (|u| = 1)
    st.omega2 = z.imag();
    st.nu = z.real();
    // Radial local slope of the per-plane normal force along u.
    const double c = u_.real(), s = u_.imag();
    st.c_n_slope = pb.dc_n * c * c + pa.dc_n * s * s;
    st.a = (qa_ * st.c_n_slope + axial) / mv_;
    st.big_b = (1.0 - t_.k) * st.a - t_.m_q - magnus_;
    const double r = (st.omega2 - st.a * t_.m_q) / (1.0 - t_.k);
    if (r > 0) st.s1 = std::sqrt(r);
    if (st.big_b > 0) {
      // |Im K| alpha = |F(p)| with Im K = p B - nu + pdot, p = sigma s,
      // F(p) = A + p B_f (A = M0 + i Mq f, B_f = (1-k) f): with cc = sigma (nu - pdot),
      //   alpha^2 (s B - cc)^2 = |A|^2 + 2 sigma s Re(conj(A) B_f) + s^2 |B_f|^2,
      // a quadratic in s. kappa = sigma sign(Im K) = +1 (s B > cc) takes its larger root,
      // kappa = -1 (the spin decelerating faster than the damping, s B < cc) the smaller.
      // No root (alpha B <= |B_f|): p2 is unbounded (kappa = +1) at this alpha.
      const double cc = sigma_ * (st.nu - pdot_);
      const double a2 = alpha * alpha, bb = st.big_b;
      const double qa = a2 * bb * bb - norm_bf_;
      const double qb = -2.0 * (a2 * bb * cc + sigma_ * re_abf_);
      const double qc = a2 * cc * cc - norm_a_;
      if (qa > 0) {
        const double disc = std::max(qb * qb - 4.0 * qa * qc, 0.0);
        st.s2 = (-qb + kappa_ * std::sqrt(disc)) / (2.0 * qa);
      } else {
        st.s2 = kappa_ * std::numeric_limits<double>::infinity();
      }
    }
    return st;
  }

  int evaluations = 0;
  std::uint32_t clamps = 0;

 private:
  // The aerodynamic moment at xi = alpha u (w_c = 0, p = 0) from the coefficient accessors
  // (LoadModel::plane, ::induced), assembled as LoadModel::evaluate does: principal force at
  // the plane's reference station plus the pure moment, induced force and moments in the
  // crossflow plane, and the induced axial force acting off the offset c.g. (i X Delta).
  // Cheaper than evaluate (no asymmetry terms, phi_a fixed); set_direction checks parity.
  cplx assembled_moment(double alpha, double& axial, LoadModel::PlaneCoefficients& pa,
                        LoadModel::PlaneCoefficients& pb) {
    const cplx i(0.0, 1.0);
    const cplx xi = alpha * u_;
    pa = loads_.plane(fc_, xi.imag(), mach_, &clamps);
    pb = loads_.plane(fc_, xi.real(), mach_, &clamps);
    const double d = fc_.diameter_m, arm = fc_.x_cg_m - pa.reference_x_m;
    const cplx f = -qa_ * cplx(pb.c_n, pa.c_n);
    cplx m = i * arm * f + qa_ * d * cplx(pa.c_m, -pb.c_m);
    double c_x = 0;
    if (loads_.model() == AeroModel::nonlinear && alpha > 0) {
      const LoadModel::InducedCoefficients ic = loads_.induced(fc_, alpha, phase_, mach_, &clamps, /*with_roll=*/false);
      const cplx f_ind = -qa_ * cplx(ic.c_n, ic.c_y) * u_;
      m += i * arm * f_ind + qa_ * d * cplx(ic.c_m, ic.c_n_yaw) * (-i * u_);
      c_x = ic.c_x;
      m += i * (-qa_ * c_x) * delta_cg_;
    }
    axial = fc_.thrust_n - qa_ * (fc_.c_a + c_x);
    return m;
  }

  const LoadModel& loads_;
  const FlightCondition& fc_;
  double pdot_, sigma_;
  SeedOptions::Assembly mode_;
  LinearTrimTerms t_;
  double qa_ = 0, mv_ = 0, ip_ = 0, magnus_ = 0;
  cplx m_ref_;
  cplx u_{0.0, 1.0};
  LoadModel::MachBrackets mach_;      // the tables located at fc's Mach, once
  LoadModel::InducedPhase phase_;     // sin(N phi_a / 2), sin(N phi_a) along u
  double kappa_ = 1.0;
  bool fast_ = false;
  cplx delta_cg_;
  double norm_a_ = 0, norm_bf_ = 0, re_abf_ = 0;
};

}  // namespace

namespace {

// The bracket [lo, hi] of g = kappa (p1 - p2) from negative to positive, and f at its ends.
struct SeedBracket {
  double lo = 0, hi = 0;
  Step s_lo, s_hi;
};

SeedResonance failed(SeedStatus st, const std::string& msg, const SeedProblem& sp) {
  SeedResonance out;
  out.status = st;
  out.message = msg;
  out.evaluations = sp.evaluations;
  out.assembled = sp.fast();
  out.clamps = sp.clamps;
  return out;
}

double g_of(const Step& st, double kappa) { return kappa * (st.s1 - st.s2); }

// Step alpha_T upward from a small value until p1 > p2 (the seed's stepping). A hint (a
// neighbouring solution: the previous time point, or another orientation of the family) only
// moves the start of the upward stepping to just below it, once p1 < p2 is confirmed there;
// the steps then grow back to step_factor. Fills `out` and returns false on a failure.
bool step_upward(SeedProblem& sp, const SeedOptions& o, double alpha_lin, double kappa, double alpha_hint,
                 double hint_spread, SeedBracket& b, SeedResonance& out) {
  double lo = o.alpha_start_ratio * alpha_lin;
  Step s_lo = sp.at(lo);
  auto usable = [](const Step& st) { return std::isfinite(st.s1) && !std::isnan(st.s2); };
  if (usable(s_lo) && g_of(s_lo, kappa) >= 0) {
    // Down on -g (p1 >= p2 keeps stepping, a zero included); the last point is the new start.
    auto minus_g = [&](double alpha) {
      s_lo = sp.at(alpha);
      lo = alpha;
      return usable(s_lo) ? -g_of(s_lo, kappa) : kNaN;
    };
    const roots::Bracket down = roots::bracket_by_ratio(minus_g, lo, -g_of(s_lo, kappa), 0.0, {kDownRatio, kDownRatio, kDownSteps});
    if (down.status == roots::Status::cap_reached)
      return out = failed(SeedStatus::no_intersection, "p1 exceeded p2 at every alpha_T stepped down to", sp), false;
  }
  if (!std::isfinite(s_lo.s1))
    return out = failed(SeedStatus::statically_unstable, "no restoring moment at small alpha_T", sp), false;
  if (std::isnan(s_lo.s2)) return out = failed(SeedStatus::negative_damping, "the local damping b is not positive", sp), false;
  const double spread = std::clamp(hint_spread, 1e-4, 0.25);
  double factor = o.step_factor;
  if (alpha_hint > lo && alpha_hint < o.alpha_max_rad) {
    const double a = (1.0 - spread) * alpha_hint;
    const Step sa = sp.at(a);
    if (std::isfinite(sa.s1) && !std::isnan(sa.s2) && g_of(sa, kappa) < 0) {
      lo = a;
      s_lo = sa;
      factor = std::min(1.0 + 2.0 * spread, o.step_factor);
    }
  }
  Step s_hi = s_lo;
  auto g = [&](double alpha) {
    s_lo = s_hi;
    s_hi = sp.at(alpha);
    return usable(s_hi) ? g_of(s_hi, kappa) : kNaN;
  };
  const roots::Bracket up = roots::bracket_by_ratio(g, lo, g_of(s_lo, kappa), o.alpha_max_rad, {factor, o.step_factor, kUpSteps});
  if (up.status == roots::Status::no_bracket || up.status == roots::Status::cap_reached)
    return out = failed(SeedStatus::no_intersection, "p1 did not exceed p2 below the largest alpha_T searched", sp), false;
  if (!std::isfinite(s_hi.s1))
    return out = failed(SeedStatus::statically_unstable, "the restoring moment vanished before p1 met p2", sp), false;
  if (std::isnan(s_hi.s2))
    return out = failed(SeedStatus::negative_damping, "the local damping b became negative", sp), false;
  b = {up.lo, up.hi, s_lo, s_hi};
  return true;
}

// Refine the crossing of g = p1 - p2 inside [lo, hi] by Dekker's scheme with the
// Anderson-Bjorck modification (roots::anderson_bjorck), to SeedOptions::tolerance relative.
// Where g is undefined (the restoring moment vanished inside the bracket) the root lies below:
// that point becomes the upper end. Returns alpha_p and its step in s_m; NaN when the bracket
// holds no change of sign (the downward steps never reached p1 < p2).
double refine_crossing(SeedProblem& sp, const SeedOptions& o, double kappa, SeedBracket b, Step& s_m) {
  s_m = b.s_hi;
  auto g = [&](double alpha) {
    s_m = sp.at(alpha);
    return g_of(s_m, kappa);
  };
  roots::AndersonBjorckOptions ab;
  ab.x = {0.0, o.tolerance};
  ab.max_iterations = kRefineIterations;
  ab.nan_past_root = true;
  const roots::Root r = roots::anderson_bjorck(g, b.lo, g_of(b.s_lo, kappa), b.hi, g_of(b.s_hi, kappa), ab);
  if (r.status == roots::Status::no_bracket) return kNaN;
  double m = r.x;
  if (!std::isfinite(s_m.s1) || !std::isfinite(s_m.s2)) {
    m = r.hi;
    s_m = sp.at(m);
  }
  return m;
}

}  // namespace

SeedResonance seed_resonance(const LoadModel& loads, const FlightCondition& fc, double pdot, double spin_sign,
                             const SeedOptions& o, double alpha_hint, double hint_spread) {
  SeedResonance out;
  const double sigma = spin_sign < 0 ? -1.0 : 1.0;
  if (!(fc.qbar_pa > 0) || !(fc.velocity_m_s > 0)) {
    out.status = SeedStatus::no_aerodynamics;
    out.message = "no dynamic pressure: no aerodynamic resonance";
    return out;
  }
  if (!(fc.omega_squared() > 0)) {
    out.status = SeedStatus::statically_unstable;
    out.message = "statically unstable (C_ma >= 0 about the c.g.): no resonance";
    return out;
  }
  SeedProblem sp(loads, fc, pdot, sigma, o.assembly);
  const double p_lin = sigma * fc.p_res();
  const cplx f0 = sp.forcing_at(p_lin);
  if (std::abs(f0) == 0.0) {
    out.status = SeedStatus::no_forcing;
    out.message = "no asymmetry moment: the steady trim is zero";
    return out;
  }
  const double b_lin = sp.terms().b;
  if (!(b_lin > 0)) {
    out.status = SeedStatus::negative_damping;
    out.message = "the damping b is not positive: no bounded steady resonance";
    return out;
  }
  const double alpha_lin = std::abs(f0) / std::max(std::fabs(p_lin * b_lin + pdot), 1e-3 * std::fabs(p_lin) * b_lin);
  // The sign of Im K at resonance, from the linear terms: p b + pdot, which turns negative
  // when the resonant spin falls faster than the damping rate (the trim then leads by
  // 90 deg). The trim direction at Re K = 0 is sign(Im K) F, and g = kappa (p1 - p2)
  // (kappa = sigma sign(Im K)) goes from negative at small alpha_T to positive at B.
  const double im_k = p_lin * b_lin + pdot;
  const double tau = im_k < 0 ? -1.0 : 1.0;
  const double kappa = sigma * tau;
  sp.set_direction(tau * f0 / std::abs(f0), kappa, std::min(alpha_lin, 0.5 * o.alpha_max_rad));
  SeedBracket bracket;
  if (!step_upward(sp, o, alpha_lin, kappa, alpha_hint, hint_spread, bracket, out)) return out;
  Step s_m;
  const double m = refine_crossing(sp, o, kappa, bracket, s_m);
  if (std::isnan(m))
    return failed(SeedStatus::no_intersection, "p1 exceeded p2 at every alpha_T stepped down to", sp);
  out.status = SeedStatus::ok;
  out.message = "p1 met p2 (the seed's point B)";
  out.alpha_p = m;
  out.p = sigma * s_m.s1;
  out.omega_secant = std::sqrt(s_m.omega2);
  out.damping_b = s_m.big_b - s_m.nu / out.p;
  out.forcing = std::abs(sp.forcing_at(out.p));
  out.xi = m * sp.direction();
  const double k = sp.terms().k;
  out.k_value = cplx(s_m.omega2 - (1.0 - k) * out.p * out.p - s_m.a * sp.terms().m_q, out.p * s_m.big_b - s_m.nu + pdot);
  out.c_n_slope = s_m.c_n_slope;
  out.evaluations = sp.evaluations;
  out.assembled = sp.fast();
  out.clamps = sp.clamps;
  return out;
}

}  // namespace rollres::core
