// The integrator contract shared by the SUNDIALS wrappers: CVODE's Adams and BDF
// (core/cvode.hpp) and ARKODE's explicit Runge-Kutta tables (core/arkode.hpp). A driver
// (core/motion.cpp) steps one internal step at a time, samples the dense output within the
// last step, and tells the integrator where the right-hand side has a breakpoint.
//
// Callback contract (SUNDIALS examples): the right-hand side is a C++ callable that may
// throw; every exception is caught in the C callback and returned to the library as a
// failure flag, never let across C code, and its message becomes error(). A non-finite
// derivative is a recoverable failure (the library retries with a smaller step).
//
// Not thread-safe: one instance per thread (each owns its SUNContext).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/rule.hpp"

namespace rollres::core {

struct IntegratorOptions {
  enum class Method {
    adams,  // CVODE Adams-Moulton, fixed-point iteration (nonstiff)
    bdf,    // CVODE BDF, Newton with a dense linear solver
    erk,    // ARKODE explicit Runge-Kutta with an embedded error estimate (erk_table)
  };
  // ARKODE's embedded ERK tables, by the order of the solution they propagate.
  enum class ErkTable {
    dormand_prince_5,  // Dormand-Prince 5(4), 7 stages, first same as last
    verner_6,          // Verner 6(5), 8 stages
    fehlberg_8,        // Fehlberg 8(7), 13 stages
  };
  Method method = Method::adams;
  double rtol = 1e-8;             // relative tolerance
  double atol = 1e-10;            // absolute tolerance, every component (unless atol_components)
  double min_step_s = 0.0;        // 0: no minimum
  double max_step_s = 0.0;        // 0: no maximum
  long max_steps = 5'000'000;     // per integration (CVODE's own default of 500 is too low)
  int max_order = 0;              // 0: CVODE's default (12 Adams, 5 BDF); must be 0 for erk
  // The short-vector kernels of core/nvector_kernels.hpp (same results, fewer instructions);
  // false keeps the library's serial operations, for benchmarks that compare the two.
  bool short_vector_kernels = true;
  ErkTable erk_table = ErkTable::dormand_prince_5;
  // Non-empty: one absolute tolerance per state component, in place of atol.
  std::vector<double> atol_components = {};
};

// The options' ranges, each broken one at pre + "/<field>" (core/rule.hpp); max_order 0 is
// the method's default (Adams 1..12, BDF 1..5, erk: the table's).
Issues check(const IntegratorOptions& o, const std::string& pre = "");
// "<pointer>: <detail>" of the first issue, or an empty string.
std::string first_issue(const Issues& issues);
const char* to_string(IntegratorOptions::Method m);
const char* to_string(IntegratorOptions::ErkTable t);
int order(IntegratorOptions::ErkTable t);

class OdeIntegrator {
 public:
  // ydot = f(t, y); may throw to signal failure.
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;
  enum class Outcome { reached, root, failed };

  virtual ~OdeIntegrator() = default;
  // (Re)starts at t0 from y0, discarding every history.
  virtual void reset(double t0, const double* y0) = 0;
  // The last step ended on a breakpoint of the right-hand side at t (state y), and the
  // next step starts there. discontinuous: f itself jumps (the integrator restarts, and
  // evaluates f on the far side); otherwise only a derivative of f does (the dense output
  // does not reach across it).
  virtual void breakpoint(double t, const double* y, bool discontinuous) = 0;
  // Integrates towards t_out, never past it. With one_step, returns after one internal
  // step (t_reached <= t_out). On a root (CVODE's root functions), t_reached is the root.
  virtual Outcome advance(double t_out, bool one_step, double* t_reached) = 0;
  // Dense output within the last step: the solution (k = 0) or its derivative (k = 1).
  virtual void dky(double t, int k, double* y) = 0;
  // The solution at the last step's end (length size()).
  virtual const double* y() const = 0;
  virtual long steps() const = 0;
  virtual long rhs_evaluations() const = 0;
  virtual const std::string& error() const = 0;
  virtual int size() const = 0;
};

// The callback contract, for the wrappers' C callbacks: rhs(t, y, ydot) with every exception
// caught (its message into *error). Returns 0, 1 (a non-finite derivative: recoverable) or -1.
int guarded_rhs(const OdeIntegrator::Rhs& rhs, double t, const double* y, double* ydot, long n, std::string* error);
// A SUNDIALS error handler's report into *error, unless it already holds one.
void keep_library_error(std::string* error, int code, const char* module, const char* function, const char* msg);

// CVODE for adams and bdf, ARKODE ERK for erk. Throws std::invalid_argument when the
// options do not pass check().
std::unique_ptr<OdeIntegrator> make_integrator(int n, OdeIntegrator::Rhs rhs, const IntegratorOptions& o);

}  // namespace rollres::core
