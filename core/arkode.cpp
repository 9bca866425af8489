#include "core/arkode.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/nvector_kernels.hpp"

namespace rollres::core {

// ---- Hermite interpolation -------------------------------------------------------------

void HermiteInterpolant::build(int n, int m, const double* t, const double* const* y, const double* const* f) {
  if (m < 1 || m > kMaxNodes || n < 1) throw std::logic_error("HermiteInterpolant: 1 to 4 nodes");
  n_ = n;
  terms_ = 2 * m;
  coefficients_.assign(std::size_t(terms_) * std::size_t(n), 0.0);
  auto d = [&](int term, int j) -> double& { return coefficients_[std::size_t(term) * std::size_t(n) + std::size_t(j)]; };
  for (int i = 0; i < m; ++i) {
    z_[2 * i] = z_[2 * i + 1] = t[i];
    for (int j = 0; j < n; ++j) d(2 * i, j) = d(2 * i + 1, j) = y[i][j];
  }
  // Divided differences in place, from the top so that d(i - 1) still holds order - 1;
  // the repeated node's first difference is the derivative.
  for (int order = 1; order < terms_; ++order)
    for (int i = terms_ - 1; i >= order; --i) {
      if (order == 1 && (i % 2) == 1) {
        for (int j = 0; j < n; ++j) d(i, j) = f[i / 2][j];
        continue;
      }
      const double dz = z_[i] - z_[i - order];
      for (int j = 0; j < n; ++j) d(i, j) = (d(i, j) - d(i - 1, j)) / dz;
    }
}

void HermiteInterpolant::evaluate(double t, int k, double* out) const {
  if (k < 0 || k > 1) throw std::logic_error("HermiteInterpolant: derivative order 0 or 1");
  const double* c = coefficients_.data();
  const std::size_t n = std::size_t(n_);
  for (std::size_t j = 0; j < n; ++j) {
    // Horner on the Newton form, with its derivative.
    double p = c[std::size_t(terms_ - 1) * n + j], dp = 0.0;
    for (int term = terms_ - 2; term >= 0; --term) {
      const double w = t - z_[term];
      dp = dp * w + p;
      p = p * w + c[std::size_t(term) * n + j];
    }
    out[j] = k == 0 ? p : dp;
  }
}

// ---- ERKStep wrapper -------------------------------------------------------------------

namespace {

ARKODE_ERKTableID table_id(IntegratorOptions::ErkTable t) {
  switch (t) {
    case IntegratorOptions::ErkTable::dormand_prince_5: return ARKODE_DORMAND_PRINCE_7_4_5;
    case IntegratorOptions::ErkTable::verner_6: return ARKODE_VERNER_8_5_6;
    case IntegratorOptions::ErkTable::fehlberg_8: return ARKODE_FEHLBERG_13_7_8;
  }
  throw std::invalid_argument("unknown ERK table");
}

struct Node {
  double t = 0;
  std::vector<double> y, f;
};

}  // namespace

struct ArkodeErk::Impl {
  static constexpr long kRing = 6;  // nodes kept: the interpolation uses at most four

  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr, out = nullptr, atol = nullptr;
  Rhs rhs;
  std::string* error = nullptr;
  IntegratorOptions options;
  int n = 0;
  long own_evaluations = 0;
  long steps_base = 0, evaluations_base = 0;  // counts before the last ERKStepReset
  // Step ends of the current segment, by absolute index: [first, last] are kept, current is
  // the end of the last step returned by advance (last may be one step ahead).
  Node ring[kRing];
  long first = 0, last = 0, current = 0;
  double t_stop = std::numeric_limits<double>::quiet_NaN();
  bool failed = false;
  HermiteInterpolant interp;
  long interp_lo = -1, interp_hi = -1;

  Node& node(long i) { return ring[i % kRing]; }

  static int f(realtype t, N_Vector yv, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    return guarded_rhs(self->rhs, t, NV_DATA_S(yv), NV_DATA_S(ydot), long(NV_LENGTH_S(ydot)), self->error);
  }
  static void err(int code, const char* module, const char* function, char* msg, void* user) {
    keep_library_error(static_cast<Impl*>(user)->error, code, module, function, msg);
  }

  // f(t, y) into out (y holds the state), through the same callback contract; a failure
  // is kept for the next advance.
  const double* evaluate(double t) {
    ++own_evaluations;
    if (Impl::f(t, y, out, this) != 0) {
      failed = true;
      if (error->empty()) *error = "right-hand side failed at t = " + std::to_string(t);
    }
    return NV_DATA_S(out);
  }
  void configure(double t0);
  // ERKStepReset at t from y, keeping the run's step and evaluation totals.
  void reset_keeping_counts(double t) {
    long s0 = 0, e0 = 0, s1 = 0, e1 = 0;
    ERKStepGetNumSteps(mem, &s0);
    ERKStepGetNumRhsEvals(mem, &e0);
    if (ERKStepReset(mem, t, y) < 0) throw std::runtime_error("ERKStepReset failed");
    ERKStepGetNumSteps(mem, &s1);
    ERKStepGetNumRhsEvals(mem, &e1);
    steps_base += s0 - s1;
    evaluations_base += e0 - e1;
  }
  void start_segment(double t, const double* y0, const double* f0);
  bool take_step();
  void build_interpolant(long lo, long hi);
};

void ArkodeErk::Impl::configure(double t0) {
  mem = ERKStepCreate(Impl::f, t0, y, ctx);
  if (!mem) throw std::runtime_error("ERKStepCreate failed");
  auto ok = [](int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string("ARKODE setup failed in ") + what);
  };
  const IntegratorOptions& o = options;
  ok(ERKStepSetUserData(mem, this), "ERKStepSetUserData");
  ok(ERKStepSetErrHandlerFn(mem, Impl::err, this), "ERKStepSetErrHandlerFn");
  ok(ERKStepSetTableNum(mem, table_id(o.erk_table)), "ERKStepSetTableNum");
  if (o.atol_components.empty()) {
    ok(ERKStepSStolerances(mem, o.rtol, o.atol), "ERKStepSStolerances");
  } else {
    atol = N_VNew_Serial(n, ctx);
    if (!atol) throw std::runtime_error("N_VNew_Serial failed");
    for (int i = 0; i < n; ++i) NV_Ith_S(atol, i) = o.atol_components[std::size_t(i)];
    ok(ERKStepSVtolerances(mem, o.rtol, atol), "ERKStepSVtolerances");
  }
  ok(ERKStepSetMaxNumSteps(mem, o.max_steps), "ERKStepSetMaxNumSteps");
  if (o.min_step_s > 0) ok(ERKStepSetMinStep(mem, o.min_step_s), "ERKStepSetMinStep");
  if (o.max_step_s > 0) ok(ERKStepSetMaxStep(mem, o.max_step_s), "ERKStepSetMaxStep");
  // The cubic Hermite costs no evaluation, and its derivative at the step's end is f there
  // exactly: the wrapper's own interpolation reads it.
  ok(ERKStepSetInterpolantType(mem, ARK_INTERP_HERMITE), "ERKStepSetInterpolantType");
  ok(ERKStepSetInterpolantDegree(mem, 3), "ERKStepSetInterpolantDegree");
  ERKStepSetMaxHnilWarns(mem, -1);
}

void ArkodeErk::Impl::start_segment(double t, const double* y0, const double* f0) {
  const long i = current + 1;
  Node& nd = node(i);
  nd.t = t;
  std::copy(y0, y0 + n, nd.y.begin());
  std::copy(f0, f0 + n, nd.f.begin());
  first = last = current = i;
  interp_lo = interp_hi = -1;
}

bool ArkodeErk::Impl::take_step() {
  if (failed) return false;
  long taken = 0;
  ERKStepGetNumSteps(mem, &taken);
  if (taken >= options.max_steps) return false;
  realtype t = 0;
  const int flag = ERKStepEvolve(mem, t_stop, y, &t, ARK_ONE_STEP);
  if (flag < 0) {
    failed = true;
    if (error->empty()) *error = std::string("ARKODE failed: ") + ERKStepGetReturnFlagName(flag);
    return false;
  }
  Node& nd = node(last + 1);
  nd.t = t;
  std::copy(NV_DATA_S(y), NV_DATA_S(y) + n, nd.y.begin());
  if (ERKStepGetDky(mem, t, 1, out) < 0) throw std::logic_error("ERKStepGetDky at the step's end failed");
  std::copy(NV_DATA_S(out), NV_DATA_S(out) + n, nd.f.begin());
  ++last;
  first = std::max(first, last - kRing + 1);
  return true;
}

void ArkodeErk::Impl::build_interpolant(long lo, long hi) {
  if (lo == interp_lo && hi == interp_hi) return;
  double t[HermiteInterpolant::kMaxNodes];
  const double* ys[HermiteInterpolant::kMaxNodes];
  const double* fs[HermiteInterpolant::kMaxNodes];
  int m = 0;
  for (long i = lo; i <= hi; ++i, ++m) {
    t[m] = node(i).t;
    ys[m] = node(i).y.data();
    fs[m] = node(i).f.data();
  }
  interp.build(n, m, t, ys, fs);
  interp_lo = lo;
  interp_hi = hi;
}

ArkodeErk::ArkodeErk(int n, Rhs rhs, const IntegratorOptions& options) : impl_(std::make_unique<Impl>()), n_(n) {
  if (const Issues e = check(options); !e.empty()) throw std::invalid_argument(first_issue(e));
  if (options.method != IntegratorOptions::Method::erk) throw std::invalid_argument("ArkodeErk: the method must be erk");
  if (n <= 0) throw std::invalid_argument("ArkodeErk: system size must be positive");
  if (!options.atol_components.empty() && int(options.atol_components.size()) != n)
    throw std::invalid_argument("ArkodeErk: atol_components must have one entry per component");
  Impl& m = *impl_;
  m.rhs = std::move(rhs);
  m.error = &error_;
  m.options = options;
  m.n = n;
  for (Node& nd : m.ring) nd.y.assign(std::size_t(n), 0.0), nd.f.assign(std::size_t(n), 0.0);
  if (SUNContext_Create(nullptr, &m.ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  m.y = N_VNew_Serial(n, m.ctx);
  m.out = N_VNew_Serial(n, m.ctx);
  if (!m.y || !m.out) throw std::runtime_error("N_VNew_Serial failed");
  // Before ERKStep clones its stage vectors from y.
  if (options.short_vector_kernels) {
    install_short_vector_kernels(m.y);
    install_short_vector_kernels(m.out);
  }
}

ArkodeErk::~ArkodeErk() {
  if (!impl_) return;
  if (impl_->mem) ERKStepFree(&impl_->mem);
  if (impl_->y) N_VDestroy(impl_->y);
  if (impl_->out) N_VDestroy(impl_->out);
  if (impl_->atol) N_VDestroy(impl_->atol);
  if (impl_->ctx) SUNContext_Free(&impl_->ctx);
}

void ArkodeErk::reset(double t0, const double* y0) {
  Impl& m = *impl_;
  error_.clear();
  m.failed = false;
  m.t_stop = std::numeric_limits<double>::quiet_NaN();
  std::copy(y0, y0 + n_, NV_DATA_S(m.y));
  if (!m.mem) {
    m.configure(t0);
  } else {
    ERKStepSetInitStep(m.mem, 0.0);  // estimate the first step anew
    m.reset_keeping_counts(t0);
  }
  m.start_segment(t0, y0, m.evaluate(t0));
}

void ArkodeErk::breakpoint(double t, const double* y, bool discontinuous) {
  Impl& m = *impl_;
  if (m.current != m.last || m.node(m.current).t != t)
    throw std::logic_error("ArkodeErk::breakpoint away from the last step's end");
  if (!discontinuous) {
    const Node here = m.node(m.current);
    m.start_segment(t, here.y.data(), here.f.data());
    return;
  }
  double h = 0;
  ERKStepGetCurrentStep(m.mem, &h);
  std::copy(y, y + n_, NV_DATA_S(m.y));
  ERKStepSetInitStep(m.mem, h);
  m.reset_keeping_counts(t);
  m.start_segment(t, y, m.evaluate(t));
}

OdeIntegrator::Outcome ArkodeErk::advance(double t_out, bool one_step, double* t_reached) {
  Impl& m = *impl_;
  if (!m.mem) throw std::logic_error("ArkodeErk::advance before reset");
  if (t_out != m.t_stop) {
    m.t_stop = t_out;
    ERKStepSetStopTime(m.mem, t_out);
  }
  do {
    if (m.current == m.last) {
      if (!(m.node(m.last).t < t_out) || !m.take_step()) {
        *t_reached = m.node(m.current).t;
        if (error_.empty())
          error_ = m.node(m.last).t < t_out ? "ARKODE reached max_steps" : "ARKODE is already at t_out";
        return Outcome::failed;
      }
    }
    ++m.current;
  } while (!one_step && m.node(m.current).t < t_out);
  *t_reached = m.node(m.current).t;
  return Outcome::reached;
}

void ArkodeErk::dky(double t, int k, double* out) {
  Impl& m = *impl_;
  if (k < 0 || k > 1) throw std::logic_error("ArkodeErk::dky: k must be 0 or 1");
  Node& b = m.node(m.current);
  if (t == b.t) {
    std::copy_n((k == 0 ? b.y : b.f).data(), n_, out);
    return;
  }
  if (m.current == m.first) throw std::logic_error("ArkodeErk::dky: no step taken in this segment");
  const Node& a = m.node(m.current - 1);
  const double h = b.t - a.t, fuzz = 1e-12 * (std::fabs(b.t) + h);
  if (t < a.t - fuzz || t > b.t + fuzz) throw std::logic_error("ArkodeErk::dky outside the last step");
  if (m.current == m.last && b.t < m.t_stop) m.take_step();  // the next step: a node beyond
  long lo = std::max(m.first, m.current - 2), hi = std::min(m.last, m.current + 1);
  if (lo < m.current - 1 && a.t - m.node(lo).t < 0.25 * h) lo = m.current - 1;
  if (hi > m.current && m.node(hi).t - b.t < 0.25 * h) hi = m.current;
  m.build_interpolant(lo, hi);
  m.interp.evaluate(t, k, out);
}

const double* ArkodeErk::y() const { return impl_->ring[impl_->current % Impl::kRing].y.data(); }

long ArkodeErk::steps() const {
  long n = 0;
  if (impl_->mem) ERKStepGetNumSteps(impl_->mem, &n);
  return impl_->steps_base + n;
}

long ArkodeErk::rhs_evaluations() const {
  long n = 0;
  if (impl_->mem) ERKStepGetNumRhsEvals(impl_->mem, &n);
  return impl_->evaluations_base + n + impl_->own_evaluations;
}

}  // namespace rollres::core
