// Drawing a series: finite runs, decimated in pixel space (Ramer-Douglas-Peucker at a
// fraction of a pixel, so what is dropped cannot be seen), coloured along a colour map when
// asked (a locus coloured by time), and symbols by shape.
#include <algorithm>

#include "api/render_svg_internal.hpp"

namespace rollres::api::svg::detail {
namespace {

using Pt = std::pair<double, double>;

constexpr double kTolerancePx = 0.3;         // the decimation's largest deviation
constexpr std::size_t kDecimateAbove = 2000;  // shorter runs are drawn point for point
constexpr std::size_t kColourSteps = 48;     // pieces of a coloured line

const char* const kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                "#E69F00", "#56B4E9", "#222222", "#8C564B"};
constexpr std::size_t kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

bool dashed(const Series& s, std::size_t i) { return s.dashed || (i / kPaletteSize) % 2 == 1; }

bool finite_at(const Series& s, std::size_t i) { return std::isfinite(s.x[i]) && std::isfinite(s.y[i]); }

// A line whose finite points are all isolated is drawn as symbols (and shown so in the legend).
bool isolated_points_only(const Series& s) {
  for (std::size_t i = 1; i < std::min(s.x.size(), s.y.size()); ++i)
    if (finite_at(s, i - 1) && finite_at(s, i)) return false;
  return true;
}

double deviation(const Pt& p, const Pt& a, const Pt& b) {
  const double dx = b.first - a.first, dy = b.second - a.second, len2 = dx * dx + dy * dy;
  if (len2 == 0.0) return std::hypot(p.first - a.first, p.second - a.second);
  const double u = std::clamp(((p.first - a.first) * dx + (p.second - a.second) * dy) / len2, 0.0, 1.0);
  return std::hypot(p.first - a.first - u * dx, p.second - a.second - u * dy);
}

// Ramer-Douglas-Peucker with an explicit stack; returns the kept indices, in order.
std::vector<std::size_t> decimate(const std::vector<Pt>& pts) {
  if (pts.size() <= kDecimateAbove) {
    std::vector<std::size_t> all(pts.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    return all;
  }
  std::vector<char> keep(pts.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, pts.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    double worst = 0;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double d = deviation(pts[i], pts[a], pts[b]);
      if (d > worst) worst = d, at = i;
    }
    if (worst <= kTolerancePx) continue;
    keep[at] = 1;
    stack.push_back({a, at});
    stack.push_back({at, b});
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (keep[i]) out.push_back(i);
  return out;
}

// Runs of finite points in pixels, each with the index of its points in the series, clipped
// to the frame grown by kClipMarginPx: a point far off the axes (a ratio of 2e5 on an axis to 3
// lies 2e7 px away) would overflow cairo's fixed-point coordinates in PNG and PDF and wrap
// back into the frame as stray lines. What is cut lies outside the frame's clip path anyway.
struct PixelRun {
  std::vector<Pt> px;
  std::vector<std::size_t> index;
};
constexpr double kClipMarginPx = 20;  // beyond a symbol's size and a stroke's width

struct ClipBox {
  double x0, y0, x1, y1;
  bool inside(const Pt& p) const { return p.first >= x0 && p.first <= x1 && p.second >= y0 && p.second <= y1; }
};

// Liang-Barsky: the part [t0, t1] of the segment a->b inside the box; false when none is.
bool clip_segment(const ClipBox& box, const Pt& a, const Pt& b, double& t0, double& t1) {
  const double dx = b.first - a.first, dy = b.second - a.second;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.first - box.x0, box.x1 - a.first, a.second - box.y0, box.y1 - a.second};
  t0 = 0, t1 = 1;
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t0 <= t1;
}

Pt along(const Pt& a, const Pt& b, double t) { return {a.first + t * (b.first - a.first), a.second + t * (b.second - a.second)}; }

// Adds the segment from point i-1 (a) to point i (b) to the runs, clipped to the box.
void add_clipped(std::vector<PixelRun>& out, const ClipBox& box, const Pt& a, const Pt& b, std::size_t i) {
  double t0 = 0, t1 = 1;
  if (!clip_segment(box, a, b, t0, t1)) {
    if (!out.back().px.empty()) out.emplace_back();
    return;
  }
  if (t0 > 0 || out.back().px.empty()) {  // entering the box (or a run's first segment)
    if (!out.back().px.empty()) out.emplace_back();
    out.back().px.push_back(along(a, b, t0));
    out.back().index.push_back(i - 1);
  }
  out.back().px.push_back(along(a, b, t1));
  out.back().index.push_back(t1 < 1 ? i - 1 : i);
  if (t1 < 1) out.emplace_back();  // leaving it
}

std::vector<PixelRun> pixel_runs(const Series& s, const Axis& ax, const Axis& ay) {
  const ClipBox box{std::min(ax.p0, ax.p1) - kClipMarginPx, std::min(ay.p0, ay.p1) - kClipMarginPx,
                    std::max(ax.p0, ax.p1) + kClipMarginPx, std::max(ay.p0, ay.p1) + kClipMarginPx};
  std::vector<PixelRun> out(1);
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite_at(s, i)) {
      if (!out.back().px.empty()) out.emplace_back();
      continue;
    }
    const Pt b{ax.px(s.x[i]), ay.px(s.y[i])};
    if (i > 0 && finite_at(s, i - 1)) {
      add_clipped(out, box, Pt{ax.px(s.x[i - 1]), ay.px(s.y[i - 1])}, b, i);
    } else if (box.inside(b)) {  // a run's first point, or an isolated one
      if (!out.back().px.empty()) out.emplace_back();
      out.back().px.push_back(b);
      out.back().index.push_back(i);
    }
  }
  if (out.back().px.empty()) out.pop_back();
  return out;
}

void polyline(std::ostringstream& o, const std::vector<Pt>& px, const std::vector<std::size_t>& keep,
              const std::string& stroke_attrs) {
  o << "<polyline fill=\"none\" stroke-width=\"1.6\"" << stroke_attrs << " points=\"";
  for (std::size_t k = 0; k < keep.size(); ++k) o << (k ? " " : "") << num(px[keep[k]].first) << "," << num(px[keep[k]].second);
  o << "\"/>\n";
}

// A coloured line: the decimated run cut into pieces, each stroked with the colour map at
// its value; neighbouring pieces share their end point so the line stays joined.
void coloured_run(std::ostringstream& o, const Series& s, const PixelRun& run, double lo, double hi) {
  const std::vector<std::size_t> keep = decimate(run.px);
  const std::size_t pieces = std::min(kColourSteps, std::max<std::size_t>(1, keep.size() - 1));
  const std::size_t per = (keep.size() - 1 + pieces - 1) / pieces;
  for (std::size_t k0 = 0; k0 + 1 < keep.size(); k0 += per) {
    const std::size_t k1 = std::min(keep.size() - 1, k0 + per);
    const double v = s.colour_by[run.index[keep[(k0 + k1) / 2]]];
    const double u = hi > lo ? (v - lo) / (hi - lo) : 0.0;
    polyline(o, run.px, std::vector<std::size_t>(keep.begin() + long(k0), keep.begin() + long(k1) + 1),
             " stroke=\"" + colour_map(std::isfinite(u) ? u : 0.0) + "\"");
  }
}

}  // namespace

std::string colour(std::size_t i) { return kPalette[i % kPaletteSize]; }

std::string colour_map(double u) {
  // viridis at nine stops
  static const int stops[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
                                  {39, 173, 129}, {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  const double t = std::clamp(u, 0.0, 1.0) * 8.0;
  const int k = std::min(7, static_cast<int>(t));
  const double f = t - k;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", int(std::lround(stops[k][0] + f * (stops[k + 1][0] - stops[k][0]))),
                int(std::lround(stops[k][1] + f * (stops[k + 1][1] - stops[k][1]))),
                int(std::lround(stops[k][2] + f * (stops[k + 1][2] - stops[k][2]))));
  return buf;
}

std::string symbol(Shape shape, double x, double y) {
  std::ostringstream o;
  const double r = 3.2;
  switch (shape) {
    case Shape::circle: o << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"" << num(r) << "\" stroke=\"none\"/>"; break;
    case Shape::open_circle:
      o << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"" << num(r) << "\" fill=\"#ffffff\" stroke-width=\"1.5\"/>";
      break;
    case Shape::square:
      o << "<rect x=\"" << num(x - r) << "\" y=\"" << num(y - r) << "\" width=\"" << num(2 * r) << "\" height=\"" << num(2 * r)
        << "\" stroke=\"none\"/>";
      break;
    case Shape::triangle:
      o << "<path d=\"M" << num(x) << "," << num(y - 1.3 * r) << " L" << num(x + 1.2 * r) << "," << num(y + 0.8 * r) << " L"
        << num(x - 1.2 * r) << "," << num(y + 0.8 * r) << " Z\" stroke=\"none\"/>";
      break;
    case Shape::cross:
      o << "<path d=\"M" << num(x - r) << "," << num(y - r) << " L" << num(x + r) << "," << num(y + r) << " M" << num(x + r)
        << "," << num(y - r) << " L" << num(x - r) << "," << num(y + r) << "\" fill=\"none\" stroke-width=\"1.8\"/>";
      break;
  }
  return o.str();
}

std::string series_element(const Series& s, std::size_t index, const Axis& ax, const Axis& ay) {
  std::ostringstream o;
  o << "<g class=\"series\" data-name=\"" << escape(plain(s.name)) << "\" stroke=\"" << colour(index) << "\" fill=\""
    << colour(index) << "\">\n";
  const bool coloured = s.colour_by.size() == s.x.size() && !s.colour_by.empty();
  double lo = INFINITY, hi = -INFINITY;
  for (double v : s.colour_by)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  for (const PixelRun& run : pixel_runs(s, ax, ay)) {
    if (s.style != Style::points && run.px.size() > 1) {
      if (coloured) coloured_run(o, s, run, lo, hi);
      else polyline(o, run.px, decimate(run.px), dashed(s, index) ? " stroke-dasharray=\"6,3\"" : "");
    }
    if (s.style != Style::line || run.px.size() == 1) {
      for (const Pt& p : run.px) o << symbol(s.shape, p.first, p.second);
      o << "\n";
    }
  }
  o << "</g>\n";
  return o.str();
}

std::string legend_swatch(const Series& s, std::size_t index, double x, double y) {
  std::ostringstream o;
  if (s.colour_by.size() == s.x.size() && !s.colour_by.empty()) {
    for (int k = 0; k < 6; ++k)
      o << "<line x1=\"" << num(x + 5 * k) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + 5 * k + 5) << "\" y2=\"" << num(y)
        << "\" stroke=\"" << colour_map(k / 5.0) << "\" stroke-width=\"3\"/>";
    return o.str();
  }
  const bool symbols_only = s.style == Style::points || isolated_points_only(s);
  if (!symbols_only)
    o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + kSwatch - 2) << "\" y2=\"" << num(y)
      << "\" stroke=\"" << colour(index) << "\" stroke-width=\"2\"" << (dashed(s, index) ? " stroke-dasharray=\"6,3\"" : "")
      << "/>";
  if (s.style != Style::line || symbols_only)
    o << "<g stroke=\"" << colour(index) << "\" fill=\"" << colour(index) << "\">" << symbol(s.shape, x + 14, y)
      << "</g>";
  return o.str();
}

}  // namespace rollres::api::svg::detail
