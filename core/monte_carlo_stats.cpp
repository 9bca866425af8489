#include "core/monte_carlo_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/normal.hpp>

namespace rollres::core::mc {

double z_of(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) throw std::invalid_argument("z_of: the confidence must lie in (0, 1)");
  return boost::math::quantile(boost::math::normal_distribution<double>(), 0.5 + 0.5 * confidence);
}

Interval wilson(long k, long n, double confidence) {
  if (n <= 0 || k < 0 || k > n) throw std::invalid_argument("wilson: needs 0 <= k <= n, n > 0");
  const double z = z_of(confidence);
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2n = z * z / nn;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / nn + z2n / (4 * nn)) / (1 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Interval clopper_pearson(long k, long n, double confidence) {
  if (n <= 0 || k < 0 || k > n) throw std::invalid_argument("clopper_pearson: needs 0 <= k <= n, n > 0");
  const double a = 0.5 * (1 - confidence);
  const double kk = static_cast<double>(k), nn = static_cast<double>(n);
  Interval out{0.0, 1.0};
  if (k > 0) out.lower = boost::math::quantile(boost::math::beta_distribution<double>(kk, nn - kk + 1), a);
  if (k < n) out.upper = boost::math::quantile(boost::math::beta_distribution<double>(kk + 1, nn - kk), 1 - a);
  return out;
}

double upper_counting_failures(long locked_in, long evaluated, long samples, double confidence) {
  if (samples <= 0) return 1.0;
  return wilson(locked_in + (samples - evaluated), samples, confidence).upper;
}

double quantile_sorted(const std::vector<double>& s, double q) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = q * static_cast<double>(s.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= s.size()) return s.back();
  return s[i] + (h - static_cast<double>(i)) * (s[i + 1] - s[i]);
}

std::vector<double> ranks(const std::vector<double>& x) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]]) ++j;
    const double average = 0.5 * static_cast<double>(i + j) + 1.0;  // ranks i+1 .. j+1
    for (std::size_t m = i; m <= j; ++m) r[order[m]] = average;
    i = j + 1;
  }
  return r;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("spearman: x and y differ in length");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (x.size() < 3) return nan;
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double n = static_cast<double>(x.size());
  const double mean = (n + 1) / 2;  // of any ranks with averaged ties
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  if (sxx == 0 || syy == 0) return nan;
  return sxy / std::sqrt(sxx * syy);
}

std::vector<ConvergencePoint> convergence(const std::vector<bool>& hit, double confidence) {
  std::vector<ConvergencePoint> out;
  const long n = static_cast<long>(hit.size());
  std::vector<long> counts;
  for (long decade = 10; decade < n; decade *= 10)
    for (long m : {1L, 2L, 5L})
      if (m * decade < n) counts.push_back(m * decade);
  if (n > 0) counts.push_back(n);
  long hits = 0, done = 0;
  for (long c : counts) {
    for (; done < c; ++done) hits += hit[static_cast<std::size_t>(done)] ? 1 : 0;
    out.push_back({c, hits, static_cast<double>(hits) / static_cast<double>(c), wilson(hits, c, confidence)});
  }
  return out;
}

void sort_drivers(std::vector<Driver>& drivers) {
  auto mag = [](double v) { return std::isnan(v) ? 0.0 : std::fabs(v); };
  std::stable_sort(drivers.begin(), drivers.end(), [&](const Driver& a, const Driver& b) {
    if (mag(a.with_lock_in) != mag(b.with_lock_in)) return mag(a.with_lock_in) > mag(b.with_lock_in);
    return mag(a.with_peak_alpha_t) > mag(b.with_peak_alpha_t);
  });
}

Histogram histogram(const std::vector<double>& x, double lo, double hi, int bins) {
  if (bins < 1 || !(lo < hi)) throw std::invalid_argument("histogram: needs bins >= 1 and lo < hi");
  Histogram h;
  for (int b = 0; b <= bins; ++b) h.edges.push_back(lo + (hi - lo) * b / bins);
  h.counts.assign(static_cast<std::size_t>(bins), 0);
  for (double v : x) {
    if (!(v >= lo && v <= hi)) continue;
    const auto b = std::min(static_cast<long>((v - lo) / (hi - lo) * bins), static_cast<long>(bins) - 1);
    ++h.counts[static_cast<std::size_t>(b)];
  }
  return h;
}

}  // namespace rollres::core::mc
