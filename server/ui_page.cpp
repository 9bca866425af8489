// The web page at /ui: one self-contained HTML document (inline CSS and JS, no external
// assets, works offline), assembled once from the parts embedded at build time
// (cmake/embed_ui.cmake): ui/index.html, ui/form.js, ui/charts.js, ui/app.js, uPlot from npm
// with its licence, and the case's form description read from openapi.yaml. It talks to the
// same HTTP API as any other client:
//   GET /v1/examples, GET /v1/examples/{name}   pick a bundled example (or paste a case)
//   POST /v1/<analysis> [Prefer: respond-async]  run it; poll /v1/jobs/{id} for progress
//   Accept: image/svg+xml, image/png, application/pdf, text/csv   the figures and downloads
// Auto-run for tests and links: /ui#example=NAME&analysis=NAME&run=1 (example=none: empty).
#include "server/ui_page.hpp"

#include <string>

#include <nlohmann/json.hpp>

#include "api/dispatch.hpp"

namespace rollres::server {

std::string_view ui_asset_page();
std::string_view ui_asset_form_js();
std::string_view ui_asset_charts_js();
std::string_view ui_asset_app_js();
std::string_view ui_asset_uplot_js();
std::string_view ui_asset_uplot_css();
std::string_view ui_asset_uplot_licence();
std::string_view ui_asset_form_schema();

namespace {

// "</" cannot close the script element from inside a script's text.
std::string script_safe(std::string_view text) {
  std::string out(text);
  for (std::size_t p = 0; (p = out.find("</", p)) != std::string::npos; p += 3) out.replace(p, 2, "<\\/");
  return out;
}

void put(std::string& page, const std::string& marker, const std::string& text) {
  const std::size_t at = page.find(marker);
  if (at != std::string::npos) page.replace(at, marker.size(), text);
}

std::string escape_html(std::string_view text) {
  std::string out;
  for (char c : text) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

std::string build_page() {
  nlohmann::json list = nlohmann::json::array();
  for (const api::AnalysisInfo& a : api::analyses())
    list.push_back({{"name", a.name}, {"path", a.path}, {"summary", a.summary}, {"always_job", a.always_job}});
  std::string page(ui_asset_page());
  put(page, "/*ROLLRES_UPLOT_CSS*/", std::string(ui_asset_uplot_css()));
  put(page, "/*ROLLRES_UPLOT_LICENCE*/", escape_html(ui_asset_uplot_licence()));
  put(page, "/*ROLLRES_UPLOT_JS*/", script_safe(ui_asset_uplot_js()));
  put(page, "/*ROLLRES_ANALYSES*/", script_safe(list.dump()));
  put(page, "/*ROLLRES_FORM_SCHEMA*/", script_safe(ui_asset_form_schema()));
  put(page, "/*ROLLRES_APP_JS*/",
      script_safe(std::string(ui_asset_form_js()) + "\n" + std::string(ui_asset_charts_js()) + "\n" +
                  std::string(ui_asset_app_js())));
  return page;
}

}  // namespace

std::string_view ui_html() {
  static const auto* page = new std::string(build_page());  // never destroyed, as route_table()
  return *page;
}

}  // namespace rollres::server
