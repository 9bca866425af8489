// 1-D and 2-D lookup tables (the seed's TABLOK): linear / bilinear interpolation that
// returns the value, the local slope, and whether the lookup was clamped at an edge.
// Out-of-range arguments are clamped, never extrapolated; the caller reports the clamp.
//
// Thread safety: Grid, Table1D and Table2D are values, immutable after construction; their
// const lookups may run on any number of threads at once. The free functions are reentrant.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace rollres::core {

struct Sample1D {
  double value = 0.0;
  double slope = 0.0;    // d value / d x, of the segment in use (0 when clamped)
  bool clamped = false;  // x was outside [x_front, x_back]
};

struct Sample2D {
  double value = 0.0;
  double slope_x = 0.0;  // d value / d x at fixed y
  double slope_y = 0.0;  // d value / d y at fixed x
  bool clamped = false;
};

// Returns an empty string when xs is usable as an abscissa (finite, strictly increasing,
// at least one point), otherwise a sentence naming the first offending index.
std::string check_abscissa(const std::vector<double>& xs);

// Locates x in a strictly increasing grid: index i of the segment [g[i], g[i+1]] and the
// fraction within it, clamped to [0, 1]. Sets *clamped when x was outside the grid.
struct Bracket {
  std::size_t i = 0;
  double frac = 0.0;
  double width = 0.0;  // g[i+1] - g[i], 0 for a one-point grid
  bool clamped = false;
};
Bracket bracket(const std::vector<double>& grid, double x);
// Cell i of g holding x (g[i] <= x < g[i+1], or x = g.back() in the last cell).
inline Bracket cell(const std::vector<double>& g, std::size_t i, double x) {
  Bracket b;
  b.i = i;
  b.width = g[i + 1] - g[i];
  b.frac = (x - g[i]) / b.width;
  return b;
}

// A grid that knows whether it is evenly spaced: then locate() is O(1) instead of a binary
// search (the angle axes of coefficient tables usually are).
class Grid {
 public:
  Grid() = default;
  explicit Grid(const std::vector<double>& g);
  Bracket locate(const std::vector<double>& g, double x) const;
  // The same bracket, found first in the cell *hint or the next one (lookups that move
  // forward in small steps, e.g. along a run's time), else by locate(); *hint becomes the
  // bracket's cell. Any value of *hint gives the same result: a stale one (from another
  // grid, or out of range) only costs the search.
  // The cell with g[i] <= x < g[i+1] is bracket()'s (at x = g[0] too: cell 0, fraction 0,
  // not clamped), so cell *hint is tried here and the rest is near().
  Bracket locate(const std::vector<double>& g, double x, std::size_t* hint) const {
    const std::size_t n = g.size(), h = *hint;
    if (n >= 2 && h <= n - 2 && g[h] <= x && x < g[h + 1]) return cell(g, h, x);
    return near(g, x, hint);
  }

 private:
  Bracket near(const std::vector<double>& g, double x, std::size_t* hint) const;
  bool uniform_ = false;
  double inv_step_ = 0.0;
};

class Table1D {
 public:
  Table1D() = default;
  // Throws std::invalid_argument when x is not strictly increasing, sizes differ, or a
  // value is not finite. A one-point table is a constant.
  Table1D(std::vector<double> x, std::vector<double> y);

  bool empty() const { return x_.empty(); }
  std::size_t size() const { return x_.size(); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  double front_x() const { return x_.front(); }
  double back_x() const { return x_.back(); }

  Sample1D at(double x) const;
  double operator()(double x) const { return at(x).value; }

 private:
  std::vector<double> x_, y_;
  Grid gx_;
};

// The columns of one input table on its abscissa, stored row by row (row i holds every
// column at x[i]; an absent column reads 0): one search and one pass over two adjacent rows
// read them all (FlightModel's lookups, once per right-hand-side evaluation). Each value is
// Table1D::at's for that column, to the last bit.
class ColumnTable {
 public:
  ColumnTable() = default;
  // Every column has x.size() values, or none (absent). Throws std::invalid_argument as
  // Table1D does.
  ColumnTable(std::vector<double> x, const std::vector<const std::vector<double>*>& columns);

  bool empty() const { return x_.empty(); }
  std::size_t size() const { return x_.size(); }
  std::size_t columns() const { return k_; }
  const std::vector<double>& x() const { return x_; }
  double front_x() const { return x_.front(); }
  double back_x() const { return x_.back(); }
  double value(std::size_t row, std::size_t column) const { return rows_[row * k_ + column]; }

  Bracket locate(double x) const { return gx_.locate(x_, x); }
  Bracket locate(double x, std::size_t* hint) const { return gx_.locate(x_, x, hint); }
  // out[j] = column j at b (b from locate), for every column; K must be columns() (the
  // count known where the table is built, so that the loop is unrolled).
  template <std::size_t K>
  void values_at(const Bracket& b, double (&out)[K]) const {
    if (K != k_) throw std::logic_error("ColumnTable::values_at: K is not the table's column count");
    if (x_.size() == 1) {
      for (std::size_t j = 0; j < K; ++j) out[j] = rows_[j];
      return;
    }
    const double* lo = rows_.data() + b.i * K;
    const double* hi = lo + K;
    for (std::size_t j = 0; j < K; ++j) out[j] = lo[j] + b.frac * (hi[j] - lo[j]);
  }

 private:
  std::vector<double> x_, rows_;
  std::size_t k_ = 0;
  Grid gx_;
};

// z(x, y) on a rectangular grid; values are row-major by x: values[ix * ny + iy].
class Table2D {
 public:
  Table2D() = default;
  Table2D(std::vector<double> x, std::vector<double> y, std::vector<double> values);

  bool empty() const { return x_.empty(); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& values() const { return v_; }

  Sample2D at(double x, double y) const;
  // Lookups at one y (one Mach number) search y once: at(x, locate_y(y)) == at(x, y).
  Bracket locate_y(double y) const { return gy_.locate(y_, y); }
  Sample2D at(double x, const Bracket& by) const;
  // Tables on equal x axes share one x search as well.
  Bracket locate_x(double x) const { return gx_.locate(x_, x); }
  bool same_x(const Table2D& other) const { return x_ == other.x_; }
  bool same_y(const Table2D& other) const { return y_ == other.y_; }
  // The value and d/dx (slope) at located (x, y): what at(x, y) gives, without d/dy.
  Sample1D along_x(const Bracket& bx, const Bracket& by) const;
  // The value alone (along_x(bx, by).value, without the slope's division).
  double value_at(const Bracket& bx, const Bracket& by) const;

 private:
  struct Corners {
    double v00, v01, v10, v11;  // (x_i, y_j), (x_i, y_j+1), (x_i+1, y_j), (x_i+1, y_j+1)
  };
  Corners corners(const Bracket& bx, const Bracket& by) const;

  std::vector<double> x_, y_, v_;
  Grid gx_, gy_;
};

}  // namespace rollres::core
