// core/monte_carlo*: the statistics against scipy's values, the samplers' laws (a pure
// function of (seed, i); the Sobol net's stratification survives the digital shift), the
// dispersions' effect on the case, and the lock-in probability against a closed form.
#include "core/monte_carlo.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/monte_carlo_stats.hpp"
#include "core/units.hpp"
#include "tests/support/known_cases.hpp"

namespace rollres::core::mc {
namespace {

using units::deg_to_rad;

// ---- statistics (reference values: scipy 1.10, /usr/bin/python3) ----------------------

// scipy.stats.binomtest(k, n).proportion_ci(0.95, 'wilson') and (0.99, 'exact').
TEST(MonteCarloStats, WilsonAndClopperPearsonMatchScipy) {
  struct Row { long k, n; double w_lo, w_hi, e_lo, e_hi; };
  const Row rows[] = {
      {7, 50, 0.0695083342702, 0.261861937106, 0.0424687873788, 0.309106965965},
      {0, 20, 0.0, 0.161125158053, 0.0, 0.232729500989},
      {81, 263, 0.255288519878, 0.366209576983, 0.236837358166, 0.38625832567},
      {20, 20, 0.838874841947, 1.0, 0.767270499011, 1.0},
  };
  for (const Row& r : rows) {
    const Interval w = wilson(r.k, r.n, 0.95);
    EXPECT_NEAR(w.lower, r.w_lo, 1e-11) << r.k << "/" << r.n;
    EXPECT_NEAR(w.upper, r.w_hi, 1e-11) << r.k << "/" << r.n;
    const Interval e = clopper_pearson(r.k, r.n, 0.99);
    EXPECT_NEAR(e.lower, r.e_lo, 1e-10) << r.k << "/" << r.n;
    EXPECT_NEAR(e.upper, r.e_hi, 1e-10) << r.k << "/" << r.n;
  }
  EXPECT_NEAR(z_of(0.95), 1.959963984540054, 1e-12);
}

// scipy.stats.spearmanr (ties averaged) and numpy.quantile (linear, type 7).
TEST(MonteCarloStats, SpearmanAndQuantilesMatchScipy) {
  EXPECT_NEAR(spearman({3.1, 1.0, 2.2, 2.2, 5.0, 4.4, 1.0, 7.5}, {1, 0, 0, 1, 1, 1, 0, 1}), 0.798372327917081, 1e-13);
  EXPECT_NEAR(spearman({0.3, 0.1, 0.9, 0.5, 0.7, 0.2, 0.8}, {2.0, 1.5, 3.0, 2.5, 2.4, 1.0, 3.5}), 0.892857142857143, 1e-13);
  EXPECT_TRUE(std::isnan(spearman({1, 2, 3, 4}, {5, 5, 5, 5})));
  const std::vector<double> s = {1.0, 2.0, 3.0, 4.0, 10.0};
  const double q[] = {0, 0.1, 0.25, 0.5, 0.9, 1}, want[] = {1, 1.4, 2, 3, 7.6, 10};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(quantile_sorted(s, q[i]), want[i], 1e-13) << q[i];
}

TEST(MonteCarloStats, ConvergenceFollowsThe125SeriesAndEndsAtTheCount) {
  std::vector<bool> hit(250);
  for (std::size_t i = 0; i < hit.size(); ++i) hit[i] = i % 4 == 0;
  const auto c = convergence(hit, 0.95);
  std::vector<long> n;
  for (const auto& p : c) n.push_back(p.samples);
  EXPECT_EQ(n, (std::vector<long>{10, 20, 50, 100, 200, 250}));
  EXPECT_EQ(c.back().hits, 63);
  EXPECT_DOUBLE_EQ(c[1].estimate, 5.0 / 20.0);
}

// scipy.stats.truncnorm(-2.5, 3, loc=1, scale=0.2).ppf and norm(2, 0.5).ppf.
TEST(MonteCarloStats, DistributionsAreTheirInverseCdfs) {
  const Distribution t = Distribution::normal_of(1.0, 0.2, 0.5, 1.6);
  const Distribution n = Distribution::normal_of(2.0, 0.5);
  const double u[] = {0.001, 0.3, 0.5, 0.97};
  const double tw[] = {0.510595634405901, 0.897380635078108, 1.00121817054277, 1.37290755451865};
  const double nw[] = {0.454883846916093, 1.73779974364598, 2.0, 2.94039680407563};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(t.at(u[i]), tw[i], 1e-12) << u[i];
    EXPECT_NEAR(n.at(u[i]), nw[i], 1e-12) << u[i];
  }
  EXPECT_DOUBLE_EQ(Distribution::uniform_on(2.0, 4.0).at(0.25), 2.5);
  EXPECT_DOUBLE_EQ(Distribution::fixed_at(3.0).at(0.9), 3.0);
  // The rules: a negative sigma, an inverted range, a truncation with no probability.
  EXPECT_EQ(validate(Distribution::normal_of(0, -1), "/d").front().pointer, "/d/sigma");
  EXPECT_EQ(validate(Distribution::uniform_on(2, 1), "/d").front().pointer, "/d/high");
  EXPECT_EQ(validate(Distribution::normal_of(0, 1, 50.0, 60.0), "/d").front().pointer, "/d/lower");
  EXPECT_TRUE(validate(Distribution::normal_of(0, 1, -1.0, 2.0), "/d").empty());
}

// ---- samplers -------------------------------------------------------------------------

TEST(MonteCarloSampling, SampleIIsAPureFunctionOfSeedAndI) {
  for (Sampling s : {Sampling::random, Sampling::sobol}) {
    UnitSampler a(s, 42, 3), b(s, 42, 3), other(s, 43, 3);
    double ua[3], ub[3], uo[3];
    std::vector<std::vector<double>> forward;
    for (std::uint64_t i = 0; i < 64; ++i) {
      a.point(i, ua);
      forward.push_back({ua[0], ua[1], ua[2]});
    }
    for (std::uint64_t i = 64; i-- > 0;) {  // any order, a fresh sampler
      b.point(i, ub);
      for (int d = 0; d < 3; ++d) ASSERT_EQ(ub[d], forward[i][d]) << to_string(s) << " " << i;
      other.point(i, uo);
      EXPECT_NE(uo[0], ub[0]);  // another seed, another point
    }
    for (const auto& p : forward)
      for (double v : p) ASSERT_TRUE(v > 0.0 && v < 1.0);
  }
}

// The first 2^m Sobol points put exactly one point in each of the 2^m cells of every
// coordinate, and in each of the 2^m cells (2^j by 2^(m-j)) of the first two: a (0, m, 2)-net.
// A digital shift (XOR) permutes the cells, so every seed keeps this.
TEST(MonteCarloSampling, TheDigitallyShiftedSobolPointsFormANet) {
  const int m = 8;
  const std::uint64_t n = 1u << m;
  for (std::uint64_t seed : {1u, 7u, 12345u}) {
    UnitSampler s(Sampling::sobol, seed, 2);
    std::vector<std::pair<double, double>> pts;
    for (std::uint64_t i = 0; i < n; ++i) {
      double u[2];
      s.point(i, u);
      pts.emplace_back(u[0], u[1]);
    }
    for (int j = 0; j <= m; ++j) {
      std::set<std::pair<long, long>> cells;
      for (const auto& [x, y] : pts)
        cells.insert({static_cast<long>(std::floor(x * (1 << j))), static_cast<long>(std::floor(y * (1 << (m - j))))});
      EXPECT_EQ(cells.size(), n) << "seed " << seed << " j " << j;
    }
  }
}

// ---- dispersions on a case ------------------------------------------------------------

TEST(MonteCarloDispersions, InputsAreNamedInOneOrderAndApplyUsesIt) {
  Dispersions d;
  d.cg_offset_m = VectorDispersion{};
  d.cg_offset_m->magnitude = Distribution::uniform_on(0, 0.01);
  d.cg_offset_m->orientation_rad = Distribution::uniform_on(0, 2 * M_PI);
  d.fin_cant = FinCantDispersion{std::nullopt, Distribution::normal_of(0, 1e-3), 0.5};
  d.scale[static_cast<int>(Scale::mass)] = Distribution::normal_of(1, 0.01);
  const auto in = inputs(d, 4);
  std::vector<std::string> names;
  for (const auto& i : in) names.push_back(i.name);
  EXPECT_EQ(names, (std::vector<std::string>{"cg_offset.magnitude_m", "cg_offset.orientation_deg",
                                              "fin_cant.misalignment_deg[0]", "fin_cant.misalignment_deg[1]",
                                              "fin_cant.misalignment_deg[2]", "fin_cant.misalignment_deg[3]",
                                              "mass_scale"}));
  const Case nominal = testing::lock_in_case();
  const Case c = apply(nominal, d, {0.004, M_PI / 2, 0, 0, 0, 0, 1.02});
  EXPECT_NEAR(c.asymmetries.cg_offset_m, 0.004, 1e-15);
  EXPECT_NEAR(c.asymmetries.cg_offset_angle_rad, M_PI / 2, 1e-15);
  EXPECT_DOUBLE_EQ(c.vehicle.mass.mass_kg.front(), 1.02 * nominal.vehicle.mass.mass_kg.front());
  EXPECT_THROW(apply(nominal, d, {0.004}), std::invalid_argument);
}

// Uneven fin cants: the roll drive follows the mean cant; the trim is along the fin force of
// each misaligned fin (i e^{i phi_k}), and equal misalignments add none (sum of e^{i phi_k} = 0).
TEST(MonteCarloDispersions, UnevenFinCantsAddATrimAlongTheFinForce) {
  Case nominal = testing::lock_in_case();
  nominal.asymmetries.c_m0 = 0.0;
  nominal.vehicle.fins.fin1_roll_rad = deg_to_rad(10.0);
  Dispersions d;
  d.fin_cant = FinCantDispersion{std::nullopt, Distribution::normal_of(0, 1e-3), 0.8};
  const double e = deg_to_rad(0.1);
  const Case one = apply(nominal, d, {0, e, 0, 0});  // fin 2 (index 1) at 10 + 90 deg
  EXPECT_NEAR(one.vehicle.fins.cant_rad, nominal.vehicle.fins.cant_rad + e / 4, 1e-15);
  EXPECT_NEAR(one.asymmetries.c_m0, 0.8 * e, 1e-15);
  EXPECT_NEAR(std::remainder(one.asymmetries.c_m0_angle_rad - deg_to_rad(10.0 + 90.0 + 90.0), 2 * M_PI), 0.0, 1e-12);
  const Case even = apply(nominal, d, {e, e, e, e});
  EXPECT_NEAR(even.vehicle.fins.cant_rad, nominal.vehicle.fins.cant_rad + e, 1e-15);
  EXPECT_NEAR(even.asymmetries.c_m0, 0.0, 1e-15);
}

// ---- the lock-in probability against a closed form ------------------------------------

// The lock-in case (tests/support): constant conditions, the offset along the trim
// (Gamma = theta_m), started in the steady resonant state and released for 300 s. Above the
// dynamic threshold it stays in the band to the end (locked_in), below it breaks out.
MotionOptions released_run() {
  MotionOptions o;
  o.t_start_s = 0.0;
  o.t_end_s = 300.0;
  o.output_interval_s = 300.0;
  o.initial.start = StartMode::steady_resonant;
  o.lock_in_duration_s = 250.0;
  return o;
}

bool locks_in(double dcg) {
  Case c = testing::lock_in_case();
  c.asymmetries.cg_offset_m = dcg;
  c.asymmetries.cg_offset_angle_rad = c.asymmetries.c_m0_angle_rad;
  return run_sample(c, AeroModel::linear, released_run()).outcome == Outcome::locked_in;
}

// The minimum p/p_res after resonance is that of the integrator's internal steps, not of the
// output rows: released above the requirement the spin swings down and back between the rows
// of the whole-window grid (start, crossings, peak, end). The second method: the same run on a
// 2 ms output grid. Its rows' minimum and the steps' agree to the steps' resolution (measured:
// 7.5e-6 to 9.4e-5 from 1.1x to 2.5x, steps ~60 ms), while the whole-window rows miss it by
// 6.5e-3 and 8.7e-3. (At 3x the spin reverses: |p| passes through 0 within a step, and the
// steps' minimum is 5e-4, the 2 ms grid's 1.3e-4.)
TEST(MonteCarloSample, TheMinimumRatioLiesBetweenTheOutputRows) {
  for (double factor : {1.6, 2.5}) {
    Case c = testing::lock_in_case();
    c.asymmetries.cg_offset_m = factor * 0.021832;
    c.asymmetries.cg_offset_angle_rad = c.asymmetries.c_m0_angle_rad;
    const MotionOptions whole = released_run();
    const SampleResult s = run_sample(c, AeroModel::linear, whole);
    EXPECT_EQ(s.outcome, Outcome::locked_in) << factor;
    auto rows_min = [&](double interval_s) {
      MotionOptions o = whole;
      o.output_interval_s = interval_s;
      double lowest = 1.0;  // released at p_res: every row is from resonance on
      for (const MotionSample& m : simulate_motion(c, AeroModel::linear, o).samples)
        lowest = std::min(lowest, std::fabs(m.p_over_p_res));
      return lowest;
    };
    const double dense = rows_min(2e-3), coarse = rows_min(whole.output_interval_s);
    EXPECT_NEAR(s.min_p_over_p_res_after_resonance, dense, 2e-4) << factor;
    EXPECT_GT(coarse - dense, 5e-3) << factor;  // the rows' minimum would be wrong
  }
}

// The second method: bisection of single motion runs on the offset, to 1e-5 relative.
double bisected_threshold(double lo, double hi) {
  EXPECT_FALSE(locks_in(lo));
  EXPECT_TRUE(locks_in(hi));
  while (hi - lo > 1e-5 * hi) (locks_in(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

// The hand-calculated requirement of the case (tests/core/motion_test.cpp, lock_in_requirement).
constexpr double kRequirement = 0.021832;

struct Ensemble {
  std::vector<SampleResult> results;
  std::vector<std::vector<double>> values;
  std::vector<Input> in;
};

Ensemble run_ensemble(const Dispersions& d, Sampling s, std::uint64_t seed, long n) {
  const Case nominal = testing::lock_in_case();
  Ensemble e;
  e.in = inputs(d, nominal.vehicle.fins.count);
  UnitSampler sampler(s, seed, e.in.size());
  for (long i = 0; i < n; ++i) {
    e.values.push_back(sample_values(e.in, sampler, static_cast<std::uint64_t>(i)));
    e.results.push_back(run_sample(apply(nominal, d, e.values.back()), AeroModel::linear, released_run()));
  }
  return e;
}

// The offset magnitude uniform on [a, b] along the trim, and a nozzle offset that cannot
// matter (the case has no thrust).
Dispersions offset_dispersion(double a, double b) {
  Dispersions d;
  d.cg_offset_m = VectorDispersion{};
  d.cg_offset_m->magnitude = Distribution::uniform_on(a, b);
  d.cg_offset_m->orientation_rad = Distribution::fixed_at(testing::lock_in_case().asymmetries.c_m0_angle_rad);
  d.nozzle_offset_m = VectorDispersion{};
  d.nozzle_offset_m->magnitude = Distribution::uniform_on(0.0, 0.01);
  d.nozzle_offset_m->orientation_rad = Distribution::uniform_on(0.0, 2 * M_PI);
  return d;
}

class MonteCarloKnownProbability : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { threshold_ = bisected_threshold(0.5 * kRequirement, 1.5 * kRequirement); }
  static double threshold_;
  const double a_ = 0.7 * kRequirement, b_ = 1.3 * kRequirement;
  double exact() const { return (b_ - threshold_) / (b_ - a_); }  // P(dcg > threshold)
};
double MonteCarloKnownProbability::threshold_ = 0.0;

// Released from the steady resonant state, the dynamic threshold is the steady requirement
// (0.99980 of the hand calculation, itself rounded to 5 figures): two methods agree.
TEST_F(MonteCarloKnownProbability, TheBisectedThresholdIsTheSteadyRequirement) {
  EXPECT_NEAR(threshold_, kRequirement, 0.002 * kRequirement);
}

// A 99% interval misses the truth in 1% of the seeds: over seeds 1..6 at most one may miss
// (two or more: P = 1.5e-3). Seed 3 does miss: its first 200 hashed values put 125 below one
// half, a 3.5-sigma draw (over seeds 1..2000 the z of that count has variance 1.025 and 4
// beyond 3 sigma, 5.4 expected: the generator is sound, seed 3 is unlucky).
TEST_F(MonteCarloKnownProbability, The99PercentIntervalContainsTheClosedFormOverSeeds) {
  const Dispersions d = offset_dispersion(a_, b_);
  int wilson_misses = 0, exact_misses = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    const Ensemble e = run_ensemble(d, Sampling::random, seed, 200);
    const EnsembleSummary s = summarize(e.results, e.in, e.values, 0.99, deg_to_rad(30.0));
    EXPECT_EQ(s.evaluated, 200) << seed;
    const bool w_in = s.wilson.lower <= exact() && exact() <= s.wilson.upper;
    const bool e_in = s.clopper_pearson.lower <= exact() && exact() <= s.clopper_pearson.upper;
    wilson_misses += w_in ? 0 : 1;
    exact_misses += e_in ? 0 : 1;
    // Even a miss stays within the 99.99% interval.
    const Interval wide = wilson(s.locked_in, s.evaluated, 0.9999);
    EXPECT_TRUE(wide.lower <= exact() && exact() <= wide.upper) << seed << ": " << s.probability;
    // Drivers: the offset's magnitude decides; the nozzle offset (no thrust) cannot.
    ASSERT_FALSE(s.drivers.empty());
    EXPECT_EQ(s.drivers.front().input, "cg_offset.magnitude_m") << seed;
    EXPECT_GT(s.drivers.front().with_lock_in, 0.7) << seed;
  }
  EXPECT_LE(wilson_misses, 1);
  EXPECT_LE(exact_misses, 1);
}

// The interval's width follows 2 z sqrt(P (1 - P) / N) (to Wilson's O(1/N) terms) along the
// convergence table: it shrinks as 1/sqrt(N).
TEST_F(MonteCarloKnownProbability, TheIntervalShrinksAsOneOverRootN) {
  const Ensemble e = run_ensemble(offset_dispersion(a_, b_), Sampling::random, 11, 800);
  const EnsembleSummary s = summarize(e.results, e.in, e.values, 0.95, deg_to_rad(30.0));
  const double p = exact();
  for (const ConvergencePoint& c : s.convergence) {
    if (c.samples < 100) continue;
    const double expected = 2 * z_of(0.95) * std::sqrt(p * (1 - p) / static_cast<double>(c.samples));
    EXPECT_NEAR(c.interval.upper - c.interval.lower, expected, 0.1 * expected) << c.samples;
  }
}

// With Sobol points the first coordinate of 2^m points has one point per cell of 1/2^m, so
// the indicator of a threshold on a uniform magnitude is off by at most one sample.
TEST_F(MonteCarloKnownProbability, SobolPointsEstimateWithinOneCell) {
  for (std::uint64_t seed : {5u, 6u}) {
    const Ensemble e = run_ensemble(offset_dispersion(a_, b_), Sampling::sobol, seed, 128);
    const EnsembleSummary s = summarize(e.results, e.in, e.values, 0.95, deg_to_rad(30.0));
    EXPECT_NEAR(s.probability, exact(), 1.0 / 128 + 1e-4) << seed;
  }
}

}  // namespace
}  // namespace rollres::core::mc
