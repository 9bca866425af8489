// Placing the labels of markers (above the frame) and reference lines (in the right margin)
// so that none overlaps another or crosses a line; what does not fit is a letter tag with its
// text in the key. Then the legend, the key and the note in rows under the x axis.
#include <algorithm>

#include "api/render_svg_internal.hpp"

namespace rollres::api::svg::detail {
namespace {

constexpr double kAscent = 0.8, kDescent = 0.25;  // of the font size, for text boxes
constexpr double kMarginLabelX = kFrameRight + 7;
constexpr double kMarginLabelWidth = kWidth - kMarginLabelX - 3;

std::string tag(std::size_t i) {
  std::string s(1, static_cast<char>('A' + i % 26));
  if (i >= 26) s += std::to_string(i / 26);
  return s;
}

Box centred_box(double x, double baseline, double width, double size) {
  return {x - width / 2, baseline - kAscent * size, x + width / 2, baseline + kDescent * size};
}

// A marker's label above the frame: the full text if it fits in one of the two rows, else
// its tag; false when not even the tag fits (the key then says where the marker is).
bool place_marker(std::ostringstream& o, std::vector<Box>& taken, double px, const std::string& label,
                  const std::string& tag_text, bool* tagged) {
  for (const bool use_tag : {false, true}) {
    const std::string& text = use_tag ? tag_text : label;
    const double w = text_width(text, kSmallFont);
    const double x = std::clamp(px, kLeft + w / 2, kFrameRight - w / 2);
    for (const double row : {kMarkerRow0, kMarkerRow1}) {
      const Box b = centred_box(x, row, w, kSmallFont);
      if (std::any_of(taken.begin(), taken.end(), [&](const Box& t) { return t.overlaps(b, 3); })) continue;
      taken.push_back(b);
      o << text_element("marker-label", x, row, "middle", kSmallFont, text, "fill=\"#333\"") << "\n";
      *tagged = use_tag;
      return true;
    }
  }
  return false;
}

// Baselines for the right-margin labels at pixel rows `want` (sorted): at least a row apart,
// as near their lines as that allows, inside the frame's height.
std::vector<double> spread(const std::vector<double>& want) {
  const double gap = 1.15 * kSmallFont, lo = kTop + kAscent * kSmallFont, hi = kBottom;
  std::vector<double> at(want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    at[i] = std::max(i ? at[i - 1] + gap : lo, std::clamp(want[i] + 4, lo, hi));
  for (std::size_t i = want.size(); i-- > 0;)  // pushed past the bottom: back up
    if (at[i] > hi - gap * double(want.size() - 1 - i)) at[i] = hi - gap * double(want.size() - 1 - i);
  return at;
}

void place_reflines(std::ostringstream& o, Labels& out, const Plot& plot, const Axis& ay, std::size_t& next_tag) {
  std::vector<std::pair<double, std::size_t>> rows;  // pixel row, refline index
  for (std::size_t i = 0; i < plot.reflines.size(); ++i) {
    const double p = ay.px(plot.reflines[i].y);
    if (p >= kTop - 0.5 && p <= kBottom + 0.5) rows.push_back({p, i});
    else out.key.push_back(plot.reflines[i].label + " (off the axis)");
  }
  std::sort(rows.begin(), rows.end());
  std::vector<double> want;
  for (const auto& r : rows) want.push_back(r.first);
  const std::vector<double> at = spread(want);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::string& label = plot.reflines[rows[k].second].label;
    std::string text = label;
    if (text_width(label, kSmallFont) > kMarginLabelWidth) {
      text = tag(next_tag++);
      out.key.push_back(text + ": " + label);
    }
    if (std::fabs(at[k] - (want[k] + 4)) > 1.5)
      o << "<line class=\"leader\" x1=\"" << num(kFrameRight) << "\" y1=\"" << num(want[k]) << "\" x2=\""
        << num(kFrameRight + 4) << "\" y2=\"" << num(at[k] - 4) << "\" stroke=\"#b00020\"/>";
    o << text_element("refline-label", kMarginLabelX, at[k], "start", kSmallFont, text, "fill=\"#b00020\"") << "\n";
  }
}

}  // namespace

Labels event_labels(const Plot& plot, const Axis& ax, const Axis& ay) {
  Labels out;
  std::ostringstream o;
  std::size_t next_tag = 0;
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < plot.markers.size(); ++i) order.push_back({ax.px(plot.markers[i].x), i});
  std::sort(order.begin(), order.end());
  std::vector<Box> taken;
  for (const auto& [px, i] : order) {
    const std::string& label = plot.markers[i].label;
    const std::string t = tag(next_tag);
    bool tagged = false;
    if (!place_marker(o, taken, px, label, t, &tagged)) {
      out.key.push_back(label + " (the dashed line at " + tick_label(plot.markers[i].x, ax.step / 100) + ")");
    } else if (tagged) {
      out.key.push_back(t + ": " + label);
      ++next_tag;
    }
  }
  place_reflines(o, out, plot, ay, next_tag);
  out.svg = o.str();
  return out;
}

std::string legend_key_note(const Plot& plot, const std::vector<std::string>& key, double top, double* bottom) {
  std::ostringstream o;
  double x = kLeft, y = top + 4;
  bool any = false;
  o << "<g class=\"legend\">\n";
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    const std::string name = s.colour_label.empty() ? s.name : s.name + ", coloured by " + s.colour_label;
    const double w = kSwatch + 6 + text_width(name, kFontSize) + 16;
    if (x > kLeft && x + w > kWidth - 8) x = kLeft, y += kRow;
    o << "<g class=\"legend-item\" data-name=\"" << escape(plain(s.name)) << "\">" << legend_swatch(s, i, x, y - 4)
      << text_element("legend-text", x + kSwatch + 4, y, "start", kFontSize, name) << "</g>\n";
    x += w;
    any = true;
  }
  o << "</g>\n";
  if (any) y += kRow;
  for (const std::string& k : key) {
    o << text_element("key", kLeft, y, "start", kSmallFont, k, "fill=\"#333\"") << "\n";
    y += kRow;
  }
  for (const std::string& line : wrap(plot.note, kWidth - kLeft - 8, kFontSize)) {
    o << text_element("note", kLeft, y, "start", kFontSize, line, "fill=\"#444\"") << "\n";
    y += kRow;
  }
  *bottom = y - kRow + 6;
  return o.str();
}

}  // namespace rollres::api::svg::detail
