// Aerodynamic-estimate plots: the normal-force slope C_Nα and the centre of pressure x_cp
// (total and per component), and the roll forcing C_lδ and damping C_lp, against Mach; the
// edges of the transonic blend (where neither theory holds) marked.
#include <cmath>

#include "api/plots.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {
namespace {

void add_components(svg::Plot& p, const json& r, const char* member) {
  if (!r.contains("estimates") || !r["estimates"].is_array() || r["estimates"].empty()) return;
  const json& first = r["estimates"][0];
  if (!first.contains("components") || !first["components"].is_array()) return;
  const std::vector<double> mach = column(r, "/aero/mach");
  for (std::size_t c = 0; c < first["components"].size(); ++c) {
    svg::Series s{text(first["components"][c], "/name", "component"), mach, {}, svg::Style::line, true};
    for (const auto& e : r["estimates"]) {
      const json& comps = e.value("components", json::array());
      s.y.push_back(c < comps.size() ? number(comps[c], (std::string("/") + member).c_str())
                                     : std::numeric_limits<double>::quiet_NaN());
    }
    p.series.push_back(std::move(s));
  }
}

std::vector<svg::Marker> blend_edges(const json& r) {
  std::vector<svg::Marker> out;
  const double lo = number(r, "/validity/subsonic_max_mach"), hi = number(r, "/validity/supersonic_min_mach");
  const std::vector<double> mach = column(r, "/aero/mach");
  if (mach.empty() || !std::isfinite(lo) || !std::isfinite(hi) || mach.back() <= lo) return out;
  out.push_back({lo, "subsonic theory to M = " + format(lo, 3)});
  if (mach.back() >= hi) out.push_back({hi, "supersonic theory from M = " + format(hi, 3)});
  return out;
}

}  // namespace

std::string aero_estimate_svg(const json& r) {
  const std::vector<double> mach = column(r, "/aero/mach");
  const std::vector<svg::Marker> edges = blend_edges(r);

  svg::Plot cn = titled("normal-force slope C_{Nα} against Mach", "Mach number M (-)", "C_{Nα} (1/rad)");
  cn.series.push_back({"total", mach, column(r, "/aero/c_n_alpha_per_rad"), svg::Style::line_points, false});
  add_components(cn, r, "c_n_alpha_per_rad");
  cn.markers = edges;

  svg::Plot cp = titled("centre of pressure x_{cp} against Mach", "Mach number M (-)", "x_{cp} from the nose (m)", false);
  cp.series.push_back({"total", mach, column(r, "/aero/x_cp_m"), svg::Style::line_points, false});
  add_components(cp, r, "x_cp_m");
  cp.markers = edges;

  svg::Plot roll = titled("roll forcing C_{lδ} and roll damping C_{lp} against Mach", "Mach number M (-)", "coefficient (1/rad)");
  roll.series.push_back({"C_{lδ}", mach, column(r, "/aero/c_l_delta_per_rad"), svg::Style::line_points, false});
  roll.series.push_back({"C_{lp}", mach, column(r, "/aero/c_lp"), svg::Style::line_points, false, svg::Shape::square});
  roll.markers = edges;
  roll.note = "status " + text(r, "/status", "unknown") + ": " + text(r, "/message");

  return svg::render({cn, cp, roll}, heading(r, "aero estimate", text(r, "/status", "unknown")), provenance_of(r));
}

}  // namespace rollres::api::plots
