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

// The smallest ratio from the first arrival at resonance (the run's start inside the band,
// or the first crossing of 1) to the end; NaN when resonance is never reached.
double min_ratio_after_resonance(const LockInInput& in) {
  double from = std::numeric_limits<double>::infinity();
  if (!in.ratio.empty() && inside(in.ratio.front(), in.band)) from = in.time_s.front();
  if (!in.crossings_s.empty()) from = std::fmin(from, in.crossings_s.front());
  double lowest = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(from)) return lowest;
  if (!in.crossings_s.empty() && in.crossings_s.front() == from) lowest = 1.0;  // the crossing itself
  for (std::size_t i = 0; i < in.time_s.size(); ++i)
    if (in.time_s[i] >= from && std::isfinite(in.ratio[i]) && !(in.ratio[i] >= lowest)) lowest = in.ratio[i];
  return lowest;
}

}  // namespace

LockInSummary diagnose_lock_in(const LockInInput& in) {
  if (in.time_s.size() != in.ratio.size()) throw std::invalid_argument("diagnose_lock_in: time and ratio differ in length");
  LockInSummary out;
  out.crossings_s = in.crossings_s;
  const std::size_t n = in.time_s.size();
  out.closest_ratio = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    const double r = in.ratio[i];
    if (std::isfinite(r) && !(std::fabs(r - 1.0) >= std::fabs(out.closest_ratio - 1.0))) out.closest_ratio = r;
  }
  if (!out.crossings_s.empty()) out.closest_ratio = 1.0;  // a refined crossing reached p_res exactly

  // Band intervals.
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

  bool locked = false, ends_resonant = false;
  bool reached = !in.crossings_s.empty();
  for (const auto& b : out.intervals) {
    if (!b.resonant) continue;
    reached = true;
    const double len = b.exit_s - b.enter_s;
    if (!locked && (len >= in.lock_in_duration_s || (b.open_at_end && in.reached_window_end))) {
      locked = true;
      out.lock_in_start_s = b.enter_s;
    }
    if (b.open_at_end) ends_resonant = true;
    else out.breakout_time_s = b.exit_s;
  }
  // Breakout is leaving resonance for good: none when the run ends at resonance.
  if (ends_resonant) out.breakout_time_s.reset();
  out.min_ratio_after_resonance = min_ratio_after_resonance(in);

  if (in.limit_exceeded) {
    out.verdict = LockInVerdict::limit_exceeded;
    out.message = "alpha_T reached its limit, which stopped the run.";
  } else if (locked) {
    out.verdict = LockInVerdict::locked_in;
    out.message = "The spin stayed within " + num(100 * in.band) + "% of p_res for " + num(out.longest_interval_s) +
                  " s" + (out.intervals.back().open_at_end ? ", to the end of the run." : ".");
  } else if (reached) {
    out.verdict = LockInVerdict::passes_through;
    out.message = "The spin passed through resonance and spent " + num(out.time_near_resonance_s) +
                  " s within " + num(100 * in.band) + "% of p_res.";
  } else {
    out.verdict = LockInVerdict::no_resonance;
    out.message = std::isfinite(out.closest_ratio)
                      ? "The spin never reached p_res; the closest approach was |p|/p_res = " + num(out.closest_ratio) + "."
                      : "The spin never reached p_res (the vehicle has no aerodynamic pitch frequency in the window).";
  }
  return out;
}

}  // namespace rollres::core
