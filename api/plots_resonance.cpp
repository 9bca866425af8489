// Resonance plots: the response curve alpha_T(p) at one time, with p_res, the peak and the
// folds marked; the spin ratio and the steady trim amplitude along the trajectory.
#include <cmath>

#include "api/plots.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {

std::string resonance_svg(const json& r) {
  std::vector<svg::Plot> plots;

  svg::Plot curve;
  curve.x_label = "spin p (deg/s)";
  curve.y_label = "steady alpha_T (deg)";
  curve.include_zero_y = true;
  const json rc = r.value("response_curve", json());
  if (rc.is_object()) {
    const double t = number(rc, "/time_s");
    curve.title = "response curve alpha_T(p) at t = " + format(t, 5) + " s";
    const std::vector<double> p = column(rc, "/points/p_deg_s"), a = column(rc, "/points/alpha_t_deg");
    curve.series.push_back({"alpha_T(p), every branch", p, a, svg::Style::line, false});
    const double p_res = number(rc, "/p_res_deg_s"), omega = number(rc, "/omega_deg_s");
    if (std::isfinite(p_res)) curve.markers.push_back({p_res, "p_res " + format(p_res, 4) + " deg/s"});
    if (std::isfinite(omega) && std::fabs(omega - p_res) > 1e-6 * std::fabs(p_res))
      curve.markers.push_back({omega, "omega " + format(omega, 4) + " deg/s"});
    if (rc.contains("peak") && rc["peak"].is_object()) {
      const double pp = number(rc, "/peak/p_deg_s"), pa = number(rc, "/peak/alpha_t_deg");
      curve.series.push_back({"peak " + format(pa, 3) + " deg at " + format(pp, 4) + " deg/s", {pp}, {pa},
                              svg::Style::points, false});
    }
    std::vector<double> fp, fa;
    if (rc.contains("folds") && rc["folds"].is_array())
      for (const auto& f : rc["folds"]) {
        fp.push_back(number(f, "/p_deg_s"));
        fa.push_back(number(f, "/alpha_t_deg"));
      }
    if (!fp.empty()) curve.series.push_back({"folds (jumps)", fp, fa, svg::Style::points, false});
    curve.note = text(rc, "/continuation_status", "") + (text(rc, "/message").empty() ? "" : ": " + text(rc, "/message"));
  } else {
    curve.title = "response curve alpha_T(p)";
    curve.note = "not requested: set options.response_curve.time_s to trace it";
  }
  plots.push_back(std::move(curve));

  // Along the trajectory, one value per time point.
  std::vector<double> t, ratio, a_ss, a_st;
  if (r.contains("points") && r["points"].is_array())
    for (const auto& pt : r["points"]) {
      t.push_back(number(pt, "/time_s"));
      ratio.push_back(std::fabs(number(pt, "/p_over_p_res")));
      a_ss.push_back(number(pt, "/alpha_ss_deg"));
      a_st.push_back(number(pt, "/alpha_st_deg"));
    }
  svg::Plot rr = titled("quasi-steady spin ratio |p_ss|/p_res against time", "time (s)", "|p_ss|/p_res (-)");
  rr.y_clip_max = 3.0;  // p_res goes to 0 above the atmosphere
  rr.series.push_back({"|p_ss|/p_res", t, ratio, svg::Style::line_points, false});
  rr.reflines.push_back({1.0, "resonance"});
  plots.push_back(std::move(rr));

  svg::Plot trim = titled("steady trim amplitude at the held spin against time", "time (s)", "alpha_T (deg)");
  trim.series.push_back({"steady trim alpha_ss", t, a_ss, svg::Style::line_points, false});
  trim.series.push_back({"static trim alpha_st", t, a_st, svg::Style::line, true});
  trim.note = "status " + text(r, "/status", "unknown") + ": " + text(r, "/message");
  plots.push_back(std::move(trim));

  return svg::render(plots, "resonance: " + text(r, "/status", "unknown") + " (" + text(r, "/model", "?") + " model)");
}

}  // namespace rollres::api::plots
