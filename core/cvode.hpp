// RAII wrapper of SUNDIALS CVODE (6.4), Adams or BDF, behind the OdeIntegrator contract
// (core/ode_integrator.hpp): one SUNContext per integrator instance, so one per job thread.
// Callbacks are C++ callables; every exception they throw is caught in the C callback and
// returned to CVODE as a failure flag, never let across C code. The exception's message
// becomes the failure message.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/ode_integrator.hpp"

namespace rollres::core {

class Cvode final : public OdeIntegrator {
 public:
  // g_i(t, y) whose zero crossings stop the integration.
  using RootFn = std::function<void(double t, const double* y, double* g)>;

  // options.method must be adams or bdf.
  Cvode(int n, Rhs rhs, const IntegratorOptions& options, int n_roots = 0, RootFn roots = {});
  ~Cvode() override;
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;

  // (Re)starts at t0 from y0.
  void reset(double t0, const double* y0) override;
  // A discontinuity restarts CVODE at t (order 1, its history is no longer valid); a
  // kink needs nothing: the step already ended on it.
  void breakpoint(double t, const double* y, bool discontinuous) override;
  // Integrates towards t_out. With one_step, returns after one internal step (t_reached
  // <= t_out, tstop enforced). On a root, t_reached is the root time.
  Outcome advance(double t_out, bool one_step, double* t_reached) override;
  // Interpolated solution (k = 0) or derivative (k = 1) at t within the last step
  // (CVODE's Nordsieck history).
  void dky(double t, int k, double* y) override;
  // Which roots were found at the last Outcome::root (+1/-1 direction, 0 not found).
  void root_info(int* directions) const;
  // Current solution vector (length n).
  const double* y() const override;
  long steps() const override;
  long rhs_evaluations() const override;
  const std::string& error() const override { return error_; }
  int size() const override { return n_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_;
  std::string error_;
};

}  // namespace rollres::core
