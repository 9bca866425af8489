// The SVG writer: every document parses as XML, has its axes, ticks, series, legend,
// markers and reference lines, and draws the data where the axes say it is.
#include "api/render_svg.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "api/render_raster.hpp"
#include "api/render_svg_internal.hpp"
#include "tests/support/xml_summary.hpp"

namespace rollres::api::svg {
namespace {

using nlohmann::json;
using rollres::testing::svg_summary;

// A step is nice when it is 1, 2 or 5 times a power of ten.
bool nice_step(double step) {
  const double mag = std::pow(10.0, std::floor(std::log10(step) + 1e-12));
  const double r = step / mag;
  return std::fabs(r - 1) < 1e-9 || std::fabs(r - 2) < 1e-9 || std::fabs(r - 5) < 1e-9 ||
         std::fabs(r - 10) < 1e-9;
}

TEST(SvgTicks, AreNiceAndCoverTheRange) {
  const double ranges[][2] = {{0, 1}, {0, 73.2}, {-0.013, 0.027}, {1.5e-5, 9.7e-5}, {58000, 61000},
                              {-3, -2.2}, {0, 1e7}, {0.1, 0.3}, {-180, 180}};
  for (const auto& r : ranges) {
    const std::vector<double> t = nice_ticks(r[0], r[1], 6);
    ASSERT_GE(t.size(), 3u) << r[0] << ".." << r[1];
    EXPECT_LE(t.size(), 13u) << r[0] << ".." << r[1];
    EXPECT_LE(t.front(), r[0]);
    EXPECT_GE(t.back(), r[1]);
    const double step = t[1] - t[0];
    EXPECT_TRUE(nice_step(step)) << step;
    for (std::size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i] - t[i - 1], step, 1e-9 * step);
    // Ticks are multiples of the step, so the labels are round numbers.
    for (double v : t) EXPECT_NEAR(v / step, std::round(v / step), 1e-6);
  }
  // A single value still gets an axis around it.
  const std::vector<double> one = nice_ticks(5, 5);
  EXPECT_LT(one.front(), 5);
  EXPECT_GT(one.back(), 5);
}

TEST(SvgTicks, LabelsAreShortDecimals) {
  EXPECT_EQ(tick_label(0.1 + 0.2, 0.1), "0.3");
  EXPECT_EQ(tick_label(3 * 0.1, 0.1), "0.3");
  EXPECT_EQ(tick_label(60000, 1000), "60000");
  EXPECT_EQ(tick_label(-2.5, 0.5), "-2.5");
  EXPECT_EQ(tick_label(-1e-17, 0.2), "0");
  EXPECT_EQ(tick_label(2e-5, 1e-5), "2e-05");
  EXPECT_EQ(tick_label(2e7, 1e7), "2e+07");
  // Labels parse back to the tick value.
  for (double v : nice_ticks(-0.013, 0.027)) EXPECT_NEAR(std::stod(tick_label(v, 0.005)), v, 1e-12);
}

Plot sample_plot() {
  Plot p;
  p.title = "alpha_T & p <vs> time \"test\"";
  p.x_label = "time (s)";
  p.y_label = "alpha_T (deg)";
  Series a{"alpha_T", {}, {}, Style::line, false};
  Series b{"p/p_res 'ratio'", {}, {}, Style::line, true};
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.5 * i;
    a.x.push_back(t);
    a.y.push_back(2.0 + std::sin(0.2 * t));
    b.x.push_back(t);
    b.y.push_back(i == 50 ? std::numeric_limits<double>::quiet_NaN() : 0.04 * t);
  }
  p.series = {a, b};
  p.markers = {{12.5, "crossing 1"}, {40.0, "peak"}};
  p.reflines = {{2.5, "limit 2.5 deg"}};
  return p;
}

// The linear map pixel = c0 + c1 * value from two tick labels of an axis.
std::pair<double, double> axis_map(const json& axis) {
  const auto& t = axis.at("ticks");
  const double v0 = t.front()[0], p0 = t.front()[1], v1 = t.back()[0], p1 = t.back()[1];
  const double c1 = (p1 - p0) / (v1 - v0);
  return {p0 - c1 * v0, c1};
}

TEST(SvgPlot, ParsesWithAxesSeriesLegendMarkersAndReflines) {
  const Plot p = sample_plot();
  const json s = svg_summary(render(p));
  EXPECT_EQ(s["root"], "{http://www.w3.org/2000/svg}svg");
  ASSERT_EQ(s["plots"].size(), 1u);
  const json& g = s["plots"][0];
  EXPECT_EQ(g["title"], p.title);  // escaped on the way out, intact after parsing
  EXPECT_EQ(g["x"]["label"], "time (s)");
  EXPECT_EQ(g["y"]["label"], "alpha_T (deg)");
  EXPECT_GE(g["x"]["ticks"].size(), 3u);
  EXPECT_GE(g["y"]["ticks"].size(), 3u);
  ASSERT_EQ(g["series"].size(), 2u);
  EXPECT_EQ(g["series"][0]["name"], "alpha_T");
  EXPECT_EQ(g["series"][1]["name"], "p/p_res 'ratio'");
  EXPECT_EQ(g["legend"], json({"alpha_T", "p/p_res 'ratio'"}));
  // The NaN breaks the second line in two.
  EXPECT_EQ(g["series"][0]["polylines"].size(), 1u);
  EXPECT_EQ(g["series"][1]["polylines"].size(), 2u);
  ASSERT_EQ(g["markers"].size(), 2u);
  EXPECT_EQ(g["markers"][0]["label"], "crossing 1");
  EXPECT_DOUBLE_EQ(g["markers"][1]["x"].get<double>(), 40.0);
  ASSERT_EQ(g["reflines"].size(), 1u);
  EXPECT_EQ(g["reflines"][0]["label"], "limit 2.5 deg");

  // The ticks span the data, and every drawn point is where the tick labels put it.
  const auto& xt = g["x"]["ticks"];
  const auto& yt = g["y"]["ticks"];
  EXPECT_LE(xt.front()[0].get<double>(), 0.0);
  EXPECT_GE(xt.back()[0].get<double>(), 50.0);
  EXPECT_LE(yt.front()[0].get<double>(), 0.0);  // series b starts at 0
  EXPECT_GE(yt.back()[0].get<double>(), 3.0);
  const auto [x0, x1] = axis_map(g["x"]);
  const auto [y0, y1] = axis_map(g["y"]);
  EXPECT_GT(x1, 0);  // x grows to the right
  EXPECT_LT(y1, 0);  // y grows upward
  const json& line = g["series"][0]["polylines"][0];
  EXPECT_GE(line.size(), 90u);  // thinning drops at most sub-pixel neighbours
  for (const auto& pt : line) {
    const double t = (pt[0].get<double>() - x0) / x1;
    const double expected_px = y0 + y1 * (2.0 + std::sin(0.2 * t));
    EXPECT_NEAR(pt[1].get<double>(), expected_px, 0.02 + 0.5 * std::fabs(y1) * 0.2 * 0.01);
  }
  const json& first = line.front();
  EXPECT_NEAR(first[0].get<double>(), x0, 0.01);
  EXPECT_NEAR(first[1].get<double>(), y0 + y1 * 2.0, 0.01);
}

TEST(SvgPlot, EqualAspectHasOneScaleOnBothAxes) {
  Plot p;
  p.title = "locus";
  p.x_label = "beta (deg)";
  p.y_label = "alpha (deg)";
  p.equal_aspect = true;
  Series s{"locus", {}, {}, Style::line, false};
  for (int i = 0; i <= 400; ++i) {
    const double th = 0.05 * i;
    s.x.push_back(3.0 * std::cos(th) * std::exp(-0.05 * th));
    s.y.push_back(1.0 + 0.5 * std::sin(th) * std::exp(-0.05 * th));
  }
  p.series = {s};
  const json g = svg_summary(render(p))["plots"][0];
  const double sx = axis_map(g["x"]).second, sy = axis_map(g["y"]).second;
  EXPECT_NEAR(std::fabs(sx), std::fabs(sy), 1e-3 * std::fabs(sx));
}

TEST(SvgPlot, SeveralPlotsInOneDocumentWithDistinctClips) {
  std::vector<Plot> plots(3, sample_plot());
  plots[1].title = "second";
  plots[2].series.clear();
  plots[2].title = "empty";
  plots[2].note = "no resonance: closest approach 0.93";
  const json s = svg_summary(render(plots, "motion: example"));
  ASSERT_EQ(s["plots"].size(), 3u);
  EXPECT_EQ(s["plots"][1]["title"], "second");
  EXPECT_TRUE(s["plots"][2]["no_data"]);
  EXPECT_FALSE(s["plots"][0]["no_data"]);
  EXPECT_EQ(s["plots"][2]["note"], "no resonance: closest approach 0.93");
  const auto ids = s["clip_ids"].get<std::vector<std::string>>();
  ASSERT_EQ(ids.size(), 3u);
  EXPECT_NE(ids[0], ids[1]);
  EXPECT_NE(ids[1], ids[2]);
  EXPECT_EQ(s["texts"][0], "motion: example");
}

TEST(SvgPlot, PointsStyleAndHostileText) {
  Plot p;
  p.title = std::string("bad \x01 control & <tags>");
  p.x_label = "magnitude C_m0";
  p.y_label = "allowable dcg (mm)";
  p.series = {{"rigid <linear>", {0, 1, 2}, {3, 2, 1}, Style::points, false},
              {"elastic & slop", {0, 1, 2}, {2.5, 1.5, 0.2}, Style::line_points, false}};
  const json g = svg_summary(render(p))["plots"][0];
  EXPECT_EQ(g["title"], "bad  control & <tags>");  // the control character is dropped
  EXPECT_EQ(g["series"][0]["circles"].size(), 3u);
  EXPECT_TRUE(g["series"][0]["polylines"].empty());
  EXPECT_EQ(g["series"][1]["circles"].size(), 3u);
  EXPECT_EQ(g["series"][1]["polylines"].size(), 1u);
  EXPECT_EQ(g["legend"], json({"rigid <linear>", "elastic & slop"}));
}

// "_{...}" is a subscript: a smaller tspan below the baseline, and back up after it.
TEST(SvgText, SubscriptsAndGreekLetters) {
  Plot p = sample_plot();
  p.y_label = "α_{T} (deg)";
  p.series[0].name = "C_{mα}";
  const std::string doc = render(p);
  const json g = svg_summary(doc)["plots"][0];
  EXPECT_EQ(g["y"]["label"], "αT (deg)");
  EXPECT_EQ(g["series"][0]["name"], "Cmα");
  EXPECT_NE(doc.find(">α<tspan dy=\"3.90\" font-size=\"9.75\">T</tspan><tspan dy=\"-3.90\"> (deg)</tspan>"),
            std::string::npos);
  EXPECT_EQ(plain("p_{res}/p^{2} and_under_scores"), "pres/p2 and_under_scores");  // bare underscores stay
}

// The layout checker's own truth: a label drawn across a line, or over another label, is found.
TEST(SvgLayout, TheCheckerFindsALabelStruckThroughByItsLine) {
  // A name of its own: /tmp is shared by every test process on the machine (other checkouts too).
  char name[] = "/tmp/rollres_struck_XXXXXX";
  const int fd = mkstemp(name);
  ASSERT_GE(fd, 0);
  close(fd);
  const std::string path = name;
  std::ofstream(path) << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"300\" height=\"100\">"
                         "<line x1=\"0\" y1=\"50\" x2=\"300\" y2=\"50\"/>"
                         "<text x=\"100\" y=\"54\" font-size=\"12\">resonance</text>"
                         "<text x=\"10\" y=\"20\" font-size=\"12\">first</text>"
                         "<text x=\"20\" y=\"22\" font-size=\"12\">second</text>"
                         "<text x=\"200\" y=\"90\" font-size=\"12\">clear</text></svg>";
  int status = 0;
  const json r = json::parse(rollres::testing::run_command(
      std::string("/usr/bin/python3 ") + ROLLRES_SOURCE_DIR + "/tests/support/svg_layout.py " + path, &status));
  std::remove(path.c_str());
  ASSERT_EQ(status, 0);
  ASSERT_EQ(r["collisions"].size(), 2u) << r.dump();
  EXPECT_EQ(r["collisions"][0]["text"], "resonance");
  EXPECT_EQ(r["collisions"][1]["other_text"], "second");
}

// The case that used to strike labels through: a band of reference lines 5% apart around 1
// on a 0..3 axis, and markers a fraction of a second apart. Every label is drawn clear of
// every line (svg_summary fails the test otherwise), and what does not fit is in the key.
TEST(SvgLayout, CrowdedMarkersAndReferenceLinesStayClear) {
  Plot p = sample_plot();
  p.y_clip_max = 3.0;
  p.reflines = {{1.0, "resonance"}, {1.05, "+5% band"}, {0.95, "−5% band"},
                {2.0, "a reference line whose label is far too long for the margin"}};
  p.markers.clear();
  for (int i = 0; i < 8; ++i) p.markers.push_back({20.0 + 0.3 * i, "p = p_{res} at " + std::to_string(20 + i) + " s"});
  const json g = svg_summary(render(p))["plots"][0];
  EXPECT_EQ(g["reflines"].size(), 4u);
  EXPECT_EQ(g["markers"].size(), 8u);
  std::size_t labelled = 0;
  for (const auto& m : g["markers"]) {
    const std::string full = m["label"];
    bool found = false;
    for (const auto& l : g["labels"]) found = found || l == full;
    for (const auto& k : g["key"]) found = found || k.get<std::string>().find(full) != std::string::npos;
    EXPECT_TRUE(found) << full << " is neither drawn nor in the key: " << g.dump().substr(0, 600);
    labelled += found;
  }
  EXPECT_EQ(labelled, 8u);
  bool long_in_key = false;
  for (const auto& k : g["key"]) long_in_key = long_in_key || k.get<std::string>().find("far too long") != std::string::npos;
  EXPECT_TRUE(long_in_key);
}

// A long locus (20000 points, 60 turns) is decimated to far fewer points, none of the data
// further than a third of a pixel from the drawn line, and coloured along time.
TEST(SvgLocus, LongLociAreDecimatedInvisiblyAndColouredByTime) {
  Plot p;
  p.title = "locus";
  p.x_label = "β (deg)";
  p.y_label = "α (deg)";
  p.equal_aspect = true;
  Series s{"ξ", {}, {}};
  for (int i = 0; i < 20000; ++i) {
    const double th = 2 * M_PI * 60 * i / 20000.0, r = 1.0 + 0.5 * i / 20000.0;
    s.x.push_back(r * std::cos(th));
    s.y.push_back(r * std::sin(th));
    s.colour_by.push_back(0.01 * i);
  }
  s.colour_label = "time (s)";
  p.series = {s};
  const json g = svg_summary(render(p))["plots"][0];
  const auto [x0, x1] = axis_map(g["x"]);
  const auto [y0, y1] = axis_map(g["y"]);
  std::vector<std::pair<double, double>> drawn;
  std::set<std::string> colours;
  for (const auto& line : g["series"][0]["polylines"])
    for (const auto& pt : line) drawn.push_back({pt[0].get<double>(), pt[1].get<double>()});
  EXPECT_LT(drawn.size(), 20000u / 3) << "not decimated";
  EXPECT_GE(g["series"][0]["polylines"].size(), 24u) << "one colour for the whole locus";
  // Each data point against the drawn polyline (its segments near the point's own order).
  double worst = 0;
  std::size_t k = 0;
  for (std::size_t i = 0; i < s.x.size(); i += 7) {
    const double px = x0 + x1 * s.x[i], py = y0 + y1 * s.y[i];
    double best = 1e9;
    for (std::size_t j = k > 40 ? k - 40 : 0; j + 1 < drawn.size() && j < k + 400; ++j) {
      const double dx = drawn[j + 1].first - drawn[j].first, dy = drawn[j + 1].second - drawn[j].second;
      const double len2 = dx * dx + dy * dy;
      const double u = len2 > 0 ? std::clamp(((px - drawn[j].first) * dx + (py - drawn[j].second) * dy) / len2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(px - drawn[j].first - u * dx, py - drawn[j].second - u * dy);
      if (d < best) best = d, k = j;
    }
    worst = std::max(worst, best);
  }
  EXPECT_LT(worst, 0.3 + 0.02) << "px";  // the decimation tolerance, plus the 0.01 px rounding
}

// A plot with no data says why inside its frame, and draws nothing else there.
TEST(SvgPlot, NoDataSaysWhyInThePlot) {
  Plot p = sample_plot();
  for (auto& s : p.series) std::fill(s.y.begin(), s.y.end(), std::numeric_limits<double>::quiet_NaN());
  p.no_data_reason = "not requested; set options.response_curve.time_s to trace it";
  const json g = svg_summary(render(p))["plots"][0];
  EXPECT_TRUE(g["no_data"]);
  EXPECT_NE(g["no_data_text"].get<std::string>().find("options.response_curve.time_s"), std::string::npos);
  EXPECT_TRUE(g["reflines"].empty());
  EXPECT_TRUE(g["markers"].empty());
}

// Every plot's caption names the case, the analysis and the provenance; the footer has the whole hash.
TEST(SvgPlot, CaptionAndFooterCarryTheProvenance) {
  const std::string sha(64, 'a');
  const json s = svg_summary(render({sample_plot(), sample_plot()}, "motion of X", {"Aerobee 150", "motion", "0.1.0", sha}));
  for (const auto& g : s["plots"])
    EXPECT_EQ(g["caption"], "Aerobee 150 · motion · rollres 0.1.0 · request aaaaaaaaaaaa") << g.dump().substr(0, 300);
  ASSERT_EQ(s["footer"].size(), 1u);
  EXPECT_NE(s["footer"][0].get<std::string>().find(sha), std::string::npos);
}

// A series that leaves the axis for values far off it (a spin ratio of 1e7 on an axis to 3):
// the SVG keeps every coordinate within a few pixels of the frame, the visible part is exact
// (the line leaves the frame where it really does), and the PNG shows nothing where the data
// are off the axis (cairo's fixed point wrapped such coordinates back into the frame).
TEST(SvgPlot, DataFarOffTheAxisAreClippedExactlyAndDoNotWrapInThePng) {
  Plot p;
  p.title = "far off";
  p.x_label = "time t (s)";
  p.y_label = "ratio (-)";
  p.include_zero_y = true;
  p.y_clip_max = 3.0;
  Series s{"ratio", {}, {}, Style::line, false};
  for (int i = 0; i <= 100; ++i) {
    s.x.push_back(i);
    s.y.push_back(i <= 30 ? 1.0 : 1e7 * (i - 30));
  }
  p.series = {s};
  const std::string doc = render(p);
  svg_summary(doc);  // well-formed, and its labels clear
  std::smatch m;
  ASSERT_TRUE(std::regex_search(doc, m, std::regex("<polyline[^>]*points=\"([^\"]*)\"")));
  std::vector<std::pair<double, double>> pts;
  std::istringstream in(m[1].str());
  for (std::string xy; in >> xy;) pts.push_back({std::stod(xy.substr(0, xy.find(','))), std::stod(xy.substr(xy.find(',') + 1))});
  EXPECT_FALSE(std::regex_search(m.suffix().str(), std::regex("<polyline"))) << "one run: the rest is off the axis";
  EXPECT_EQ(pts.size(), 32u);  // the 31 points at 1, and where the rise leaves the clip box
  ASSERT_GE(pts.size(), 31u);
  const double margin = 20;    // the clip box: the frame grown by 20 px
  for (const auto& [x, y] : pts) {
    EXPECT_GE(x, detail::kLeft - margin - 1e-6);
    EXPECT_LE(x, detail::kFrameRight + margin + 1e-6);
    EXPECT_GE(y, detail::kTop - margin - 1e-6);
    EXPECT_LE(y, detail::kBottom + margin + 1e-6);
  }
  // From (30, 1) to (31, 1e7) the line reaches the box's top (y = 3.2 on the axis, 20 px above
  // 3) after 2.2 / (1e7 - 1) of the step: 1.3e-4 px to the right of the point at 30.
  EXPECT_NEAR(pts.back().second, detail::kTop - margin, 0.01);
  EXPECT_NEAR(pts.back().first, pts[30].first + 2.2 / (1e7 - 1) * (pts[30].first - pts[29].first), 0.01);
  // The PNG (2 px per SVG px): the series' blue is on the line at 1 and nowhere right of t = 35.
  char name[] = "/tmp/rollres_far_off_XXXXXX";
  const int fd = mkstemp(name);
  ASSERT_GE(fd, 0);
  close(fd);
  { std::ofstream(name, std::ios::binary) << raster::png_from_svg(doc, 2.0); }
  const double right_of = pts[30].first + 5 * (pts[30].first - pts[29].first);
  std::ostringstream cmd;
  cmd << "/usr/bin/python3 -c \"from PIL import Image; im = Image.open('" << name << "').convert('RGB'); "
      << "blue = lambda p: abs(p[0] - 0) + abs(p[1] - 114) + abs(p[2] - 178) < 60; "
      << "print(sum(blue(im.getpixel((x, y))) for x in range(" << int(2 * right_of) << ", " << int(2 * detail::kFrameRight)
      << ") for y in range(" << int(2 * detail::kTop) << ", " << int(2 * detail::kBottom) << ")), "
      << "sum(blue(im.getpixel((x, " << int(2 * pts[10].second) << "))) for x in range(" << int(2 * pts[1].first) << ", "
      << int(2 * pts[29].first) << ")))\"";
  int status = 0;
  const std::string out = rollres::testing::run_command(cmd.str(), &status);
  std::remove(name);
  ASSERT_EQ(status, 0) << out;
  std::istringstream counts(out);
  int stray = -1, on_line = -1;
  counts >> stray >> on_line;
  EXPECT_EQ(stray, 0) << "series pixels where the data are off the axis";
  EXPECT_GT(on_line, 100) << "the check does not see the series' colour at all";
}

TEST(SvgPlot, MalformedXmlIsDetected) {
  // The helper's own truth: a broken document must not pass for SVG.
  EXPECT_THROW(svg_summary("<svg xmlns=\"http://www.w3.org/2000/svg\"><g></svg>"), std::runtime_error);
}

}  // namespace
}  // namespace rollres::api::svg
