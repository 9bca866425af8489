// DELCG at one time point (docs/physics.md §4, steps 1-4 and its validity rules): the
// resonant state, the worst orientation, the root of the roll balance and the guards.
// The history, its support and the tolerance are in cg_tolerance_summary.cpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/cg_tolerance.hpp"
#include "core/linear_trim.hpp"
#include "core/roots.hpp"
#include "core/units.hpp"

namespace rollres::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = units::kPi;

// The worst orientation's refinement: Newton on the zero of the slope (central differences of
// step kOrientationStep), kept within one sample spacing of the best sample.
constexpr double kOrientationStep = 1e-3;            // rad
constexpr double kOrientationTolerance = 1e-13;      // rad, on Newton's step
constexpr int kOrientationIterations = 8;
// alpha*'s search: C_lI scanned every 0.1 deg from 0.05 deg to 89.95 deg, the first change of
// sign bisected until its bracket is two adjacent doubles (the cap of 60 halvings of 0.1 deg
// is never reached before).
constexpr double kAlphaStarFirstDeg = 0.05;
constexpr double kAlphaStarLastDeg = 89.95;
constexpr int kAlphaStarIntervals = 899;
constexpr int kAlphaStarBisections = 60;

double wrap(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

}  // namespace

const char* to_string(CgCriterion c) { return c == CgCriterion::minimum ? "minimum" : "gamma_intersection"; }

const char* to_string(DcgForm f) { return f == DcgForm::self_trim ? "self_trim" : "seed_linear"; }

const char* describe(DcgForm f) {
  return f == DcgForm::self_trim
             ? "self-trim form: the offset also trims the vehicle (i X Delta), L_cg = -K1 dcg + K2 dcg^2; it gives "
               "the dynamic lock-in threshold wherever it has a root"
             : "the seed's linear form (K2 = 0, dcg_req = D_t/K1), for comparison with the seed's figures: it does "
               "not match the dynamics (non-conservative in coast, where offsets of 0.24-0.44 of it lock in; under "
               "thrust it predicts lock-in that does not happen)";
}

const char* to_string(Side s) {
  switch (s) {
    case Side::two_sided: return "two_sided";
    case Side::before: return "before";
    case Side::after: return "after";
  }
  return "unknown";
}

const char* to_string(CgPointStatus s) {
  switch (s) {
    case CgPointStatus::offset_required: return "offset_required";
    case CgPointStatus::none_needed: return "none_needed";
    case CgPointStatus::no_offset_holds: return "no_offset_holds";
    case CgPointStatus::no_trim: return "no_trim";
    case CgPointStatus::trim_out_of_range: return "trim_out_of_range";
    case CgPointStatus::near_singular: return "near_singular";
    case CgPointStatus::discontinuity: return "discontinuity";
  }
  return "unknown";
}

bool holds_offset(CgPointStatus s) { return s == CgPointStatus::offset_required || s == CgPointStatus::none_needed; }

bool guarded(CgPointStatus s) {
  return s == CgPointStatus::trim_out_of_range || s == CgPointStatus::near_singular || s == CgPointStatus::discontinuity;
}

const char* to_string(CgStatus s) {
  switch (s) {
    case CgStatus::ok: return "ok";
    case CgStatus::no_resonance: return "no_resonance";
    case CgStatus::no_offset_holds_anywhere: return "no_offset_holds_anywhere";
    case CgStatus::cancelled: return "cancelled";
  }
  return "unknown";
}

ResonantState resonant_state(const LoadModel& loads, const FlightCondition& fc, double sigma, double p_res,
                             double pdot, const SeedOptions& seed, double alpha_hint, double hint_spread) {
  ResonantState s;
  s.sigma = sigma < 0 ? -1.0 : 1.0;
  s.pdot = pdot;
  if (!(fc.qbar_pa > 0) || !(fc.velocity_m_s > 0)) {
    s.message = "no dynamic pressure: no aerodynamic resonance";
    return s;
  }
  if (!(fc.omega_squared() > 0)) {
    s.message = "statically unstable (C_ma about the c.g. is not negative): no resonance";
    return s;
  }
  if (loads.model() == AeroModel::linear) {
    const LinearTrimTerms t = linear_trim_terms(fc, loads.asymmetries());
    s.p = s.sigma * p_res;
    s.xi = linear_steady_trim(t, s.p, pdot);
    s.den = cplx(-t.omega_squared + (1.0 - t.k) * s.p * s.p + t.a * t.m_q, -(s.p * t.b + pdot));
    s.c_n_slope = fc.c_n_alpha;
    s.damping_pb = s.p * t.b;
  } else {
    const SeedResonance b = seed_resonance(loads, fc, pdot, s.sigma, seed, alpha_hint, hint_spread);
    s.clamps |= b.clamps;
    if (b.status != SeedStatus::ok) {
      s.message = "the seed's p1/p2 method found no resonant trim: " + b.message;
      return s;
    }
    s.p = b.p;
    s.xi = b.xi;
    s.den = -b.k_value;
    s.c_n_slope = b.c_n_slope;
    s.damping_pb = b.p * b.damping_b;  // p B - nu: Im K without pdot
  }
  const Loads l = loads.evaluate(fc, {s.xi, cplx(0.0), s.p});
  s.clamps |= l.clamps;
  s.force_n = l.force_n;
  s.axial_n = l.axial_n;
  s.roll = l.roll;
  s.ok = true;
  return s;
}

double worst_cg_orientation(cplx force, double sigma, int samples) {
  // sigma L_cg per unit offset at orientation Gamma is -sigma Im(e^{-i Gamma} F); the most
  // retarding orientation maximises K1(Gamma) = sigma Im(e^{-i Gamma} F).
  const int n = std::max(samples, 3);
  // Samples on a uniform grid (the unit phasor advanced by multiplication).
  const cplx step = std::polar(1.0, -2.0 * kPi / n);
  cplx phasor(1.0, 0.0);
  int best = 0;
  double best_v = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j, phasor *= step) {
    const double v = sigma * std::imag(phasor * force);
    if (v > best_v) {
      best_v = v;
      best = j;
    }
  }
  // Newton on the zero of the central-difference slope, from the best sample, kept within
  // one sample spacing of it (the maximum is flat: the slope locates it sharply). A curvature
  // that is not negative (no maximum there, e.g. F = 0) stops it.
  const double h = kOrientationStep, span = 2.0 * kPi / n, g0 = 2.0 * kPi * best / n;
  const cplx rot_p = std::polar(1.0, -h), rot_m = std::conj(rot_p);  // e^{-i(g+h)} = e^{-ig} e^{-ih}
  auto slope_and_curvature = [&](double g) {
    const cplx e = std::polar(1.0, -g) * force;
    const double f0 = sigma * e.imag(), fp = sigma * (e * rot_p).imag(), fm = sigma * (e * rot_m).imag();
    const double slope = (fp - fm) / (2.0 * h), curv = (fp - 2.0 * f0 + fm) / (h * h);
    return std::pair{slope, curv < 0 ? curv : kNaN};
  };
  const roots::Root r = roots::newton_bounded(slope_and_curvature, g0, g0 - span, g0 + span,
                                              {{kOrientationTolerance, 0.0}, kOrientationIterations});
  return wrap(r.x);
}

double smallest_positive_root(double k2, double k1, double d) {
  // K2 x^2 - K1 x + D = 0 with D > 0. The root 2D / (K1 + sqrt(K1^2 - 4 K2 D)) is the
  // smaller positive one when K2 > 0 and the only positive one when K2 < 0; K2 = 0 gives D/K1.
  const double disc = k1 * k1 - 4.0 * k2 * d;
  if (disc < 0) return kNaN;
  const double q = k1 + std::sqrt(disc);
  if (!(q > 0)) return kNaN;
  return 2.0 * d / q;
}

RequiredOffset required_offset(const ResonantState& s, const FlightCondition& fc, int samples, DcgForm form) {
  RequiredOffset r;
  if (!s.ok) {
    r.dcg_m = kNaN;
    return r;
  }
  const double qA = fc.qbar_pa * fc.area_m2;
  r.cg_angle_rad = worst_cg_orientation(s.force_n, s.sigma, samples);
  r.k1 = s.sigma * std::imag(std::polar(1.0, -r.cg_angle_rad) * s.force_n);
  r.k2 = form == DcgForm::seed_linear
             ? 0.0
             : s.sigma * qA * s.c_n_slope * s.axial_n * std::imag(1.0 / s.den) / fc.pitch_inertia_kg_m2;
  r.max_retarding_nm = r.k2 > 0 ? r.k1 * r.k1 / (4.0 * r.k2) : kInf;
  r.damping_ratio = s.damping_pb != 0.0 ? -s.den.imag() / s.damping_pb : kNaN;
  // Torque surplus D_t = fins + damping + induced - Ix pdot_res, in the spin's sense.
  r.torque_surplus = s.sigma * (s.roll.fins_nm + s.roll.damping_nm + s.roll.induced_nm - fc.roll_inertia_kg_m2 * s.pdot);
  if (r.torque_surplus <= 0) {
    r.status = CgPointStatus::none_needed;
    r.dcg_m = 0.0;
    return r;
  }
  const double x = smallest_positive_root(r.k2, r.k1, r.torque_surplus);
  if (std::isnan(x)) {
    r.status = CgPointStatus::no_offset_holds;
    r.dcg_m = kNaN;
  } else {
    r.status = CgPointStatus::offset_required;
    r.dcg_m = x;
  }
  return r;
}

namespace {

// The bound of trim_out_of_range: for nonlinear aerodynamics the smallest top angle of the
// tables present (alpha_T bounds each plane's angle), and max_trim for any part that is
// still linear (no principal C_N or C_m table); for linear aerodynamics max_trim.
double trim_bound(const NonlinearAero& nl, bool nonlinear, double max_trim) {
  if (!nonlinear) return max_trim;
  double bound = (nl.c_n.present() && nl.c_m.present()) ? kInf : max_trim;
  for (const CoefficientTable* t : {&nl.c_n, &nl.c_m, &nl.c_xi, &nl.c_ni, &nl.c_yi, &nl.c_mi, &nl.c_nyi, &nl.c_li})
    if (t->present()) bound = std::min(bound, t->angle_rad.back());
  return bound;
}

}  // namespace

CgHistory::CgHistory(const Case& c, AeroModel model, const CgToleranceOptions& o)
    : flight_(c), options_(o), cant_(c.vehicle.fins.cant_rad), fins_(c.vehicle.fins.count) {
  gammas_ = o.gamma_family_rad.empty() ? std::vector<double>{0.0} : o.gamma_family_rad;
  nonlinear_ = model == AeroModel::nonlinear;
  trim_bound_rad_ = trim_bound(c.vehicle.nonlinear, nonlinear_, o.max_trim_rad);
  // Linear loads are invariant under rotation about the axis (spec 9.3: rotating every
  // asymmetry rotates xi_ss), so the family members are rotations of member 0.
  rotation_invariant_ = !nonlinear_;
  has_c_li_ = nonlinear_ && c.vehicle.nonlinear.c_li.present() && fins_ > 0;
  // The seed's steps may assemble the moment from LoadModel's coefficient accessors without
  // re-checking it at every time when the induced lateral forces (if any) act at the same
  // station as the principal ones: the C_N, C_m tables share moment_reference_x_m.
  // (tests/core/cg_tolerance_test checks the history against the verified assembly.)
  const NonlinearAero& nl = c.vehicle.nonlinear;
  const bool same_reference = (nl.c_n.present() && nl.c_m.present()) || (!nl.c_ni.present() && !nl.c_yi.present());
  if (nonlinear_ && options_.seed.assembly == SeedOptions::Assembly::verify && same_reference)
    options_.seed.assembly = SeedOptions::Assembly::trusted;
  for (double g : gammas_) {
    Asymmetries a = c.asymmetries;
    a.cg_offset_m = 0.0;  // alpha_R: the trim from the asymmetry without the c.g. offset
    a.c_m0_angle_rad += g;
    a.thrust_misalignment_angle_rad += g;
    a.nozzle_offset_angle_rad += g;
    theta_m_.push_back(a.c_m0_angle_rad);
    members_.emplace_back(c.vehicle, a, model);
    if (rotation_invariant_) break;
  }
}

double CgHistory::discontinuity_guard_s() const {
  return std::max(options_.discontinuity_guard_s, options_.derivative_step_s);
}

double CgHistory::alpha_star(const FlightCondition& fc) const {
  // alpha*: where C_lI(alpha_T, M) first changes sign above zero (seed glossary). The
  // induced accessor returns C_lI sin(N phi_a); phi_a = pi / (2N) makes the sine one.
  const LoadModel& l = members_.front();
  const double phi = kPi / (2.0 * fins_);
  // The sign class searched is that of -C_lI (C_lI < 0): a zero of C_lI counts with the
  // positive values, as in the seed's march.
  auto minus_c_li = [&](double a) { return -l.induced(fc, a, phi).c_l; };
  const roots::Bracket b = roots::scan_linear(minus_c_li, units::deg_to_rad(kAlphaStarFirstDeg),
                                              units::deg_to_rad(kAlphaStarLastDeg), {kAlphaStarIntervals});
  if (b.status != roots::Status::converged) return -1.0;
  const roots::Root r = roots::bisect(minus_c_li, b.lo, b.f_lo, b.hi, b.f_hi, {{0.0, 0.0}, kAlphaStarBisections});
  return r.x;
}

// sigma dp_res/dt along the trajectory: central, or on one side of a jump (the condition
// taken from that side), one-sided at the trajectory's ends.
double CgHistory::pdot_res(double t, double sigma, Side side) const {
  const double h = options_.derivative_step_s;
  const Limit lim = side == Side::before ? Limit::before : Limit::after;
  const double ta = side == Side::after ? t : std::max(t - h, flight_.t_begin());
  const double tb = side == Side::before ? t : std::min(t + h, flight_.t_end());
  if (!(tb > ta)) return 0.0;
  const bool seed = options_.seed_p_res;
  return sigma * (flight_.at(tb, lim).p_res(seed) - flight_.at(ta, lim).p_res(seed)) / (tb - ta);
}

// The validity guards (docs/physics.md §4, step 3), in order of precedence. They keep K1,
// K2 and D_t for the report and drop the number.
void CgHistory::apply_guards(RequiredOffset& o, double alpha_r, double t, Side side) const {
  if (!options_.validity_guards || o.status == CgPointStatus::no_trim) return;
  const double guard = discontinuity_guard_s();
  bool near_jump = false;
  if (side == Side::two_sided)
    for (double b : flight_.jumps()) near_jump |= std::fabs(t - b) <= guard;
  if (near_jump) o.status = CgPointStatus::discontinuity;
  // The denominator p b + pdot within the fraction of zero, or past it (the spin's rate of change
  // overwhelms the damping: the trim would lead instead of lag, and no steady trim settles).
  else if (!(o.damping_ratio >= options_.near_singular_fraction)) o.status = CgPointStatus::near_singular;
  else if (alpha_r > trim_bound_rad_) o.status = CgPointStatus::trim_out_of_range;
  else return;
  o.dcg_m = kNaN;
}

// One family member at one time. Hint for the seed's search: this member extrapolated from
// the two previous times, else at the previous time, else the member before at this time;
// the spread is its typical relative error on a smooth history (extrapolated ~0.03%,
// previous ~1.4% on the benchmark's 0.1 s).
CgFamilyValue CgHistory::member_value(std::size_t j, const FlightCondition& fc, double sigma, double p_res, double pdot,
                                      const CgTimePoint& pt, const CgTimePoint* previous,
                                      const CgTimePoint* before) const {
  CgFamilyValue v;
  v.gamma_rad = gammas_[j];
  auto trimmed = [j](const CgTimePoint* q) {
    return q && j < q->family.size() && q->family[j].offset.status != CgPointStatus::no_trim;
  };
  double hint = 0.0, spread = 0.02;
  if (trimmed(previous)) {
    hint = previous->family[j].alpha_r;
    if (trimmed(before) && previous->time_s > before->time_s) {
      const double slope = (hint - before->family[j].alpha_r) / (previous->time_s - before->time_s);
      const double extrapolated = hint + slope * (pt.time_s - previous->time_s);
      if (extrapolated > 0.5 * hint && extrapolated < 2.0 * hint) {
        hint = extrapolated;
        spread = 0.002;
      }
    }
  } else if (j > 0 && pt.family[j - 1].offset.status != CgPointStatus::no_trim) {
    hint = pt.family[j - 1].alpha_r;
  }
  const ResonantState s = resonant_state(members_[j], fc, sigma, p_res, pdot, options_.seed, hint, spread);
  v.offset = required_offset(s, fc, options_.orientation_samples, options_.dcg_form);
  if (!s.ok) {
    v.message = s.message;
  } else {
    v.alpha_r = std::abs(s.xi);
    v.phase = std::arg(s.xi / std::polar(1.0, theta_m_[j]));
    v.induced_roll_nm = s.roll.induced_nm;
    v.p_res = s.p;
  }
  v.clamps = s.clamps;
  apply_guards(v.offset, v.alpha_r, pt.time_s, pt.side);
  // The seed's search that found no trim inside the tables' angle range (it left them): the
  // trim lies beyond the range the tables describe.
  if (options_.validity_guards && !s.ok && nonlinear_ && (s.clamps & kClampNonlinearAngle)) {
    v.offset.status = CgPointStatus::trim_out_of_range;
    v.message += " (the search left the tables' angle range)";
  }
  return v;
}

CgTimePoint CgHistory::at(double t, const CgTimePoint* previous, const CgTimePoint* before, Side side) const {
  CgTimePoint pt;
  pt.time_s = t;
  pt.side = side;
  const FlightCondition fc = flight_.at(t, side == Side::before ? Limit::before : Limit::after);
  const double p_ss = fc.p_ss(cant_);
  const double sigma = (std::isfinite(p_ss) && p_ss < 0) ? -1.0 : 1.0;
  const double p_res = fc.p_res(options_.seed_p_res);
  pt.p_ss = p_ss;
  pt.p_ratio = p_res > 0 ? std::fabs(p_ss) / p_res : kNaN;
  const double pdot = pdot_res(t, sigma, side);
  pt.pdot_res = pdot;
  pt.p_res = sigma * p_res;
  pt.clamps = fc.clamps;
  if (options_.criterion == CgCriterion::gamma_intersection && has_c_li_) pt.alpha_star = alpha_star(fc);
  pt.family.reserve(gammas_.size());
  for (std::size_t j = 0; j < gammas_.size(); ++j) {
    if (rotation_invariant_ && j > 0) {
      CgFamilyValue v = pt.family.front();
      v.gamma_rad = gammas_[j];
      v.offset.cg_angle_rad = wrap(v.offset.cg_angle_rad + gammas_[j] - gammas_[0]);
      pt.family.push_back(v);
      continue;
    }
    pt.family.push_back(member_value(j, fc, sigma, p_res, pdot, pt, previous, before));
    const CgFamilyValue& v = pt.family.back();
    pt.clamps |= v.clamps;
    if (j == 0 && v.offset.status != CgPointStatus::no_trim) pt.p_res = v.p_res;
  }
  return pt;
}

}  // namespace rollres::core
