#include "core/contour.hpp"

#include <stdexcept>

namespace rollres::core {

std::optional<double> intercept(const Contour& c) {
  const auto& p = c.points;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const auto& a = p[i - 1];
    const auto& b = p[i];
    // A magnitude without a value (no offset can hold resonance, or no resonance) has no
    // steady lock-in at any offset: the allowable offset is unbounded there, not zero.
    if (!a.dcg_allow_m || *a.dcg_allow_m <= 0 || !b.dcg_allow_m) continue;
    if (*b.dcg_allow_m <= 0) {
      const double fa = *a.dcg_allow_m, fb = *b.dcg_allow_m;
      return a.magnitude + (b.magnitude - a.magnitude) * fa / (fa - fb);
    }
  }
  if (!p.empty() && p.front().dcg_allow_m && *p.front().dcg_allow_m <= 0) return p.front().magnitude;
  return std::nullopt;
}

std::optional<double> percent_change(std::optional<double> variant, std::optional<double> reference) {
  if (!variant || !reference || *reference == 0.0) return std::nullopt;
  return 100.0 * (*variant - *reference) / *reference;
}

std::vector<double> magnitude_grid(double from, double to, int count) {
  if (count < 2) throw std::invalid_argument("magnitude_grid: count must be at least 2");
  std::vector<double> g(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) g[static_cast<std::size_t>(i)] = from + (to - from) * i / (count - 1);
  return g;
}

}  // namespace rollres::core
