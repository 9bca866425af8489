#include "core/ode_integrator.hpp"

#include <cmath>
#include <stdexcept>

#include "core/arkode.hpp"
#include "core/cvode.hpp"

namespace rollres::core {

std::string check(const IntegratorOptions& o) {
  auto bad = [](const char* field, double v, const char* rule) {
    return std::string(field) + " = " + std::to_string(v) + ": " + rule;
  };
  if (!(o.rtol >= 1e-14 && o.rtol <= 1e-2)) return bad("rtol", o.rtol, "must be between 1e-14 and 1e-2");
  if (!(o.atol > 0 && o.atol <= 1)) return bad("atol", o.atol, "must be > 0 and <= 1");
  for (const double a : o.atol_components)
    if (!(a > 0 && a <= 1)) return bad("atol", a, "must be > 0 and <= 1 for every component");
  if (!(o.min_step_s >= 0 && std::isfinite(o.min_step_s))) return bad("min_step_s", o.min_step_s, "must be >= 0");
  if (!(o.max_step_s >= 0 && std::isfinite(o.max_step_s))) return bad("max_step_s", o.max_step_s, "must be >= 0");
  if (o.max_step_s > 0 && o.min_step_s > o.max_step_s) return bad("min_step_s", o.min_step_s, "must not exceed max_step_s");
  if (o.max_steps < 1 || o.max_steps > 100'000'000) return bad("max_steps", double(o.max_steps), "must be between 1 and 1e8");
  using M = IntegratorOptions::Method;
  if (o.method == M::erk) {
    if (o.max_order != 0) return bad("max_order", o.max_order, "must be 0 for erk (the table sets the order)");
    return {};
  }
  const int max_order = o.method == M::adams ? 12 : 5;
  if (o.max_order < 0 || o.max_order > max_order)
    return bad("max_order", o.max_order, "must be 0 (default) or 1..12 for Adams, 1..5 for BDF");
  return {};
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
