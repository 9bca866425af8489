// Fin stiffness plots: the aeroelastic effectiveness of the fin's lift and of its roll
// damping, the tip twist, and the divergence and flutter margins, each against time along
// the trajectory; a margin of 0 is the limit.
#include <cmath>

#include "api/plots.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {
namespace {
constexpr double kMarginClip = 10.0;  // margins far above the limit say nothing more
}  // namespace

std::string fins_svg(const json& r) {
  const std::vector<double> t = column(r, "/series/time_s");
  const double t_div = number(r, "/summary/min_divergence_margin_time_s");
  const double t_flut = number(r, "/summary/min_flutter_margin_time_s");

  svg::Plot eff = titled("fin effectiveness (elastic / rigid) against time", "time t (s)", "effectiveness (-)");
  eff.series.push_back({"lift at uniform incidence", t, column(r, "/series/effectiveness"), svg::Style::line, false});
  eff.series.push_back({"roll damping", t, column(r, "/series/roll_damping_effectiveness"), svg::Style::line, true});
  eff.reflines.push_back({1.0, "rigid"});

  svg::Plot twist = titled("fin tip twist against time", "time t (s)", "tip twist θ_{tip} (deg)");
  twist.series.push_back({"per the request's incidence", t, column(r, "/series/tip_twist_deg"), svg::Style::line, false});
  twist.series.push_back({"at the fin cant", t, column(r, "/series/tip_twist_at_cant_deg"), svg::Style::line, true});

  svg::Plot margins =
      titled("divergence and flutter margins (limit / flight value - 1) against time", "time t (s)", "margin (-)");
  margins.y_clip_max = kMarginClip;
  margins.series.push_back({"divergence (q̄)", t, column(r, "/series/divergence_margin"), svg::Style::line, false});
  margins.series.push_back({"flutter (TN 4197 velocity)", t, column(r, "/series/flutter_margin"), svg::Style::line, true});
  margins.reflines.push_back({0.0, "limit"});
  if (std::isfinite(number(r, "/summary/min_divergence_margin"))) margins.markers.push_back({t_div, "least divergence margin"});
  if (std::isfinite(number(r, "/summary/min_flutter_margin"))) margins.markers.push_back({t_flut, "least flutter margin"});
  margins.note = "status " + text(r, "/status", "unknown") + ": " + text(r, "/message");

  return svg::render({eff, twist, margins}, heading(r, "fin stiffness", text(r, "/status", "unknown")), provenance_of(r));
}

}  // namespace rollres::api::plots
