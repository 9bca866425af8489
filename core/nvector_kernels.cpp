#include "core/nvector_kernels.hpp"

#include <nvector/nvector_serial.h>

#include <cmath>
#include <stdexcept>

namespace rollres::core {
namespace {

using Real = realtype;

inline sunindextype len(N_Vector v) { return NV_LENGTH_S(v); }
inline Real* dat(N_Vector v) { return NV_DATA_S(v); }

// Calls body(i) for i in [0, n). The motion state's length gets a loop of constant trip
// count, which the compiler unrolls (about half the instructions of the general loop).
constexpr sunindextype kMotionLength = 8;
template <class Body>
inline void each(sunindextype n, Body body) {
  if (n == kMotionLength) {
    for (sunindextype i = 0; i < kMotionLength; ++i) body(i);
  } else {
    for (sunindextype i = 0; i < n; ++i) body(i);
  }
}

// The special cases of N_VLinearSum_Serial are kept, so that the results are the same to
// the last bit: a (x + y) and a (x - y) round differently from a x + b y.
void linear_sum(Real a, N_Vector x, Real b, N_Vector y, N_Vector z) {
  const sunindextype n = len(x);
  const Real* xd = dat(x);
  const Real* yd = dat(y);
  Real* zd = dat(z);
  if (a == b) {
    each(n, [&](sunindextype i) { zd[i] = a * (xd[i] + yd[i]); });
  } else if (a == -b) {
    each(n, [&](sunindextype i) { zd[i] = a * (xd[i] - yd[i]); });
  } else {
    // Covers a or b = +-1 (exact products) and the axpy forms z == x or z == y.
    each(n, [&](sunindextype i) { zd[i] = a * xd[i] + b * yd[i]; });
  }
}

void const_fill(Real c, N_Vector z) {
  Real* zd = dat(z);
  each(len(z), [&](sunindextype i) { zd[i] = c; });
}

void prod(N_Vector x, N_Vector y, N_Vector z) {
  const Real *xd = dat(x), *yd = dat(y);
  Real* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = xd[i] * yd[i]; });
}

void divide(N_Vector x, N_Vector y, N_Vector z) {
  const Real *xd = dat(x), *yd = dat(y);
  Real* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = xd[i] / yd[i]; });
}

void scale(Real c, N_Vector x, N_Vector z) {
  const Real* xd = dat(x);
  Real* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = c * xd[i]; });
}

void abs_value(N_Vector x, N_Vector z) {
  const Real* xd = dat(x);
  Real* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = std::fabs(xd[i]); });
}

void inv(N_Vector x, N_Vector z) {
  const Real* xd = dat(x);
  Real* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = 1.0 / xd[i]; });
}

void add_const(N_Vector x, Real b, N_Vector z) {
  const Real* xd = dat(x);
  Real* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = xd[i] + b; });
}

Real dot(N_Vector x, N_Vector y) {
  const Real *xd = dat(x), *yd = dat(y);
  Real sum = 0.0;
  each(len(x), [&](sunindextype i) { sum += xd[i] * yd[i]; });
  return sum;
}

Real max_norm(N_Vector x) {
  const Real* xd = dat(x);
  Real m = 0.0;
  each(len(x), [&](sunindextype i) {
    if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
  });
  return m;
}

Real wsqr_sum(N_Vector x, N_Vector w) {
  const Real *xd = dat(x), *wd = dat(w);
  Real sum = 0.0;
  each(len(x), [&](sunindextype i) {
    const Real p = xd[i] * wd[i];
    sum += p * p;
  });
  return sum;
}

// sqrt(sum (x_i w_i)^2 / N), as N_VWrmsNorm_Serial.
Real wrms_norm(N_Vector x, N_Vector w) { return std::sqrt(wsqr_sum(x, w) / Real(len(x))); }

Real min_value(N_Vector x) {
  const Real* xd = dat(x);
  Real m = xd[0];
  for (sunindextype i = 1, n = len(x); i < n; ++i)
    if (xd[i] < m) m = xd[i];
  return m;
}

void compare(Real c, N_Vector x, N_Vector z) {
  const Real* xd = dat(x);
  Real* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = std::fabs(xd[i]) >= c ? 1.0 : 0.0; });
}

booleantype inv_test(N_Vector x, N_Vector z) {
  const Real* xd = dat(x);
  Real* zd = dat(z);
  booleantype no_zero = SUNTRUE;
  for (sunindextype i = 0, n = len(x); i < n; ++i) {
    if (xd[i] == 0.0) no_zero = SUNFALSE;
    else zd[i] = 1.0 / xd[i];
  }
  return no_zero;
}

// z = sum_j c_j X_j, accumulated in j order as the library's fallback (fused operations
// off, the serial default) does.
int linear_combination(int nvec, Real* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  if (nvec == 1) {
    scale(c[0], X[0], z);
    return 0;
  }
  const sunindextype n = len(z);
  Real* zd = dat(z);
  const Real* x0 = dat(X[0]);
  bool z_is_a_later_term = false;  // then each term must read z as the sum so far
  for (int j = 1; j < nvec; ++j) z_is_a_later_term |= dat(X[j]) == zd;
  if (n == kMotionLength && !z_is_a_later_term) {
    // The motion state: the sum in registers, the same operations in the same order.
    Real sum[kMotionLength];
    for (sunindextype i = 0; i < kMotionLength; ++i) sum[i] = c[0] * x0[i];
    for (int j = 1; j < nvec; ++j) {
      const Real* xd = dat(X[j]);
      const Real cj = c[j];
      for (sunindextype i = 0; i < kMotionLength; ++i) sum[i] += cj * xd[i];
    }
    for (sunindextype i = 0; i < kMotionLength; ++i) zd[i] = sum[i];
    return 0;
  }
  each(n, [&](sunindextype i) { zd[i] = c[0] * x0[i]; });
  for (int j = 1; j < nvec; ++j) {
    const Real* xd = dat(X[j]);
    const Real cj = c[j];
    each(n, [&](sunindextype i) { zd[i] += cj * xd[i]; });
  }
  return 0;
}

// Z_j = a_j x + Y_j.
int scale_add_multi(int nvec, Real* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const sunindextype n = len(x);
  const Real* xd = dat(x);
  for (int j = 0; j < nvec; ++j) {
    const Real* yd = dat(Y[j]);
    Real* zd = dat(Z[j]);
    const Real aj = a[j];
    each(n, [&](sunindextype i) { zd[i] = aj * xd[i] + yd[i]; });
  }
  return 0;
}

int scale_vector_array(int nvec, Real* c, N_Vector* X, N_Vector* Z) {
  for (int j = 0; j < nvec; ++j) scale(c[j], X[j], Z[j]);
  return 0;
}

int linear_sum_vector_array(int nvec, Real a, N_Vector* X, Real b, N_Vector* Y, N_Vector* Z) {
  for (int j = 0; j < nvec; ++j) linear_sum(a, X[j], b, Y[j], Z[j]);
  return 0;
}

int const_vector_array(int nvec, Real c, N_Vector* Z) {
  for (int j = 0; j < nvec; ++j) const_fill(c, Z[j]);
  return 0;
}

int wrms_norm_vector_array(int nvec, N_Vector* X, N_Vector* W, Real* norms) {
  for (int j = 0; j < nvec; ++j) norms[j] = wrms_norm(X[j], W[j]);
  return 0;
}

}  // namespace

void install_short_vector_kernels(N_Vector v) {
  if (!v || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL)
    throw std::invalid_argument("install_short_vector_kernels: not a serial N_Vector");
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = const_fill;
  o->nvprod = prod;
  o->nvdiv = divide;
  o->nvscale = scale;
  o->nvabs = abs_value;
  o->nvinv = inv;
  o->nvaddconst = add_const;
  o->nvdotprod = dot;
  o->nvmaxnorm = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvmin = min_value;
  o->nvcompare = compare;
  o->nvinvtest = inv_test;
  o->nvdotprodlocal = dot;
  o->nvmaxnormlocal = max_norm;
  o->nvminlocal = min_value;
  o->nvinvtestlocal = inv_test;
  o->nvwsqrsumlocal = wsqr_sum;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
  o->nvscalevectorarray = scale_vector_array;
  o->nvlinearsumvectorarray = linear_sum_vector_array;
  o->nvconstvectorarray = const_vector_array;
  o->nvwrmsnormvectorarray = wrms_norm_vector_array;
}

}  // namespace rollres::core
