// Motion plots (the seed's RPM plotter output): the alpha-beta locus, the inertial
// attitude locus, alpha_T(t), p with p_res against time, and p/p_res with the lock-in band.
// Resonance crossings and the peak alpha_T are marked.
#include <algorithm>
#include <cmath>

#include "api/plots.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {
namespace {

constexpr std::size_t kMaxLabelledMarkers = 12;

std::vector<svg::Marker> crossing_markers(const std::vector<double>& crossings) {
  std::vector<svg::Marker> out;
  for (std::size_t i = 0; i < crossings.size() && i < kMaxLabelledMarkers; ++i)
    if (std::isfinite(crossings[i])) out.push_back({crossings[i], "p = p_res at " + format(crossings[i], 4) + " s"});
  return out;
}

// The first and last finite points of a locus, drawn as dots so the direction is readable.
void add_ends(svg::Plot& p, const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  std::size_t first = n, last = n;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      if (first == n) first = i;
      last = i;
    }
  if (first == n) return;
  p.series.push_back({"start", {x[first]}, {y[first]}, svg::Style::points, false});
  p.series.push_back({"end", {x[last]}, {y[last]}, svg::Style::points, false});
}

}  // namespace

std::string motion_svg(const json& r) {
  const std::vector<double> t = column(r, "/series/time_s");
  const std::vector<double> alpha = column(r, "/series/alpha_deg"), beta = column(r, "/series/beta_deg");
  const std::vector<double> alpha_t = column(r, "/series/alpha_t_deg");
  const std::vector<double> p = column(r, "/series/p_deg_s"), p_res = column(r, "/series/p_res_deg_s");
  const std::vector<double> ratio = column(r, "/series/p_over_p_res");
  const std::vector<double> theta = column(r, "/series/theta_nr_deg"), psi = column(r, "/series/psi_nr_deg");
  const std::vector<double> crossings = column(r, "/summary/resonance_crossings_s");
  const double peak = number(r, "/summary/peak_alpha_t_deg"), peak_t = number(r, "/summary/peak_alpha_t_time_s");
  const double limit = number(r, "/provenance/options/alpha_t_limit_deg");
  const double band = number(r, "/summary/lock_in_band");
  const std::string status = text(r, "/status", "unknown"), verdict = text(r, "/summary/verdict", "unknown");

  std::vector<svg::Plot> plots;

  svg::Plot ab = titled("alpha-beta locus (body axes)", "beta, sideslip (deg)", "alpha, angle of attack (deg)",
                        false);
  ab.equal_aspect = true;
  ab.series.push_back({"xi = beta + i alpha", beta, alpha, svg::Style::line, false});
  add_ends(ab, beta, alpha);
  plots.push_back(std::move(ab));

  svg::Plot att = titled("inertial attitude locus (non-rolling axes)", "psi_nr, yaw attitude (deg)",
                         "theta_nr, pitch attitude (deg)", false);
  att.equal_aspect = true;
  att.series.push_back({"theta_nr + i psi_nr", psi, theta, svg::Style::line, false});
  add_ends(att, psi, theta);
  plots.push_back(std::move(att));

  svg::Plot at = titled("total angle of attack alpha_T against time", "time (s)", "alpha_T (deg)");
  at.series.push_back({"alpha_T", t, alpha_t, svg::Style::line, false});
  at.markers = crossing_markers(crossings);
  if (std::isfinite(peak_t)) at.markers.push_back({peak_t, "peak " + format(peak, 3) + " deg at " + format(peak_t, 4) + " s"});
  const double top = alpha_t.empty() ? 0.0 : *std::max_element(alpha_t.begin(), alpha_t.end(), [](double a, double b) {
    return std::isnan(a) || (!std::isnan(b) && a < b);
  });
  if (std::isfinite(limit) && limit <= 1.5 * top) at.reflines.push_back({limit, "alpha_T limit " + format(limit, 3) + " deg"});
  at.note = "status " + status + ": " + text(r, "/message");
  plots.push_back(std::move(at));

  svg::Plot spin = titled("roll rate p and resonant spin p_res against time", "time (s)", "roll rate (deg/s)");
  spin.series.push_back({"p", t, p, svg::Style::line, false});
  spin.series.push_back({"p_res", t, p_res, svg::Style::line, true});
  if (std::any_of(p.begin(), p.end(), [](double v) { return v < 0; })) {
    std::vector<double> neg(p_res.size());
    std::transform(p_res.begin(), p_res.end(), neg.begin(), [](double v) { return -v; });
    spin.series.push_back({"-p_res", t, std::move(neg), svg::Style::line, true});
  }
  spin.markers = crossing_markers(crossings);
  plots.push_back(std::move(spin));

  svg::Plot rr = titled("spin ratio |p|/p_res against time", "time (s)", "|p|/p_res (-)", false);
  std::vector<double> abs_ratio(ratio.size());
  std::transform(ratio.begin(), ratio.end(), abs_ratio.begin(), [](double v) { return std::fabs(v); });
  rr.series.push_back({"|p|/p_res", t, std::move(abs_ratio), svg::Style::line, false});
  // Above the atmosphere p_res goes to 0 and the ratio to infinity: show up to 3.
  rr.y_clip_max = 3.0;
  rr.reflines.push_back({1.0, "resonance"});
  if (std::isfinite(band) && band > 0) {
    rr.reflines.push_back({1.0 + band, "+" + format(100 * band, 3) + "%"});
    rr.reflines.push_back({1.0 - band, "-" + format(100 * band, 3) + "%"});
  }
  rr.markers = crossing_markers(crossings);
  rr.note = "lock-in verdict " + verdict + ": " + text(r, "/summary/verdict_message");
  plots.push_back(std::move(rr));

  return svg::render(plots, "motion: " + status + ", lock-in verdict " + verdict);
}

}  // namespace rollres::api::plots
