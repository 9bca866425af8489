#include "core/contour.hpp"

#include <gtest/gtest.h>

namespace rollres::core {
namespace {

Contour linear_contour(double slope, double at_zero, std::vector<double> mags) {
  Contour c;
  for (double m : mags) c.points.push_back({m, at_zero + slope * m, 0, 0, "ok"});
  return c;
}

TEST(Contour, InterceptOfAStraightLineIsExact) {
  // dcg = 0.01 - 0.5 m reaches zero at m = 0.02.
  const Contour c = linear_contour(-0.5, 0.01, magnitude_grid(0.0, 0.05, 11));
  ASSERT_TRUE(intercept(c).has_value());
  EXPECT_NEAR(*intercept(c), 0.02, 1e-15);
}

TEST(Contour, NoInterceptInsideTheSweep) {
  EXPECT_FALSE(intercept(linear_contour(-0.1, 0.01, magnitude_grid(0.0, 0.05, 6))).has_value());
}

// A magnitude where no offset can hold resonance has an unbounded allowable offset, not a
// zero one: it is no intercept, and the curve resumes after it.
TEST(Contour, MissingValueIsNoIntercept) {
  Contour c = linear_contour(-0.1, 0.01, {0.0, 0.01, 0.02});
  c.points[2].dcg_allow_m.reset();
  c.points[2].status = "no_offset_holds_anywhere";
  EXPECT_FALSE(intercept(c).has_value());
  Contour d = linear_contour(-0.5, 0.01, magnitude_grid(0.0, 0.05, 11));  // zero at 0.02
  d.points[1].dcg_allow_m.reset();
  ASSERT_TRUE(intercept(d).has_value());
  EXPECT_NEAR(*intercept(d), 0.02, 1e-15);
}

TEST(Contour, PercentChange) {
  EXPECT_DOUBLE_EQ(*percent_change(0.57, 1.0), -43.0);
  EXPECT_FALSE(percent_change(std::nullopt, 1.0).has_value());
  EXPECT_FALSE(percent_change(1.0, 0.0).has_value());
}

TEST(Contour, GridEndsAndSpacing) {
  const auto g = magnitude_grid(-1.0, 1.0, 5);
  ASSERT_EQ(g.size(), 5u);
  EXPECT_DOUBLE_EQ(g.front(), -1.0);
  EXPECT_DOUBLE_EQ(g[2], 0.0);
  EXPECT_DOUBLE_EQ(g.back(), 1.0);
  EXPECT_THROW(magnitude_grid(0, 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace rollres::core
