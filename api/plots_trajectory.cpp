// Trajectory plots: altitude and downrange, Mach number, dynamic pressure and thrust against
// time, with the flight events (ignitions, burnouts, separations, rail exit, apogee) marked;
// events at one instant share one marker.
#include <cmath>

#include "api/plots.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {
namespace {

constexpr double kKilometresPerMetre = 1e-3;
constexpr double kKilopascalsPerPascal = 1e-3;
constexpr double kKilonewtonsPerNewton = 1e-3;

std::vector<svg::Marker> event_markers(const json& r) {
  std::vector<svg::Marker> out;
  if (!r.contains("events") || !r["events"].is_array()) return out;
  for (const auto& e : r["events"]) {
    const double t = number(e, "/time_s");
    if (!std::isfinite(t)) continue;
    const std::string kind = text(e, "/kind", "event");
    if (!out.empty() && std::fabs(out.back().x - t) < 1e-6) {
      out.back().label.insert(out.back().label.rfind(" at "), ", " + kind);
      continue;
    }
    out.push_back({t, kind + " at " + format(t, 4) + " s"});
  }
  return out;
}

std::vector<double> scaled(std::vector<double> v, double factor) {
  for (double& x : v) x *= factor;
  return v;
}

svg::Plot over_time(std::string title, std::string y_label, const std::vector<double>& t, std::string name,
                    std::vector<double> y, const std::vector<svg::Marker>& events) {
  svg::Plot p = titled(std::move(title), "time t (s)", std::move(y_label));
  p.series.push_back({std::move(name), t, std::move(y), svg::Style::line, false});
  p.markers = events;
  p.no_data_reason = "the trajectory has no time points";
  return p;
}

}  // namespace

std::string trajectory_svg(const json& r) {
  const std::vector<double> t = column(r, "/series/time_s");
  const std::vector<svg::Marker> events = event_markers(r);
  std::vector<svg::Plot> plots;
  svg::Plot alt = over_time("altitude and downrange against time", "distance (km)", t, "altitude h",
                            scaled(column(r, "/series/altitude_m"), kKilometresPerMetre), events);
  alt.series.push_back({"downrange", t, scaled(column(r, "/series/downrange_m"), kKilometresPerMetre), svg::Style::line, true});
  const double apogee = number(r, "/summary/apogee_altitude_m");
  alt.note = "status " + text(r, "/status", "unknown") + ": " + text(r, "/message") +
             (std::isfinite(apogee) ? ". Apogee " + format(apogee * kKilometresPerMetre, 4) + " km at " +
                                          format(number(r, "/summary/apogee_time_s"), 4) + " s."
                                    : "");
  plots.push_back(std::move(alt));
  plots.push_back(over_time("Mach number against time", "Mach number M (-)", t, "M", column(r, "/series/mach"), events));
  svg::Plot q = over_time("dynamic pressure q̄ against time", "q̄ (kPa)", t, "q̄",
                          scaled(column(r, "/series/qbar_pa"), kKilopascalsPerPascal), events);
  const double q_max = number(r, "/summary/max_qbar_pa");
  if (std::isfinite(q_max))
    q.note = "max q̄ " + format(q_max * kKilopascalsPerPascal, 4) + " kPa at " + format(number(r, "/summary/max_qbar_time_s"), 4) + " s";
  plots.push_back(std::move(q));
  plots.push_back(over_time("thrust and drag against time", "force (kN)", t, "thrust",
                            scaled(column(r, "/series/thrust_n"), kKilonewtonsPerNewton), events));
  plots.back().series.push_back(
      {"drag", t, scaled(column(r, "/series/drag_n"), kKilonewtonsPerNewton), svg::Style::line, true});
  return svg::render(plots, heading(r, "trajectory", text(r, "/status", "unknown")), provenance_of(r));
}

}  // namespace rollres::api::plots
