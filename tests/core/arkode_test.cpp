// The ARKODE ERK wrapper (core/arkode.hpp) against closed forms: its Hermite dense output
// is exact on polynomials of its degree, each table integrates a harmonic oscillator to its
// tolerance with dense output as accurate as its step ends, a breakpoint restarts it on
// the far side of a jump, and no exception crosses C.
#include "core/arkode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace rollres::core {
namespace {

using Table = IntegratorOptions::ErkTable;

// p(t) = sum c_k t^k and its derivative.
double poly(const std::vector<double>& c, double t, int k) {
  double v = 0, dv = 0;
  for (std::size_t i = c.size(); i-- > 0;) {
    dv = dv * t + v;
    v = v * t + c[i];
  }
  return k == 0 ? v : dv;
}

TEST(Hermite, ExactOnPolynomialsOfItsDegree) {
  for (int m = 1; m <= HermiteInterpolant::kMaxNodes; ++m) {
    std::vector<double> c;
    for (int k = 0; k < 2 * m; ++k) c.push_back(0.3 * k - 1.0 + 0.1 * k * k);  // degree 2m - 1
    double t[4], y[4], f[4];
    const double* ys[4];
    const double* fs[4];
    const double nodes[4] = {10.0, 10.7, 11.1, 12.0};  // uneven, away from 0
    for (int i = 0; i < m; ++i) {
      t[i] = nodes[i];
      y[i] = poly(c, t[i], 0);
      f[i] = poly(c, t[i], 1);
      ys[i] = &y[i];
      fs[i] = &f[i];
    }
    HermiteInterpolant h;
    h.build(1, m, t, ys, fs);
    for (double s = 10.0; s <= 12.0; s += 0.125) {
      double v = 0, dv = 0;
      h.evaluate(s, 0, &v);
      h.evaluate(s, 1, &dv);
      EXPECT_NEAR(v, poly(c, s, 0), 1e-9 * std::fabs(poly(c, s, 0)) + 1e-9) << m << " nodes at " << s;
      EXPECT_NEAR(dv, poly(c, s, 1), 1e-8 * std::fabs(poly(c, s, 1)) + 1e-8) << m << " nodes at " << s;
    }
  }
}

IntegratorOptions erk(Table table, double tol) {
  IntegratorOptions o;
  o.method = IntegratorOptions::Method::erk;
  o.erk_table = table;
  o.rtol = tol;
  o.atol = tol;
  return o;
}

// y'' = -w^2 y as (y, y'/w): the exact solution (cos wt, -sin wt).
TEST(ArkodeErk, EveryTableFollowsTheOscillatorAndItsDenseOutputDoesToo) {
  const double w = 3.0;
  for (const Table table : {Table::dormand_prince_5, Table::verner_6, Table::fehlberg_8}) {
    ArkodeErk ode(2, [w](double, const double* y, double* yd) { yd[0] = w * y[1], yd[1] = -w * y[0]; },
                  erk(table, 1e-10));
    const double y0[2] = {1.0, 0.0};
    ode.reset(0.0, y0);
    double t = 0, prev = 0, worst_end = 0, worst_dense = 0, worst_rate = 0;
    while (t < 10.0) {
      ASSERT_EQ(ode.advance(10.0, true, &t), OdeIntegrator::Outcome::reached) << ode.error();
      worst_end = std::max(worst_end, std::hypot(ode.y()[0] - std::cos(w * t), ode.y()[1] + std::sin(w * t)));
      for (double s = prev; s <= t; s += (t - prev) / 7.0) {
        double y[2], d[2];
        ode.dky(s, 0, y);
        ode.dky(s, 1, d);
        worst_dense = std::max(worst_dense, std::hypot(y[0] - std::cos(w * s), y[1] + std::sin(w * s)));
        worst_rate = std::max(worst_rate, std::hypot(d[0] + w * std::sin(w * s), d[1] + w * std::cos(w * s)) / w);
      }
      prev = t;
    }
    EXPECT_EQ(t, 10.0);  // lands on t_out
    // Verner 6(5) in SUNDIALS 6.4 holds its tolerance worst of the three (measured: 1.8e-7
    // here, and the largest tolerance factor in core/motion_tolerances.cpp).
    EXPECT_LT(worst_end, table == Table::verner_6 ? 1e-6 : 1e-8) << to_string(table);
    // Within the steps: the degree-7 Hermite through four step ends, and its derivative.
    EXPECT_LT(worst_dense, 3 * worst_end + 1e-8) << to_string(table);
    EXPECT_LT(worst_rate, 10 * worst_end + 1e-7) << to_string(table);
    EXPECT_GT(ode.steps(), 5);
  }
}

// y' = 1 before t = 1 and -2 after: stepping to the jump and restarting there on its far
// side integrates the kink exactly (every polynomial method is exact on each side).
TEST(ArkodeErk, BreakpointRestartsOnTheFarSideOfAJump) {
  bool after = false;
  ArkodeErk ode(1, [&](double, const double*, double* yd) { yd[0] = after ? -2.0 : 1.0; },
                erk(Table::dormand_prince_5, 1e-8));
  const double y0 = 0.0;
  ode.reset(0.0, &y0);
  double t = 0;
  while (t < 1.0) ASSERT_EQ(ode.advance(1.0, true, &t), OdeIntegrator::Outcome::reached);
  EXPECT_EQ(t, 1.0);
  EXPECT_NEAR(ode.y()[0], 1.0, 1e-14);
  after = true;
  ode.breakpoint(t, ode.y(), true);
  while (t < 2.0) ASSERT_EQ(ode.advance(2.0, true, &t), OdeIntegrator::Outcome::reached);
  EXPECT_NEAR(ode.y()[0], -1.0, 1e-13);
  double y = 0;
  ode.dky(t, 1, &y);
  EXPECT_EQ(y, -2.0);
}

TEST(ArkodeErk, AnExceptionInTheRightHandSideIsAFailureWithItsMessage) {
  ArkodeErk ode(1, [](double t, const double*, double* yd) {
    if (t > 0.5) throw std::runtime_error("table ended");
    yd[0] = 1.0;
  }, erk(Table::fehlberg_8, 1e-8));
  const double y0 = 0.0;
  ode.reset(0.0, &y0);
  double t = 0;
  OdeIntegrator::Outcome out = OdeIntegrator::Outcome::reached;
  for (int i = 0; i < 1000 && out == OdeIntegrator::Outcome::reached && t < 1.0; ++i) out = ode.advance(1.0, true, &t);
  EXPECT_EQ(out, OdeIntegrator::Outcome::failed);
  EXPECT_NE(ode.error().find("table ended"), std::string::npos) << ode.error();
  EXPECT_LE(t, 0.5);
}

TEST(ArkodeErk, OptionsAreChecked) {
  IntegratorOptions o = erk(Table::verner_6, 1e-8);
  o.max_order = 3;
  EXPECT_FALSE(check(o).empty());
  EXPECT_THROW(ArkodeErk(1, [](double, const double*, double*) {}, o), std::invalid_argument);
  o.max_order = 0;
  o.atol_components = {1e-9, 1e-9};  // two for one component
  EXPECT_THROW(ArkodeErk(1, [](double, const double*, double*) {}, o), std::invalid_argument);
}

}  // namespace
}  // namespace rollres::core
