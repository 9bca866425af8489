// Envelope plots (docs/physics.md §13). One variable: the criterion's margin along the range
// (or +1 where it holds and -1 where it fails, for a criterion without a graded figure), the
// grid pass and the bisection points apart, each crossing's limit marked. Two variables: the
// grid points by outcome and the traced boundary, as the tolerance contours are drawn.
#include <cctype>
#include <cmath>
#include <utility>

#include "api/plots.hpp"
#include "api/plots_util.hpp"

namespace rollres::api::plots {
namespace {

// The variable with its unit, read from its name's suffix (the API's naming rule: the unit is
// in the field name); a count or a bare number is "(-)".
std::string variable_label(const json& d) {
  const std::string v = text(d, "/variable", "value");
  static const std::pair<const char*, const char*> kUnits[] = {
      {"_deg", "deg"}, {"_deg_s", "deg/s"}, {"_kg_m2", "kg m^2"}, {"_kg", "kg"}, {"_m", "m"},
      {"_s", "s"},     {"_n", "N"},         {"_pa", "Pa"},        {"_per_rad", "1/rad"}};
  const std::string leaf = v.substr(v.rfind('/') + 1);
  const std::string field = std::isdigit(static_cast<unsigned char>(leaf.empty() ? 'x' : leaf[0])) ? v.substr(0, v.rfind('/')) : v;
  for (const auto& [suffix, unit] : kUnits) {
    const std::string s = suffix;
    if (field.size() > s.size() && field.compare(field.size() - s.size(), s.size(), s) == 0) return v + " (" + unit + ")";
  }
  return v + " (-)";
}

svg::Plot one_variable(const json& r) {
  const json& d = r["design"][0];
  bool graded = false;
  for (const auto& p : r["curve"]) graded = graded || p["margin"].is_number();
  svg::Plot p = titled("envelope: " + text(r, "/criterion/name", "criterion") + " against " + variable_label(d),
                       variable_label(d), graded ? "margin (the criterion's units; > 0 holds)" : "+1 holds, -1 fails");
  svg::Series line{"margin", {}, {}, svg::Style::line, false};
  svg::Series grid_pass{"grid: holds", {}, {}, svg::Style::points, false}, grid_fail{"grid: fails", {}, {}, svg::Style::points, false};
  svg::Series bisect{"bisection", {}, {}, svg::Style::points, false}, undecided{"undecided", {}, {}, svg::Style::points, false};
  for (const auto& pt : r["curve"]) {
    const std::string o = text(pt, "/outcome");
    const double x = number(pt, "/value");
    const double y = graded ? number(pt, "/margin") : (o == "pass" ? 1.0 : o == "fail" ? -1.0 : 0.0);
    if (o == "unavailable") {
      undecided.x.push_back(x), undecided.y.push_back(0.0);
      continue;
    }
    line.x.push_back(x), line.y.push_back(y);
    svg::Series& s = number(pt, "/stage") > 0 ? bisect : o == "pass" ? grid_pass : grid_fail;
    s.x.push_back(x), s.y.push_back(y);
  }
  for (svg::Series* s : {&line, &grid_pass, &grid_fail, &bisect, &undecided})
    if (!s->x.empty()) p.series.push_back(std::move(*s));
  for (const auto& c : r["crossings"])
    p.markers.push_back({number(c, "/limit"), text(c, "/kind") + " limit " + format(number(c, "/limit"), 5)});
  p.reflines.push_back({0.0, ""});
  p.note = text(r, "/status") + ": " + text(r, "/message");
  return p;
}

svg::Plot two_variables(const json& r) {
  const json& d = r["design"];
  svg::Plot p = titled("envelope: " + text(r, "/criterion/name", "criterion"), variable_label(d[0]), variable_label(d[1]), false);
  svg::Series pass{"holds", {}, {}, svg::Style::points, false}, fail{"fails", {}, {}, svg::Style::points, false};
  svg::Series undecided{"undecided", {}, {}, svg::Style::points, false};
  const std::vector<double> a = column(r, "/grid/a"), b = column(r, "/grid/b");
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) {
      const std::string o = r["grid"]["outcome"][i][j];
      svg::Series& s = o == "pass" ? pass : o == "fail" ? fail : undecided;
      s.x.push_back(a[i]), s.y.push_back(b[j]);
    }
  for (svg::Series* s : {&pass, &fail, &undecided})
    if (!s->x.empty()) p.series.push_back(std::move(*s));
  int k = 0;
  for (const auto& line : r["boundary"]) {
    svg::Series s{r["boundary"].size() == 1 ? "boundary" : "boundary " + std::to_string(++k), {}, {}, svg::Style::line, false};
    for (const auto& v : line) s.x.push_back(v[0].get<double>()), s.y.push_back(v[1].get<double>());
    p.series.push_back(std::move(s));
  }
  p.note = text(r, "/status") + ": " + text(r, "/message");
  return p;
}

}  // namespace

std::string envelope_svg(const json& r) {
  const bool two = number(r, "/dimensions") == 2;
  return svg::render({two ? two_variables(r) : one_variable(r)}, "design envelope");
}

}  // namespace rollres::api::plots
