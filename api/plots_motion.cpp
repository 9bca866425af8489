// Motion plots (the seed's RPM plotter output): the α-β locus and the inertial attitude
// locus, each coloured by time and marked at its start, its end and the resonance crossings;
// α_T(t); p with p_res against time; and p/p_res with the lock-in band. Resonance crossings
// and the peak α_T are marked.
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
    if (std::isfinite(crossings[i])) out.push_back({crossings[i], "p = p_{res} at " + format(crossings[i], 4) + " s"});
  return out;
}

// The value of y at time `at`, linearly between the samples around it (NaN outside).
double at_time(const std::vector<double>& t, const std::vector<double>& y, double at) {
  for (std::size_t i = 1; i < std::min(t.size(), y.size()); ++i)
    if (t[i - 1] <= at && at <= t[i] && t[i] > t[i - 1]) return y[i - 1] + (y[i] - y[i - 1]) * (at - t[i - 1]) / (t[i] - t[i - 1]);
  return std::numeric_limits<double>::quiet_NaN();
}

// A locus x(t), y(t) coloured by time, with its start, its end and the resonance crossings marked.
svg::Plot locus(std::string title, std::string x_label, std::string y_label, std::string name,
                const std::vector<double>& t, const std::vector<double>& x, const std::vector<double>& y,
                const std::vector<double>& crossings) {
  svg::Plot p = titled(std::move(title), std::move(x_label), std::move(y_label), false);
  p.equal_aspect = true;
  svg::Series s{std::move(name), x, y, svg::Style::line, false};
  if (t.size() == x.size()) s.colour_by = t, s.colour_label = "time " + format(t.empty() ? 0 : t.front(), 3) + " → " +
                                                               format(t.empty() ? 0 : t.back(), 4) + " s";
  p.series.push_back(std::move(s));
  std::size_t first = x.size(), last = x.size();
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    if (first == x.size()) first = i;
    last = i;
  }
  if (first == x.size()) return p;
  p.series.push_back({"start", {x[first]}, {y[first]}, svg::Style::points, false, svg::Shape::circle});
  p.series.push_back({"end", {x[last]}, {y[last]}, svg::Style::points, false, svg::Shape::square});
  svg::Series res{"resonance p = p_{res}", {}, {}, svg::Style::points, false, svg::Shape::triangle};
  for (double c : crossings) res.x.push_back(at_time(t, x, c)), res.y.push_back(at_time(t, y, c));
  if (!res.x.empty()) p.series.push_back(std::move(res));
  return p;
}

double finite_max(const std::vector<double>& v) {
  double top = -std::numeric_limits<double>::infinity();
  for (double x : v)
    if (std::isfinite(x)) top = std::max(top, x);
  return top;
}

svg::Plot total_angle(const json& r, const std::vector<double>& t, const std::vector<double>& crossings) {
  const std::vector<double> alpha_t = column(r, "/series/alpha_t_deg");
  const double peak = number(r, "/summary/peak_alpha_t_deg"), peak_t = number(r, "/summary/peak_alpha_t_time_s");
  const double limit = number(r, "/provenance/options/alpha_t_limit_deg");
  svg::Plot at = titled("total angle of attack α_{T} against time", "time t (s)", "α_{T} (deg)");
  at.series.push_back({"α_{T}", t, alpha_t, svg::Style::line, false});
  at.markers = crossing_markers(crossings);
  if (std::isfinite(peak_t)) at.markers.push_back({peak_t, "peak " + format(peak, 3) + "° at " + format(peak_t, 4) + " s"});
  if (std::isfinite(limit) && limit <= 1.5 * finite_max(alpha_t))
    at.reflines.push_back({limit, "limit " + format(limit, 3) + "°"});
  at.note = "status " + text(r, "/status", "unknown") + ": " + text(r, "/message");
  return at;
}

svg::Plot spin(const std::vector<double>& t, const std::vector<double>& p, const std::vector<double>& p_res,
               const std::vector<double>& crossings) {
  svg::Plot s = titled("roll rate p and resonant spin p_{res} against time", "time t (s)", "roll rate (deg/s)");
  s.series.push_back({"p", t, p, svg::Style::line, false});
  s.series.push_back({"p_{res}", t, p_res, svg::Style::line, true});
  if (std::any_of(p.begin(), p.end(), [](double v) { return v < 0; })) {
    std::vector<double> neg(p_res.size());
    std::transform(p_res.begin(), p_res.end(), neg.begin(), [](double v) { return -v; });
    s.series.push_back({"−p_{res}", t, std::move(neg), svg::Style::line, true});
  }
  s.markers = crossing_markers(crossings);
  return s;
}

svg::Plot spin_ratio(const json& r, const std::vector<double>& t, const std::vector<double>& crossings) {
  std::vector<double> ratio = column(r, "/series/p_over_p_res");
  for (double& v : ratio) v = std::fabs(v);
  const double band = number(r, "/summary/lock_in_band");
  svg::Plot rr = titled("spin ratio |p|/p_{res} against time", "time t (s)", "|p|/p_{res} (-)", false);
  rr.series.push_back({"|p|/p_{res}", t, std::move(ratio), svg::Style::line, false});
  rr.y_clip_max = 3.0;  // above the atmosphere p_res goes to 0 and the ratio to infinity
  rr.reflines.push_back({1.0, "resonance"});
  if (std::isfinite(band) && band > 0) {
    rr.reflines.push_back({1.0 + band, "+" + format(100 * band, 3) + "% band"});
    rr.reflines.push_back({1.0 - band, "−" + format(100 * band, 3) + "% band"});
  }
  rr.markers = crossing_markers(crossings);
  rr.note = "lock-in verdict " + text(r, "/summary/verdict", "unknown") + ": " + text(r, "/summary/verdict_message");
  return rr;
}

}  // namespace

std::string motion_svg(const json& r) {
  const std::vector<double> t = column(r, "/series/time_s");
  const std::vector<double> crossings = column(r, "/summary/resonance_crossings_s");
  std::vector<svg::Plot> plots;
  plots.push_back(locus("α-β locus (body axes)", "sideslip β (deg)", "angle of attack α (deg)", "ξ = β + iα", t,
                        column(r, "/series/beta_deg"), column(r, "/series/alpha_deg"), crossings));
  plots.push_back(locus("inertial attitude locus (non-rolling axes)", "yaw attitude ψ_{nr} (deg)",
                        "pitch attitude θ_{nr} (deg)", "θ_{nr} + iψ_{nr}", t, column(r, "/series/psi_nr_deg"),
                        column(r, "/series/theta_nr_deg"), crossings));
  plots.push_back(total_angle(r, t, crossings));
  plots.push_back(spin(t, column(r, "/series/p_deg_s"), column(r, "/series/p_res_deg_s"), crossings));
  plots.push_back(spin_ratio(r, t, crossings));
  const std::string outcome = text(r, "/status", "unknown") + ", lock-in verdict " + text(r, "/summary/verdict", "unknown");
  return svg::render(plots, heading(r, "motion", outcome), provenance_of(r));
}

}  // namespace rollres::api::plots
