// Our own small SVG writer: line plots with axes, nice ticks, units, a legend, vertical
// event markers and horizontal reference lines. No physics and no JSON here: the
// api/plots_<analysis>.cpp files turn a result into Plot descriptions.
//
// The output is one standalone, well-formed SVG 1.1 document. Elements carry classes
// ("axis x", "tick", "series", "legend", "marker", "refline", "key", "caption", "footer")
// so that tests and style sheets can find them.
//
// Labels (titles, axis labels, series names, marker and reference-line labels) take one
// piece of markup: "_{...}" is a subscript and "^{...}" a superscript, so "α_{T} (deg)"
// draws α with a subscript T. Write Greek letters as UTF-8 (α β γ Γ θ ψ ω ξ ε Δ). Notes,
// which quote result text, are drawn as they are.
//
// Layout rule: no text is drawn inside the data area except the reason a plot has no data
// (and then nothing else is drawn there). Marker labels go above the frame, reference-line
// labels in the right margin; a label that does not fit gets a letter tag there and its full
// text in the key under the legend. tests/support/svg_summary.py checks that no label
// overlaps another label or any drawn line.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace rollres::api::svg {

enum class Style { line, points, line_points };
// The symbol of a points series (verdicts, start and end of a locus told apart by shape).
enum class Shape { circle, open_circle, square, triangle, cross };

struct Series {
  Series() = default;
  Series(std::string name_, std::vector<double> x_, std::vector<double> y_, Style style_ = Style::line,
         bool dashed_ = false, Shape shape_ = Shape::circle)
      : name(std::move(name_)), x(std::move(x_)), y(std::move(y_)), style(style_), dashed(dashed_), shape(shape_) {}

  std::string name;        // shown in the legend
  std::vector<double> x;   // same length as y; a non-finite pair breaks the line
  std::vector<double> y;
  Style style = Style::line;
  bool dashed = false;
  Shape shape = Shape::circle;
  // When set (same length as x): the line's colour runs along a colour map over these
  // values (time, for a locus) instead of the series colour; the legend shows the range.
  std::vector<double> colour_by;
  std::string colour_label;  // e.g. "time (s)"
};

// A vertical line at x (an event: a resonance crossing, the peak, a window edge).
struct Marker {
  double x = 0.0;
  std::string label;
};

// A horizontal line at y (a limit, a tolerance, p/p_res = 1).
struct RefLine {
  double y = 0.0;
  std::string label;
};

struct Plot {
  std::string title;
  std::string x_label;  // with the unit, e.g. "time (s)"
  std::string y_label;  // e.g. "α_{T} (deg)"
  std::vector<Series> series;
  std::vector<Marker> markers;
  std::vector<RefLine> reflines;
  bool equal_aspect = false;     // loci: one unit of x is one unit of y on screen
  bool include_zero_y = false;   // the y range always contains 0
  // The y axis ends here even where the data go further (they are clipped): NaN for none.
  double y_clip_max = std::numeric_limits<double>::quiet_NaN();
  std::string note;              // an optional sentence under the plot (e.g. a status)
  // Why there is nothing to draw, shown in the plot when no series has a finite point.
  std::string no_data_reason = "the result has no finite values for this plot";
};

// What every plot of a document names: the case, the analysis, and the provenance of the
// result (shown under each plot's title and in the document's footer).
struct Provenance {
  std::string case_name;       // the vehicle's name
  std::string analysis;        // "motion"
  std::string version;         // the service version
  std::string request_sha256;  // the canonical request's hash
};

// One plot as a standalone SVG document.
std::string render(const Plot& plot, const Provenance& provenance = {});
// Several plots stacked vertically in one SVG document, under an optional heading.
std::string render(const std::vector<Plot>& plots, const std::string& heading = {}, const Provenance& provenance = {});

// Tick values at a 1-2-5 step covering [lo, hi] with about `target` intervals.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
// A tick label: the shortest decimal that tells ticks `step` apart (no "0.30000000004").
std::string tick_label(double value, double step);
// XML text escaping (& < > " '), dropping characters XML 1.0 forbids.
std::string escape(const std::string& text);
// A label's text without its markup ("α_{T} (deg)" -> "αT (deg)").
std::string plain(const std::string& label);

}  // namespace rollres::api::svg
