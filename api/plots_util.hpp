// Small helpers shared by the api/plots_<analysis>.cpp files. Internal to api/.
#pragma once

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/render_svg.hpp"

namespace rollres::api::plots {

// A numeric array member (by JSON pointer); nulls become NaN (a gap in the line). Empty
// when absent.
inline std::vector<double> column(const nlohmann::json& r, const char* pointer) {
  std::vector<double> out;
  const nlohmann::json::json_pointer p(pointer);
  if (!r.contains(p) || !r.at(p).is_array()) return out;
  for (const auto& v : r.at(p)) out.push_back(v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN());
  return out;
}

inline std::string text(const nlohmann::json& r, const char* pointer, std::string fallback = {}) {
  const nlohmann::json::json_pointer p(pointer);
  return r.contains(p) && r.at(p).is_string() ? r.at(p).get<std::string>() : fallback;
}

inline double number(const nlohmann::json& r, const char* pointer) {
  const nlohmann::json::json_pointer p(pointer);
  return r.contains(p) && r.at(p).is_number() ? r.at(p).get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// A plot with its title and axis labels (the units in the labels); the y range holds 0
// unless include_zero_y is false.
inline svg::Plot titled(std::string title, std::string x_label, std::string y_label, bool include_zero_y = true) {
  svg::Plot p;
  p.title = std::move(title);
  p.x_label = std::move(x_label);
  p.y_label = std::move(y_label);
  p.include_zero_y = include_zero_y;
  return p;
}

// The case, the analysis and the provenance of a combined result, for every plot's caption
// and the document's footer.
inline svg::Provenance provenance_of(const nlohmann::json& r) {
  return {text(r, "/provenance/case_name"), text(r, "/provenance/analysis"), text(r, "/provenance/service_version"),
          text(r, "/provenance/request_sha256")};
}

// The document heading: the analysis and the case, then what the result says.
inline std::string heading(const nlohmann::json& r, const std::string& analysis, const std::string& outcome) {
  const std::string name = text(r, "/provenance/case_name");
  return analysis + (name.empty() ? "" : " of " + name) + (outcome.empty() ? "" : ": " + outcome);
}

inline std::string format(double v, int digits = 4) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace rollres::api::plots
