#include "core/table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rollres::core {

std::string check_abscissa(const std::vector<double>& xs) {
  if (xs.empty()) return "the table is empty; it needs at least one point";
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (!std::isfinite(xs[i])) {
      std::ostringstream s;
      s << "abscissa[" << i << "] is not a finite number";
      return s.str();
    }
    if (i > 0 && !(xs[i] > xs[i - 1])) {
      std::ostringstream s;
      s << "abscissa must be strictly increasing, but [" << i << "] = " << xs[i]
        << " follows [" << i - 1 << "] = " << xs[i - 1];
      return s.str();
    }
  }
  return {};
}

namespace {
void require_finite(const std::vector<double>& v, const char* what) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw std::invalid_argument(std::string(what) + "[" + std::to_string(i) + "] is not finite");
}
}  // namespace

Bracket bracket(const std::vector<double>& g, double x) {
  Bracket b;
  const std::size_t n = g.size();
  if (n < 2) {
    b.clamped = n == 1 && x != g[0];
    return b;
  }
  if (x <= g.front()) {
    b.clamped = x < g.front();
    b.i = 0;
    b.width = g[1] - g[0];
    b.frac = 0.0;
    return b;
  }
  if (x >= g.back()) {
    b.clamped = x > g.back();
    b.i = n - 2;
    b.width = g[n - 1] - g[n - 2];
    b.frac = 1.0;
    return b;
  }
  const auto it = std::upper_bound(g.begin(), g.end(), x);
  return cell(g, static_cast<std::size_t>(it - g.begin()) - 1, x);
}

Grid::Grid(const std::vector<double>& g) {
  const std::size_t n = g.size();
  if (n < 3) return;
  const double h = (g.back() - g.front()) / double(n - 1);
  for (std::size_t i = 1; i < n; ++i)
    if (std::fabs((g[i] - g[i - 1]) - h) > 1e-12 * std::fabs(h)) return;
  uniform_ = true;
  inv_step_ = 1.0 / h;
}

Bracket Grid::locate(const std::vector<double>& g, double x) const {
  const std::size_t n = g.size();
  if (!uniform_ || !(x > g.front()) || !(x < g.back())) return bracket(g, x);
  std::size_t i = static_cast<std::size_t>((x - g.front()) * inv_step_);
  if (i > n - 2) i = n - 2;
  // Rounding in (x - x0)/h may land one cell off near a node: step to the cell holding x,
  // the same cell bracket() picks (a node belongs to the segment on its right).
  while (i > 0 && x < g[i]) --i;
  while (i + 2 < n && x >= g[i + 1]) ++i;
  return cell(g, i, x);
}

// Past cell *hint: strictly inside the grid cells h + 1 and h - 1 (h - 1 wraps to a huge
// index for h = 0, which fails i < n - 1 like any stale h); at or past an end (and for a
// one-point grid) locate() decides.
Bracket Grid::near(const std::vector<double>& g, double x, std::size_t* hint) const {
  const std::size_t n = g.size(), h = *hint;
  if (x > g.front() && x < g.back())
    for (const std::size_t i : {h + 1, h - 1})
      if (i < n - 1 && g[i] <= x && x < g[i + 1]) {  // n >= 2 here
        *hint = i;
        return cell(g, i, x);
      }
  const Bracket b = locate(g, x);
  *hint = b.i;
  return b;
}

Table1D::Table1D(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  if (x_.size() != y_.size())
    throw std::invalid_argument("table abscissa and values differ in length");
  if (auto e = check_abscissa(x_); !e.empty()) throw std::invalid_argument(e);
  require_finite(y_, "value");
  gx_ = Grid(x_);
}

ColumnTable::ColumnTable(std::vector<double> x, const std::vector<const std::vector<double>*>& columns)
    : x_(std::move(x)), k_(columns.size()) {
  if (auto e = check_abscissa(x_); !e.empty()) throw std::invalid_argument(e);
  rows_.assign(x_.size() * k_, 0.0);
  for (std::size_t j = 0; j < k_; ++j) {
    const std::vector<double>& c = *columns[j];
    if (c.empty()) continue;
    if (c.size() != x_.size()) throw std::invalid_argument("table abscissa and values differ in length");
    require_finite(c, "value");
    for (std::size_t i = 0; i < x_.size(); ++i) rows_[i * k_ + j] = c[i];
  }
  gx_ = Grid(x_);
}

Sample1D Table1D::at(double x) const {
  Sample1D s;
  if (x_.empty()) return s;
  const Bracket b = gx_.locate(x_, x);
  s.clamped = b.clamped;
  if (x_.size() == 1) {
    s.value = y_[0];
    return s;
  }
  const double y0 = y_[b.i], y1 = y_[b.i + 1];
  s.value = y0 + b.frac * (y1 - y0);
  s.slope = b.clamped ? 0.0 : (y1 - y0) / b.width;
  return s;
}

Table2D::Table2D(std::vector<double> x, std::vector<double> y, std::vector<double> values)
    : x_(std::move(x)), y_(std::move(y)), v_(std::move(values)) {
  if (auto e = check_abscissa(x_); !e.empty()) throw std::invalid_argument("x: " + e);
  if (auto e = check_abscissa(y_); !e.empty()) throw std::invalid_argument("y: " + e);
  if (v_.size() != x_.size() * y_.size())
    throw std::invalid_argument("2-D table values must number len(x) * len(y)");
  require_finite(v_, "value");
  gx_ = Grid(x_);
  gy_ = Grid(y_);
}

Sample2D Table2D::at(double x, double y) const { return at(x, locate_y(y)); }

Table2D::Corners Table2D::corners(const Bracket& bx, const Bracket& by) const {
  const std::size_t ny = y_.size();
  const std::size_t ix1 = x_.size() > 1 ? bx.i + 1 : bx.i;
  const std::size_t iy1 = ny > 1 ? by.i + 1 : by.i;
  return {v_[bx.i * ny + by.i], v_[bx.i * ny + iy1], v_[ix1 * ny + by.i], v_[ix1 * ny + iy1]};
}

Sample1D Table2D::along_x(const Bracket& bx, const Bracket& by) const {
  Sample1D s;
  if (x_.empty()) return s;
  s.clamped = bx.clamped || by.clamped;
  const Corners c = corners(bx, by);
  const double a = c.v00 + by.frac * (c.v01 - c.v00);  // at x_i
  const double b = c.v10 + by.frac * (c.v11 - c.v10);  // at x_{i+1}
  s.value = a + bx.frac * (b - a);
  if (bx.width > 0 && !bx.clamped) s.slope = (b - a) / bx.width;
  return s;
}

double Table2D::value_at(const Bracket& bx, const Bracket& by) const {
  if (x_.empty()) return 0.0;
  const Corners c = corners(bx, by);
  const double a = c.v00 + by.frac * (c.v01 - c.v00);
  const double b = c.v10 + by.frac * (c.v11 - c.v10);
  return a + bx.frac * (b - a);
}

Sample2D Table2D::at(double x, const Bracket& by) const {
  Sample2D s;
  if (x_.empty()) return s;
  const Bracket bx = locate_x(x);
  const Sample1D along = along_x(bx, by);
  s.value = along.value;
  s.slope_x = along.slope;
  s.clamped = along.clamped;
  if (by.width > 0 && !by.clamped) {
    const Corners c = corners(bx, by);
    const double lo = c.v00 + bx.frac * (c.v10 - c.v00);
    const double hi = c.v01 + bx.frac * (c.v11 - c.v01);
    s.slope_y = (hi - lo) / by.width;
  }
  return s;
}

}  // namespace rollres::core
