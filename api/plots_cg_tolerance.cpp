// c.g.-tolerance plots (the seed's RPM c.g. option output): the required offset Δcg_req(t)
// for each asymmetry orientation Γ, with the tolerance, the nominal resonance crossing and
// the analysis window marked; the quasi-steady spin ratio against time.
#include <cmath>

#include "api/plots.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;  // offsets are plotted in mm for readability
const svg::Shape kShapes[] = {svg::Shape::circle, svg::Shape::square, svg::Shape::triangle, svg::Shape::open_circle,
                              svg::Shape::cross};

svg::Plot family(const json& r, const std::vector<double>& t) {
  svg::Plot fam = titled("required c.g. offset Δcg_{req}(t), one curve per orientation Γ", "time t (s)",
                         "Δcg_{req} (mm)");
  std::size_t finite = 0;
  if (r.contains("/history/family"_json_pointer) && r["history"]["family"].is_array())
    for (const auto& f : r["history"]["family"]) {
      std::vector<double> d = column(f, "/dcg_req_m");
      for (double& v : d) finite += std::isfinite(v), v *= kMillimetresPerMetre;
      svg::Series s{"Γ = " + format(number(f, "/gamma_deg"), 4) + "°", t, std::move(d), svg::Style::line, false};
      s.shape = kShapes[fam.series.size() % (sizeof kShapes / sizeof kShapes[0])];
      fam.series.push_back(std::move(s));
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
  const std::size_t points = fam.series.empty() ? 0 : t.size() * fam.series.size();
  fam.note = "status " + text(r, "/status", "unknown") + ": " + text(r, "/message") + ". Δcg_{req} is finite at " +
             std::to_string(finite) + " of " + std::to_string(points) +
             " (time, Γ) points: where a steady resonant spin can be held.";
  fam.no_data_reason = "no time point in the window can hold a steady resonant spin for any Γ";
  return fam;
}

}  // namespace

std::string cg_tolerance_svg(const json& r) {
  const std::vector<double> t = column(r, "/history/time_s");
  svg::Plot rr = titled("quasi-steady spin ratio |p_{ss}|/p_{res} against time", "time t (s)", "|p_{ss}|/p_{res} (-)");
  rr.y_clip_max = 3.0;
  std::vector<double> ratio = column(r, "/history/p_over_p_res");
  for (double& v : ratio) v = std::fabs(v);
  rr.series.push_back({"|p_{ss}|/p_{res}", t, std::move(ratio), svg::Style::line, false});
  rr.reflines.push_back({1.0, "resonance"});
  const double cross = number(r, "/crossing/time_s");
  if (std::isfinite(cross)) rr.markers.push_back({cross, "nominal crossing"});
  return svg::render({family(r, t), rr}, heading(r, "c.g. tolerance", text(r, "/status", "unknown")), provenance_of(r));
}

}  // namespace rollres::api::plots
