// The statistics of a Monte Carlo ensemble (docs/physics.md §12), in one place: binomial
// confidence intervals, quantiles, the convergence table and the drivers (rank correlations).
//
// Thread safety: pure functions of their arguments.
#pragma once

#include <string>
#include <vector>

namespace rollres::core::mc {

struct Interval {
  double lower = 0.0, upper = 0.0;
};

// The two-sided standard normal quantile of a confidence level: z with P(|Z| <= z) = level.
double z_of(double confidence);
// Wilson's score interval for k successes in n trials (n > 0):
//   (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n),  p = k/n.
Interval wilson(long k, long n, double confidence);
// The exact (Clopper-Pearson) interval from the beta quantiles:
//   lower = B^-1((1-c)/2; k, n-k+1), upper = B^-1((1+c)/2; k+1, n-k); 0 and 1 at the ends.
Interval clopper_pearson(long k, long n, double confidence);

// The bound a design is gated on: Wilson's upper bound over all `samples` with every sample
// without a verdict (samples - evaluated) counted as a lock-in, so that no failed run can hide
// one. 1 when there are no samples.
double upper_counting_failures(long locked_in, long evaluated, long samples, double confidence);

// The q-quantile (0 <= q <= 1) of sorted values by linear interpolation between order
// statistics (Hyndman and Fan's type 7, numpy's default). NaN when empty.
double quantile_sorted(const std::vector<double>& sorted, double q);

// Counts in `bins` equal bins over [lo, hi] (a value at hi goes in the last bin; values
// outside are not counted): edges has bins + 1 entries. bins >= 1 and lo < hi.
struct Histogram {
  std::vector<double> edges;
  std::vector<long> counts;
};
Histogram histogram(const std::vector<double>& x, double lo, double hi, int bins);

// Ranks 1..n with ties given their average rank.
std::vector<double> ranks(const std::vector<double>& x);
// Spearman's rank correlation: Pearson's correlation of the ranks. NaN when x or y is
// constant or there are fewer than 3 pairs.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

// The estimate and its interval after the first n samples, at n = 10, 20, 50, 100, ... (the
// 1-2-5 series) and at the full count.
struct ConvergencePoint {
  long samples = 0;
  long hits = 0;
  double estimate = 0.0;
  Interval interval;  // Wilson
};
std::vector<ConvergencePoint> convergence(const std::vector<bool>& hit, double confidence);

// A dispersed input's rank correlations with the lock-in indicator and with peak alpha_T.
struct Driver {
  std::string input;
  double with_lock_in = 0.0;       // NaN when undefined (a constant input or outcome)
  double with_peak_alpha_t = 0.0;
};
// Sorted by |with_lock_in| (then |with_peak_alpha_t|, then the input's order), largest
// first; undefined correlations count as 0.
void sort_drivers(std::vector<Driver>& drivers);

}  // namespace rollres::core::mc
