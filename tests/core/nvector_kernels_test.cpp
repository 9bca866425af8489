// The short-vector kernels against the library's own serial N_Vector: every replaced
// operation, with the aliasing and coefficient special cases CVODE uses, must give the
// same numbers to the last bit (the motion results did not move when they were installed).
#include "core/nvector_kernels.hpp"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <stdexcept>
#include <vector>

namespace rollres::core {
namespace {

constexpr int kVectors = 6;

// Two sets of vectors holding the same data: one with the library's operations, one with
// the kernels installed on its template (the others are clones, as CVODE makes them).
// The parameter is the vector length: the motion state's 8 takes the kernels' fixed-length
// loops, every other length their general loops.
class KernelsTest : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    length_ = GetParam();
    ASSERT_EQ(SUNContext_Create(nullptr, &ctx_), 0);
    N_Vector lib_template = N_VNew_Serial(length_, ctx_);
    N_Vector fast_template = N_VNew_Serial(length_, ctx_);
    install_short_vector_kernels(fast_template);
    for (int j = 0; j < kVectors; ++j) {
      lib_.push_back(N_VClone(lib_template));
      fast_.push_back(N_VClone(fast_template));
    }
    N_VDestroy(lib_template);
    N_VDestroy(fast_template);
    fill(1);
  }
  void TearDown() override {
    for (N_Vector v : lib_) N_VDestroy(v);
    for (N_Vector v : fast_) N_VDestroy(v);
    SUNContext_Free(&ctx_);
  }
  // Values over several decades and both signs, some exactly zero.
  void fill(unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> mant(-1.0, 1.0);
    std::uniform_int_distribution<int> expo(-12, 6);
    for (int j = 0; j < kVectors; ++j)
      for (int i = 0; i < length_; ++i) {
        const double v = (i + j) % 7 == 3 ? 0.0 : std::ldexp(mant(gen), expo(gen));
        NV_Ith_S(lib_[j], i) = v;
        NV_Ith_S(fast_[j], i) = v;
      }
  }
  void expect_same(const char* what) {
    for (int j = 0; j < kVectors; ++j)
      for (int i = 0; i < length_; ++i) {
        const double a = NV_Ith_S(lib_[j], i), b = NV_Ith_S(fast_[j], i);
        ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << what << ": vector " << j << "[" << i << "] library "
                                                    << a << ", kernel " << b;
      }
  }
  static void expect_same_value(double a, double b, const char* what) {
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << what << ": library " << a << ", kernel " << b;
  }

  int length_ = 0;
  SUNContext ctx_ = nullptr;
  std::vector<N_Vector> lib_, fast_;
};

INSTANTIATE_TEST_SUITE_P(Lengths, KernelsTest, ::testing::Values(8, 1, 5, 13),
                         [](const ::testing::TestParamInfo<int>& length) { return "n" + std::to_string(length.param); });

TEST_P(KernelsTest, LinearSumEveryCoefficientCaseAndAlias) {
  const double coefficients[] = {1.0, -1.0, 0.0, 0.375, -2.5e-3, 7.0};
  for (const double a : coefficients)
    for (const double b : {1.0, -1.0, 0.0, 0.375, -0.375, 2.5e-3, 7.0, a, -a}) {
      for (int alias = 0; alias < 3; ++alias) {  // z separate, z == x, z == y
        fill(unsigned(alias + 7 * int(1000 * a + b)));
        auto run = [&](std::vector<N_Vector>& v) {
          N_Vector z = alias == 0 ? v[2] : alias == 1 ? v[0] : v[1];
          N_VLinearSum(a, v[0], b, v[1], z);
        };
        run(lib_);
        run(fast_);
        expect_same("N_VLinearSum");
      }
    }
}

TEST_P(KernelsTest, ElementwiseOperations) {
  for (const double c : {1.0, -1.0, 0.0, 3.25, -1e-7}) {
    fill(11);
    for (auto* v : {&lib_, &fast_}) {
      N_VScale(c, (*v)[0], (*v)[1]);
      N_VScale(c, (*v)[2], (*v)[2]);  // in place
      N_VConst(c, (*v)[3]);
      N_VAddConst((*v)[4], c, (*v)[5]);
    }
    expect_same("N_VScale / N_VConst / N_VAddConst");
  }
  fill(12);
  for (auto* v : {&lib_, &fast_}) {
    N_VProd((*v)[0], (*v)[1], (*v)[2]);
    N_VAbs((*v)[3], (*v)[4]);
    N_VCompare(1e-3, (*v)[1], (*v)[5]);
  }
  expect_same("N_VProd / N_VAbs / N_VCompare");
  fill(13);
  for (auto* v : {&lib_, &fast_}) {
    N_VAbs((*v)[1], (*v)[1]);
    N_VAddConst((*v)[1], 1.0, (*v)[1]);  // no zeros
    N_VDiv((*v)[0], (*v)[1], (*v)[2]);
    N_VInv((*v)[1], (*v)[3]);
  }
  expect_same("N_VDiv / N_VInv");
}

TEST_P(KernelsTest, ReductionsInTheSameOrder) {
  for (unsigned seed = 20; seed < 30; ++seed) {
    fill(seed);
    expect_same_value(N_VWrmsNorm(lib_[0], lib_[1]), N_VWrmsNorm(fast_[0], fast_[1]), "N_VWrmsNorm");
    expect_same_value(N_VDotProd(lib_[0], lib_[1]), N_VDotProd(fast_[0], fast_[1]), "N_VDotProd");
    expect_same_value(N_VMaxNorm(lib_[2]), N_VMaxNorm(fast_[2]), "N_VMaxNorm");
    expect_same_value(N_VMin(lib_[3]), N_VMin(fast_[3]), "N_VMin");
    expect_same_value(N_VWSqrSumLocal(lib_[0], lib_[4]), N_VWSqrSumLocal(fast_[0], fast_[4]), "N_VWSqrSumLocal");
    // Zeros present: the test reports them and inverts the rest.
    const bool lib_ok = N_VInvTest(lib_[5], lib_[0]) != SUNFALSE;
    const bool fast_ok = N_VInvTest(fast_[5], fast_[0]) != SUNFALSE;
    EXPECT_EQ(lib_ok, fast_ok);
    expect_same("N_VInvTest");
  }
}

TEST_P(KernelsTest, FusedAndVectorArrayOperations) {
  double c[kVectors] = {1.0, -0.5, 2.0, 1e-3, -1.0, 0.25};
  for (int nvec = 1; nvec <= 4; ++nvec) {
    // z separate (ERK stages), z == X[0] (Nordsieck updates), z == the last term (each
    // term then reads the sum so far, as the library's fallback does).
    for (int alias = 0; alias < 3; ++alias) {
      fill(unsigned(40 + nvec * 3 + alias));
      for (auto* v : {&lib_, &fast_}) {
        N_Vector X[4] = {(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
        N_VLinearCombination(nvec, c, X, alias == 0 ? (*v)[5] : alias == 1 ? (*v)[0] : (*v)[nvec - 1]);
      }
      expect_same("N_VLinearCombination");
    }
    fill(unsigned(60 + nvec));
    for (auto* v : {&lib_, &fast_}) {
      N_Vector Y[3] = {(*v)[1], (*v)[2], (*v)[3]};
      N_Vector Z[3] = {(*v)[1], (*v)[4], (*v)[3]};  // in place and out of place
      N_VScaleAddMulti(std::min(nvec, 3), c, (*v)[0], Y, Z);
    }
    expect_same("N_VScaleAddMulti");
  }
  fill(70);
  double norms_lib[2], norms_fast[2];
  for (auto* v : {&lib_, &fast_}) {
    N_Vector X[2] = {(*v)[0], (*v)[1]}, Y[2] = {(*v)[2], (*v)[3]}, Z[2] = {(*v)[4], (*v)[5]};
    N_VScaleVectorArray(2, c, X, X);
    N_VLinearSumVectorArray(2, 0.5, X, -2.0, Y, Z);
    N_Vector W[2] = {(*v)[2], (*v)[3]};
    N_VWrmsNormVectorArray(2, Z, W, v == &lib_ ? norms_lib : norms_fast);
    N_VConstVectorArray(2, 4.0, Y);
  }
  expect_same("vector-array operations");
  expect_same_value(norms_lib[0], norms_fast[0], "N_VWrmsNormVectorArray[0]");
  expect_same_value(norms_lib[1], norms_fast[1], "N_VWrmsNormVectorArray[1]");
}

TEST(ShortVectorKernels, RefuseANonSerialVector) {
  EXPECT_THROW(install_short_vector_kernels(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace rollres::core
