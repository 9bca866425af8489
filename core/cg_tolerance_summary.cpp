// DELCG over the analysis window (docs/physics.md §4): the nominal crossing, the history
// with each side of a jump evaluated one-sidedly, the tolerance by its criterion with what
// it rests on, the refinement around the minimizing time, fragile_tolerance, and the lock-in
// margin when no valid time holds an offset. The time point itself is cg_tolerance.cpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/cg_tolerance.hpp"
#include "core/cg_tolerance_stability.hpp"
#include "core/format.hpp"
#include "core/motion.hpp"
#include "core/roots.hpp"

namespace rollres::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSpanFraction = 1.1;    // the span around the minimum: dcg_req within 10% of it
constexpr std::size_t kFewSamples = 3;  // fragile_tolerance below this many samples in the run
constexpr int kStatusCount = 7;          // CgPointStatus values
// The nominal crossing between two trajectory times: 60 halvings (the bracket shrinks to
// 2^-60 of the interval, or to two adjacent doubles first), the time where the ratio holds.
constexpr int kCrossingBisections = 60;
// A meeting alpha_R = alpha*: bisection in t until the bracket is within 1e-10 max(1, |t|) s.
constexpr roots::Tolerance kMeetingTolerance{0.0, 1e-10, 1.0};
constexpr int kMeetingBisections = 50;

struct Best {
  double dcg = std::numeric_limits<double>::infinity();
  double time = 0, angle = 0;
  Side side = Side::two_sided;
  std::size_t index = 0;
  CgPointStatus status = CgPointStatus::no_trim;
  bool found = false;
};

bool consider(Best& b, const CgTimePoint& pt) {
  bool better = false;
  for (std::size_t j = 0; j < pt.family.size(); ++j) {
    const RequiredOffset& o = pt.family[j].offset;
    if (!holds_offset(o.status) || !(o.dcg_m < b.dcg)) continue;
    b = {o.dcg_m, pt.time_s, o.cg_angle_rad, pt.side, j, o.status, true};
    better = true;
  }
  return better;
}

bool stop(const CgToleranceOptions& o) { return o.cancel && o.cancel->load(std::memory_order_relaxed); }

bool same_time(double a, double b) { return std::fabs(a - b) <= 1e-9 * (1.0 + std::fabs(b)); }

// The nominal resonance crossing from a motion run of the symmetric vehicle (no
// asymmetries) spun up from rest: its first refined crossing of |p|/p_res through 1.
void crossing_from_motion(const Case& c, AeroModel model, const CgToleranceOptions& o, const FlightModel& fm,
                          CgToleranceResult& res) {
  Case sym = c;
  sym.asymmetries = Asymmetries{};
  const double t0 = fm.t_begin(), t1 = fm.t_end();
  MotionOptions mo;
  mo.t_start_s = t0;
  mo.t_end_s = t1;
  mo.output_interval_s = std::max((t1 - t0) / 1000.0, 1e-3);
  mo.seed_p_res = o.seed_p_res;
  mo.max_simulated_time_s = std::max(mo.max_simulated_time_s, t1 - t0);
  mo.cancel = o.cancel;
  const MotionResult run = simulate_motion(sym, model, mo);
  res.clamps |= run.clamps;
  res.closest_ratio = run.lock_in.closest_ratio;
  if (!run.lock_in.crossings_s.empty()) {
    res.crossing_found = true;
    res.crossing_time_s = run.lock_in.crossings_s.front();
    res.closest_ratio = 1.0;
    res.closest_time_s = res.crossing_time_s;
  }
}

// The nominal resonance crossing (docs/physics.md §4): where the spin of the vehicle without
// asymmetries first reaches p_res, from p_ss(t) (bisection between trajectory points) or from
// a motion run; and the closest approach of |p|/p_res to 1.
void find_crossing(const Case& c, AeroModel model, const CgToleranceOptions& o, const FlightModel& fm,
                   CgToleranceResult& res) {
  if (o.crossing_from_motion) return crossing_from_motion(c, model, o, fm, res);
  auto ratio = [&](double t) {
    const FlightCondition fc = fm.at(t);
    const double pr = fc.p_res(o.seed_p_res), ps = fc.p_ss(c.vehicle.fins.cant_rad);
    return (pr > 0 && std::isfinite(ps)) ? std::fabs(ps) / pr : kNaN;
  };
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
        auto reached = [&](double t) {
          const double r_t = ratio(t);
          return std::isfinite(r_t) && r_t >= 1.0;
        };
        res.crossing_time_s = roots::bisect_boundary(reached, prev_t, false, tt[i], true,
                                                     {{0.0, 0.0}, kCrossingBisections}).hi;
      }
      res.closest_ratio = 1.0;
      res.closest_time_s = res.crossing_time_s;
      return;
    }
    prev_t = tt[i];
    prev_r = r;
  }
}

// The history's times: the window's ends and the grid inside it, with each jump inside the
// window evaluated on both sides (a grid time at a jump is replaced by the pair; one at the
// window's start or end keeps the side inside the window).
std::vector<std::pair<double, Side>> history_times(const std::vector<double>& grid, const std::vector<double>& jumps,
                                                   double w0, double w1) {
  auto jump_at = [&](double t) {
    for (double b : jumps)
      if (same_time(t, b)) return true;
    return false;
  };
  std::vector<std::pair<double, Side>> pts;
  pts.emplace_back(w0, jump_at(w0) ? Side::after : Side::two_sided);
  for (double t : grid)
    if (t > w0 && t < w1 && !jump_at(t)) pts.emplace_back(t, Side::two_sided);
  for (double b : jumps)
    if (b > w0 && b < w1 && !same_time(b, w0) && !same_time(b, w1)) {
      pts.emplace_back(b, Side::before);
      pts.emplace_back(b, Side::after);
    }
  if (w1 > w0) pts.emplace_back(w1, jump_at(w1) ? Side::before : Side::two_sided);
  auto rank = [](Side s) { return s == Side::before ? 0 : s == Side::two_sided ? 1 : 2; };
  std::stable_sort(pts.begin(), pts.end(), [&](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && rank(a.second) < rank(b.second));
  });
  return pts;
}

// The meetings of the family's curves, alpha_R(t) = alpha*(t) (seed 4.5), located on the
// history between valid two-sided neighbours and refined by bisection in t.
void find_meetings(const CgHistory& hist, CgToleranceResult& res) {
  auto g = [](const CgTimePoint& p) {
    const auto& f = p.family.front();
    const bool valid = f.offset.status != CgPointStatus::no_trim && !guarded(f.offset.status);
    return (p.alpha_star > 0 && valid) ? f.alpha_r - p.alpha_star : kNaN;
  };
  for (std::size_t i = 0; i + 1 < res.history.size() && !stop(hist.options()); ++i) {
    const double ga = g(res.history[i]), gb = g(res.history[i + 1]);
    if (!std::isfinite(ga) || !std::isfinite(gb) || (ga < 0) == (gb < 0)) continue;
    const double lo = res.history[i].time_s, hi = res.history[i + 1].time_s;
    if (!(hi > lo)) continue;  // the two sides of a jump
    // On -g: a zero of g counts with its positive values. The meeting is the last point evaluated.
    CgTimePoint at = res.history[i];
    auto minus_g = [&](double t) {
      at = hist.at(t);
      const double v = g(at);
      return std::isfinite(v) ? -v : kNaN;
    };
    roots::bisect(minus_g, lo, -ga, hi, -gb, {kMeetingTolerance, kMeetingBisections, hist.options().cancel});
    CgIntersection x;
    x.time_s = at.time_s;
    x.alpha_r = at.family.front().alpha_r;
    x.alpha_star = at.alpha_star;
    double lo_d = std::numeric_limits<double>::infinity(), hi_d = -lo_d;
    for (std::size_t j = 0; j < at.family.size(); ++j) {
      const RequiredOffset& ro = at.family[j].offset;
      if (!holds_offset(ro.status)) continue;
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

// Around member j's minimum at i_min: the run of valid points holding an offset and, inside
// it, the span where dcg_req <= 1.1 min; neither crosses from one side of a jump to the other.
void run_and_span(const std::vector<CgTimePoint>& h, std::size_t j, std::size_t i_min, CgSupport& s) {
  auto holds = [&](std::size_t i) { return holds_offset(h[i].family[j].offset.status); };
  auto near_min = [&](std::size_t i) { return holds(i) && h[i].family[j].offset.dcg_m <= kSpanFraction * s.min_dcg_m; };
  auto across_jump = [&](std::size_t a) { return h[a].side == Side::before && h[a + 1].side == Side::after; };
  auto extent = [&](auto&& in) {
    std::size_t lo = i_min, hi = i_min;
    while (lo > 0 && !across_jump(lo - 1) && in(lo - 1)) --lo;
    while (hi + 1 < h.size() && !across_jump(hi) && in(hi + 1)) ++hi;
    return std::pair{lo, hi};
  };
  const auto [lo, hi] = extent(holds);
  s.run_samples = hi - lo + 1;
  s.run_start_s = h[lo].time_s;
  s.run_end_s = h[hi].time_s;
  for (std::size_t i = lo; i <= hi; ++i) s.run_one_sided |= h[i].side != Side::two_sided;
  s.open_before = lo == 0;
  s.open_after = hi + 1 == h.size();
  if (!s.open_before) s.bounded_before = h[lo - 1].family[j].offset.status;
  if (!s.open_after) s.bounded_after = h[hi + 1].family[j].offset.status;
  s.run_one_sided |= (!s.open_before && (s.bounded_before == CgPointStatus::discontinuity || across_jump(lo - 1))) ||
                     (!s.open_after && (s.bounded_after == CgPointStatus::discontinuity || across_jump(hi)));
  const auto [a, b] = extent(near_min);
  s.span_samples = b - a + 1;
  s.span_start_s = h[a].time_s;
  s.span_end_s = h[b].time_s;
}

// What member j's minimum over the history rests on.
CgSupport support_of(const std::vector<CgTimePoint>& h, std::size_t j) {
  CgSupport s;
  s.samples = h.size();
  s.status_counts.assign(kStatusCount, 0);
  s.min_dcg_m = kNaN;
  std::size_t i_min = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const RequiredOffset& o = h[i].family[j].offset;
    ++s.status_counts[static_cast<std::size_t>(o.status)];
    if (!holds_offset(o.status)) continue;
    ++s.holding;
    if (!(o.dcg_m >= s.min_dcg_m)) {
      s.min_dcg_m = o.dcg_m;
      i_min = i;
    }
  }
  s.fraction = s.samples ? static_cast<double>(s.holding) / static_cast<double>(s.samples) : 0.0;
  if (s.holding == 0) return s;
  s.min_time_s = h[i_min].time_s;
  s.min_side = h[i_min].side;
  run_and_span(h, j, i_min, s);
  return s;
}

// Refines the grid around the minimizing time (criterion minimum): midpoints between the
// best time and its bracket, narrowing on the best, until a pass changes the tolerance by
// less than refine_change (at least two passes). Points near a jump are set aside by the
// guards like any other, so they cannot lower the tolerance.
void refine(const CgHistory& hist, Best& best, std::size_t history_index, CgToleranceResult& res) {
  const CgToleranceOptions& o = hist.options();
  const std::vector<CgTimePoint>& h = res.history;
  CgRefinement& rf = res.refinement;
  rf.grid_tolerance_m = best.dcg;
  if (!o.refine || !(best.dcg > 0)) return;
  double lo = history_index > 0 && best.side != Side::after ? h[history_index - 1].time_s : best.time;
  double hi = history_index + 1 < h.size() && best.side != Side::before ? h[history_index + 1].time_s : best.time;
  for (int pass = 1; pass <= o.refine_max_passes && !stop(o); ++pass) {
    const double before = best.dcg, t_best = best.time;
    int evaluated = 0;
    double moved_to = t_best;
    for (double m : {0.5 * (lo + t_best), 0.5 * (t_best + hi)}) {
      if (!(m > lo && m < hi) || same_time(m, t_best)) continue;
      rf.points.push_back(hist.at(m));
      res.clamps |= rf.points.back().clamps;
      ++evaluated;
      if (consider(best, rf.points.back())) moved_to = m;
    }
    if (evaluated == 0) break;
    if (moved_to < t_best) {
      hi = t_best;
    } else if (moved_to > t_best) {
      lo = t_best;
    } else {
      lo = 0.5 * (lo + t_best);
      hi = 0.5 * (t_best + hi);
    }
    rf.passes = pass;
    rf.last_change = (before - best.dcg) / before;
    if (pass >= 2 && rf.last_change < o.refine_change) {
      rf.converged = true;
      break;
    }
  }
}

// The lock-in margin over the valid points: the closest approach of K1^2/(4 K2) to D_t.
CgLockInMargin lock_in_margin(const std::vector<CgTimePoint>& h) {
  CgLockInMargin m;
  for (const CgTimePoint& pt : h)
    for (std::size_t j = 0; j < pt.family.size(); ++j) {
      const RequiredOffset& o = pt.family[j].offset;
      if (o.status != CgPointStatus::no_offset_holds || !std::isfinite(o.max_retarding_nm) || !(o.torque_surplus > 0))
        continue;
      const double ratio = o.max_retarding_nm / o.torque_surplus;
      if (m.found && !(ratio > m.ratio)) continue;
      m = {true, pt.time_s, pt.side, j, ratio, o.max_retarding_nm, o.torque_surplus};
    }
  return m;
}

std::string count_text(const CgSupport& s) {
  std::string out;
  for (int k = 0; k < kStatusCount; ++k) {
    const std::size_t n = s.status_counts[static_cast<std::size_t>(k)];
    if (n == 0) continue;
    out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + to_string(static_cast<CgPointStatus>(k));
  }
  return out;
}

void no_offset_anywhere(CgToleranceResult& res) {
  res.status = CgStatus::no_offset_holds_anywhere;
  res.tolerance_m = kNaN;
  res.margin = lock_in_margin(res.history);
  const CgSupport& s = res.support.at(res.margin.found ? res.margin.gamma_index : 0);
  res.message = "no c.g. offset can hold steady resonance at any valid time in the window (of " +
                std::to_string(s.samples) + " points: " + count_text(s) + ")";
  if (res.margin.found)
    res.message += "; closest approach at t = " + format_number(res.margin.time_s, 6) +
                   " s: the largest retarding torque of any offset, K1^2/(4 K2) = " +
                   format_number(res.margin.max_retarding_nm, 4) + " N m, against the surplus D_t = " +
                   format_number(res.margin.torque_surplus_nm, 4) + " N m (ratio " + format_number(res.margin.ratio, 4) + ")";
  else
    res.message += "; no valid point bounds the retarding torque, so no lock-in margin is given";
}

void judge_fragility(CgToleranceResult& res) {
  if (res.criterion_used != CgCriterion::minimum) return;
  const CgSupport& s = res.support.at(res.tolerance_gamma_index);
  std::string why;
  if (s.run_samples < kFewSamples)
    why = "it rests on " + std::to_string(s.run_samples) + " valid sample" + (s.run_samples == 1 ? "" : "s") +
          " holding an offset (fewer than " + std::to_string(kFewSamples) + ")";
  if (s.run_one_sided)
    why += std::string(why.empty() ? "it" : "; it") + " rests on one side of a jump in thrust or mass";
  res.fragile = !why.empty();
  res.fragile_reason = why;
}

void choose_criterion(const CgHistory& hist, const CgToleranceOptions& o, Best& chosen, CgToleranceResult& res) {
  res.criterion_used = CgCriterion::minimum;
  if (o.criterion != CgCriterion::gamma_intersection) {
    res.criterion_message = "the minimum of dcg_req over the family and the window";
    return;
  }
  find_meetings(hist, res);
  Best meet;
  for (const auto& x : res.intersections) {
    if (!std::isfinite(x.dcg_m) || !(x.dcg_m < meet.dcg)) continue;
    const CgTimePoint at = hist.at(x.time_s);
    meet = {x.dcg_m, x.time_s, at.family[x.gamma_index].offset.cg_angle_rad, Side::two_sided, x.gamma_index, x.status, true};
  }
  if (meet.found) {
    chosen = meet;
    res.criterion_used = CgCriterion::gamma_intersection;
    res.criterion_message = res.intersections.size() > 1
                                ? "the family's curves meet more than once; the lowest meeting sets the tolerance"
                                : "the family's curves meet where alpha_R = alpha*; that meeting sets the tolerance";
  } else {
    res.fell_back = true;
    res.criterion_message = std::string(hist.has_induced_roll() ? "alpha_R never equals alpha* in the window"
                                                                 : "there is no induced roll table (C_lI), so no alpha*") +
                            ": no meeting of the family's curves; fell back to the minimum";
  }
}

// The window (default: from the nominal crossing to the end of the trajectory) and the
// history over it. False when there is no resonance.
bool run_history(const Case& c, AeroModel model, const CgToleranceOptions& o, const CgHistory& hist,
                 CgToleranceResult& res) {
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
  if (!res.crossing_found && !o.window_start_s) return false;
  res.window_start_s = o.window_start_s ? *o.window_start_s : res.crossing_time_s;
  res.window_end_s = o.window_end_s ? *o.window_end_s : t1;
  if (res.window_end_s < res.window_start_s) throw std::invalid_argument("the window ends before it starts");
  const std::vector<double> jumps = o.validity_guards ? fm.jumps() : std::vector<double>{};
  for (double b : jumps)
    if (b >= res.window_start_s && b <= res.window_end_s) res.jumps_s.push_back(b);
  const auto pts = history_times(grid, jumps, res.window_start_s, res.window_end_s);
  res.history.reserve(pts.size());
  for (const auto& [t, side] : pts) {
    if (stop(o)) break;
    const std::size_t n = res.history.size();
    res.history.push_back(hist.at(t, n > 0 ? &res.history[n - 1] : nullptr, n > 1 ? &res.history[n - 2] : nullptr, side));
    res.clamps |= res.history.back().clamps;
  }
  return true;
}

// The run was cancelled (CgToleranceOptions::cancel): no tolerance from a partial history.
void cancelled(CgToleranceResult& res) {
  res.status = CgStatus::cancelled;
  res.tolerance_m = kNaN;
  res.support.clear();
  res.intersections.clear();
  res.message = "the run was cancelled after " + std::to_string(res.history.size()) +
                " history points; a partial history gives no tolerance";
}

}  // namespace

CgToleranceResult cg_tolerance(const Case& c, AeroModel model, const CgToleranceOptions& o) {
  CgToleranceResult res;
  const CgHistory hist(c, model, o);
  const bool resonance = run_history(c, model, o, hist, res);
  if (stop(o)) {
    cancelled(res);
    return res;
  }
  if (!resonance) {
    res.status = CgStatus::no_resonance;
    res.message = std::string(o.crossing_from_motion ? "in the motion run" : "at its quasi-steady value") +
                  " the spin never reaches p_res: no resonance (closest approach p/p_res = " +
                  format_number(res.closest_ratio, 6) + ")";
    res.tolerance_m = kNaN;
    return res;
  }
  const std::size_t members = res.history.front().family.size();
  for (std::size_t j = 0; j < members; ++j) res.support.push_back(support_of(res.history, j));
  Best minimum;
  std::size_t min_index = 0;
  for (std::size_t i = 0; i < res.history.size(); ++i)
    if (consider(minimum, res.history[i])) min_index = i;
  Best chosen = minimum;
  choose_criterion(hist, o, chosen, res);
  if (stop(o)) {
    cancelled(res);
    return res;
  }
  if (!chosen.found) {
    no_offset_anywhere(res);
    return res;
  }
  if (res.criterion_used == CgCriterion::minimum) refine(hist, chosen, min_index, res);
  if (stop(o)) {
    cancelled(res);
    return res;
  }
  res.status = CgStatus::ok;
  res.tolerance_m = chosen.dcg;
  res.tolerance_time_s = chosen.time;
  res.tolerance_side = chosen.side;
  res.tolerance_gamma_index = chosen.index;
  res.tolerance_cg_angle_rad = chosen.angle;
  res.tolerance_point_status = chosen.status;
  judge_fragility(res);
  if (o.check_lock && res.criterion_used == CgCriterion::minimum)
    res.stability = lock_stability_per_member(c, model, hist, res, o.lock_check);
  res.message = chosen.status == CgPointStatus::none_needed
                    ? "the fins cannot drive the spin through resonance at some time in the window even without an offset: the tolerance is zero"
                    : "the c.g. offset below which no steady resonance can be held in the window";
  return res;
}

}  // namespace rollres::core
