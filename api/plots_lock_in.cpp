// Plots of the ensembles of motion runs: the dynamic lock-in threshold against the offset
// orientation, beside the steady tolerance.
#include <cmath>

#include "api/plots.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {
namespace {
constexpr double kMillimetresPerMetre = 1000.0;  // offsets are plotted in mm
}

std::string lock_in_threshold_svg(const json& r) {
  svg::Plot p = titled("dynamic lock-in threshold against the c.g.-offset orientation", "orientation from the trim direction (deg)",
                       "c.g. offset (mm)");
  std::vector<double> x, thr, below;
  if (r.contains("orientations") && r["orientations"].is_array())
    for (const auto& o : r["orientations"]) {
      x.push_back(number(o, "/orientation_deg"));
      thr.push_back(number(o, "/threshold_m") * kMillimetresPerMetre);
      below.push_back(number(o, "/below_m") * kMillimetresPerMetre);
    }
  p.series.push_back({"threshold: smallest offset that locks in", x, thr, svg::Style::line_points, false});
  p.series.push_back({"largest offset that passes", x, below, svg::Style::points, false});
  const double tol = number(r, "/steady/tolerance_m");
  if (std::isfinite(tol))
    p.reflines.push_back({tol * kMillimetresPerMetre, "steady tolerance " + format(tol * kMillimetresPerMetre, 4) + " mm (" +
                                                          text(r, "/steady/status", "?") + ")"});
  const double steady_rel = number(r, "/steady/cg_orientation_relative_deg");
  if (std::isfinite(steady_rel)) p.markers.push_back({steady_rel, "steady worst orientation"});
  p.note = text(r, "/message");
  return svg::render({p}, "lock-in threshold: " + text(r, "/status", "unknown"));
}

}  // namespace rollres::api::plots
