// Design envelopes (docs/physics.md §13): where a design criterion stops holding as one or
// two design variables change. The criterion is a black box that says, for one value of the
// variables, whether it holds (pass), does not (fail) or cannot tell (unavailable), with an
// optional margin; this file only searches.
//
// The search, in stages (the order is fixed, so the result is a deterministic function of
// the criterion's answers, and a stage can be computed apart: api/analysis_envelope.cpp runs
// one shard per grid point and one per bisection stage):
//   stage 0   the grid pass: every grid point (an axis's `points` values, evenly spaced, and
//             in 1-D the nominal value). Adjacent grid points of which one passes and one
//             fails bracket a crossing; every crossing is found here, so a criterion that is
//             not monotonic in the variable reports all of them (as far as the grid resolves
//             them: two crossings inside one grid interval cancel and are not seen).
//   stage s   one step on every bracket not yet within its axis's tolerance: a stage
//             evaluates `points_per_stage` interior points spread over the open brackets (each
//             at least one): one open bracket and 2 points cut it in thirds, two brackets are
//             each bisected; the bracket kept is the first subinterval, from its lower end,
//             whose ends differ. With one point per stage this is bisection (core/roots.hpp's
//             midpoint). bisection_stages() stages close the widest grid interval whatever
//             the points per stage (a stage shrinks each bracket at least by half). An
//             interior point the criterion cannot decide stops that bracket (status
//             unavailable) with the subinterval below it.
// The points of a stage are evaluated as one batch (BatchEval), so that a caller can spread
// them over workers (api/analysis_envelope.cpp: points_per_stage shards a stage, slot k taking
// the batch's values k, k + n, ...).
// In 2-D the brackets are the grid's edges (along either axis) whose ends pass and fail; the
// boundary is traced through their refined crossings by marching squares.
//
// Integer variables (joint_count, fins/count) are evaluated at floor(x): brackets close to
// adjacent integers (tolerance 0.5), and each distinct value is evaluated once.
//
// Thread-safety: every function is reentrant; eval is called from the caller's thread only
// (a BatchEval may spread its batch over threads and return when all are done).
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/case.hpp"
#include "core/roots.hpp"

namespace rollres::core::envelope {

enum class Outcome { pass, fail, unavailable };
const char* to_string(Outcome o);

// One evaluation of the criterion.
struct Evaluation {
  Outcome outcome = Outcome::unavailable;
  double margin = std::numeric_limits<double>::quiet_NaN();  // > 0 where it holds; NaN: none
};

struct Axis {
  double from = 0.0, to = 1.0;  // from < to
  int points = 9;               // grid points, ends included (2 ... kMaxPoints)
  double tolerance = 0.0;       // > 0: each bracket closes to hi - lo <= tolerance
  bool integer = false;         // evaluated at floor(x); the tolerance is then 0.5
  std::optional<double> nominal;  // 1-D only: the design as given, a grid point when in range
};
constexpr int kMaxPoints = 201;
constexpr int kMaxStages = 60;

// Every rule the axis breaks, with pointers rooted at `prefix` ("/design/0").
Issues validate(const Axis& a, const std::string& prefix);
// The value the criterion is evaluated at for x: x, or floor(x) on an integer axis.
double value_of(const Axis& a, double x);
// The effective tolerance: a.tolerance, or 0.5 on an integer axis.
double tolerance_of(const Axis& a);
// The grid values, increasing: `points` evenly spaced from `from` to `to` (integer axes:
// rounded, duplicates dropped), and the nominal when inside the range.
std::vector<double> grid(const Axis& a);
// Bisection stages that bring the widest grid interval within the tolerance (0 when it is).
int bisection_stages(const Axis& a);

// A bracket on one line of the grid: its ends and their outcomes, as the search leaves it.
enum class BracketStatus { converged, open, unavailable };
const char* to_string(BracketStatus s);
struct Crossing {
  double lo = 0.0, hi = 0.0;  // the final bracket: the evaluated values at its ends
  double line_lo = 0.0, line_hi = 0.0;  // the same on the bisection's line (lo = value_of(line_lo))
  Outcome lo_outcome = Outcome::pass, hi_outcome = Outcome::fail;
  BracketStatus status = BracketStatus::open;
  std::optional<double> unavailable_at;  // the midpoint the criterion could not decide
  // The end where the criterion holds: the limit on the safe side.
  double passing() const { return lo_outcome == Outcome::pass ? lo : hi; }
  // Holds below and fails above (an upper limit of the variable); else a lower limit.
  bool upper() const { return lo_outcome == Outcome::pass; }
};

// One evaluation of the search, with the stage that made it (0: the grid pass).
struct Point {
  std::array<double, 2> x{0.0, 0.0};  // the evaluated values (1-D: x[1] unused)
  Evaluation e;
  int stage = 0;
};

struct Interval {
  double lo = 0.0, hi = 0.0;
};

struct Result1D {
  std::vector<double> grid;               // the grid values
  std::vector<Evaluation> grid_outcomes;  // at each grid value
  std::vector<Point> points;              // every evaluation in the order made (distinct values)
  std::vector<Crossing> crossings;        // increasing in x
  std::vector<Interval> holds;            // where the criterion holds, ends refined
  int stages_run = 0;
  bool monotonic() const;                 // at most one crossing and every grid point decided
};

// How a search spends its evaluations.
struct SearchOptions {
  int stages = -1;           // stages after the grid pass (every stage when negative)
  int points_per_stage = 1;  // interior points a stage evaluates (1 ... kMaxPointsPerStage)
};
constexpr int kMaxPointsPerStage = 16;

// The evaluations of one stage's distinct new values (1-D: x[1] is 0), in order; stage 0 is
// the grid pass. Returns one Evaluation per value.
using Values = std::array<double, 2>;
using BatchEval = std::function<std::vector<Evaluation>(const std::vector<Values>& values, int stage)>;

// The grid pass and the stages. Each distinct value is evaluated once.
Result1D search_1d(const Axis& a, const BatchEval& eval, const SearchOptions& o = {});
// The same with one point per stage, evaluating one value at a time.
Result1D search_1d(const Axis& a, const std::function<Evaluation(double)>& eval, int stages = -1);

// ---- two variables ----------------------------------------------------------------------

// A grid edge whose ends pass and fail: along axis 0 (first variable varies, the second
// fixed at xb[j]) or axis 1; (i, j) is its lower end in the grid.
struct Edge {
  int axis = 0;
  int i = 0, j = 0;
  Crossing bracket;
  double fixed = 0.0;  // the other variable's value
};

struct Result2D {
  std::vector<double> grid_a, grid_b;
  std::vector<Evaluation> grid_outcomes;  // row-major: [i * grid_b.size() + j]
  std::vector<Point> points;              // every evaluation in the order made
  std::vector<Edge> edges;                // axis 0 edges first, then axis 1, each by (j, i) / (i, j)
  // The boundary between where the criterion holds and where it fails: polylines through
  // the edges' refined crossings (each vertex the midpoint of its final bracket).
  std::vector<std::vector<std::array<double, 2>>> boundary;
  int ambiguous_cells = 0;  // saddle cells (two crossings on each of two opposite pairs)
  int stages_run = 0;
};

Result2D search_2d(const Axis& a, const Axis& b, const BatchEval& eval, const SearchOptions& o = {});
Result2D search_2d(const Axis& a, const Axis& b, const std::function<Evaluation(double, double)>& eval,
                   int stages = -1);

}  // namespace rollres::core::envelope
