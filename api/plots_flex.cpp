// FLEXCOR plots: the lowest pitch bending mode shapes along the body (each scaled to a
// largest deflection of 1), the steady aeroelastic deflection at the resonant state, the
// axial load along the body when there is thrust or drag, and the RPM-FLEXCOR passes'
// tolerance when the request iterated.
#include <algorithm>
#include <cmath>

#include "api/errors.hpp"
#include "api/plots.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {
namespace {
constexpr double kMillimetresPerMetre = 1000.0;  // deflections are plotted in mm
constexpr double kKilonewtonsPerNewton = 1e-3;    // the axial load is plotted in kN
constexpr std::size_t kModesShown = 3;
}  // namespace

std::string flex_svg(const json& r) {
  const std::vector<double> station = column(r, "/modes/station_m");
  std::vector<svg::Plot> plots;

  svg::Plot modes = titled("pitch bending mode shapes, each scaled to a largest deflection of 1",
                           "station x from the nose (m)", "deflection (-)");
  if (r.contains("/modes/pitch"_json_pointer) && r["modes"]["pitch"].is_array())
    for (const auto& m : r["modes"]["pitch"]) {
      if (modes.series.size() == kModesShown) break;
      std::vector<double> u = column(m, "/deflection");
      if (u.size() != station.size() || u.empty()) continue;
      double peak = 0.0;
      for (double v : u) peak = std::max(peak, std::fabs(v));
      if (!(peak > 0)) continue;
      for (double& v : u) v /= peak;
      modes.series.push_back({"mode " + std::to_string(modes.series.size() + 1) + ": " +
                                  format(number(m, "/frequency_hz"), 4) + " Hz",
                              station, std::move(u), svg::Style::line, false});
    }
  if (!modes.series.empty()) plots.push_back(std::move(modes));

  svg::Plot def = titled("steady aeroelastic deflection at the resonant state", "station x from the nose (m)", "deflection (mm)");
  const std::vector<double> at = column(r, "/correction/deflection/station_m");
  for (const auto& [pointer, name] : {std::pair<const char*, const char*>{"/correction/deflection/w_m", "w (pitch plane)"},
                                      {"/correction/deflection/v_m", "v (yaw plane)"}}) {
    std::vector<double> d = column(r, pointer);
    if (d.size() != at.size() || d.empty()) continue;
    for (double& v : d) v *= kMillimetresPerMetre;
    def.series.push_back({name, at, std::move(d), svg::Style::line, false});
  }
  def.note = "correction " + text(r, "/correction/status", "?") + ": " + text(r, "/correction/message");
  if (!def.series.empty()) plots.push_back(std::move(def));

  const std::vector<double> ax = column(r, "/correction/axial_load/x_m");
  std::vector<double> compression = column(r, "/correction/axial_load/compression_n");
  if (!ax.empty() && compression.size() == ax.size() &&
      std::any_of(compression.begin(), compression.end(), [](double v) { return v != 0.0; })) {
    svg::Plot axial = titled("axial load at the resonant state (thrust against inertia and drag)",
                             "station x from the nose (m)", "compression (kN)");
    for (double& v : compression) v *= kKilonewtonsPerNewton;
    axial.series.push_back({"compression", ax, std::move(compression), svg::Style::line, false});
    plots.push_back(std::move(axial));
  }

  if (r.contains("/iteration/passes"_json_pointer) && r["iteration"]["passes"].is_array()) {
    svg::Plot it = titled("RPM-FLEXCOR passes: the tolerance after each (pass 0 is rigid)", "pass (-)",
                          "tolerance (" + text(r, "/iteration/tolerance_units", "-") + ")", false);
    std::vector<double> pass, tol;
    for (const auto& p : r["iteration"]["passes"]) {
      pass.push_back(number(p, "/pass"));
      tol.push_back(number(p, "/tolerance"));
    }
    it.series.push_back({text(r, "/iteration/tolerance", "tolerance"), std::move(pass), std::move(tol),
                         svg::Style::line_points, false});
    it.note = "iteration " + text(r, "/iteration/status", "?") + ": " + text(r, "/iteration/message");
    plots.push_back(std::move(it));
  }
  if (plots.empty()) throw ApiError(ErrorCode::not_acceptable, "no mode shapes or deflection to plot: " + text(r, "/message"));
  return svg::render(plots, heading(r, "FLEXCOR", text(r, "/status", "unknown")), provenance_of(r));
}

}  // namespace rollres::api::plots
