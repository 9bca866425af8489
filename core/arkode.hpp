// SUNDIALS ARKODE (5.4, in SUNDIALS 6.4) explicit Runge-Kutta behind the OdeIntegrator
// contract (core/ode_integrator.hpp): ERKStep with one of the embedded tables of
// IntegratorOptions::ErkTable. One SUNContext per instance, so one per job thread; the
// right-hand side may throw, and every exception is caught in the C callback (its message
// becomes error()).
//
// Dense output. ARKODE's own interpolant is a Hermite polynomial on the last step of degree
// at most 5, whose degrees 4 and 5 cost four extra right-hand-side evaluations per call; at
// the long steps of the order 6-8 tables its cubic loses about 1e-4 of the solution. So the
// wrapper keeps the step ends (t_i, y_i, f_i) of the current segment and interpolates the
// last step [t_{k-1}, t_k] by the Hermite polynomial through up to four of them,
// t_{k-2} .. t_{k+1} (degree 7): when the solution within the last step is asked for and
// t_{k+1} is not known yet, the wrapper takes that step first (it is the next step
// anyway), so the first step after a breakpoint is interpolated as well as the others.
// A neighbour whose step is under a quarter of the interpolated one is left out (close
// nodes make the divided differences amplify the step errors).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/ode_integrator.hpp"

namespace rollres::core {

// Hermite interpolation through m distinct nodes with values and first derivatives
// (confluent divided differences, Newton form): degree 2m - 1, exact for polynomials of
// that degree. n components per node.
class HermiteInterpolant {
 public:
  static constexpr int kMaxNodes = 4;
  // t[i], y[i][0..n), f[i][0..n) for i < m (1 <= m <= kMaxNodes, t distinct).
  void build(int n, int m, const double* t, const double* const* y, const double* const* f);
  // The polynomial (k = 0) or its derivative (k = 1) at t.
  void evaluate(double t, int k, double* out) const;

 private:
  int n_ = 0, terms_ = 0;
  double z_[2 * kMaxNodes] = {};
  std::vector<double> coefficients_;  // [term][component]
};

class ArkodeErk final : public OdeIntegrator {
 public:
  // options.method must be erk. No root functions: the driver finds its events on the
  // dense output.
  ArkodeErk(int n, Rhs rhs, const IntegratorOptions& options);
  ~ArkodeErk() override;
  ArkodeErk(const ArkodeErk&) = delete;
  ArkodeErk& operator=(const ArkodeErk&) = delete;

  void reset(double t0, const double* y0) override;
  // A discontinuity restarts ERKStep at t (its first stage is then f on the far side),
  // with the last step size as the first; either way the interpolation nodes start anew.
  void breakpoint(double t, const double* y, bool discontinuous) override;
  Outcome advance(double t_out, bool one_step, double* t_reached) override;
  // May take the next step first (see above); within the last step returned by advance.
  void dky(double t, int k, double* y) override;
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
