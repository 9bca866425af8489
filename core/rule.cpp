#include "core/rule.hpp"

#include <cmath>

#include "core/format.hpp"

namespace rollres::core {

namespace {

std::string num(double v) { return format_number(v, 10); }

std::string with_unit(const std::string& s, const char* unit) { return *unit ? s + " " + unit : s; }

}  // namespace

std::optional<Breach> Bound::breach(double v) const {
  if (!std::isfinite(v)) return std::nullopt;
  if (lo_open ? !(v > lo) : v < lo) return Breach{lo, lo_open ? ">" : ">="};
  if (hi_open ? !(v < hi) : v > hi) return Breach{hi, hi_open ? "<" : "<="};
  return std::nullopt;
}

bool Bound::admits(double v) const { return std::isfinite(v) && !breach(v); }

std::string Bound::violation(double v) const {
  if (!std::isfinite(v)) return "must be a finite number";
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string rule;
  if (has_lo && has_hi && !lo_open && !hi_open) {
    rule = "must be between " + num(lo) + " and " + with_unit(num(hi), unit);
  } else {
    if (has_lo) rule = std::string(lo_open ? "> " : ">= ") + num(lo);
    if (has_hi) rule += (has_lo ? " and " : "") + std::string(hi_open ? "< " : "<= ") + num(hi);
    rule = "must be " + with_unit(rule, unit);
  }
  return rule + ", is " + with_unit(num(v), unit);
}

bool TimeSpan::admits(double t_s) const { return std::isfinite(t_s) && t_s >= t_begin_s && t_s <= t_end_s; }

std::string TimeSpan::violation(double t_s) const {
  return "must lie within the trajectory, which spans " + format_number(t_begin_s) + " to " + format_number(t_end_s) +
         " s; is " + format_number(t_s);
}

bool check(Issues& out, const std::string& pointer, double t_s, const TimeSpan& span) {
  if (span.admits(t_s)) return true;
  out.push_back({pointer, span.violation(t_s)});
  return false;
}

bool check(Issues& out, const std::string& pointer, double v, const Bound& b) {
  if (b.admits(v)) return true;
  out.push_back({pointer, b.violation(v)});
  return false;
}

}  // namespace rollres::core
