// Resonance plots: the spin ratio and the steady trim amplitude along the trajectory; the
// response curve α_T(p) at one time, with p_res, the peak and the folds marked, when the
// request asked for one (last, and saying how to ask for it when it did not).
#include <cmath>

#include "api/plots.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {
namespace {

svg::Plot response_curve(const json& r) {
  svg::Plot curve = titled("response curve α_{T}(p)", "spin p (deg/s)", "steady α_{T} (deg)");
  const json rc = r.value("response_curve", json());
  if (!rc.is_object()) {
    curve.no_data_reason = "not requested; set options.response_curve.time_s to trace it";
    return curve;
  }
  curve.title = "response curve α_{T}(p) at t = " + format(number(rc, "/time_s"), 5) + " s";
  curve.series.push_back({"α_{T}(p), every branch", column(rc, "/points/p_deg_s"), column(rc, "/points/alpha_t_deg"),
                          svg::Style::line, false});
  const double p_res = number(rc, "/p_res_deg_s"), omega = number(rc, "/omega_deg_s");
  if (std::isfinite(p_res)) curve.markers.push_back({p_res, "p_{res} " + format(p_res, 4) + " deg/s"});
  if (std::isfinite(omega) && std::fabs(omega - p_res) > 1e-6 * std::fabs(p_res))
    curve.markers.push_back({omega, "ω " + format(omega, 4) + " deg/s"});
  if (rc.contains("peak") && rc["peak"].is_object()) {
    const double pp = number(rc, "/peak/p_deg_s"), pa = number(rc, "/peak/alpha_t_deg");
    curve.series.push_back({"peak " + format(pa, 3) + "° at " + format(pp, 4) + " deg/s", {pp}, {pa}, svg::Style::points,
                            false, svg::Shape::triangle});
  }
  svg::Series folds{"folds (jumps)", {}, {}, svg::Style::points, false, svg::Shape::open_circle};
  if (rc.contains("folds") && rc["folds"].is_array())
    for (const auto& f : rc["folds"]) {
      folds.x.push_back(number(f, "/p_deg_s"));
      folds.y.push_back(number(f, "/alpha_t_deg"));
    }
  if (!folds.x.empty()) curve.series.push_back(std::move(folds));
  curve.note = text(rc, "/continuation_status", "") + (text(rc, "/message").empty() ? "" : ": " + text(rc, "/message"));
  curve.no_data_reason = "the continuation gave no finite point (" + text(rc, "/continuation_status", "?") + ")";
  return curve;
}

}  // namespace

std::string resonance_svg(const json& r) {
  // Along the trajectory, one value per time point.
  std::vector<double> t, ratio, a_ss, a_st;
  if (r.contains("points") && r["points"].is_array())
    for (const auto& pt : r["points"]) {
      t.push_back(number(pt, "/time_s"));
      ratio.push_back(std::fabs(number(pt, "/p_over_p_res")));
      a_ss.push_back(number(pt, "/alpha_ss_deg"));
      a_st.push_back(number(pt, "/alpha_st_deg"));
    }
  svg::Plot rr = titled("quasi-steady spin ratio |p_{ss}|/p_{res} against time", "time t (s)", "|p_{ss}|/p_{res} (-)");
  rr.y_clip_max = 3.0;  // p_res goes to 0 above the atmosphere
  rr.series.push_back({"|p_{ss}|/p_{res}", t, ratio, svg::Style::line_points, false});
  rr.reflines.push_back({1.0, "resonance"});
  rr.no_data_reason = "no time point of the trajectory had a steady state (" + text(r, "/status", "?") + ")";

  svg::Plot trim = titled("steady trim amplitude at the held spin against time", "time t (s)", "α_{T} (deg)");
  trim.series.push_back({"steady trim α_{ss}", t, a_ss, svg::Style::line_points, false});
  trim.series.push_back({"static trim α_{st}", t, a_st, svg::Style::line, true});
  trim.note = "status " + text(r, "/status", "unknown") + ": " + text(r, "/message");
  trim.no_data_reason = rr.no_data_reason;

  const std::string outcome = text(r, "/status", "unknown") + " (" + text(r, "/model", "?") + " model)";
  return svg::render({rr, trim, response_curve(r)}, heading(r, "resonance", outcome), provenance_of(r));
}

}  // namespace rollres::api::plots
