// RAII wrapper of SUNDIALS CVODE (6.4): one SUNContext per integrator instance, so one
// per job thread. Callbacks are C++ callables; every exception they throw is caught in
// the C callback and returned to CVODE as a failure flag, never let across C code. The
// exception's message becomes the failure message.
#pragma once

#include <functional>
#include <memory>
#include <string>

namespace rollres::core {

struct IntegratorOptions {
  enum class Method { adams, bdf };
  Method method = Method::adams;  // Adams-Moulton with fixed-point iteration (nonstiff)
  double rtol = 1e-8;             // relative tolerance
  double atol = 1e-10;            // absolute tolerance, every component
  double min_step_s = 0.0;        // 0: no minimum
  double max_step_s = 0.0;        // 0: no maximum
  long max_steps = 5'000'000;     // per integration (CVODE's own default of 500 is too low)
  int max_order = 0;              // 0: CVODE's default (12 Adams, 5 BDF)
  // The short-vector kernels of core/nvector_kernels.hpp (same results, fewer instructions);
  // false keeps the library's serial operations, for benchmarks that compare the two.
  bool short_vector_kernels = true;
};

// Returns an empty string, or a sentence naming the first option that is out of range.
std::string check(const IntegratorOptions& o);

class Cvode {
 public:
  // ydot = f(t, y); may throw to signal failure.
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;
  // g_i(t, y) whose zero crossings stop the integration.
  using RootFn = std::function<void(double t, const double* y, double* g)>;

  enum class Outcome { reached, root, failed };

  Cvode(int n, Rhs rhs, const IntegratorOptions& options, int n_roots = 0, RootFn roots = {});
  ~Cvode();
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;

  // (Re)starts at t0 from y0.
  void reset(double t0, const double* y0);
  // Integrates towards t_out. With one_step, returns after one internal step (t_reached
  // <= t_out, tstop enforced). On a root, t_reached is the root time.
  Outcome advance(double t_out, bool one_step, double* t_reached);
  // Interpolated solution (k = 0) or derivative (k = 1) at t within the last step.
  void dky(double t, int k, double* y) const;
  // Which roots were found at the last Outcome::root (+1/-1 direction, 0 not found).
  void root_info(int* directions) const;
  // Current solution vector (length n).
  const double* y() const;
  long steps() const;
  long rhs_evaluations() const;
  const std::string& error() const { return error_; }
  int size() const { return n_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_;
  std::string error_;
};

}  // namespace rollres::core
