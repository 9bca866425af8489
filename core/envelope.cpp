#include "core/envelope.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace rollres::core::envelope {
namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

bool decided(const Evaluation& e) { return e.outcome != Outcome::unavailable; }

// The criterion at distinct values, each evaluated once (a stage's new values in one batch)
// and recorded with its stage.
class Memo {
 public:
  Memo(const BatchEval& f, std::vector<Point>& points) : f_(f), points_(points) {}
  // Evaluates the values not seen before (each once, in order of first appearance).
  void evaluate(const std::vector<Values>& xs, int stage) {
    std::vector<Values> fresh;
    for (const Values& x : xs)
      if (!seen_.count(x) && std::find(fresh.begin(), fresh.end(), x) == fresh.end()) fresh.push_back(x);
    if (fresh.empty()) return;
    const std::vector<Evaluation> e = f_(fresh, stage);
    if (e.size() != fresh.size()) throw std::logic_error("envelope: a batch evaluation returned the wrong count");
    for (std::size_t k = 0; k < fresh.size(); ++k) {
      points_.push_back({fresh[k], e[k], stage});
      seen_.emplace(fresh[k], e[k]);
    }
  }
  const Evaluation& at(const Values& x) const { return seen_.at(x); }

 private:
  const BatchEval& f_;
  std::vector<Point>& points_;
  std::map<Values, Evaluation> seen_;
};

bool within(double lo, double hi, double tol) { return hi - lo <= tol * (1.0 + 1e-9); }

// A bracket between two decided line coordinates of different outcomes.
Crossing make_crossing(const Axis& axis, double x0, const Evaluation& e0, double x1, const Evaluation& e1) {
  Crossing c;
  c.line_lo = x0, c.line_hi = x1;
  c.lo = value_of(axis, x0), c.hi = value_of(axis, x1);
  c.lo_outcome = e0.outcome, c.hi_outcome = e1.outcome;
  c.status = within(x0, x1, tolerance_of(axis)) ? BracketStatus::converged : BracketStatus::open;
  return c;
}

// A bracket on a line of the grid: the line's variable (axis 0 or 1) and the other's value.
struct Line {
  Crossing* c = nullptr;
  const Axis* axis = nullptr;
  int along = 0;
  double fixed = 0.0;
  Values at(double line_x) const {
    const double v = value_of(*axis, line_x);
    return along == 0 ? Values{v, fixed} : Values{fixed, v};
  }
};

// The n interior points cutting [lo, hi] in n + 1 equal parts (n = 1: the midpoint).
std::vector<double> interior(double lo, double hi, int n) {
  std::vector<double> out;
  for (int i = 1; i <= n; ++i) out.push_back((lo * (n + 1 - i) + hi * i) / (n + 1));
  return out;
}

// Keeps the first subinterval from the lower end whose ends differ; an undecided point stops
// the bracket with the subinterval below it.
void narrow(const Line& l, const std::vector<double>& xs, const Memo& memo) {
  Crossing& c = *l.c;
  double prev = c.line_lo, hi = c.line_hi;
  for (double m : xs) {
    const Evaluation& e = memo.at(l.at(m));
    if (e.outcome == Outcome::unavailable) {
      c.status = BracketStatus::unavailable;
      c.unavailable_at = value_of(*l.axis, m);
      hi = c.line_hi;
      break;
    }
    if (e.outcome != c.lo_outcome) {
      hi = m;
      break;
    }
    prev = m;
  }
  c.line_lo = prev, c.line_hi = hi;
  c.lo = value_of(*l.axis, prev), c.hi = value_of(*l.axis, hi);
  if (c.status == BracketStatus::open && within(prev, hi, tolerance_of(*l.axis))) c.status = BracketStatus::converged;
}

// One stage on the open lines: `per_stage` interior points spread over them (each at least
// one, the first ones one more). False when no line is open.
bool run_stage(const std::vector<Line>& lines, Memo& memo, int per_stage, int stage) {
  std::vector<const Line*> open;
  for (const Line& l : lines)
    if (l.c->status == BracketStatus::open) open.push_back(&l);
  if (open.empty()) return false;
  const int n = static_cast<int>(open.size()), share = std::max(1, per_stage / n), extra = n < per_stage ? per_stage % n : 0;
  std::vector<std::vector<double>> xs(open.size());
  std::vector<Values> batch;
  for (int k = 0; k < n; ++k) {
    xs[static_cast<std::size_t>(k)] = interior(open[k]->c->line_lo, open[k]->c->line_hi, share + (k < extra ? 1 : 0));
    for (double m : xs[static_cast<std::size_t>(k)]) batch.push_back(open[k]->at(m));
  }
  memo.evaluate(batch, stage);
  for (int k = 0; k < n; ++k) narrow(*open[k], xs[static_cast<std::size_t>(k)], memo);
  return true;
}

// Stages 1 ... (o.stages, or every one) of the lines; returns the last stage that evaluated.
int run_stages(const std::vector<Line>& lines, Memo& memo, int all, const SearchOptions& o) {
  const int last = o.stages < 0 ? all : std::min(o.stages, all);
  const int per_stage = std::clamp(o.points_per_stage, 1, kMaxPointsPerStage);
  int run = 0;
  for (int s = 1; s <= last && run_stage(lines, memo, per_stage, s); ++s) run = s;
  return run;
}

// The intervals of the grid where the criterion holds, their ends moved to the crossings'
// passing sides. `crossing_after[i]` is the crossing between grid points i and i + 1.
std::vector<Interval> holding_intervals(const Result1D& r, const std::vector<const Crossing*>& crossing_after) {
  std::vector<Interval> out;
  const std::size_t n = r.grid.size();
  bool open = false;
  double start = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool pass = r.grid_outcomes[i].outcome == Outcome::pass;
    const Crossing* before = i > 0 ? crossing_after[i - 1] : nullptr;
    if (pass && !open) {
      open = true;
      start = before ? before->passing() : r.grid[i];
    }
    if (!pass && open) {
      out.push_back({start, before ? before->passing() : r.grid[i - 1]});
      open = false;
    }
  }
  if (open) out.push_back({start, r.grid.back()});
  return out;
}

}  // namespace

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::pass: return "pass";
    case Outcome::fail: return "fail";
    default: return "unavailable";
  }
}

const char* to_string(BracketStatus s) {
  switch (s) {
    case BracketStatus::converged: return "converged";
    case BracketStatus::open: return "open";
    default: return "unavailable";
  }
}

Issues validate(const Axis& a, const std::string& prefix) {
  Issues out;
  auto add = [&](const std::string& key, std::string what) { out.push_back({prefix + "/" + key, std::move(what)}); };
  if (!std::isfinite(a.from)) add("from", "must be a finite number");
  if (!std::isfinite(a.to)) add("to", "must be a finite number");
  if (std::isfinite(a.from) && std::isfinite(a.to) && !(a.to > a.from))
    add("to", "must be greater than from (" + num(a.from) + "), is " + num(a.to));
  if (a.points < 2 || a.points > kMaxPoints) add("points", "must be in [2, " + std::to_string(kMaxPoints) + "], is " + std::to_string(a.points));
  if (a.integer) {
    if (std::isfinite(a.from) && a.from != std::floor(a.from)) add("from", "must be an integer: the variable takes integer values");
    if (std::isfinite(a.to) && a.to != std::floor(a.to)) add("to", "must be an integer: the variable takes integer values");
  } else if (!(std::isfinite(a.tolerance) && a.tolerance > 0)) {
    add("tolerance", "must be a number > 0, is " + num(a.tolerance));
  }
  if (a.nominal && !std::isfinite(*a.nominal)) add("nominal", "must be a finite number");
  if (out.empty() && bisection_stages(a) >= kMaxStages)
    add("tolerance", "is too small for the range: bisection would take more than " + std::to_string(kMaxStages) + " stages");
  return out;
}

double value_of(const Axis& a, double x) { return a.integer ? std::floor(x) : x; }

double tolerance_of(const Axis& a) { return a.integer ? 0.5 : a.tolerance; }

std::vector<double> grid(const Axis& a) {
  std::vector<double> g;
  const int n = std::max(2, a.points);
  for (int k = 0; k < n; ++k) {
    const double x = k == n - 1 ? a.to : a.from + (a.to - a.from) * k / (n - 1);
    g.push_back(a.integer ? std::round(x) : x);
  }
  if (a.nominal && *a.nominal >= a.from && *a.nominal <= a.to) g.push_back(value_of(a, *a.nominal));
  std::sort(g.begin(), g.end());
  g.erase(std::unique(g.begin(), g.end()), g.end());
  return g;
}

int bisection_stages(const Axis& a) {
  const std::vector<double> g = grid(a);
  double widest = 0.0;
  for (std::size_t i = 1; i < g.size(); ++i) widest = std::max(widest, g[i] - g[i - 1]);
  const double tol = tolerance_of(a);
  if (!(tol > 0) || !(widest > tol)) return 0;
  const double s = std::ceil(std::log2(widest / tol) - 1e-12);
  return s > kMaxStages ? kMaxStages : static_cast<int>(s);
}

bool Result1D::monotonic() const {
  if (crossings.size() > 1) return false;
  return std::all_of(grid_outcomes.begin(), grid_outcomes.end(), decided);
}

Result1D search_1d(const Axis& a, const BatchEval& eval, const SearchOptions& o) {
  Result1D r;
  Memo memo(eval, r.points);
  r.grid = grid(a);
  std::vector<Values> g;
  for (double x : r.grid) g.push_back({x, 0.0});
  memo.evaluate(g, 0);
  for (const Values& x : g) r.grid_outcomes.push_back(memo.at(x));
  std::vector<std::size_t> lower_index;  // the grid point below each crossing
  for (std::size_t i = 0; i + 1 < r.grid.size(); ++i) {
    const Evaluation &e0 = r.grid_outcomes[i], &e1 = r.grid_outcomes[i + 1];
    if (decided(e0) && decided(e1) && e0.outcome != e1.outcome) {
      r.crossings.push_back(make_crossing(a, r.grid[i], e0, r.grid[i + 1], e1));
      lower_index.push_back(i);
    }
  }
  std::vector<Line> lines;
  for (Crossing& c : r.crossings) lines.push_back({&c, &a, 0, 0.0});
  r.stages_run = run_stages(lines, memo, bisection_stages(a), o);
  std::vector<const Crossing*> after(r.grid.size(), nullptr);
  for (std::size_t k = 0; k < r.crossings.size(); ++k) after[lower_index[k]] = &r.crossings[k];
  r.holds = holding_intervals(r, after);
  return r;
}

// Evaluates a batch one value at a time.
static BatchEval one_at_a_time(const std::function<Evaluation(double, double)>& eval) {
  return [&eval](const std::vector<Values>& xs, int) {
    std::vector<Evaluation> out;
    for (const Values& x : xs) out.push_back(eval(x[0], x[1]));
    return out;
  };
}

Result1D search_1d(const Axis& a, const std::function<Evaluation(double)>& eval, int stages) {
  const std::function<Evaluation(double, double)> f2 = [&](double x, double) { return eval(x); };
  SearchOptions o;
  o.stages = stages;
  return search_1d(a, one_at_a_time(f2), o);
}

namespace {

// The grid edges whose ends pass and fail: axis 0 edges (j outer, i inner), then axis 1.
std::vector<Edge> grid_edges(const Axis& a, const Axis& b, const Result2D& r) {
  std::vector<Edge> out;
  const std::size_t na = r.grid_a.size(), nb = r.grid_b.size();
  auto at = [&](std::size_t i, std::size_t j) -> const Evaluation& { return r.grid_outcomes[i * nb + j]; };
  auto add = [&](int axis, std::size_t i, std::size_t j, std::size_t i1, std::size_t j1) {
    const Evaluation &e0 = at(i, j), &e1 = at(i1, j1);
    if (!decided(e0) || !decided(e1) || e0.outcome == e1.outcome) return;
    Edge e;
    e.axis = axis, e.i = static_cast<int>(i), e.j = static_cast<int>(j);
    e.fixed = axis == 0 ? r.grid_b[j] : r.grid_a[i];
    e.bracket = axis == 0 ? make_crossing(a, r.grid_a[i], e0, r.grid_a[i1], e1) : make_crossing(b, r.grid_b[j], e0, r.grid_b[j1], e1);
    out.push_back(e);
  };
  for (std::size_t j = 0; j < nb; ++j)
    for (std::size_t i = 0; i + 1 < na; ++i) add(0, i, j, i + 1, j);
  for (std::size_t i = 0; i < na; ++i)
    for (std::size_t j = 0; j + 1 < nb; ++j) add(1, i, j, i, j + 1);
  return out;
}

std::array<double, 2> vertex(const Edge& e) {
  const double mid = 0.5 * (e.bracket.lo + e.bracket.hi);
  return e.axis == 0 ? std::array<double, 2>{mid, e.fixed} : std::array<double, 2>{e.fixed, mid};
}

using Segment = std::pair<int, int>;  // two edge indices

// Marching squares: per cell, the segments between its crossing edges. A saddle (all four
// edges cross) is cut around the failing corners when the corners' mean margin is positive
// (the centre taken to hold), else around the passing corners.
std::vector<Segment> cell_segments(const Result2D& r, int& ambiguous) {
  const int na = static_cast<int>(r.grid_a.size()), nb = static_cast<int>(r.grid_b.size());
  std::map<std::array<int, 3>, int> index;
  for (std::size_t k = 0; k < r.edges.size(); ++k) index[{r.edges[k].axis, r.edges[k].i, r.edges[k].j}] = static_cast<int>(k);
  auto edge = [&](int axis, int i, int j) { const auto it = index.find({axis, i, j}); return it == index.end() ? -1 : it->second; };
  auto corner = [&](int i, int j) -> const Evaluation& { return r.grid_outcomes[static_cast<std::size_t>(i * nb + j)]; };
  std::vector<Segment> out;
  for (int i = 0; i + 1 < na; ++i)
    for (int j = 0; j + 1 < nb; ++j) {
      const Evaluation* c[4] = {&corner(i, j), &corner(i + 1, j), &corner(i + 1, j + 1), &corner(i, j + 1)};
      if (!std::all_of(std::begin(c), std::end(c), [](const Evaluation* e) { return decided(*e); })) continue;
      // Edges in order around the cell: bottom (c0-c1), right (c1-c2), top (c3-c2), left (c0-c3).
      const int e[4] = {edge(0, i, j), edge(1, i + 1, j), edge(0, i, j + 1), edge(1, i, j)};
      std::vector<int> crossing;
      for (int k : e)
        if (k >= 0) crossing.push_back(k);
      if (crossing.size() == 2) {
        out.emplace_back(crossing[0], crossing[1]);
      } else if (crossing.size() == 4) {
        ++ambiguous;
        double mean = 0.0;
        for (const Evaluation* ev : c) mean += ev->margin / 4;
        const bool centre_passes = std::isfinite(mean) && mean > 0;
        // Corner k lies between edges k - 1 and k (mod 4): cut around corners 0 and 2 or 1 and 3.
        const bool around_02 = (c[0]->outcome == Outcome::pass) != centre_passes;
        if (around_02) out.insert(out.end(), {{e[3], e[0]}, {e[1], e[2]}});
        else out.insert(out.end(), {{e[0], e[1]}, {e[2], e[3]}});
      }
    }
  return out;
}

// Joins segments that share an edge into polylines: open ones first (from an edge that
// ends one), then closed loops.
std::vector<std::vector<std::array<double, 2>>> join(const Result2D& r, const std::vector<Segment>& segments) {
  std::vector<std::vector<int>> at(r.edges.size());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    at[static_cast<std::size_t>(segments[s].first)].push_back(static_cast<int>(s));
    at[static_cast<std::size_t>(segments[s].second)].push_back(static_cast<int>(s));
  }
  std::vector<char> used(segments.size(), 0);
  std::vector<std::vector<std::array<double, 2>>> out;
  auto walk = [&](int edge) {
    std::vector<std::array<double, 2>> line{vertex(r.edges[static_cast<std::size_t>(edge)])};
    for (;;) {
      int next = -1;
      for (int s : at[static_cast<std::size_t>(edge)])
        if (!used[static_cast<std::size_t>(s)]) { next = s; break; }
      if (next < 0) break;
      used[static_cast<std::size_t>(next)] = 1;
      const Segment& g = segments[static_cast<std::size_t>(next)];
      edge = g.first == edge ? g.second : g.first;
      line.push_back(vertex(r.edges[static_cast<std::size_t>(edge)]));
    }
    if (line.size() > 1) out.push_back(std::move(line));
  };
  for (std::size_t e = 0; e < at.size(); ++e)
    if (at[e].size() == 1 && !used[static_cast<std::size_t>(at[e][0])]) walk(static_cast<int>(e));
  for (std::size_t e = 0; e < at.size(); ++e)
    if (std::any_of(at[e].begin(), at[e].end(), [&](int s) { return !used[static_cast<std::size_t>(s)]; })) walk(static_cast<int>(e));
  return out;
}

}  // namespace

Result2D search_2d(const Axis& a, const Axis& b, const BatchEval& eval, const SearchOptions& o) {
  Result2D r;
  Memo memo(eval, r.points);
  Axis ga = a, gb = b;
  ga.nominal.reset(), gb.nominal.reset();
  r.grid_a = grid(ga), r.grid_b = grid(gb);
  std::vector<Values> g;
  for (double x : r.grid_a)
    for (double y : r.grid_b) g.push_back({x, y});
  memo.evaluate(g, 0);
  for (const Values& x : g) r.grid_outcomes.push_back(memo.at(x));
  r.edges = grid_edges(ga, gb, r);
  std::vector<Line> lines;
  for (Edge& e : r.edges) lines.push_back({&e.bracket, e.axis == 0 ? &ga : &gb, e.axis, e.fixed});
  r.stages_run = run_stages(lines, memo, std::max(bisection_stages(ga), bisection_stages(gb)), o);
  r.boundary = join(r, cell_segments(r, r.ambiguous_cells));
  return r;
}

Result2D search_2d(const Axis& a, const Axis& b, const std::function<Evaluation(double, double)>& eval, int stages) {
  SearchOptions o;
  o.stages = stages;
  return search_2d(a, b, one_at_a_time(eval), o);
}

}  // namespace rollres::core::envelope
