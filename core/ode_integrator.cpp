#include "core/ode_integrator.hpp"

#include <cmath>
#include <stdexcept>

#include "core/arkode.hpp"
#include "core/cvode.hpp"
#include "core/format.hpp"

namespace rollres::core {

Issues check(const IntegratorOptions& o, const std::string& pre) {
  Issues out;
  check(out, pre + "/rtol", o.rtol, Bound::closed(1e-14, 1e-2));
  check(out, pre + "/atol", o.atol, Bound::above_to(0, 1));
  for (const double a : o.atol_components)  // one given atol, or derived from the accuracy: one pointer
    if (!check(out, pre + "/atol", a, Bound::above_to(0, 1))) break;
  check(out, pre + "/min_step_s", o.min_step_s, Bound::at_least(0).in("s"));
  check(out, pre + "/max_step_s", o.max_step_s, Bound::at_least(0).in("s"));
  if (o.max_step_s > 0 && o.min_step_s > o.max_step_s)
    out.push_back({pre + "/min_step_s", "must not exceed max_step_s (" + format_number(o.max_step_s) + " s), is " +
                                            format_number(o.min_step_s) + " s"});
  check(out, pre + "/max_steps", double(o.max_steps), Bound::closed(1, 1e8));
  using M = IntegratorOptions::Method;
  if (o.method == M::erk) {
    if (o.max_order != 0)
      out.push_back({pre + "/max_order", "must be 0 for erk (the table sets the order), is " + std::to_string(o.max_order)});
    return out;
  }
  check(out, pre + "/max_order", o.max_order, Bound::closed(0, o.method == M::adams ? 12 : 5));
  return out;
}

std::string first_issue(const Issues& issues) {
  return issues.empty() ? std::string() : issues.front().pointer + ": " + issues.front().detail;
}

const char* to_string(IntegratorOptions::Method m) {
  switch (m) {
    case IntegratorOptions::Method::adams: return "adams";
    case IntegratorOptions::Method::bdf: return "bdf";
    case IntegratorOptions::Method::erk: return "erk";
  }
  return "unknown";
}

const char* to_string(IntegratorOptions::ErkTable t) {
  switch (t) {
    case IntegratorOptions::ErkTable::dormand_prince_5: return "dormand_prince_5";
    case IntegratorOptions::ErkTable::verner_6: return "verner_6";
    case IntegratorOptions::ErkTable::fehlberg_8: return "fehlberg_8";
  }
  return "unknown";
}

int order(IntegratorOptions::ErkTable t) {
  switch (t) {
    case IntegratorOptions::ErkTable::dormand_prince_5: return 5;
    case IntegratorOptions::ErkTable::verner_6: return 6;
    case IntegratorOptions::ErkTable::fehlberg_8: return 8;
  }
  return 0;
}

int guarded_rhs(const OdeIntegrator::Rhs& rhs, double t, const double* y, double* ydot, long n, std::string* error) {
  try {
    rhs(t, y, ydot);
    for (long i = 0; i < n; ++i)
      if (!std::isfinite(ydot[i])) return 1;  // recoverable: the library retries smaller
    return 0;
  } catch (const std::exception& e) {
    *error = std::string("right-hand side failed: ") + e.what();
  } catch (...) {
    *error = "right-hand side failed with an unknown exception";
  }
  return -1;  // unrecoverable
}

void keep_library_error(std::string* error, int code, const char* module, const char* function, const char* msg) {
  if (error->empty()) *error = std::string(module) + " " + function + " (" + std::to_string(code) + "): " + msg;
}

std::unique_ptr<OdeIntegrator> make_integrator(int n, OdeIntegrator::Rhs rhs, const IntegratorOptions& o) {
  if (o.method == IntegratorOptions::Method::erk) return std::make_unique<ArkodeErk>(n, std::move(rhs), o);
  return std::make_unique<Cvode>(n, std::move(rhs), o);
}

}  // namespace rollres::core
