// Monte Carlo plots (docs/physics.md §12): the convergence of the lock-in probability with its
// interval, the histogram of peak α_T, the drivers as stems (rank correlations), and the
// samples over the two strongest drivers, one series (symbol) per outcome.
#include <algorithm>
#include <cmath>
#include <map>

#include "api/plots.hpp"
#include "api/json_reader.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {
namespace {

svg::Plot convergence_plot(const json& r) {
  svg::Plot p = titled("lock-in probability against the sample count", "samples (-)", "P(lock-in) (-)");
  svg::Series est{"estimate", {}, {}, svg::Style::line_points};
  svg::Series lo{"interval, lower", {}, {}, svg::Style::line, true};
  svg::Series hi{"interval, upper", {}, {}, svg::Style::line, true};
  if (r.contains("convergence") && r["convergence"].is_array())
    for (const auto& c : r["convergence"]) {
      const double n = number(c, "/samples");
      est.x.push_back(n), est.y.push_back(number(c, "/estimate"));
      lo.x.push_back(n), lo.y.push_back(number(c, "/lower"));
      hi.x.push_back(n), hi.y.push_back(number(c, "/upper"));
    }
  p.series = {est, lo, hi};
  p.note = text(r, "/status", "unknown") + ": " + text(r, "/message");
  return p;
}

// The result's histogram of peak alpha_T (every sample with a verdict) as a staircase.
svg::Plot histogram_plot(const json& r) {
  svg::Plot p = titled("distribution of peak α_{T}", "peak α_{T} (deg)", "samples per bin (-)");
  const std::vector<double> edges = column(r, "/peak_alpha_t_deg/histogram/edges_deg");
  const std::vector<double> counts = column(r, "/peak_alpha_t_deg/histogram/counts");
  svg::Series s{"samples", {}, {}, svg::Style::line};
  for (std::size_t b = 0; b + 1 < edges.size() && b < counts.size(); ++b) {
    s.x.insert(s.x.end(), {edges[b], edges[b + 1]});
    s.y.insert(s.y.end(), {counts[b], counts[b]});
  }
  p.series = {s};
  const double limit = number(r, "/exceedance/alpha_t_deg");
  if (std::isfinite(limit)) p.markers.push_back({limit, "exceedance limit " + format(limit, 3) + " deg"});
  return p;
}

// One stem per driver (input k at x = k + 1, shifted apart for the two correlations).
svg::Plot drivers_plot(const json& r) {
  svg::Plot p = titled("drivers: rank correlation with lock-in and with peak α_{T}", "driver rank (-)",
                       "Spearman correlation (-)");
  svg::Series lock{"with lock-in", {}, {}, svg::Style::line_points};
  svg::Series peak{"with peak α_{T}", {}, {}, svg::Style::line_points, true};
  std::string names;
  if (r.contains("drivers") && r["drivers"].is_array())
    for (std::size_t k = 0; k < r["drivers"].size(); ++k) {
      const json& d = r["drivers"][k];
      const double x = static_cast<double>(k + 1);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      lock.x.insert(lock.x.end(), {x - 0.1, x - 0.1, nan});
      lock.y.insert(lock.y.end(), {0.0, number(d, "/with_lock_in"), nan});
      peak.x.insert(peak.x.end(), {x + 0.1, x + 0.1, nan});
      peak.y.insert(peak.y.end(), {0.0, number(d, "/with_peak_alpha_t"), nan});
      names += (names.empty() ? "" : "; ") + std::to_string(k + 1) + ": " + text(d, "/input");
    }
  p.series = {lock, peak};
  p.note = names.empty() ? "no dispersed input varies" : names;
  p.no_data_reason = "no dispersed input varies, or no sample has a verdict";
  return p;
}

svg::Shape outcome_shape(const std::string& o) {
  if (o == "locked_in") return svg::Shape::cross;
  if (o == "passes_through") return svg::Shape::open_circle;
  if (o == "limit_exceeded") return svg::Shape::triangle;
  if (o == "no_resonance") return svg::Shape::square;
  return svg::Shape::circle;
}

// The samples over the inputs of the two strongest drivers, by outcome.
svg::Plot scatter_plot(const json& r) {
  std::vector<std::string> top;
  if (r.contains("drivers") && r["drivers"].is_array())
    for (const auto& d : r["drivers"])
      if (top.size() < 2) top.push_back(text(d, "/input"));
  const std::string xs = top.size() > 0 ? top[0] : "", ys = top.size() > 1 ? top[1] : "";
  svg::Plot p = titled("samples over the two strongest drivers", xs.empty() ? "(no driver)" : xs,
                       ys.empty() ? "(no second driver)" : ys, false);
  if (ys.empty()) {
    p.no_data_reason = "fewer than two dispersed inputs vary";
    return p;
  }
  const std::vector<double> x = column(r, ("/samples/inputs/" + escape_pointer(xs)).c_str());
  const std::vector<double> y = column(r, ("/samples/inputs/" + escape_pointer(ys)).c_str());
  std::map<std::string, svg::Series> by;
  const json& outcome = r.at("/samples/outcome"_json_pointer);
  for (std::size_t k = 0; k < std::min({x.size(), y.size(), outcome.size()}); ++k) {
    const std::string o = outcome[k].is_string() ? outcome[k].get<std::string>() : "unknown";
    svg::Series& s = by[o];
    if (s.name.empty()) s = svg::Series{o, {}, {}, svg::Style::points, false, outcome_shape(o)};
    s.x.push_back(x[k]);
    s.y.push_back(y[k]);
  }
  for (auto& [o, s] : by) p.series.push_back(std::move(s));
  const double listed = number(r, "/samples_listed"), done = number(r, "/samples_done");
  if (listed < done) p.note = "the first " + format(listed, 6) + " of " + format(done, 7) + " samples";
  return p;
}

}  // namespace

std::string monte_carlo_svg(const json& r) {
  const double est = number(r, "/lock_in_probability/estimate");
  const std::string outcome = std::isfinite(est) ? "P(lock-in) " + format(est, 3) : "no sample has a verdict";
  return svg::render({convergence_plot(r), histogram_plot(r), drivers_plot(r), scatter_plot(r)},
                     heading(r, "monte-carlo", outcome), provenance_of(r));
}

}  // namespace rollres::api::plots
