// Tolerance-contour plots (docs/physics.md §5): the allowable c.g. offset against the
// asymmetry magnitude (C_m0, or the thrust misalignment ε), one curve per model variant;
// the intercepts at Δcg = 0 marked; the optional motion verification runs drawn as points,
// one series per side of the tolerance and verdict, each verdict its own symbol.
#include <cmath>
#include <map>

#include "api/plots.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;  // offsets are plotted in mm for readability

svg::Shape verdict_shape(const std::string& verdict) {
  if (verdict == "passes_through") return svg::Shape::open_circle;
  if (verdict == "locked_in") return svg::Shape::cross;
  if (verdict == "limit_exceeded") return svg::Shape::triangle;
  return svg::Shape::square;  // no_resonance, unknown
}

// The verification runs of one contour point, added to the series of their side and verdict.
void add_verification(const json& pt, std::map<std::string, svg::Series>& by_group) {
  if (!pt.contains("verification") || !pt["verification"].is_array()) return;
  for (const auto& v : pt["verification"]) {
    const std::string verdict = text(v, "/verdict", "unknown");
    const double factor = number(v, "/factor");
    const std::string side = factor < 1 ? "inside" : factor > 1 ? "outside" : "at";
    const std::string key = side + " " + verdict;
    svg::Series& s = by_group[key];
    if (s.name.empty()) {
      s.name = "motion run " + side + " the tolerance (" + format(factor, 3) + "×): " + verdict;
      s.style = svg::Style::points;
      s.shape = verdict_shape(verdict);
    }
    s.x.push_back(number(pt, "/magnitude"));
    s.y.push_back(number(v, "/dcg_m") * kMillimetresPerMetre);
  }
}

std::string intercept_changes(const json& r) {
  std::string changes;
  if (r.contains("intercept_changes") && r["intercept_changes"].is_array())
    for (const auto& c : r["intercept_changes"]) {
      const double pc = number(c, "/intercept_change_percent");
      changes += (changes.empty() ? "" : "; ") + text(c, "/variant") + " vs " + text(c, "/reference") + ": " +
                 (std::isfinite(pc) ? format(pc, 3) + "%" : std::string("n/a"));
    }
  return changes.empty() ? "" : " Intercept change " + changes + ".";
}

}  // namespace

std::string contours_svg(const json& r) {
  const std::string parameter = text(r, "/parameter", "c_m0");
  svg::Plot p = titled("tolerance contours: allowable c.g. offset against asymmetry magnitude",
                       parameter == "c_m0" ? "trim moment coefficient C_{m0} (-)" : "thrust misalignment ε (deg)",
                       "allowable Δcg (mm)");
  std::map<std::string, svg::Series> verification;
  if (r.contains("contours") && r["contours"].is_object())
    for (const auto& [variant, points] : r["contours"].items()) {
      svg::Series s{variant, {}, {}, svg::Style::line_points, false};
      svg::Series dynamic{variant + " dynamic threshold", {}, {}, svg::Style::line_points, false};
      for (const auto& pt : points) {
        s.x.push_back(number(pt, "/magnitude"));
        s.y.push_back(number(pt, "/dcg_allow_m") * kMillimetresPerMetre);
        add_verification(pt, verification);
        if (pt.contains("threshold")) {
          dynamic.x.push_back(number(pt, "/magnitude"));
          dynamic.y.push_back(number(pt, "/threshold/threshold_m") * kMillimetresPerMetre);
        }
      }
      p.series.push_back(std::move(s));
      if (!dynamic.x.empty()) p.series.push_back(std::move(dynamic));
      const double x = number(r, ("/intercepts/" + variant).c_str());
      if (std::isfinite(x)) p.markers.push_back({x, variant + " intercept " + format(x, 4)});
    }
  for (auto& [group, s] : verification) p.series.push_back(std::move(s));
  p.note = text(r, "/status", "unknown") + ": " + text(r, "/message") + intercept_changes(r);
  p.no_data_reason = "no magnitude of the sweep has an allowable offset (" + text(r, "/status", "?") + ")";
  return svg::render({p}, heading(r, "contours", parameter == "c_m0" ? "over C_{m0}" : "over ε"), provenance_of(r));
}

}  // namespace rollres::api::plots
