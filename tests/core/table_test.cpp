#include "core/table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>

namespace rollres::core {
namespace {

TEST(Table1D, InterpolatesWithSlope) {
  const Table1D t({0.0, 1.0, 3.0}, {0.0, 2.0, 3.0});
  const Sample1D a = t.at(0.5);
  EXPECT_DOUBLE_EQ(a.value, 1.0);
  EXPECT_DOUBLE_EQ(a.slope, 2.0);
  EXPECT_FALSE(a.clamped);
  const Sample1D b = t.at(2.0);
  EXPECT_DOUBLE_EQ(b.value, 2.5);
  EXPECT_DOUBLE_EQ(b.slope, 0.5);
  EXPECT_DOUBLE_EQ(t.at(3.0).value, 3.0);  // the last point is inside
  EXPECT_FALSE(t.at(3.0).clamped);
}

TEST(Table1D, ClampsAndReportsOutsideRange) {
  const Table1D t({0.0, 1.0}, {5.0, 7.0});
  const Sample1D lo = t.at(-1.0), hi = t.at(2.0);
  EXPECT_TRUE(lo.clamped);
  EXPECT_TRUE(hi.clamped);
  EXPECT_DOUBLE_EQ(lo.value, 5.0);
  EXPECT_DOUBLE_EQ(hi.value, 7.0);
  EXPECT_DOUBLE_EQ(hi.slope, 0.0);
}

TEST(Table1D, OnePointIsConstant) {
  const Table1D t({2.0}, {4.0});
  EXPECT_DOUBLE_EQ(t.at(10.0).value, 4.0);
  EXPECT_TRUE(t.at(10.0).clamped);
  EXPECT_FALSE(t.at(2.0).clamped);
}

TEST(Table1D, RejectsBadInput) {
  EXPECT_THROW(Table1D({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);   // not increasing
  EXPECT_THROW(Table1D({1.0, 0.0}, {1.0, 2.0}), std::invalid_argument);   // unsorted
  EXPECT_THROW(Table1D({0.0, 1.0}, {1.0}), std::invalid_argument);        // sizes
  EXPECT_THROW(Table1D({}, {}), std::invalid_argument);                   // empty
  EXPECT_THROW(Table1D({0.0, 1.0}, {1.0, std::nan("")}), std::invalid_argument);
  EXPECT_FALSE(check_abscissa({0.0, 1.0, 1.0}).empty());
  EXPECT_TRUE(check_abscissa({0.0, 1.0, 2.0}).empty());
}

TEST(Table2D, BilinearReproducesAPlaneExactly) {
  // z = 2 + 3x - 0.5y + xy is bilinear, so interpolation is exact anywhere inside.
  std::vector<double> x{0.0, 1.0, 2.5}, y{0.0, 0.5, 2.0}, v;
  auto f = [](double a, double b) { return 2 + 3 * a - 0.5 * b + a * b; };
  for (double a : x)
    for (double b : y) v.push_back(f(a, b));
  const Table2D t(x, y, v);
  for (double a : {0.1, 0.9, 1.7, 2.4})
    for (double b : {0.2, 0.6, 1.9}) {
      const Sample2D s = t.at(a, b);
      EXPECT_NEAR(s.value, f(a, b), 1e-12);
      EXPECT_NEAR(s.slope_x, 3 + b, 1e-12);
      EXPECT_NEAR(s.slope_y, -0.5 + a, 1e-12);
      EXPECT_FALSE(s.clamped);
    }
  EXPECT_TRUE(t.at(3.0, 1.0).clamped);
  EXPECT_NEAR(t.at(3.0, 1.0).value, f(2.5, 1.0), 1e-12);
}

TEST(Table2D, RejectsBadShape) {
  EXPECT_THROW(Table2D({0.0, 1.0}, {0.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(Table2D({0.0, 1.0}, {1.0, 0.0}, {1, 2, 3, 4}), std::invalid_argument);
}

// A ColumnTable reads each column as its own Table1D does, to the bit (inside, at nodes,
// clamped outside, from any hint); an absent column reads 0; a one-row table is constant.
TEST(ColumnTable, EachColumnEqualsItsTable1D) {
  const std::vector<double> xs{0.0, 1.0, 2.5, 7.0, 7.3};
  const std::vector<double> a{1.0, -2.0, 0.5, 4.0, 1e-3}, b{0.1, 0.2, 0.3, 0.4, 0.7}, absent;
  const ColumnTable tab(xs, {&a, &absent, &b});
  const Table1D ta(xs, a), tb(xs, b);
  ASSERT_EQ(tab.columns(), 3u);
  std::size_t hint = 3;
  for (int k = -10; k <= 90; ++k) {
    const double x = 0.1 * k;
    double v[3] = {-1, -1, -1}, w[3] = {-1, -1, -1};
    const Bracket bx = tab.locate(x);
    tab.values_at(bx, v);
    tab.values_at(tab.locate(x, &hint), w);
    EXPECT_EQ(v[0], ta(x)) << x;
    EXPECT_EQ(v[1], 0.0) << x;
    EXPECT_EQ(v[2], tb(x)) << x;
    for (int j = 0; j < 3; ++j) EXPECT_EQ(v[j], w[j]) << x;
    EXPECT_EQ(bx.clamped, ta.at(x).clamped) << x;
  }
  const std::vector<double> one_x{2.0}, one_y{9.0};
  const ColumnTable one(one_x, {&one_y});
  double c[1] = {0};
  one.values_at(one.locate(-4.0), c);
  EXPECT_EQ(c[0], 9.0);
  double wrong[2];
  EXPECT_THROW(tab.values_at(tab.locate(1.0), wrong), std::logic_error);
}

TEST(ColumnTable, RejectsWhatTable1DRejects) {
  const std::vector<double> xs{0.0, 1.0}, short_column{1.0}, nan_column{1.0, std::nan("")}, back{1.0, 0.0};
  EXPECT_THROW(ColumnTable(xs, {&short_column}), std::invalid_argument);
  EXPECT_THROW(ColumnTable(xs, {&nan_column}), std::invalid_argument);
  EXPECT_THROW(ColumnTable(back, {&xs}), std::invalid_argument);
}

}  // namespace
}  // namespace rollres::core

namespace rollres::core {
namespace {

// The O(1) path for evenly spaced grids picks the same cell as the binary search, at nodes,
// between them and outside the grid.
TEST(Grid, UniformLocateAgreesWithBinarySearch) {
  std::vector<double> g;
  for (int i = 0; i <= 30; ++i) g.push_back(0.1 * i);  // 0.1 * i is not exact in binary
  const Grid grid(g);
  for (int k = -20; k <= 320; ++k) {
    const double x = 0.01 * k;
    const Bracket a = grid.locate(g, x), b = bracket(g, x);
    EXPECT_EQ(a.i, b.i) << x;
    EXPECT_DOUBLE_EQ(a.frac, b.frac) << x;
    EXPECT_EQ(a.clamped, b.clamped) << x;
  }
  for (double node : g) {
    EXPECT_EQ(grid.locate(g, node).i, bracket(g, node).i) << node;
    EXPECT_DOUBLE_EQ(grid.locate(g, node).frac, bracket(g, node).frac) << node;
  }
}

// A lookup from a hint (the cell of a caller's last lookup) gives the binary search's bracket
// bit for bit, whatever the hint: the query order (forward in small steps, backward, random,
// at nodes, outside the grid) and stale hints (from another grid, out of range, the largest
// index) change only the cost. The hint ends on the bracket's cell.
TEST(Grid, HintedLocateAgreesWithBinarySearchForAnyHint) {
  std::vector<double> uneven, even;
  for (int i = 0; i <= 40; ++i) uneven.push_back(0.5 * i + 0.01 * i * i);
  for (int i = 0; i <= 12; ++i) even.push_back(0.25 * i);
  const std::vector<double> one_point{2.0};
  std::vector<double> xs;
  for (int k = -50; k <= 3000; ++k) xs.push_back(0.011 * k);  // forward in small steps
  for (int k = 3000; k >= -50; k -= 7) xs.push_back(0.0113 * k);  // backward
  std::uint64_t state = 12345;
  for (int k = 0; k < 500; ++k) {  // random order (a fixed LCG)
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    xs.push_back(-2.0 + 40.0 * double(state >> 11) / double(1ULL << 53));
  }
  for (const std::vector<double>* g : {&std::as_const(uneven), &std::as_const(even), &one_point}) {
    for (double node : *g) xs.push_back(node);
    const Grid grid(*g);
    for (const std::size_t start : {std::size_t(0), std::size_t(5), std::size_t(39), std::size_t(1000), SIZE_MAX}) {
      std::size_t hint = start;
      for (const double x : xs) {
        std::size_t stale = start;  // a hint that never follows the lookups
        for (std::size_t* h : {&hint, &stale}) {
          const Bracket a = grid.locate(*g, x, h), b = bracket(*g, x);
          ASSERT_EQ(a.i, b.i) << x;
          ASSERT_EQ(a.frac, b.frac) << x;
          ASSERT_EQ(a.width, b.width) << x;
          ASSERT_EQ(a.clamped, b.clamped) << x;
          ASSERT_EQ(*h, b.i) << x;
        }
      }
    }
  }
}

// A search shared between lookups (locate_x / locate_y once, then along_x) gives what
// at(x, y) gives, to the bit, inside, at nodes and clamped outside; also on a one-point axis.
TEST(Table2D, SharedSearchesEqualTheFullLookup) {
  const std::vector<double> xs{0.0, 0.1, 0.2, 0.3, 0.4}, ys{0.5, 0.9, 2.0, 4.5};
  std::vector<double> v;
  for (double x : xs)
    for (double y : ys) v.push_back(std::sin(3.0 * x) * (1.0 + y * y) - 0.3 * x * y);
  const Table2D t(xs, ys, v);
  const Table2D single({0.0, 0.2, 0.4}, {1.5}, {0.0, 1.0, 3.0});
  for (int i = -3; i <= 45; ++i)
    for (int j = -2; j <= 52; ++j) {
      const double x = 0.01 * i, y = 0.1 * j;
      for (const Table2D* tab : {&t, &single}) {
        const Sample2D full = tab->at(x, y);
        const Sample2D by_y = tab->at(x, tab->locate_y(y));
        const Sample1D along = tab->along_x(tab->locate_x(x), tab->locate_y(y));
        EXPECT_EQ(full.value, by_y.value) << x << " " << y;
        EXPECT_EQ(full.slope_x, by_y.slope_x) << x << " " << y;
        EXPECT_EQ(full.slope_y, by_y.slope_y) << x << " " << y;
        EXPECT_EQ(full.clamped, by_y.clamped) << x << " " << y;
        EXPECT_EQ(full.value, along.value) << x << " " << y;
        EXPECT_EQ(full.value, tab->value_at(tab->locate_x(x), tab->locate_y(y))) << x << " " << y;
        EXPECT_EQ(full.slope_x, along.slope) << x << " " << y;
        EXPECT_EQ(full.clamped, along.clamped) << x << " " << y;
      }
    }
  EXPECT_TRUE(t.same_x(Table2D(xs, {1.0}, {1, 2, 3, 4, 5})));
  EXPECT_FALSE(t.same_x(single));
}

}  // namespace
}  // namespace rollres::core
