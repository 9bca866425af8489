// The envelope search (core/envelope.hpp) on criteria whose crossings are known exactly, and
// the structured design changes (core/envelope_changes.hpp) against the parallel-axis theorem
// computed directly from point components.
#include "core/envelope.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <map>

#include "core/envelope_changes.hpp"

namespace rollres::core::envelope {
namespace {

Evaluation pass_if(bool holds, double margin = std::numeric_limits<double>::quiet_NaN()) {
  return {holds ? Outcome::pass : Outcome::fail, margin};
}

Axis axis(double from, double to, int points, double tol) {
  Axis a;
  a.from = from, a.to = to, a.points = points, a.tolerance = tol;
  return a;
}

TEST(EnvelopeSearch, FindsAnUpperLimitWithinTheToleranceOnTheSideWhereItHolds) {
  const double root = std::sqrt(2.0);
  const Axis a = axis(0.0, 3.0, 7, 1e-3);
  int calls = 0;
  const Result1D r = search_1d(a, [&](double x) { ++calls; return pass_if(x < root, root - x); });
  ASSERT_EQ(r.crossings.size(), 1u);
  const Crossing& c = r.crossings[0];
  EXPECT_EQ(c.status, BracketStatus::converged);
  EXPECT_TRUE(c.upper());
  EXPECT_LE(c.lo, root);
  EXPECT_GT(c.hi, root);
  EXPECT_LE(c.hi - c.lo, 1e-3);
  EXPECT_EQ(c.passing(), c.lo);
  EXPECT_TRUE(r.monotonic());
  ASSERT_EQ(r.holds.size(), 1u);
  EXPECT_EQ(r.holds[0].lo, 0.0);
  EXPECT_EQ(r.holds[0].hi, c.lo);
  // 7 grid points, then one evaluation per stage: the grid spacing 0.5 needs 9 halvings.
  EXPECT_EQ(bisection_stages(a), 9);
  EXPECT_EQ(calls, 7 + 9);
  EXPECT_EQ(static_cast<int>(r.points.size()), calls);
}

TEST(EnvelopeSearch, StagesCloseTheWidestGridIntervalAndNoMore) {
  for (double tol : {0.3, 0.25, 0.1, 1e-2, 1e-6}) {
    const Axis a = axis(-1.0, 1.0, 5, tol);  // spacing 0.5
    const int s = bisection_stages(a);
    EXPECT_LE(0.5 / std::ldexp(1.0, s), tol * (1 + 1e-12)) << tol;
    EXPECT_GT(0.5 / std::ldexp(1.0, s - 1), tol) << tol;
  }
  EXPECT_EQ(bisection_stages(axis(0.0, 1.0, 3, 0.6)), 0);  // the grid alone is fine enough
}

TEST(EnvelopeSearch, ReportsEveryCrossingOfACriterionThatIsNotMonotonic) {
  // Holds outside (1.1, 2.3): two crossings, a lower and an upper limit of the failing band.
  const Axis a = axis(0.0, 4.0, 9, 1e-4);
  const Result1D r = search_1d(a, [](double x) { return pass_if(x <= 1.1 || x >= 2.3); });
  ASSERT_EQ(r.crossings.size(), 2u);
  EXPECT_FALSE(r.monotonic());
  EXPECT_TRUE(r.crossings[0].upper());
  EXPECT_FALSE(r.crossings[1].upper());
  EXPECT_NEAR(r.crossings[0].passing(), 1.1, 1e-4);
  EXPECT_NEAR(r.crossings[1].passing(), 2.3, 1e-4);
  EXPECT_LE(r.crossings[0].passing(), 1.1);
  EXPECT_GE(r.crossings[1].passing(), 2.3);
  ASSERT_EQ(r.holds.size(), 2u);
  EXPECT_EQ(r.holds[0].lo, 0.0);
  EXPECT_EQ(r.holds[1].hi, 4.0);
}

TEST(EnvelopeSearch, IntegerVariablesCloseOnAdjacentIntegersEvaluatingEachValueOnce) {
  Axis a = axis(0, 20, 5, 0);
  a.integer = true;
  std::map<double, int> calls;
  const Result1D r = search_1d(a, [&](double n) { ++calls[n]; return pass_if(n <= 7); });
  ASSERT_EQ(r.crossings.size(), 1u);
  EXPECT_EQ(r.crossings[0].lo, 7.0);
  EXPECT_EQ(r.crossings[0].hi, 8.0);
  EXPECT_EQ(r.crossings[0].status, BracketStatus::converged);
  for (const auto& [n, k] : calls) {
    EXPECT_EQ(n, std::floor(n));
    EXPECT_EQ(k, 1) << n;
  }
}

TEST(EnvelopeSearch, UndecidedPointsSplitTheGridAndStopABracket) {
  const Axis a = axis(0.0, 8.0, 9, 1e-3);
  // Undecided on (2.5, 3.5) (a grid point at 3), fails above 6.3, and a midpoint that cannot
  // be decided inside the bracket of the second crossing.
  const Result1D r = search_1d(a, [](double x) {
    if ((x > 2.5 && x < 3.5) || (x > 6.4 && x < 6.6)) return Evaluation{};
    return pass_if(x < 6.3);
  });
  EXPECT_FALSE(r.monotonic());
  ASSERT_EQ(r.crossings.size(), 1u);
  EXPECT_EQ(r.crossings[0].status, BracketStatus::unavailable);
  ASSERT_TRUE(r.crossings[0].unavailable_at);
  EXPECT_EQ(*r.crossings[0].unavailable_at, 6.5);
  ASSERT_EQ(r.holds.size(), 2u);  // [0, 2] and [4, 6]: the undecided point ends the first
  EXPECT_EQ(r.holds[0].hi, 2.0);
  EXPECT_EQ(r.holds[1].lo, 4.0);
  EXPECT_EQ(r.holds[1].hi, 6.0);
}

TEST(EnvelopeSearch, TheNominalValueJoinsTheGrid) {
  Axis a = axis(0.0, 1.0, 3, 0.01);
  a.nominal = 0.3;
  const std::vector<double> g = grid(a);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[1], 0.3);
}

// A shard of stage s runs the search with `stages = s`: its evaluations must be exactly the
// first ones of the whole search (the search is a fixed sequence given the answers).
TEST(EnvelopeSearch, EachStageIsAPrefixOfTheWholeSearch) {
  const Axis a = axis(0.0, 4.0, 5, 1e-3);
  auto f = [](double x) { return pass_if(x <= 1.1 || x >= 2.3); };
  const Result1D all = search_1d(a, f);
  for (int s = 0; s <= all.stages_run; ++s) {
    const Result1D part = search_1d(a, f, s);
    std::size_t n = 0;
    for (const Point& p : all.points) n += p.stage <= s;
    ASSERT_EQ(part.points.size(), n) << s;
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_EQ(part.points[k].x[0], all.points[k].x[0]);
      EXPECT_EQ(part.points[k].stage, all.points[k].stage);
    }
  }
}

// A batch evaluator of f that records each stage's batch sizes.
struct Batches {
  std::function<Evaluation(double)> f;
  std::map<int, std::vector<std::size_t>> sizes;  // per stage, the size of each batch
  BatchEval eval() {
    return [this](const std::vector<Values>& xs, int stage) {
      sizes[stage].push_back(xs.size());
      std::vector<Evaluation> out;
      for (const Values& x : xs) out.push_back(f(x[0]));
      return out;
    };
  }
};

SearchOptions per_stage(int n, int stages = -1) {
  SearchOptions o;
  o.points_per_stage = n, o.stages = stages;
  return o;
}

// One bracket and two points a stage: the bracket shrinks to a third per stage, so the grid
// spacing 0.5 closes to 1e-3 in ceil(log3(500)) = 6 stages of two points (bisection: 9 of one),
// and the limit is within the tolerance of the root, on the side where the criterion holds.
TEST(EnvelopeSearch, TwoPointsAStageCutOneBracketInThirdsToTheSameTolerance) {
  const double root = std::sqrt(2.0);
  const Axis a = axis(0.0, 3.0, 7, 1e-3);
  Batches b{[&](double x) { return pass_if(x < root, root - x); }, {}};
  const Result1D r = search_1d(a, b.eval(), per_stage(2));
  ASSERT_EQ(r.crossings.size(), 1u);
  const Crossing& c = r.crossings[0];
  EXPECT_EQ(c.status, BracketStatus::converged);
  EXPECT_LE(c.lo, root);
  EXPECT_GT(c.hi, root);
  EXPECT_LE(c.hi - c.lo, 1e-3 * (1 + 1e-9));
  EXPECT_GE(c.passing(), root - 1e-3);
  EXPECT_EQ(r.stages_run, 6);
  EXPECT_EQ(b.sizes[0], std::vector<std::size_t>{7});
  for (int s = 1; s <= 6; ++s) EXPECT_EQ(b.sizes[s], std::vector<std::size_t>{2}) << s;
  EXPECT_EQ(r.points.size(), 7u + 12u);
  // The thirds of the bracket, exactly: each stage's points are lo + (hi - lo) i / 3.
  const Point& p1 = r.points[7];
  const Point& p2 = r.points[8];
  EXPECT_DOUBLE_EQ(p1.x[0], 1.0 + 0.5 / 3);
  EXPECT_DOUBLE_EQ(p2.x[0], 1.0 + 1.0 / 3);
  // With one point a stage the same search is the bisection, to the same tolerance.
  const Result1D one = search_1d(a, [&](double x) { return pass_if(x < root, root - x); });
  EXPECT_EQ(one.stages_run, 9);
  EXPECT_LE(std::fabs(one.crossings[0].passing() - c.passing()), 1e-3);
}

// Two brackets and two points a stage: each bracket is bisected, exactly as with one point a
// stage (the same values, in the same order), two values per batch.
TEST(EnvelopeSearch, TwoPointsAStageBisectTwoBracketsAsOnePointAStageDoes) {
  const Axis a = axis(0.0, 4.0, 9, 1e-4);
  auto f = [](double x) { return pass_if(x <= 1.1 || x >= 2.3); };
  Batches b{f, {}};
  const Result1D two = search_1d(a, b.eval(), per_stage(2));
  const Result1D one = search_1d(a, f);
  ASSERT_EQ(two.crossings.size(), 2u);
  ASSERT_EQ(two.points.size(), one.points.size());
  for (std::size_t k = 0; k < one.points.size(); ++k) EXPECT_EQ(two.points[k].x[0], one.points[k].x[0]) << k;
  for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(two.crossings[k].passing(), one.crossings[k].passing());
  for (int s = 1; s <= two.stages_run; ++s) EXPECT_EQ(b.sizes[s], std::vector<std::size_t>{2}) << s;
}

// Three points on one bracket cut it in quarters; an interior point the criterion cannot decide
// stops the bracket with the subinterval below it (which still brackets the crossing).
TEST(EnvelopeSearch, AnUndecidedInteriorPointStopsTheBracketKeepingTheSubintervalBelow) {
  const Axis a = axis(0.0, 8.0, 9, 1e-3);
  // One crossing in [6, 7] at 6.3; undecided on (6.45, 6.55), the second quarter point.
  Batches b{[](double x) { return x > 6.45 && x < 6.55 ? Evaluation{} : pass_if(x < 6.3); }, {}};
  const Result1D r = search_1d(a, b.eval(), per_stage(3));
  ASSERT_EQ(r.crossings.size(), 1u);
  const Crossing& c = r.crossings[0];
  EXPECT_EQ(c.status, BracketStatus::unavailable);
  ASSERT_TRUE(c.unavailable_at);
  EXPECT_EQ(*c.unavailable_at, 6.5);
  EXPECT_EQ(c.lo, 6.25);  // the first quarter point passed
  EXPECT_EQ(c.hi, 7.0);
  EXPECT_EQ(r.stages_run, 1);
}

// A shard of stage s runs the search with `stages = s`: with two points a stage too, its
// evaluations are exactly the first ones of the whole search.
TEST(EnvelopeSearch, EachStageOfTwoPointsIsAPrefixOfTheWholeSearch) {
  const Axis a = axis(0.0, 4.0, 5, 1e-3);
  const double root = 2.7182818;
  Batches b{[&](double x) { return pass_if(x < root); }, {}};
  const Result1D all = search_1d(a, b.eval(), per_stage(2));
  for (int s = 0; s <= all.stages_run; ++s) {
    const Result1D part = search_1d(a, b.eval(), per_stage(2, s));
    std::size_t n = 0;
    for (const Point& p : all.points) n += p.stage <= s;
    ASSERT_EQ(part.points.size(), n) << s;
    for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(part.points[k].x[0], all.points[k].x[0]);
  }
}

TEST(EnvelopeSearch, TwoVariablesTraceTheBoundaryOfADisc) {
  // Holds inside the unit circle: every boundary vertex's bracket straddles the circle
  // along its edge, within the axis tolerance, and the boundary is one closed loop.
  const Axis a = axis(-1.5, 1.5, 9, 1e-3), b = axis(-1.5, 1.5, 7, 2e-3);
  const Result2D r = search_2d(a, b, [](double x, double y) { return pass_if(x * x + y * y < 1.0, 1.0 - x * x - y * y); });
  ASSERT_FALSE(r.edges.empty());
  for (const Edge& e : r.edges) {
    EXPECT_EQ(e.bracket.status, BracketStatus::converged);
    const double other = e.fixed;
    const double root = std::sqrt(1.0 - other * other);
    const double along = std::fabs(e.bracket.lo) < root ? e.bracket.hi : e.bracket.lo;  // the failing end
    EXPECT_GE(std::fabs(along), root - 1e-12);
    EXPECT_LE(e.bracket.hi - e.bracket.lo, e.axis == 0 ? 1e-3 : 2e-3);
    EXPECT_NEAR(std::fabs(e.bracket.passing()), root, e.axis == 0 ? 1e-3 : 2e-3);
  }
  ASSERT_EQ(r.boundary.size(), 1u);
  const auto& loop = r.boundary[0];
  EXPECT_EQ(loop.front(), loop.back());
  EXPECT_EQ(loop.size(), r.edges.size() + 1);
  for (const auto& v : loop) EXPECT_NEAR(std::hypot(v[0], v[1]), 1.0, 2e-3);
  EXPECT_EQ(r.ambiguous_cells, 0);
}

TEST(EnvelopeSearch, AxisRulesNameTheirFields) {
  Axis a = axis(1.0, 1.0, 1, -1.0);
  const Issues issues = validate(a, "/design/0");
  std::vector<std::string> where;
  for (const Issue& i : issues) where.push_back(i.pointer);
  EXPECT_NE(std::find(where.begin(), where.end(), "/design/0/to"), where.end());
  EXPECT_NE(std::find(where.begin(), where.end(), "/design/0/points"), where.end());
  EXPECT_NE(std::find(where.begin(), where.end(), "/design/0/tolerance"), where.end());
  a = axis(0.0, 1.0, 3, 1e-300);
  EXPECT_FALSE(validate(a, "/d").empty());  // more than kMaxStages halvings
  a = axis(0.5, 4.0, 3, 0);
  a.integer = true;
  EXPECT_FALSE(validate(a, "/d").empty());
}

// ---- structured changes ---------------------------------------------------------------

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The mass properties of point components, computed directly: m, x_cg, I about x_cg.
StageMass direct(const std::vector<PointMass>& parts) {
  StageMass s;
  for (const auto& p : parts) s.mass_kg += p.mass_kg;
  for (const auto& p : parts) s.x_cg_m += p.mass_kg * p.x_m / s.mass_kg;
  for (const auto& p : parts) {
    s.pitch_inertia_kg_m2 += p.pitch_inertia_kg_m2 + p.mass_kg * (p.x_m - s.x_cg_m) * (p.x_m - s.x_cg_m);
    s.roll_inertia_kg_m2 += p.roll_inertia_kg_m2;
  }
  return s;
}

TEST(EnvelopeChanges, APayloadMovesTheCgAndInertiasAsTheParallelAxisTheoremSays) {
  const std::vector<PointMass> body = {{120.0, 1.2, 3.0, 0.8}, {300.0, 4.5, 40.0, 6.0}, {80.0, 7.0, 2.0, 1.5}};
  const PointMass payload{45.0, 0.6, 1.1, 0.4};
  const StageMass with = with_point_mass(direct(body), payload);
  std::vector<PointMass> all = body;
  all.push_back(payload);
  const StageMass want = direct(all);
  EXPECT_NEAR(with.mass_kg, want.mass_kg, 1e-12 * want.mass_kg);
  EXPECT_NEAR(with.x_cg_m, want.x_cg_m, 1e-12 * want.x_cg_m);
  EXPECT_NEAR(with.pitch_inertia_kg_m2, want.pitch_inertia_kg_m2, 1e-11 * want.pitch_inertia_kg_m2);
  EXPECT_NEAR(with.roll_inertia_kg_m2, want.roll_inertia_kg_m2, 1e-12 * want.roll_inertia_kg_m2);
  EXPECT_LT(with.x_cg_m, direct(body).x_cg_m);  // a payload forward of the c.g. moves it forward
}

TEST(EnvelopeChanges, ZeroChangesLeaveEveryValueBitForBit) {
  const StageMass s{681.296, 2132.67, 16.8761, 4.45994};
  const StageMass p = with_point_mass(s, PointMass{0.0, 0.7, 0.0, 0.0});
  EXPECT_TRUE(same_bits(p.mass_kg, s.mass_kg) && same_bits(p.x_cg_m, s.x_cg_m) &&
              same_bits(p.pitch_inertia_kg_m2, s.pitch_inertia_kg_m2) && same_bits(p.roll_inertia_kg_m2, s.roll_inertia_kg_m2));
  Lengthening l;
  l.cut_x_m = 2.0, l.added_m = 0.0, l.forward_mass_kg = 120.0, l.forward_x_cg_m = 1.1;
  l.section_mass_per_m_kg = 30.0, l.section_radius_m = 0.19, l.forward_c_n_alpha = 2.0;
  const StageMass q = lengthened_carrier(s, l);
  EXPECT_TRUE(same_bits(q.mass_kg, s.mass_kg) && same_bits(q.x_cg_m, s.x_cg_m) &&
              same_bits(q.pitch_inertia_kg_m2, s.pitch_inertia_kg_m2) && same_bits(q.roll_inertia_kg_m2, s.roll_inertia_kg_m2));
  EXPECT_TRUE(same_bits(lengthened_x_cp(6.0786, 17.1887, l), 6.0786));
  EXPECT_TRUE(same_bits(shifted(5.0, l), 5.0));
}

TEST(EnvelopeChanges, LengtheningMovesTheAftBodyAndAddsTheSection) {
  const PointMass fwd{120.0, 1.1, 5.0, 1.0}, aft{500.0, 5.0, 900.0, 12.0};
  Lengthening l;
  l.cut_x_m = 2.0, l.added_m = 0.75, l.forward_mass_kg = fwd.mass_kg, l.forward_x_cg_m = fwd.x_m;
  l.section_mass_per_m_kg = 30.0, l.section_radius_m = 0.19;
  const StageMass got = lengthened_carrier(direct({fwd, aft}), l);
  PointMass moved = aft;
  moved.x_m += l.added_m;
  const PointMass sec{30.0 * 0.75, 2.0 + 0.375, 30.0 * 0.75 * 0.75 * 0.75 / 12.0, 30.0 * 0.75 * 0.19 * 0.19};
  const StageMass want = direct({fwd, moved, sec});
  EXPECT_NEAR(got.mass_kg, want.mass_kg, 1e-12 * want.mass_kg);
  EXPECT_NEAR(got.x_cg_m, want.x_cg_m, 1e-12 * want.x_cg_m);
  EXPECT_NEAR(got.pitch_inertia_kg_m2, want.pitch_inertia_kg_m2, 1e-11 * want.pitch_inertia_kg_m2);
  EXPECT_NEAR(got.roll_inertia_kg_m2, want.roll_inertia_kg_m2, 1e-12 * want.roll_inertia_kg_m2);
  // The c.p.: the forward lift (2 of 17 per rad) stays, the rest moves aft with the aft body.
  l.forward_c_n_alpha = 2.0;
  const double x_cp = 6.0, c_n = 17.0, x_nose = 0.5;
  const double x_aft = (c_n * x_cp - 2.0 * x_nose) / (c_n - 2.0);
  EXPECT_NEAR(lengthened_x_cp(x_cp, c_n, l), (2.0 * x_nose + (c_n - 2.0) * (x_aft + 0.75)) / c_n, 1e-12);
  EXPECT_THROW(lengthened_carrier(direct({fwd}), l), std::invalid_argument);
}

TEST(EnvelopeChanges, JointsAreAddedInTheLongestBaysAndRemovedWhereClosest) {
  flex::Structure s;
  s.segments.push_back({0.0, 10.0, 1e6, 1e6, 1e6});
  s.joints = {{"A", 2.0, 5e5, 5e5, 1e-4}, {"B", 3.0, 7e5, 7e5, 2e-4}};
  EXPECT_EQ(with_joint_count(s, 2)[1].name, "B");
  // Bays: [0,2] [2,3] [3,10]: the first added joint halves [3,10] at 6.5 (a copy of B); the
  // bays [3,6.5] and [6.5,10] then tie, and the forward one is halved at 4.75.
  const std::vector<flex::Joint> four = with_joint_count(s, 4);
  ASSERT_EQ(four.size(), 4u);
  EXPECT_EQ(four[2].x_m, 4.75);
  EXPECT_EQ(four[3].x_m, 6.5);
  EXPECT_EQ(four[2].k_y_n_m_rad, 7e5);
  EXPECT_EQ(four[3].name, "added 1");
  EXPECT_EQ(four[2].name, "added 2");
  // Removing from two: A spans [0, 3] and B [2, 10], so A goes.
  const std::vector<flex::Joint> one = with_joint_count(s, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].name, "B");
  EXPECT_TRUE(with_joint_count(s, 0).empty());
  flex::Structure none = s;
  none.joints.clear();
  EXPECT_THROW(with_joint_count(none, 1), std::invalid_argument);
}

}  // namespace
}  // namespace rollres::core::envelope
