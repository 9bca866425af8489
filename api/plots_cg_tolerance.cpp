// c.g.-tolerance plots (the seed's RPM c.g. option output): the required offset dcg_req(t)
// for each asymmetry orientation Gamma, with the tolerance, the nominal resonance crossing
// and the analysis window marked; the quasi-steady spin ratio against time.
#include <cmath>

#include "api/plots.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {
namespace {
constexpr double kMillimetresPerMetre = 1000.0;  // offsets are plotted in mm for readability
}

std::string cg_tolerance_svg(const json& r) {
  const std::vector<double> t = column(r, "/history/time_s");
  const std::string status = text(r, "/status", "unknown");

  svg::Plot fam = titled("required c.g. offset dcg_req(t), one curve per orientation Gamma", "time (s)", "dcg_req (mm)");
  if (r.contains("/history/family"_json_pointer) && r["history"]["family"].is_array())
    for (const auto& f : r["history"]["family"]) {
      std::vector<double> d = column(f, "/dcg_req_m");
      for (double& v : d) v *= kMillimetresPerMetre;
      fam.series.push_back({"Gamma = " + format(number(f, "/gamma_deg"), 4) + " deg", t, std::move(d),
                            svg::Style::line, false});
    }
  const double tol = number(r, "/tolerance/dcg_m"), tol_t = number(r, "/tolerance/time_s");
  if (std::isfinite(tol))
    fam.reflines.push_back({tol * kMillimetresPerMetre, "tolerance " + format(tol * kMillimetresPerMetre, 4) + " mm at t = " +
                                                            format(tol_t, 4) + " s (" + text(r, "/criterion/used", "?") + ")"});
  const double cross = number(r, "/crossing/time_s");
  if (std::isfinite(cross)) fam.markers.push_back({cross, "nominal crossing " + format(cross, 4) + " s"});
  const double w0 = number(r, "/window/start_s"), w1 = number(r, "/window/end_s");
  if (std::isfinite(w0) && !(std::isfinite(cross) && std::fabs(w0 - cross) < 1e-9)) fam.markers.push_back({w0, "window start"});
  if (std::isfinite(w1)) fam.markers.push_back({w1, "window end"});
  fam.note = "status " + status + ": " + text(r, "/message");

  svg::Plot rr = titled("quasi-steady spin ratio |p_ss|/p_res against time", "time (s)", "|p_ss|/p_res (-)");
  rr.y_clip_max = 3.0;
  std::vector<double> ratio = column(r, "/history/p_over_p_res");
  for (double& v : ratio) v = std::fabs(v);
  rr.series.push_back({"|p_ss|/p_res", t, std::move(ratio), svg::Style::line, false});
  rr.reflines.push_back({1.0, "resonance"});
  if (std::isfinite(cross)) rr.markers.push_back({cross, "nominal crossing"});

  return svg::render({fam, rr}, "c.g. tolerance: " + status);
}

}  // namespace rollres::api::plots
