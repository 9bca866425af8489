#include "core/lock_in.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/format.hpp"

namespace rollres::core {

const char* to_string(LockInVerdict v) {
  switch (v) {
    case LockInVerdict::passes_through: return "passes_through";
    case LockInVerdict::locked_in: return "locked_in";
    case LockInVerdict::limit_exceeded: return "limit_exceeded";
    case LockInVerdict::no_resonance: return "no_resonance";
  }
  return "unknown";
}

namespace {

bool inside(double r, double band) { return std::isfinite(r) && std::fabs(r - 1.0) <= band; }

// Where the ratio crosses the band edge between samples (r0 -> r1), by linear interpolation.
double edge_time(double t0, double r0, double t1, double r1, double band) {
  if (!std::isfinite(r0) || !std::isfinite(r1) || r1 == r0) return t1;
  const bool in1 = inside(r1, band);
  const double r_out = in1 ? r0 : r1;  // the sample outside the band
  const double edge = r_out > 1.0 ? 1.0 + band : 1.0 - band;
  const double s = (edge - r0) / (r1 - r0);
  return t0 + std::fmin(std::fmax(s, 0.0), 1.0) * (t1 - t0);
}

std::string num(double v) { return format_number(v, 4); }

// When resonance is first reached: the run's start inside the band, or the first crossing of
// 1; infinity when never.
double first_arrival(const LockInInput& in) {
  double from = std::numeric_limits<double>::infinity();
  if (!in.ratio.empty() && inside(in.ratio.front(), in.band)) from = in.time_s.front();
  if (!in.crossings_s.empty()) from = std::fmin(from, in.crossings_s.front());
  return from;
}

// The smallest ratio from the first arrival at resonance to the end, over the internal steps
// (and the refined band edges); NaN when resonance is never reached.
double min_ratio_after_resonance(const LockInInput& in, double from) {
  double lowest = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(from)) return lowest;
  if (!in.crossings_s.empty() && in.crossings_s.front() == from) lowest = 1.0;  // the crossing itself
  for (std::size_t i = 0; i < in.time_s.size(); ++i)
    if (in.time_s[i] >= from && std::isfinite(in.ratio[i]) && !(in.ratio[i] >= lowest)) lowest = in.ratio[i];
  return lowest;
}

void fill_intervals(const LockInInput& in, LockInSummary& out) {
  const std::size_t n = in.time_s.size();
  for (std::size_t i = 0; i < n; ++i) {
    const bool in_now = inside(in.ratio[i], in.band);
    const bool in_before = i > 0 && inside(in.ratio[i - 1], in.band);
    if (in_now && !in_before) {
      BandInterval b;
      b.open_at_start = i == 0;
      b.enter_s = i == 0 ? in.time_s[0] : edge_time(in.time_s[i - 1], in.ratio[i - 1], in.time_s[i], in.ratio[i], in.band);
      out.intervals.push_back(b);
    } else if (!in_now && in_before) {
      out.intervals.back().exit_s = edge_time(in.time_s[i - 1], in.ratio[i - 1], in.time_s[i], in.ratio[i], in.band);
    }
  }
  if (!out.intervals.empty() && n > 0 && inside(in.ratio[n - 1], in.band)) {
    out.intervals.back().exit_s = in.time_s[n - 1];
    out.intervals.back().open_at_end = true;
  }
  // An interval may be entered and left between two samples when the step is long; the
  // crossings of 1 are refined separately, so a crossing outside every interval (a fast
  // passage) is still counted as resonance reached.
  // A return to the band after resonance was reached is resonant too: a spin held just
  // below p_res after one passage is the lock-in the seed describes.
  for (auto& b : out.intervals) {
    b.resonant = b.open_at_start;
    for (double tc : in.crossings_s)
      if (tc <= b.exit_s) b.resonant = true;
    const double len = b.exit_s - b.enter_s;
    out.time_near_resonance_s += len;
    out.longest_interval_s = std::fmax(out.longest_interval_s, len);
  }
}

// The band rule: a resonant interval of lock_in_duration_s, or open at the window's end.
// Sets the breakout time; whether resonance was reached.
bool apply_band_rule(const LockInInput& in, LockInSummary& out) {
  bool ends_resonant = false, reached = !in.crossings_s.empty();
  for (const auto& b : out.intervals) {
    if (!b.resonant) continue;
    reached = true;
    const double len = b.exit_s - b.enter_s;
    if (out.cause == LockInCause::none && (len >= in.lock_in_duration_s || (b.open_at_end && in.reached_window_end))) {
      out.cause = LockInCause::within_band;
      out.lock_in_start_s = b.enter_s;
    }
    if (b.open_at_end) ends_resonant = true;
    else out.breakout_time_s = b.exit_s;
  }
  // Breakout is leaving resonance for good: none when the run ends at resonance.
  if (ends_resonant) out.breakout_time_s.reset();
  return reached;
}

struct HeldStretch {
  double start_s = 0, length_s = 0, lowest = 1;
  bool to_end = false;
};

// Whether the stretch [from, to) (between crossings of 1, or to the end) stayed under 1 with
// the steady spin above p_res, for lock_in_duration_s or to the window's end.
std::optional<HeldStretch> held_stretch(const LockInInput& in, double from, double to, bool to_end) {
  HeldStretch h{from, to - from, 1.0, to_end};
  if (!(h.length_s >= in.lock_in_duration_s || (to_end && in.reached_window_end))) return std::nullopt;
  const double checked_to = h.length_s >= in.lock_in_duration_s ? from + in.lock_in_duration_s : to;
  bool any = false;
  for (std::size_t i = 0; i < in.time_s.size(); ++i) {
    const double t = in.time_s[i];
    if (!(t > from) || t > to) continue;
    if (!(in.ratio[i] < 1.0)) return std::nullopt;  // NaN too: no resonance to be held under
    h.lowest = std::fmin(h.lowest, in.ratio[i]);
    if (t <= checked_to && !(in.steady_ratio_at(t) > 1.0)) return std::nullopt;
    any = true;
  }
  if (!any) return std::nullopt;
  return h;
}

// The held-below rule: from the first arrival at resonance, the first stretch between
// crossings of 1 (or to the end) held under p_res.
std::optional<HeldStretch> held_below(const LockInInput& in, double arrival) {
  if (!in.steady_ratio_at || !std::isfinite(arrival) || in.time_s.empty()) return std::nullopt;
  std::vector<double> starts{arrival};
  for (double tc : in.crossings_s)
    if (tc > arrival) starts.push_back(tc);
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const bool last = k + 1 == starts.size();
    const double to = last ? in.time_s.back() : starts[k + 1];
    if (auto h = held_stretch(in, starts[k], to, last)) return h;
  }
  return std::nullopt;
}

void set_verdict(const LockInInput& in, bool reached, const std::optional<HeldStretch>& held, LockInSummary& out) {
  const std::string band = num(100 * in.band) + "%";
  if (in.limit_exceeded) {
    out.verdict = LockInVerdict::limit_exceeded;
    out.cause = LockInCause::none;
    out.message = "alpha_T reached its limit, which stopped the run.";
  } else if (out.cause == LockInCause::within_band) {
    out.verdict = LockInVerdict::locked_in;
    out.message = "The spin stayed within " + band + " of p_res for " + num(out.longest_interval_s) + " s" +
                  (out.intervals.back().open_at_end ? ", to the end of the run." : ".");
  } else if (held) {
    out.verdict = LockInVerdict::locked_in;
    out.cause = LockInCause::held_below;
    out.lock_in_start_s = held->start_s;
    if (held->to_end) out.breakout_time_s.reset();
    out.message = "After reaching p_res the spin was held under it for " + num(held->length_s) + " s" +
                  (held->to_end ? ", to the end of the run" : "") + " (down to |p|/p_res = " + num(held->lowest) +
                  ", the band is " + band + ") while the fins' steady spin lay above p_res.";
  } else if (reached) {
    out.verdict = LockInVerdict::passes_through;
    out.message = "The spin passed through resonance and spent " + num(out.time_near_resonance_s) + " s within " +
                  band + " of p_res.";
  } else {
    out.verdict = LockInVerdict::no_resonance;
    out.message = std::isfinite(out.closest_ratio)
                      ? "The spin never reached p_res; the closest approach was |p|/p_res = " + num(out.closest_ratio) + "."
                      : "The spin never reached p_res (the vehicle has no aerodynamic pitch frequency in the window).";
  }
}

}  // namespace

const char* to_string(LockInCause c) {
  switch (c) {
    case LockInCause::none: return "none";
    case LockInCause::within_band: return "within_band";
    case LockInCause::held_below: return "held_below";
  }
  return "unknown";
}

double steady_spin_ratio(const FlightCondition& fc, double cant_rad, bool seed_p_res) {
  const double p_res = fc.p_res(seed_p_res);
  return p_res > 0 ? std::fabs(fc.p_ss(cant_rad)) / p_res : std::numeric_limits<double>::quiet_NaN();
}

LockInSummary diagnose_lock_in(const LockInInput& in) {
  if (in.time_s.size() != in.ratio.size()) throw std::invalid_argument("diagnose_lock_in: time and ratio differ in length");
  LockInSummary out;
  out.crossings_s = in.crossings_s;
  out.closest_ratio = std::numeric_limits<double>::quiet_NaN();
  for (const double r : in.ratio)
    if (std::isfinite(r) && !(std::fabs(r - 1.0) >= std::fabs(out.closest_ratio - 1.0))) out.closest_ratio = r;
  if (!out.crossings_s.empty()) out.closest_ratio = 1.0;  // a refined crossing reached p_res exactly
  fill_intervals(in, out);
  const bool reached = apply_band_rule(in, out);
  const double arrival = first_arrival(in);
  out.min_ratio_after_resonance = min_ratio_after_resonance(in, arrival);
  std::optional<HeldStretch> held;
  if (out.cause == LockInCause::none && !in.limit_exceeded) held = held_below(in, arrival);
  set_verdict(in, reached, held, out);
  return out;
}

}  // namespace rollres::core
