// Internal to api/render_svg*.cpp: page geometry, axes, label text and layout helpers.
#pragma once

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "api/render_svg.hpp"

namespace rollres::api::svg::detail {

// Page geometry (px). The frame (the data area) is [kLeft, kWidth - kRight] x [kTop, kTop + kPlotHeight].
constexpr double kWidth = 760;
constexpr double kLeft = 84;        // the y tick labels and the y label
constexpr double kRight = 100;      // reference-line labels
constexpr double kTitleY = 22;      // baseline of the title (15 px bold)
constexpr double kCaptionY = 38;    // baseline of the caption (case, analysis, provenance; 11 px)
constexpr double kMarkerRow0 = 53;  // baselines of the two rows of marker labels (11 px)
constexpr double kMarkerRow1 = 66;
constexpr double kTop = 72;
constexpr double kPlotHeight = 300;
constexpr double kBottom = kTop + kPlotHeight;
constexpr double kFrameRight = kWidth - kRight;
constexpr double kAxisBelow = 50;   // x tick labels and the x label
constexpr double kRow = 17;         // a legend, key or note row
constexpr double kHeading = 34;
constexpr double kFooter = 22;
constexpr double kFontSize = 12;
constexpr double kSmallFont = 11;

std::string num(double v);
std::string colour(std::size_t i);
// The colour map for coloured lines (viridis, u in [0, 1]).
std::string colour_map(double u);

// An axis: data [lo, hi] onto pixels [p0, p1], and its ticks.
struct Axis {
  double lo = 0, hi = 1, p0 = 0, p1 = 1;
  std::vector<double> ticks;
  double step = 1;
  double px(double v) const { return p0 + (v - lo) / (hi - lo) * (p1 - p0); }
};

// A text's box on the page (y grows downward), for the layout.
struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o, double gap = 1.0) const {
    return x0 < o.x1 + gap && o.x0 < x1 + gap && y0 < o.y1 + gap && o.y0 < y1 + gap;
  }
};

// Label markup: the runs of a label, each normal, subscript or superscript.
struct Run {
  std::string text;
  int shift = 0;  // 0 normal, -1 subscript, +1 superscript
};
std::vector<Run> parse_label(const std::string& label);
// The drawn width of a label at `font_size`: an upper estimate for DejaVu Sans / Helvetica.
double text_width(const std::string& label, double font_size);
// `<text ...>label</text>` with the markup as tspans; `attrs` are extra attributes.
std::string text_element(const std::string& cls, double x, double y, const char* anchor, double font_size,
                         const std::string& label, const std::string& attrs = {});
// Words of `text` wrapped into lines no wider than `width` at `font_size` (plain text).
std::vector<std::string> wrap(const std::string& text, double width, double font_size);

// The series drawn as SVG (decimated polylines, coloured runs, symbols).
std::string series_element(const Series& s, std::size_t index, const Axis& ax, const Axis& ay);
// The legend swatch of series `index` at (x, y): the line, the symbol or the colour ramp.
std::string legend_swatch(const Series& s, std::size_t index, double x, double y);
constexpr double kSwatch = 30;  // its width

// Marker and reference-line labels: where they are drawn, and what goes to the key.
struct Labels {
  std::string svg;                // the labels and their leader lines
  std::vector<std::string> key;   // "A: full label" lines for the key under the legend
};
Labels event_labels(const Plot& plot, const Axis& ax, const Axis& ay);

// Legend items, then the key, then the note, in rows under the x axis from `top`.
// Returns the SVG and sets *bottom to the last row's bottom.
std::string legend_key_note(const Plot& plot, const std::vector<std::string>& key, double top, double* bottom);

}  // namespace rollres::api::svg::detail
