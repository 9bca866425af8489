// The criteria of a design check, each evaluated against the combined result of the
// analysis it needs, and the JUnit / text renderings of a checks result.
//
// Where a result lacks the figure a criterion needs, the criterion is "unavailable" with
// the reason: an honest non-answer, which fails the check.
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "api/checks.hpp"
#include "api/render_svg.hpp"
#include "core/monte_carlo_stats.hpp"

namespace rollres::api::checks {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json outcome(const json& c, const std::string& status, const std::string& message, json figures = json::object()) {
  return {{"name", c.at("name")},       {"kind", c.at("kind")},  {"analysis", c.at("analysis")},
          {"status", status},           {"message", message},   {"figures", std::move(figures)}};
}

std::string fmt(double v, int digits = 4) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

// The first of the JSON pointers present (and not null) in the result; the member names are
// those of each analysis's result schema in openapi.yaml.
const json* member(const json& r, std::initializer_list<const char*> pointers) {
  for (const char* p : pointers) {
    const json::json_pointer ptr(p);
    if (r.contains(ptr) && !r.at(ptr).is_null()) return &r.at(ptr);
  }
  return nullptr;
}

std::vector<double> numbers(const json* a) {
  std::vector<double> out;
  if (!a || !a->is_array()) return out;
  out.reserve(a->size());
  for (const auto& v : *a) out.push_back(v.is_number() ? v.get<double>() : kNaN);
  return out;
}

std::string result_status(const json& r) { return r.contains("status") && r["status"].is_string() ? r["status"].get<std::string>() : ""; }

// ---- motion ---------------------------------------------------------------------------------
json max_alpha_t(const json& c, const json& r) {
  const std::vector<double> t = numbers(member(r, {"/series/time_s"}));
  const std::vector<double> a = numbers(member(r, {"/series/alpha_t_deg"}));
  if (t.empty() || t.size() != a.size())
    return outcome(c, "unavailable", "the motion result has no alpha_T time history (series/time_s, series/alpha_t_deg)");
  const double limit = c.at("max_alpha_t_deg");
  const double from = c["from_s"].is_number() ? c["from_s"].get<double>() : -std::numeric_limits<double>::infinity();
  const double to = c["to_s"].is_number() ? c["to_s"].get<double>() : std::numeric_limits<double>::infinity();
  double peak = -1, peak_t = kNaN;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!(t[i] >= from && t[i] <= to) || !std::isfinite(a[i])) continue;
    ++n;
    if (a[i] > peak) {
      peak = a[i];
      peak_t = t[i];
    }
  }
  const std::string status = result_status(r);
  const double t_last = t.back();
  json fig = {{"max_alpha_t_deg", limit},
              {"window_s", {std::isfinite(from) ? json(from) : json(t.front()), std::isfinite(to) ? json(to) : json(t_last)}},
              {"samples_in_window", n},
              {"motion_status", status}};
  if (n == 0) return outcome(c, "unavailable", "the motion run has no samples in the window", fig);
  fig["peak_alpha_t_deg"] = peak;
  fig["peak_time_s"] = peak_t;
  if (peak > limit)
    return outcome(c, "fail",
                   "alpha_T reaches " + fmt(peak) + " deg at t = " + fmt(peak_t) + " s, above the limit of " + fmt(limit) + " deg",
                   fig);
  // A run that stopped inside the window cannot vouch for the rest of it.
  if (status != "completed" && t_last < to)
    return outcome(c, "unavailable",
                   "the motion run stopped at t = " + fmt(t_last) + " s (" + status + ") before the end of the window; " +
                       r.value("message", std::string("")),
                   fig);
  return outcome(c, "pass",
                 "peak alpha_T " + fmt(peak) + " deg at t = " + fmt(peak_t) + " s, within the limit of " + fmt(limit) + " deg",
                 fig);
}

json no_lock_in(const json& c, const json& r) {
  const json* li = member(r, {"/summary"});
  const json* v = member(r, {"/summary/verdict"});
  if (!v || !v->is_string()) return outcome(c, "unavailable", "the motion result has no lock-in verdict (summary/verdict)");
  const std::string verdict = *v;
  json fig = {{"verdict", verdict}, {"motion_status", result_status(r)}};
  if (li && li->is_object())
    for (const char* k : {"resonance_crossings_s", "time_near_resonance_s", "longest_time_near_resonance_s", "breakout_time_s",
                          "closest_p_over_p_res", "peak_alpha_t_deg", "peak_alpha_t_time_s"})
      if (li->contains(k)) fig[k] = (*li)[k];
  const std::string why = li && li->contains("verdict_message") ? (*li)["verdict_message"].get<std::string>() : r.value("message", std::string());
  if (result_status(r) == "integrator_failed")
    return outcome(c, "unavailable", "the motion run failed before the end: " + r.value("message", std::string()), fig);
  if (verdict == "passes_through" || verdict == "no_resonance") return outcome(c, "pass", "verdict " + verdict + ": " + why, fig);
  if (verdict == "locked_in" || verdict == "limit_exceeded") return outcome(c, "fail", "verdict " + verdict + ": " + why, fig);
  return outcome(c, "unavailable", "unknown lock-in verdict \"" + verdict + "\"", fig);
}

// ---- c.g. tolerance ---------------------------------------------------------------------------
// No resonance, or no valid time that holds an offset (with the lock-in margin): no steady
// lock-in exists, so the criterion passes; without any valid time to vouch for that it is
// unavailable. A tolerance is compared with the expected offset; a fragile one says so.
json cg_no_offset_anywhere(const json& c, const json& r, json fig) {
  const json* m = member(r, {"/lock_in_margin"});
  if (!m || !m->is_object())
    return outcome(c, "unavailable",
                   "no valid time in the window gives a lock-in margin, so no verdict can be given: " +
                       r.value("message", std::string()),
                   fig);
  const double ratio = m->value("ratio", kNaN);
  fig["lock_in_margin_ratio"] = ratio;
  fig["lock_in_margin_time_s"] = (*m)["time_s"];
  fig["max_retarding_torque_nm"] = (*m)["max_retarding_torque_nm"];
  fig["torque_surplus_nm"] = (*m)["torque_surplus_nm"];
  return outcome(c, "pass",
                 "no c.g. offset can hold steady resonance at any valid time in the window (no_offset_holds_anywhere), "
                 "so no steady lock-in exists; closest approach: the largest retarding torque of any offset is " +
                     fmt(ratio, 3) + " x the fins' surplus at t = " + fmt(m->value("time_s", kNaN)) + " s",
                 fig);
}

json cg_tolerance_margin(const json& c, const json& r) {
  const double expected = c.at("expected_cg_offset_m"), factor = c.at("min_margin_factor");
  json fig = {{"expected_cg_offset_m", expected}, {"min_margin_factor", factor}, {"cg_tolerance_status", result_status(r)}};
  const std::string status = result_status(r);
  if (status == "no_resonance")
    return outcome(c, "pass",
                   "the spin never reaches resonance, so no steady lock-in exists at any c.g. offset: " +
                       r.value("message", std::string()),
                   fig);
  if (status == "no_offset_holds_anywhere") return cg_no_offset_anywhere(c, r, std::move(fig));
  const json* tol = member(r, {"/tolerance/dcg_m"});
  if (!tol || !tol->is_number())
    return outcome(c, "unavailable",
                   "the c.g.-tolerance result gives no tolerance (status " + (status.empty() ? std::string("none") : status) +
                       "): " + r.value("message", std::string()),
                   fig);
  const double tolerance = *tol;
  const double ratio = tolerance / expected;
  fig["tolerance_m"] = tolerance;
  if (const json* t = member(r, {"/tolerance/time_s"})) fig["tolerance_time_s"] = *t;
  fig["margin_factor"] = ratio;
  std::string figures = "tolerance " + fmt(tolerance) + " m is " + fmt(ratio, 3) + " x the expected offset " +
                        fmt(expected) + " m (required " + fmt(factor, 3) + " x)";
  if (const json* f = member(r, {"/tolerance/fragile"}); f && f->is_boolean()) {
    fig["fragile_tolerance"] = *f;
    if (f->get<bool>()) {
      const json* why = member(r, {"/tolerance/fragile_reason"});
      figures += "; fragile_tolerance: " + (why && why->is_string() ? why->get<std::string>() : std::string("see the result"));
    }
  }
  // Whether the tolerance is a threshold or only a bound (its locked state's stability).
  if (const json* k = member(r, {"/tolerance/kind"}); k && k->is_string()) {
    fig["tolerance_kind"] = *k;
    const json* why = member(r, {"/tolerance/lock/message"});
    figures += "; the tolerance is " + std::string(*k == "threshold" ? "a threshold" : *k == "bound" ? "only a bound" : "unchecked") +
               (why && why->is_string() ? " (" + why->get<std::string>() + ")" : std::string());
  }
  return outcome(c, ratio >= factor ? "pass" : "fail", figures, fig);
}

// ---- the flexible vehicle's c.g. tolerance (FLEXCOR iterated with RPM, docs/physics.md §6) ----
// The tolerance of pass `pass` of /v1/flex's iteration (pass 0 is the rigid vehicle), or of the
// converged iteration when no pass is named. An iteration that does not settle gives no
// converged tolerance: unavailable, naming the passes' values. Divergence (the structure loses
// its stiffness at the resonant state) fails: no c.g. tolerance holds for a diverging vehicle.
json flex_cg_tolerance_margin(const json& c, const json& r) {
  const double expected = c.at("expected_cg_offset_m"), factor = c.at("min_margin_factor");
  json fig = {{"expected_cg_offset_m", expected}, {"min_margin_factor", factor}, {"flex_status", result_status(r)}};
  const json* it = member(r, {"/iteration"});
  const json* passes = it && it->is_object() ? member(*it, {"/passes"}) : nullptr;
  if (!passes || !passes->is_array() || passes->empty())
    return outcome(c, "unavailable", "the flex result has no RPM-FLEXCOR iteration: " + r.value("message", std::string()), fig);
  auto tolerance_of = [](const json& p) -> std::optional<double> {
    const auto t = p.find("tolerance");
    return t != p.end() && t->is_number() ? std::optional<double>(t->get<double>()) : std::nullopt;
  };
  const std::string status = it->value("status", std::string());
  fig["iteration_status"] = status;
  fig["last_pass"] = passes->back().value("pass", 0);
  if (status == "divergence")
    return outcome(c, "fail", "the structure diverges in the RPM-FLEXCOR iteration: " + it->value("message", std::string()), fig);
  const auto named = c.find("pass");
  const long want = named != c.end() && named->is_number() ? named->get<long>() : -1;
  if (want >= static_cast<long>(passes->size()))
    return outcome(c, "unavailable",
                   "the iteration stopped after pass " + std::to_string(passes->size() - 1) + " (" + status + "), before pass " +
                       std::to_string(want) + ": " + it->value("message", std::string()),
                   fig);
  if (want < 0 && status != "converged") {
    std::string values;
    for (const auto& p : *passes) values += (values.empty() ? "" : ", ") + (tolerance_of(p) ? fmt(*tolerance_of(p)) : std::string("none"));
    return outcome(c, "unavailable",
                   "the RPM-FLEXCOR iteration gives no converged tolerance (" + status + "; the passes' tolerances, m: " + values +
                       "): name a pass (criterion pass) or damp it (options.relaxation)",
                   fig);
  }
  const json& chosen = want >= 0 ? (*passes)[static_cast<std::size_t>(want)] : passes->back();
  const long pass = chosen.value("pass", 0L);
  fig["pass"] = pass;
  const std::optional<double> tolerance = tolerance_of(chosen);
  if (!tolerance)
    return outcome(c, "unavailable",
                   "pass " + std::to_string(pass) + " gives no tolerance (" + chosen.value("tolerance_status", std::string()) +
                       "): " + chosen.value("tolerance_message", std::string()),
                   fig);
  const double ratio = *tolerance / expected;
  fig["tolerance_m"] = *tolerance;
  fig["margin_factor"] = ratio;
  if (const auto rigid = tolerance_of(passes->front())) fig["rigid_tolerance_m"] = *rigid;
  const std::string figures = "flexible-vehicle tolerance " + fmt(*tolerance) + " m (pass " + std::to_string(pass) +
                              (want >= 0 ? "" : ", converged") + ") is " + fmt(ratio, 3) + " x the expected offset " +
                              fmt(expected) + " m (required " + fmt(factor, 3) + " x)";
  return outcome(c, ratio >= factor ? "pass" : "fail", figures, fig);
}

// ---- fins -----------------------------------------------------------------------------------
// The fins/stiffness result's margin is q_div/qbar - 1 at each time; its summary holds the
// minimum over the trajectory (null when the fins cannot diverge at any time evaluated).
json fin_divergence_margin(const json& c, const json& r) {
  const double need = c.at("min_margin");
  const std::string status = result_status(r);
  json fig = {{"min_margin", need}, {"fins_status", status}};
  const json* s = member(r, {"/summary"});
  if (!s || !s->is_object() || !s->contains("min_divergence_margin") || !r.contains("rows"))
    return outcome(c, "unavailable", "the fin result gives no divergence margin (summary/min_divergence_margin)", fig);
  const json& m = (*s)["min_divergence_margin"];
  if (m.is_null()) {
    if (status == "ok" && r["rows"].is_number() && r["rows"].get<double>() > 0)
      return outcome(c, "pass", "the fins have no finite divergence dynamic pressure at any time evaluated", fig);
    return outcome(c, "unavailable", "the fin result has no divergence margin: " + r.value("message", std::string()), fig);
  }
  const double margin = m.get<double>();
  fig["min_divergence_margin"] = margin;
  if (s->contains("min_divergence_margin_time_s")) fig["time_s"] = (*s)["min_divergence_margin_time_s"];
  const std::string when = s->contains("min_divergence_margin_time_s") && (*s)["min_divergence_margin_time_s"].is_number()
                               ? " at t = " + fmt((*s)["min_divergence_margin_time_s"].get<double>()) + " s"
                               : "";
  return outcome(c, margin >= need ? "pass" : "fail",
                 "smallest divergence margin q_div/qbar - 1 = " + fmt(margin, 3) + when + " (required " + fmt(need, 3) + ")",
                 fig);
}

// ---- envelope ---------------------------------------------------------------------------------
// The flown value (the case's own, the envelope's nominal) against each limit of the interval
// where the envelope's criterion holds around it: the fraction (U - x)/|U| below an upper
// limit U, (x - L)/|L| above a lower limit L; the least of them must reach min_margin_fraction.
// A side without a limit in the range bounds the fraction by the range's end there; a bound
// short of the requirement cannot decide (unavailable: widen the range).
json envelope_margin(const json& c, const json& r) {
  const double need = c.at("min_margin_fraction");
  const json* n = member(r, {"/nominal"});
  const json* d = member(r, {"/design/0"});
  json fig = {{"min_margin_fraction", need}, {"envelope_status", result_status(r)}};
  if (!n || !d || r.value("dimensions", 0) != 1 || !(*n)["value"].is_number())
    return outcome(c, "unavailable", "the envelope result has no flown value to judge (a 1-D envelope's nominal)", fig);
  const double x = (*n)["value"], from = d->at("from"), to = d->at("to");
  fig["variable"] = d->value("variable", json());  // the unit of the values that follow
  fig["flown_value"] = x, fig["lower_limit"] = (*n)["lower_limit"], fig["upper_limit"] = (*n)["upper_limit"];
  fig["flown_holds"] = (*n)["holds"];
  if (!(*n)["holds"].is_boolean()) return outcome(c, "unavailable", envelope_margin_message(fig), fig);
  if (!(*n)["holds"].get<bool>()) return outcome(c, "fail", envelope_margin_message(fig), fig);
  double least = std::numeric_limits<double>::infinity();
  for (const bool upper : {true, false}) {
    const json& lim = (*n)[upper ? "upper_limit" : "lower_limit"];
    const double end = upper ? to : from;
    if (lim.is_number()) {
      const double l = lim.get<double>();
      least = std::fmin(least, (upper ? l - x : x - l) / std::fabs(l));
    } else if (end != x && (upper ? end - x : x - end) / std::fabs(end) < need) {
      fig["open_range_end"] = end;
    }
  }
  fig["margin_fraction"] = std::isfinite(least) ? json(least) : json();
  const std::string said = envelope_margin_message(fig);
  if (std::isfinite(least) && least < need) return outcome(c, "fail", said, fig);
  if (fig.contains("open_range_end")) return outcome(c, "unavailable", said, fig);
  return outcome(c, "pass", said, fig);
}

// ---- Monte Carlo ------------------------------------------------------------------------------
// Gated on the upper bound of the interval at the criterion's confidence, with every sample
// without a verdict counted as a lock-in (core::mc::upper_counting_failures).
json max_lock_in_probability(const json& c, const json& r) {
  const double max_p = c.at("max_probability"), confidence = c.at("confidence");
  json fig = {{"max_probability", max_p}, {"confidence", confidence}, {"monte_carlo_status", result_status(r)}};
  const json* locked = member(r, {"/lock_in_probability/locked_in"});
  const json* evaluated = member(r, {"/lock_in_probability/evaluated"});
  const json* samples = member(r, {"/samples_done"});
  if (!locked || !evaluated || !samples || !locked->is_number_integer() || !evaluated->is_number_integer() ||
      !samples->is_number_integer() || samples->get<long>() <= 0)
    return outcome(c, "unavailable", "the Monte Carlo result has no samples (lock_in_probability, samples_done)", fig);
  if (result_status(r) != "completed")
    return outcome(c, "unavailable", "the Monte Carlo job did not run every sample: " + r.value("message", std::string()), fig);
  const long k = *locked, n = *evaluated, all = *samples;
  const double upper = core::mc::upper_counting_failures(k, n, all, confidence);
  fig["samples"] = all;
  fig["evaluated"] = n;
  fig["locked_in"] = k;
  fig["estimate"] = n > 0 ? json(static_cast<double>(k) / static_cast<double>(n)) : json();
  fig["upper_bound"] = upper;
  const std::string figures = std::to_string(k) + " of " + std::to_string(n) + " samples locked in" +
                              (all > n ? " (" + std::to_string(all - n) + " without a verdict, counted as lock-ins)" : "") +
                              "; upper bound " + fmt(upper, 3) + " at " + fmt(confidence * 100, 3) + "% confidence, allowed " +
                              fmt(max_p, 3);
  return outcome(c, upper <= max_p ? "pass" : "fail", figures, fig);
}

}  // namespace

const char* analysis_for(const std::string& kind) {
  if (kind == "max_alpha_t" || kind == "no_lock_in") return "motion";
  if (kind == "cg_tolerance_margin") return "cg-tolerance";
  if (kind == "flex_cg_tolerance_margin") return "flex";
  if (kind == "fin_divergence_margin") return "fins/stiffness";
  if (kind == "envelope_margin") return "envelope";
  if (kind == "max_lock_in_probability") return "monte-carlo";
  return "";
}

std::string envelope_margin_message(const json& f) {
  const std::string var = f.value("variable", json()).is_string() ? " of " + f["variable"].get<std::string>() : "";
  const std::string x = fmt(f.value("flown_value", kNaN)) + var;
  const json& holds = f.contains("flown_holds") ? f["flown_holds"] : json();
  if (!holds.is_boolean()) return "the envelope could not decide the flown value " + x;
  if (!holds.get<bool>()) return "the flown value " + x + " is outside the envelope";
  const json& least = f.contains("margin_fraction") ? f["margin_fraction"] : json();
  std::string said = "the flown value " + x +
                     (least.is_number() ? " is " + fmt(100 * least.get<double>(), 3) + "% inside its nearest limit" : " has no limit in the range") +
                     " (required " + fmt(100 * f.value("min_margin_fraction", kNaN), 3) + "%)";
  if (f.contains("open_range_end") && f["open_range_end"].is_number())
    said += "; the criterion holds to the range's end at " + fmt(f["open_range_end"].get<double>()) + ", too close to tell: widen the range";
  return said;
}

bool reads_structure(const json& criterion) {
  const std::string a = criterion.value("analysis", std::string());
  return a == "flex" || a == "contours";
}

json evaluate(const json& c, const json* r, const std::string& unavailable_reason) {
  if (!r) return outcome(c, "unavailable", unavailable_reason);
  const std::string kind = c.at("kind");
  if (kind == "max_alpha_t") return max_alpha_t(c, *r);
  if (kind == "no_lock_in") return no_lock_in(c, *r);
  if (kind == "cg_tolerance_margin") return cg_tolerance_margin(c, *r);
  if (kind == "fin_divergence_margin") return fin_divergence_margin(c, *r);
  if (kind == "flex_cg_tolerance_margin") return flex_cg_tolerance_margin(c, *r);
  if (kind == "envelope_margin") return envelope_margin(c, *r);
  if (kind == "max_lock_in_probability") return max_lock_in_probability(c, *r);
  return outcome(c, "unavailable", "unknown criterion kind " + kind);
}

std::optional<double> margin(const json& o) {
  const std::string kind = o.value("kind", std::string());
  const json& f = o.contains("figures") ? o["figures"] : json::object();
  auto diff = [&](const char* a, const char* b) -> std::optional<double> {
    if (!f.contains(a) || !f.contains(b) || !f[a].is_number() || !f[b].is_number()) return std::nullopt;
    return f[a].get<double>() - f[b].get<double>();
  };
  if (kind == "max_alpha_t") return diff("max_alpha_t_deg", "peak_alpha_t_deg");
  if (kind == "cg_tolerance_margin" || kind == "flex_cg_tolerance_margin") return diff("margin_factor", "min_margin_factor");
  if (kind == "fin_divergence_margin") return diff("min_divergence_margin", "min_margin");
  if (kind == "envelope_margin") return diff("margin_fraction", "min_margin_fraction");
  if (kind == "max_lock_in_probability") return diff("max_probability", "upper_bound");
  return std::nullopt;
}

std::string junit_xml(const json& res, const std::string& suite_name) {
  using svg::escape;
  const json& criteria = res.at("criteria");
  int failures = 0, errors = 0;
  for (const auto& c : criteria) {
    failures += c["status"] == "fail";
    errors += c["status"] == "unavailable";
  }
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<testsuites name=\"rollres check\" tests=\"" << criteria.size() << "\" failures=\"" << failures
    << "\" errors=\"" << errors << "\">\n";
  o << "  <testsuite name=\"" << escape(suite_name) << "\" tests=\"" << criteria.size() << "\" failures=\""
    << failures << "\" errors=\"" << errors << "\" skipped=\"0\">\n";
  if (res.contains("provenance")) {
    const json& p = res["provenance"];
    o << "    <properties>\n";
    for (const char* k : {"service_version", "request_sha256", "model_variant"})
      if (p.contains(k) && p[k].is_string())
        o << "      <property name=\"" << k << "\" value=\"" << escape(p[k].get<std::string>()) << "\"/>\n";
    o << "    </properties>\n";
  }
  for (const auto& c : criteria) {
    const std::string status = c.value("status", "");
    const std::string message = c.value("message", "");
    o << "    <testcase classname=\"rollres.check." << escape(c.value("kind", "")) << "\" name=\""
      << escape(c.value("name", "")) << "\">\n";
    if (status == "fail")
      o << "      <failure type=\"fail\" message=\"" << escape(message) << "\">" << escape(message) << "</failure>\n";
    else if (status == "unavailable")
      o << "      <error type=\"unavailable\" message=\"" << escape(message) << "\">" << escape(message) << "</error>\n";
    o << "      <system-out>" << escape(c.value("figures", json::object()).dump()) << "</system-out>\n";
    o << "    </testcase>\n";
  }
  o << "  </testsuite>\n</testsuites>\n";
  return o.str();
}

std::string text_summary(const json& res) {
  std::ostringstream o;
  for (const auto& c : res.at("criteria")) {
    std::string s = c.value("status", "");
    for (auto& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    o << (s == "PASS" ? "PASS        " : s == "FAIL" ? "FAIL        " : "UNAVAILABLE ") << c.value("name", "") << "\n"
      << "            " << c.value("message", "") << "\n";
  }
  o << (res.value("passed", false) ? "check passed: " : "check FAILED: ") << res.value("message", "") << "\n";
  return o.str();
}

}  // namespace rollres::api::checks
