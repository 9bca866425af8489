#include "core/cg_tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/linear_trim.hpp"
#include "core/motion.hpp"
#include "core/units.hpp"

namespace rollres::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = units::kPi;

double wrap(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

bool usable(CgPointStatus s) { return s == CgPointStatus::offset_required || s == CgPointStatus::none_needed; }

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

const char* to_string(CgPointStatus s) {
  switch (s) {
    case CgPointStatus::offset_required: return "offset_required";
    case CgPointStatus::none_needed: return "none_needed";
    case CgPointStatus::no_offset_holds: return "no_offset_holds";
    case CgPointStatus::no_trim: return "no_trim";
  }
  return "unknown";
}

const char* to_string(CgStatus s) {
  switch (s) {
    case CgStatus::ok: return "ok";
    case CgStatus::no_resonance: return "no_resonance";
    case CgStatus::no_offset_holds: return "no_offset_holds";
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
  // one sample spacing of it (the maximum is flat: the slope locates it sharply).
  const double h = 1e-3, span = 2.0 * kPi / n, g0 = 2.0 * kPi * best / n;
  const cplx rot_p = std::polar(1.0, -h), rot_m = std::conj(rot_p);  // e^{-i(g+h)} = e^{-ig} e^{-ih}
  double g = g0;
  for (int it = 0; it < 8; ++it) {
    const cplx e = std::polar(1.0, -g) * force;
    const double f0 = sigma * e.imag(), fp = sigma * (e * rot_p).imag(), fm = sigma * (e * rot_m).imag();
    const double slope = (fp - fm) / (2.0 * h), curv = (fp - 2.0 * f0 + fm) / (h * h);
    if (!(curv < 0)) break;
    const double dg = -slope / curv;
    g = std::clamp(g + dg, g0 - span, g0 + span);
    if (std::fabs(dg) < 1e-13) break;
  }
  return wrap(g);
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
  if (!s.ok) return r;
  const double qA = fc.qbar_pa * fc.area_m2;
  r.cg_angle_rad = worst_cg_orientation(s.force_n, s.sigma, samples);
  r.k1 = s.sigma * std::imag(std::polar(1.0, -r.cg_angle_rad) * s.force_n);
  r.k2 = form == DcgForm::seed_linear
             ? 0.0
             : s.sigma * qA * s.c_n_slope * s.axial_n * std::imag(1.0 / s.den) / fc.pitch_inertia_kg_m2;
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

CgHistory::CgHistory(const Case& c, AeroModel model, const CgToleranceOptions& o)
    : flight_(c), options_(o), cant_(c.vehicle.fins.cant_rad), fins_(c.vehicle.fins.count) {
  gammas_ = o.gamma_family_rad.empty() ? std::vector<double>{0.0} : o.gamma_family_rad;
  nonlinear_ = model == AeroModel::nonlinear;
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

double CgHistory::alpha_star(const FlightCondition& fc) const {
  // alpha*: where C_lI(alpha_T, M) first changes sign above zero (seed glossary). The
  // induced accessor returns C_lI sin(N phi_a); phi_a = pi / (2N) makes the sine one.
  const LoadModel& l = members_.front();
  const double phi = kPi / (2.0 * fins_);
  auto c_li = [&](double a) { return l.induced(fc, a, phi).c_l; };
  const double step = units::deg_to_rad(0.1), top = units::deg_to_rad(90.0);
  double a0 = step * 0.5, v0 = c_li(a0);
  for (double a1 = a0 + step; a1 <= top; a0 = a1, a1 += step) {
    const double v1 = c_li(a1);
    if (v0 == 0.0) return a0;
    if ((v0 < 0) != (v1 < 0)) {
      double lo = a0, hi = a1, vlo = v0;
      for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (lo + hi), vm = c_li(m);
        if ((vm < 0) == (vlo < 0)) { lo = m; vlo = vm; } else { hi = m; }
      }
      return 0.5 * (lo + hi);
    }
    v0 = v1;
  }
  return -1.0;
}

CgTimePoint CgHistory::at(double t, const CgTimePoint* previous, const CgTimePoint* before) const {
  CgTimePoint pt;
  pt.time_s = t;
  const FlightCondition fc = flight_.at(t);
  const double p_ss = fc.p_ss(cant_);
  const double sigma = (std::isfinite(p_ss) && p_ss < 0) ? -1.0 : 1.0;
  const double p_res = fc.p_res(options_.seed_p_res);
  pt.p_ss = p_ss;
  pt.p_ratio = p_res > 0 ? std::fabs(p_ss) / p_res : kNaN;
  // pdot_res: central difference of sigma p_res(t) along the trajectory, one-sided at its ends.
  const double h = options_.derivative_step_s;
  const double ta = std::max(t - h, flight_.t_begin()), tb = std::min(t + h, flight_.t_end());
  const double pdot =
      tb > ta ? sigma * (flight_.at(tb).p_res(options_.seed_p_res) - flight_.at(ta).p_res(options_.seed_p_res)) / (tb - ta)
              : 0.0;
  pt.pdot_res = pdot;
  pt.p_res = sigma * p_res;
  if (options_.criterion == CgCriterion::gamma_intersection && has_c_li_) pt.alpha_star = alpha_star(fc);
  pt.family.reserve(gammas_.size());
  for (std::size_t j = 0; j < gammas_.size(); ++j) {
    CgFamilyValue v;
    v.gamma_rad = gammas_[j];
    if (rotation_invariant_ && j > 0) {
      v = pt.family.front();
      v.gamma_rad = gammas_[j];
      v.offset.cg_angle_rad = wrap(v.offset.cg_angle_rad + gammas_[j] - gammas_[0]);
      pt.family.push_back(v);
      continue;
    }
    // Hint: this member extrapolated from the two previous times, else at the previous
    // time, else the member before at this time; the spread is its typical relative error
    // on a smooth history (extrapolated ~0.03%, previous ~1.4% on the benchmark's 0.1 s).
    auto trimmed = [j](const CgTimePoint* q) {
      return q && j < q->family.size() && q->family[j].offset.status != CgPointStatus::no_trim;
    };
    double hint = 0.0, spread = 0.02;
    if (trimmed(previous)) {
      hint = previous->family[j].alpha_r;
      if (trimmed(before) && previous->time_s > before->time_s) {
        const double slope = (hint - before->family[j].alpha_r) / (previous->time_s - before->time_s);
        const double extrapolated = hint + slope * (t - previous->time_s);
        if (extrapolated > 0.5 * hint && extrapolated < 2.0 * hint) {
          hint = extrapolated;
          spread = 0.002;
        }
      }
    } else if (j > 0 && pt.family[j - 1].offset.status != CgPointStatus::no_trim) {
      hint = pt.family[j - 1].alpha_r;
    }
    const ResonantState s = resonant_state(members_[j], fc, sigma, p_res, pdot, options_.seed, hint, spread);
    pt.clamps |= s.clamps | fc.clamps;
    if (j == 0 && s.ok) pt.p_res = s.p;
    v.offset = required_offset(s, fc, options_.orientation_samples, options_.dcg_form);
    if (!s.ok) {
      v.message = s.message;
    } else {
      v.alpha_r = std::abs(s.xi);
      v.phase = std::arg(s.xi / std::polar(1.0, theta_m_[j]));
      v.induced_roll_nm = s.roll.induced_nm;
    }
    pt.family.push_back(v);
  }
  return pt;
}

namespace {

struct Best {
  double dcg = std::numeric_limits<double>::infinity();
  double time = 0, angle = 0;
  std::size_t index = 0;
  CgPointStatus status = CgPointStatus::no_trim;
  bool found = false;
};

void consider(Best& b, const CgTimePoint& pt) {
  for (std::size_t j = 0; j < pt.family.size(); ++j) {
    const RequiredOffset& o = pt.family[j].offset;
    if (!usable(o.status) || !(o.dcg_m < b.dcg)) continue;
    b = {o.dcg_m, pt.time_s, o.cg_angle_rad, j, o.status, true};
  }
}

}  // namespace

namespace {

// The nominal resonance crossing (docs/physics.md §4): where the spin of the vehicle without
// asymmetries first reaches p_res, from p_ss(t) or from a motion run; and the closest
// approach of |p|/p_res to 1.
void find_crossing(const Case& c, AeroModel model, const CgToleranceOptions& o, const FlightModel& fm,
                   CgToleranceResult& res) {
  const double t0 = fm.t_begin(), t1 = fm.t_end();
  auto ratio = [&](double t) {
    const FlightCondition fc = fm.at(t);
    const double pr = fc.p_res(o.seed_p_res), ps = fc.p_ss(c.vehicle.fins.cant_rad);
    return (pr > 0 && std::isfinite(ps)) ? std::fabs(ps) / pr : kNaN;
  };
  if (o.crossing_from_motion) {
    // The symmetric vehicle (no asymmetries) spun up from rest by the motion option; the
    // first refined crossing of |p|/p_res through 1 is the nominal one.
    Case sym = c;
    sym.asymmetries = Asymmetries{};
    MotionOptions mo;
    mo.t_start_s = t0;
    mo.t_end_s = t1;
    mo.output_interval_s = std::max((t1 - t0) / 1000.0, 1e-3);
    mo.seed_p_res = o.seed_p_res;
    mo.max_simulated_time_s = std::max(mo.max_simulated_time_s, t1 - t0);
    const MotionResult run = simulate_motion(sym, model, mo);
    res.clamps |= run.clamps;
    res.closest_ratio = run.lock_in.closest_ratio;
    if (!run.lock_in.crossings_s.empty()) {
      res.crossing_found = true;
      res.crossing_time_s = run.lock_in.crossings_s.front();
      res.closest_ratio = 1.0;
      res.closest_time_s = res.crossing_time_s;
    }
  } else {
    const std::vector<double>& tt = fm.trajectory_times();
    double prev_t = tt.front(), prev_r = ratio(prev_t);
    double closest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < tt.size(); ++i) {
      const double r = i == 0 ? prev_r : ratio(tt[i]);
      if (std::isfinite(r) && std::fabs(r - 1.0) < closest) {
        closest = std::fabs(r - 1.0);
        res.closest_ratio = r;
        res.closest_time_s = tt[i];
      }
      if (std::isfinite(r) && r >= 1.0) {
        res.crossing_found = true;
        if (i == 0 || !std::isfinite(prev_r)) {
          res.crossing_time_s = tt[i];
        } else {
          double lo = prev_t, hi = tt[i];
          for (int k = 0; k < 60; ++k) {
            const double m = 0.5 * (lo + hi), rm = ratio(m);
            if (std::isfinite(rm) && rm >= 1.0) hi = m; else lo = m;
          }
          res.crossing_time_s = hi;
        }
        res.closest_ratio = 1.0;
        res.closest_time_s = res.crossing_time_s;
        break;
      }
      prev_t = tt[i];
      prev_r = r;
    }
  }
}

// The meetings of the family's curves, alpha_R(t) = alpha*(t) (seed 4.5), located on the
// history and refined by bisection in t.
void find_meetings(const CgHistory& hist, CgToleranceResult& res) {
  // Meetings of the family: alpha_R(t) = alpha*(t), found on the history and refined.
  auto g = [](const CgTimePoint& p) {
    const auto& f = p.family.front();
    return (p.alpha_star > 0 && f.offset.status != CgPointStatus::no_trim) ? f.alpha_r - p.alpha_star : kNaN;
  };
  for (std::size_t i = 0; i + 1 < res.history.size(); ++i) {
    const double ga = g(res.history[i]), gb = g(res.history[i + 1]);
    if (!std::isfinite(ga) || !std::isfinite(gb) || (ga < 0) == (gb < 0)) continue;
    double lo = res.history[i].time_s, hi = res.history[i + 1].time_s, glo = ga;
    CgTimePoint at = res.history[i];
    for (int k = 0; k < 50 && hi - lo > 1e-10 * std::max(1.0, std::fabs(hi)); ++k) {
      const double m = 0.5 * (lo + hi);
      at = hist.at(m);
      const double gm = g(at);
      if (!std::isfinite(gm)) break;
      if ((gm < 0) == (glo < 0)) { lo = m; glo = gm; } else { hi = m; }
    }
    CgIntersection x;
    x.time_s = at.time_s;
    x.alpha_r = at.family.front().alpha_r;
    x.alpha_star = at.alpha_star;
    double lo_d = std::numeric_limits<double>::infinity(), hi_d = -lo_d;
    for (std::size_t j = 0; j < at.family.size(); ++j) {
      const RequiredOffset& ro = at.family[j].offset;
      if (!usable(ro.status)) continue;
      if (ro.dcg_m < lo_d) {
        lo_d = ro.dcg_m;
        x.gamma_index = j;
        x.status = ro.status;
      }
      hi_d = std::max(hi_d, ro.dcg_m);
    }
    x.dcg_m = std::isfinite(lo_d) ? lo_d : kNaN;
    x.family_spread_m = std::isfinite(lo_d) ? hi_d - lo_d : kNaN;
    if (!std::isfinite(lo_d)) x.status = at.family.front().offset.status;
    res.intersections.push_back(x);
  }
}

}  // namespace

CgToleranceResult cg_tolerance(const Case& c, AeroModel model, const CgToleranceOptions& o) {
  CgToleranceResult res;
  const CgHistory hist(c, model, o);
  const FlightModel& fm = hist.flight();
  const double t0 = fm.t_begin(), t1 = fm.t_end();
  std::vector<double> grid = o.times_s.empty() ? fm.trajectory_times() : o.times_s;
  for (double t : grid)
    if (!(t >= t0 && t <= t1)) throw std::invalid_argument("a time point lies outside the trajectory");
  std::sort(grid.begin(), grid.end());
  if (o.window_start_s && !(*o.window_start_s >= t0 && *o.window_start_s <= t1))
    throw std::invalid_argument("the window start lies outside the trajectory");
  if (o.window_end_s && !(*o.window_end_s >= t0 && *o.window_end_s <= t1))
    throw std::invalid_argument("the window end lies outside the trajectory");

  find_crossing(c, model, o, fm, res);
  if (!res.crossing_found && !o.window_start_s) {
    res.status = CgStatus::no_resonance;
    res.message = std::string(o.crossing_from_motion ? "in the motion run" : "at its quasi-steady value") +
                  " the spin never reaches p_res: no resonance (closest approach p/p_res = " +
                  std::to_string(res.closest_ratio) + ")";
    res.tolerance_m = kNaN;
    return res;
  }
  res.window_start_s = o.window_start_s ? *o.window_start_s : res.crossing_time_s;
  res.window_end_s = o.window_end_s ? *o.window_end_s : t1;
  if (res.window_end_s < res.window_start_s) throw std::invalid_argument("the window ends before it starts");

  std::vector<double> pts{res.window_start_s};
  for (double t : grid)
    if (t > res.window_start_s && t < res.window_end_s) pts.push_back(t);
  if (res.window_end_s > res.window_start_s) pts.push_back(res.window_end_s);
  res.history.reserve(pts.size());
  for (double t : pts) {
    const std::size_t n = res.history.size();
    res.history.push_back(hist.at(t, n > 0 ? &res.history[n - 1] : nullptr, n > 1 ? &res.history[n - 2] : nullptr));
    res.clamps |= res.history.back().clamps;
  }

  Best minimum;
  for (const auto& pt : res.history) consider(minimum, pt);

  Best chosen = minimum;
  res.criterion_used = CgCriterion::minimum;
  if (o.criterion == CgCriterion::gamma_intersection) {
    find_meetings(hist, res);
    Best meet;
    for (const auto& x : res.intersections) {
      if (!std::isfinite(x.dcg_m) || !(x.dcg_m < meet.dcg)) continue;
      const CgTimePoint at = hist.at(x.time_s);
      meet = {x.dcg_m, x.time_s, at.family[x.gamma_index].offset.cg_angle_rad, x.gamma_index, x.status, true};
    }
    if (meet.found) {
      chosen = meet;
      res.criterion_used = CgCriterion::gamma_intersection;
      res.criterion_message = res.intersections.size() > 1
                                  ? "the family's curves meet more than once; the lowest meeting sets the tolerance"
                                  : "the family's curves meet where alpha_R = alpha*; that meeting sets the tolerance";
    } else {
      res.fell_back = true;
      res.criterion_message = std::string(hist.has_c_li_ ? "alpha_R never equals alpha* in the window"
                                                          : "there is no induced roll table (C_lI), so no alpha*") +
                              ": no meeting of the family's curves; fell back to the minimum";
    }
  } else {
    res.criterion_message = "the minimum of dcg_req over the family and the window";
  }
  if (!chosen.found) {
    res.status = CgStatus::no_offset_holds;
    res.message = "no c.g. offset can hold resonance at any time in the window";
    res.tolerance_m = kNaN;
    return res;
  }
  res.status = CgStatus::ok;
  res.tolerance_m = chosen.dcg;
  res.tolerance_time_s = chosen.time;
  res.tolerance_gamma_index = chosen.index;
  res.tolerance_cg_angle_rad = chosen.angle;
  res.tolerance_point_status = chosen.status;
  res.message = chosen.status == CgPointStatus::none_needed
                    ? "the fins cannot drive the spin through resonance at some time in the window even without an offset: the tolerance is zero"
                    : "the c.g. offset below which no steady resonance can be held in the window";
  return res;
}

}  // namespace rollres::core
