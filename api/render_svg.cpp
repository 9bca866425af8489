// The page of plots: axes and ticks, the frame with its data, then the labels (placed by
// render_svg_labels.cpp so that none overlaps a line or another label), the caption naming
// the case, the analysis and the provenance, and the document's footer.
#include "api/render_svg.hpp"

#include <algorithm>

#include "api/render_svg_internal.hpp"

namespace rollres::api::svg {
namespace {

using namespace detail;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

// A degenerate range (one value, or none) widened so that it can be drawn.
void widen(Range& r) {
  if (r.empty()) {
    r.lo = 0.0;
    r.hi = 1.0;
  } else if (r.hi - r.lo <= 1e-12 * std::max(1.0, std::fabs(r.hi))) {
    const double d = r.lo == 0.0 ? 1.0 : 0.1 * std::fabs(r.lo);
    r.lo -= d;
    r.hi += d;
  }
}

Axis make_axis(Range r, double p0, double p1, bool snap_to_ticks, int target) {
  Axis a;
  a.p0 = p0;
  a.p1 = p1;
  std::vector<double> t = nice_ticks(r.lo, r.hi, target);
  a.step = t.size() > 1 ? t[1] - t[0] : 1.0;
  if (snap_to_ticks) {
    a.lo = t.front();
    a.hi = t.back();
    a.ticks = t;
  } else {
    a.lo = r.lo;
    a.hi = r.hi;
    const double eps = 1e-9 * a.step;
    for (double v : t)
      if (v >= r.lo - eps && v <= r.hi + eps) a.ticks.push_back(v);
  }
  return a;
}

bool has_finite_point(const Series& s) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) return true;
  return false;
}

// The axes of a plot: the data, markers and reference lines in range; one scale on both for loci.
std::pair<Axis, Axis> axes_for(const Plot& plot, bool no_data) {
  Range rx, ry;
  for (const Series& s : plot.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) rx.add(s.x[i]), ry.add(s.y[i]);
  if (!no_data) {
    for (const Marker& m : plot.markers) rx.add(m.x);
    for (const RefLine& l : plot.reflines) ry.add(l.y);
  }
  if (plot.include_zero_y) ry.add(0.0);
  if (std::isfinite(plot.y_clip_max) && !ry.empty() && ry.hi > plot.y_clip_max) ry.hi = std::max(plot.y_clip_max, ry.lo);
  widen(rx);
  widen(ry);
  if (!plot.equal_aspect) return {make_axis(rx, kLeft, kFrameRight, true, 8), make_axis(ry, kBottom, kTop, true, 5)};
  // Pad by 5%, then grow the narrower range so that both axes have one scale.
  const double pw = kFrameRight - kLeft, ph = kBottom - kTop;
  const double cx = 0.5 * (rx.lo + rx.hi), cy = 0.5 * (ry.lo + ry.hi);
  double hx = 0.55 * (rx.hi - rx.lo), hy = 0.55 * (ry.hi - ry.lo);
  if (hx / pw > hy / ph) hy = hx * ph / pw; else hx = hy * pw / ph;
  return {make_axis({cx - hx, cx + hx}, kLeft, kFrameRight, false, 8), make_axis({cy - hy, cy + hy}, kBottom, kTop, false, 5)};
}

void tick(std::ostringstream& o, bool x_axis, double v, double p, double step, bool grid) {
  if (grid)
    o << "<line class=\"grid\" x1=\"" << num(x_axis ? p : kLeft) << "\" y1=\"" << num(x_axis ? kTop : p) << "\" x2=\""
      << num(x_axis ? p : kFrameRight) << "\" y2=\"" << num(x_axis ? kBottom : p) << "\" stroke=\"#e4e4e4\"/>";
  o << "<line class=\"tick\" x1=\"" << num(x_axis ? p : kLeft - 5) << "\" y1=\"" << num(x_axis ? kBottom : p) << "\" x2=\""
    << num(x_axis ? p : kLeft) << "\" y2=\"" << num(x_axis ? kBottom + 5 : p) << "\" stroke=\"#444\"/>";
  std::ostringstream data;
  data.precision(12);
  data << "data-value=\"" << v << "\" data-px=\"" << num(p) << "\"";
  o << text_element("tick-label", x_axis ? p : kLeft - 8, x_axis ? kBottom + 17 : p + 4, x_axis ? "middle" : "end",
                    kFontSize, tick_label(v, step), data.str())
    << "\n";
}

std::string axes_element(const Plot& plot, const Axis& ax, const Axis& ay, bool grid) {
  std::ostringstream o;
  o << "<g class=\"axis x\" data-label=\"" << escape(plain(plot.x_label)) << "\">\n";
  for (double t : ax.ticks) tick(o, true, t, ax.px(t), ax.step, grid);
  o << text_element("axis-label", 0.5 * (kLeft + kFrameRight), kBottom + 38, "middle", 13, plot.x_label) << "\n</g>\n";
  o << "<g class=\"axis y\" data-label=\"" << escape(plain(plot.y_label)) << "\">\n";
  for (double t : ay.ticks) tick(o, false, t, ay.px(t), ay.step, grid);
  o << text_element("axis-label", 0, 0, "middle", 13, plot.y_label,
                    "transform=\"translate(20," + num(0.5 * (kTop + kBottom)) + ") rotate(-90)\"")
    << "\n</g>\n";
  return o.str();
}

// Inside the frame: the reference and marker lines, then the series, clipped to the frame.
std::string data_element(const Plot& plot, std::size_t id, const Axis& ax, const Axis& ay) {
  std::ostringstream o;
  o.precision(12);
  o << "<g clip-path=\"url(#clip" << id << ")\">\n";
  // Lines off the axes are not drawn (the key names them): far off, their coordinates would
  // overflow cairo's fixed point in PNG and PDF and wrap back into the frame.
  const auto on_axis = [](double p, double a, double b) { return p >= std::min(a, b) - 1 && p <= std::max(a, b) + 1; };
  for (const RefLine& l : plot.reflines) {
    if (!on_axis(ay.px(l.y), ay.p0, ay.p1)) continue;
    o << "<g class=\"refline\" data-y=\"" << l.y << "\" data-label=\"" << escape(plain(l.label)) << "\"><line x1=\""
      << num(kLeft) << "\" y1=\"" << num(ay.px(l.y)) << "\" x2=\"" << num(kFrameRight) << "\" y2=\"" << num(ay.px(l.y))
      << "\" stroke=\"#b00020\" stroke-width=\"1.2\" stroke-dasharray=\"7,4\"/></g>\n";
  }
  for (const Marker& m : plot.markers) {
    if (!on_axis(ax.px(m.x), ax.p0, ax.p1)) continue;
    o << "<g class=\"marker\" data-x=\"" << m.x << "\" data-label=\"" << escape(plain(m.label)) << "\"><line x1=\""
      << num(ax.px(m.x)) << "\" y1=\"" << num(kTop) << "\" x2=\"" << num(ax.px(m.x)) << "\" y2=\"" << num(kBottom)
      << "\" stroke=\"#555\" stroke-dasharray=\"3,3\"/></g>\n";
  }
  for (std::size_t i = 0; i < plot.series.size(); ++i) o << series_element(plot.series[i], i, ax, ay);
  o << "</g>\n";
  return o.str();
}

// The reason there is nothing to draw, wrapped in the middle of the empty frame.
std::string no_data_element(const Plot& plot) {
  std::ostringstream o;
  const std::vector<std::string> lines = wrap("no data: " + plot.no_data_reason, kFrameRight - kLeft - 40, 13);
  double y = 0.5 * (kTop + kBottom) - 8.0 * double(lines.size() - 1);
  for (const std::string& l : lines) {
    o << text_element("no-data", 0.5 * (kLeft + kFrameRight), y, "middle", 13, l, "fill=\"#666\"") << "\n";
    y += 16;
  }
  return o.str();
}

std::string caption(const Provenance& p) {
  std::string c;
  for (const std::string& part : {p.case_name, p.analysis, p.version.empty() ? "" : "rollres " + p.version,
                                  p.request_sha256.empty() ? "" : "request " + p.request_sha256.substr(0, 12)})
    if (!part.empty()) c += (c.empty() ? "" : " · ") + part;
  return c;
}

struct Rendered {
  std::string body;
  double height = 0;
};

Rendered render_one(Plot plot, std::size_t id, const Provenance& prov) {
  std::vector<std::string> empty_series;
  for (const Series& s : plot.series)
    if (!has_finite_point(s)) empty_series.push_back(plain(s.name));
  plot.series.erase(std::remove_if(plot.series.begin(), plot.series.end(), [](const Series& s) { return !has_finite_point(s); }),
                    plot.series.end());
  const bool no_data = plot.series.empty();
  if (no_data) plot.markers.clear(), plot.reflines.clear();
  const auto [ax, ay] = axes_for(plot, no_data);

  std::ostringstream o;
  o << "<g class=\"plot\" data-title=\"" << escape(plain(plot.title)) << "\">\n"
    << text_element("title", kWidth / 2, kTitleY, "middle", 15, plot.title, "font-weight=\"bold\"") << "\n";
  if (!caption(prov).empty()) o << text_element("caption", kWidth / 2, kCaptionY, "middle", kSmallFont, caption(prov), "fill=\"#666\"") << "\n";
  o << "<clipPath id=\"clip" << id << "\"><rect x=\"" << num(kLeft) << "\" y=\"" << num(kTop) << "\" width=\""
    << num(kFrameRight - kLeft) << "\" height=\"" << num(kPlotHeight) << "\"/></clipPath>\n"
    << "<rect class=\"frame\" x=\"" << num(kLeft) << "\" y=\"" << num(kTop) << "\" width=\"" << num(kFrameRight - kLeft)
    << "\" height=\"" << num(kPlotHeight) << "\" fill=\"none\" stroke=\"#444\"/>\n"
    << axes_element(plot, ax, ay, !no_data) << data_element(plot, id, ax, ay);
  if (no_data) o << no_data_element(plot);
  Labels labels = event_labels(plot, ax, ay);
  if (!empty_series.empty() && !no_data) {
    std::string names;
    for (const std::string& n : empty_series) names += (names.empty() ? "" : ", ") + n;
    labels.key.push_back("not drawn, no finite values: " + names);
  }
  double bottom = 0;
  o << labels.svg << legend_key_note(plot, labels.key, kBottom + kAxisBelow, &bottom) << "</g>\n";
  return {o.str(), bottom + 10};
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(hi))) {
    const double d = lo == 0.0 ? 1.0 : 0.1 * std::fabs(lo);
    lo -= d;
    hi += d;
  }
  target = std::max(target, 2);
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  const double step = (r < 1.5 ? 1.0 : r < 3.0 ? 2.0 : r < 7.0 ? 5.0 : 10.0) * mag;
  const double first = std::floor(lo / step + 1e-9), last = std::ceil(hi / step - 1e-9);
  std::vector<double> out;
  for (double k = first; k <= last + 0.5; k += 1.0) {
    double v = k * step;
    if (std::fabs(v) < 1e-9 * step) v = 0.0;
    out.push_back(v);
  }
  return out;
}

std::string tick_label(double value, double step) {
  char buf[48];
  step = std::fabs(step);
  if (!(step > 0.0) || std::fabs(value) < 1e-9 * step) return "0";
  const double exp_step = std::floor(std::log10(step) + 1e-9);
  if (std::fabs(value) >= 1e6 || std::fabs(value) < 1e-3 || exp_step < -4) {
    const int sig = std::max(1, static_cast<int>(std::floor(std::log10(std::fabs(value)) + 1e-9) - exp_step) + 1);
    std::snprintf(buf, sizeof buf, "%.*g", std::min(sig, 15), value);
  } else {
    const int decimals = exp_step >= 0 ? 0 : static_cast<int>(-exp_step);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  }
  std::string s(buf);
  if (s.find_first_not_of("-0.") == std::string::npos) return "0";
  return s;
}

std::string render(const Plot& plot, const Provenance& provenance) {
  return render(std::vector<Plot>{plot}, {}, provenance);
}

std::string render(const std::vector<Plot>& plots, const std::string& heading, const Provenance& provenance) {
  std::ostringstream body;
  double y = 0;
  for (const std::string& line : wrap(heading, kWidth - 2 * 8, 17)) {
    body << text_element("heading", 8, y + 24, "start", 17, line, "font-weight=\"bold\"") << "\n";
    y += kHeading - 10;
  }
  if (!heading.empty()) y += 10;
  for (std::size_t i = 0; i < plots.size(); ++i) {
    const Rendered r = render_one(plots[i], i, provenance);
    body << "<g transform=\"translate(0," << num(y) << ")\">\n" << r.body << "</g>\n";
    y += r.height;
  }
  const std::string footer = caption({provenance.case_name, provenance.analysis, provenance.version, {}}) +
                             (provenance.request_sha256.empty() ? "" : " · request SHA-256 " + provenance.request_sha256);
  if (!footer.empty()) {
    body << text_element("footer", 8, y + 12, "start", 9, footer, "fill=\"#666\"") << "\n";
    y += kFooter;
  }
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(kWidth) << "\" height=\"" << num(y)
    << "\" viewBox=\"0 0 " << num(kWidth) << " " << num(y)
    << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
    << body.str() << "</svg>\n";
  return o.str();
}

}  // namespace rollres::api::svg
