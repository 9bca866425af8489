#include "core/cvode.hpp"

#include "core/nvector_kernels.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <stdexcept>

namespace rollres::core {

struct Cvode::Impl {
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr;
  N_Vector dky = nullptr;
  N_Vector atol = nullptr;  // per component (IntegratorOptions::atol_components)
  SUNMatrix A = nullptr;
  SUNLinearSolver ls = nullptr;
  SUNNonlinearSolver nls = nullptr;
  Rhs rhs;
  RootFn roots;
  std::string* error = nullptr;
  bool initialized = false;
  int n_roots = 0;
  IntegratorOptions options;
  long steps_base = 0, evaluations_base = 0;  // counts before the last reinitialization

  static int f(realtype t, N_Vector y, N_Vector ydot, void* user) {
    // Serial vectors (N_VNew_Serial and its clones): their data directly.
    auto* self = static_cast<Impl*>(user);
    return guarded_rhs(self->rhs, t, NV_DATA_S(y), NV_DATA_S(ydot), long(NV_LENGTH_S(ydot)), self->error);
  }
  static int g(realtype t, N_Vector y, realtype* gout, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      self->roots(t, N_VGetArrayPointer(y), gout);
      return 0;
    } catch (const std::exception& e) {
      *self->error = std::string("root function failed: ") + e.what();
    } catch (...) {
      *self->error = "root function failed with an unknown exception";
    }
    return -1;
  }
  static void err(int code, const char* module, const char* function, char* msg, void* user) {
    keep_library_error(static_cast<Impl*>(user)->error, code, module, function, msg);
  }
};

Cvode::Cvode(int n, Rhs rhs, const IntegratorOptions& options, int n_roots, RootFn roots)
    : impl_(std::make_unique<Impl>()), n_(n) {
  if (const Issues e = check(options); !e.empty()) throw std::invalid_argument(first_issue(e));
  if (options.method == IntegratorOptions::Method::erk) throw std::invalid_argument("Cvode: erk is ARKODE's (core/arkode.hpp)");
  if (!options.atol_components.empty() && int(options.atol_components.size()) != n)
    throw std::invalid_argument("Cvode: atol_components must have one entry per component");
  if (n <= 0) throw std::invalid_argument("Cvode: system size must be positive");
  if (n_roots > 0 && !roots) throw std::invalid_argument("Cvode: root count given without a root function");
  impl_->rhs = std::move(rhs);
  impl_->roots = std::move(roots);
  impl_->n_roots = n_roots;
  impl_->error = &error_;
  impl_->options = options;
  if (SUNContext_Create(nullptr, &impl_->ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  impl_->y = N_VNew_Serial(n, impl_->ctx);
  impl_->dky = N_VNew_Serial(n, impl_->ctx);
  if (!impl_->y || !impl_->dky) throw std::runtime_error("N_VNew_Serial failed");
  // Before any clone: CVODE's and the solver's vectors copy these kernels.
  if (options.short_vector_kernels) {
    install_short_vector_kernels(impl_->y);
    install_short_vector_kernels(impl_->dky);
  }
  const bool adams = options.method == IntegratorOptions::Method::adams;
  impl_->mem = CVodeCreate(adams ? CV_ADAMS : CV_BDF, impl_->ctx);
  if (!impl_->mem || !impl_->y) throw std::runtime_error("CVodeCreate failed");
}

Cvode::~Cvode() {
  if (!impl_) return;
  if (impl_->mem) CVodeFree(&impl_->mem);
  if (impl_->ls) SUNLinSolFree(impl_->ls);
  if (impl_->nls) SUNNonlinSolFree(impl_->nls);
  if (impl_->A) SUNMatDestroy(impl_->A);
  if (impl_->y) N_VDestroy(impl_->y);
  if (impl_->dky) N_VDestroy(impl_->dky);
  if (impl_->atol) N_VDestroy(impl_->atol);
  if (impl_->ctx) SUNContext_Free(&impl_->ctx);
}

void Cvode::reset(double t0, const double* y0) {
  error_.clear();
  double* y = N_VGetArrayPointer(impl_->y);
  for (int i = 0; i < n_; ++i) y[i] = y0[i];
  void* mem = impl_->mem;
  if (impl_->initialized) {
    // CVodeReInit zeroes the counters: keep the run's totals.
    const long steps_before = steps(), evaluations_before = rhs_evaluations();
    CVodeReInit(mem, t0, impl_->y);
    impl_->steps_base += steps_before - steps();
    impl_->evaluations_base += evaluations_before - rhs_evaluations();
    return;
  }
  const IntegratorOptions& o = impl_->options;
  auto ok = [](int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string("CVODE setup failed in ") + what);
  };
  ok(CVodeInit(mem, Impl::f, t0, impl_->y), "CVodeInit");
  ok(CVodeSetUserData(mem, impl_.get()), "CVodeSetUserData");
  ok(CVodeSetErrHandlerFn(mem, Impl::err, impl_.get()), "CVodeSetErrHandlerFn");
  if (o.atol_components.empty()) {
    ok(CVodeSStolerances(mem, o.rtol, o.atol), "CVodeSStolerances");
  } else {
    impl_->atol = N_VNew_Serial(n_, impl_->ctx);
    if (!impl_->atol) throw std::runtime_error("N_VNew_Serial failed");
    for (int i = 0; i < n_; ++i) NV_Ith_S(impl_->atol, i) = o.atol_components[std::size_t(i)];
    ok(CVodeSVtolerances(mem, o.rtol, impl_->atol), "CVodeSVtolerances");
  }
  ok(CVodeSetMaxNumSteps(mem, o.max_steps), "CVodeSetMaxNumSteps");
  if (o.min_step_s > 0) ok(CVodeSetMinStep(mem, o.min_step_s), "CVodeSetMinStep");
  if (o.max_step_s > 0) ok(CVodeSetMaxStep(mem, o.max_step_s), "CVodeSetMaxStep");
  if (o.max_order > 0) ok(CVodeSetMaxOrd(mem, o.max_order), "CVodeSetMaxOrd");
  CVodeSetMaxHnilWarns(mem, -1);
  if (o.method == IntegratorOptions::Method::adams) {
    impl_->nls = SUNNonlinSol_FixedPoint(impl_->y, 0, impl_->ctx);
    ok(CVodeSetNonlinearSolver(mem, impl_->nls), "CVodeSetNonlinearSolver");
  } else {
    impl_->A = SUNDenseMatrix(n_, n_, impl_->ctx);
    impl_->ls = SUNLinSol_Dense(impl_->y, impl_->A, impl_->ctx);
    ok(CVodeSetLinearSolver(mem, impl_->ls, impl_->A), "CVodeSetLinearSolver");
  }
  if (impl_->n_roots > 0) ok(CVodeRootInit(mem, impl_->n_roots, Impl::g), "CVodeRootInit");
  impl_->initialized = true;
}

void Cvode::breakpoint(double t, const double* y, bool discontinuous) {
  if (discontinuous) reset(t, y);
}

Cvode::Outcome Cvode::advance(double t_out, bool one_step, double* t_reached) {
  if (!impl_->initialized) throw std::logic_error("Cvode::advance before reset");
  CVodeSetStopTime(impl_->mem, t_out);
  realtype t = 0;
  const int flag = CVode(impl_->mem, t_out, impl_->y, &t, one_step ? CV_ONE_STEP : CV_NORMAL);
  *t_reached = t;
  if (flag == CV_ROOT_RETURN) return Outcome::root;
  if (flag >= 0) return Outcome::reached;
  if (error_.empty()) error_ = std::string("CVODE failed: ") + CVodeGetReturnFlagName(flag);
  return Outcome::failed;
}

void Cvode::dky(double t, int k, double* y) {
  if (CVodeGetDky(impl_->mem, t, k, impl_->dky) < 0)
    throw std::logic_error("CVodeGetDky outside the last step");
  const double* d = N_VGetArrayPointer(impl_->dky);
  for (int i = 0; i < n_; ++i) y[i] = d[i];
}

void Cvode::root_info(int* directions) const { CVodeGetRootInfo(impl_->mem, directions); }

const double* Cvode::y() const { return N_VGetArrayPointer(impl_->y); }

long Cvode::steps() const {
  long n = 0;
  CVodeGetNumSteps(impl_->mem, &n);
  return impl_->steps_base + n;
}

long Cvode::rhs_evaluations() const {
  long n = 0;
  CVodeGetNumRhsEvals(impl_->mem, &n);
  return impl_->evaluations_base + n;
}

}  // namespace rollres::core
