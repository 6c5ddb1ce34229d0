#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <regex>
#include <stdexcept>

#include "plot/chart_parts.hpp"
#include "plot/charts.hpp"
#include "plot/svg_writer.hpp"
#include "plot/ticks.hpp"
#include "xml_check.hpp"

using namespace workability::plot;
using workability::test::count_elements;
using workability::test::xml_error;

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

XYChart cdf_chart() {
  XYChart c;
  c.title = "Duration of the lift";
  c.x = {"duration [h]", {}, {}};
  c.y = {"P(duration <= t) [-]", 0.0, 1.0};
  c.series.push_back({"exact", {0, 10, 20, 30, 40}, {0, 0.3, 0.6, 0.9, 1.0}, LineStyle::step, std::nullopt});
  c.series.push_back({"Monte Carlo", {0, 10, 20, 30, 40}, {0, 0.32, 0.58, 0.91, 1.0}, LineStyle::dashed, std::nullopt});
  c.series.push_back({"replay", {5, 15, 25}, {0.1, 0.5, 0.8}, LineStyle::points, std::nullopt});
  c.horizontal_lines = {0.5, 0.9};
  return c;
}

XYChart scatter_chart() {
  XYChart c;
  c.title = "Limiting Hs on the scatter diagram";
  c.x = {"Tz [s]", {}, {}};
  c.y = {"Hs [m]", {}, {}};
  for (int tz = 4; tz <= 12; ++tz)
    for (int k = 1; k <= 8; ++k) c.bubbles.push_back({tz + 0.5, k * 0.5 - 0.25, std::exp(-std::abs(tz - 7) - k * 0.4)});
  c.bubble_label = "occurrence (area)";
  c.series.push_back({"limiting Hs, 180 deg", {4, 6, 8, 10, 12}, {2.1, 2.6, 3.0, 2.4, 2.2}, LineStyle::line, std::nullopt});
  return c;
}

PolarChart polar_chart() {
  PolarChart c;
  c.title = "Workability over headings";
  c.radial_label = "workability [%]";
  c.series.push_back({"crane lift", {0, 30, 60, 90, 120, 150, 180}, {92, 88, 71, 55, 74, 86, 90}});
  c.series.push_back({"ROV launch", {0, 30, 60, 90, 120, 150, 180}, {95, 90, 80, 62, 79, 91, 94}});
  return c;
}

BarChart bar_chart() {
  BarChart c;
  c.title = "Expected duration by start month";
  c.categories = {"Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  c.y = {"mean duration [h]", {}, {}};
  c.x_label = "start month";
  c.series.push_back({"P50", {40, 38, 30, 22, 15, 12, 11, 12, 18, 26, 34, 41}});
  c.series.push_back({"P90", {90, 85, 66, 44, 30, 22, 20, 24, 38, 58, 80, not_a_number}});
  return c;
}

CategoryStrip strip_chart() {
  CategoryStrip c;
  c.title = "Governing criterion";
  c.x = {"Tz [s]", {}, {}};
  c.x_values = {4, 5, 6, 7, 8, 9, 10};
  c.rows = {"180 deg", "150 deg", "120 deg"};
  c.category = {{"roll", "roll", "pitch", "pitch", "", "", ""},
                {"roll", "pitch", "pitch", "crane tip", "crane tip", "", ""},
                {"roll", "roll", "crane tip", "crane tip", "crane tip", "crane tip", ""}};
  return c;
}

void expect_well_formed(const std::string& svg_text) {
  const auto error = xml_error(svg_text);
  EXPECT_FALSE(error.has_value()) << *error << "\n" << svg_text;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The text of the <title> that must be the root's first child.
std::string first_child_title(const std::string& svg_text) {
  const std::regex re(R"(^<svg [^>]*>\s*<title>([^<]*)</title>)");
  std::smatch m;
  return std::regex_search(svg_text, m, re) ? m[1].str() : std::string("(no title first)");
}

struct Point {
  double x, y;
};
std::vector<Point> circle_centres(const std::string& svg_text) {
  std::vector<Point> out;
  const std::regex re(R"re(<circle cx="([-0-9.]+)" cy="([-0-9.]+)")re");
  for (auto it = std::sregex_iterator(svg_text.begin(), svg_text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({std::stod((*it)[1].str()), std::stod((*it)[2].str())});
  return out;
}

}  // namespace

// --- the checker itself --------------------------------------------------------------------

TEST(XmlCheck, AcceptsWellFormedDocuments) {
  EXPECT_EQ(xml_error("<a/>"), std::nullopt);
  EXPECT_EQ(xml_error("<a x=\"1\" y='2'><b>t &amp; &lt; &gt; &quot; &apos; &#176; &#xB0;</b><c/></a>\n"), std::nullopt);
  EXPECT_EQ(xml_error("<!DOCTYPE html>\n<!-- c -->\n<html><body><svg xmlns=\"x\"><title>a > b</title></svg></body></html>"),
            std::nullopt);
  EXPECT_EQ(xml_error("<?xml version=\"1.0\"?><a><![CDATA[ <&> ]]></a>"), std::nullopt);
}

TEST(XmlCheck, RejectsBrokenXml) {
  const auto rejects = [](const std::string& text, const std::string& what) {
    const auto e = xml_error(text);
    EXPECT_TRUE(e.has_value()) << "accepted: " << text;
    if (e) {
      EXPECT_TRUE(contains(*e, what)) << *e;
    }
  };
  rejects("<a><b></a>", "does not close <b>");
  rejects("<a><b></b>", "<a> is not closed");
  rejects("<a><b><c></b></c></a>", "does not close <c>");
  rejects("<a x=1/>", "not quoted");
  rejects("<a>this & that</a>", "bare '&'");
  rejects("<a x=\"this & that\"/>", "bare '&'");
  rejects("<a>1 < 2</a>", "'<' in text");
  rejects("<a x=\"1 < 2\"/>", "'<' in an attribute value");
  rejects("<a x=\"1\" x=\"2\"/>", "repeated");
  rejects("<a x=\"1\"y=\"2\"/>", "separated by whitespace");
  rejects("<a>&nbsp;</a>", "unknown entity");
  rejects("<a/><b/>", "after the root");
  rejects("text<a/>", "before the root");
  rejects("", "no root");
}

TEST(XmlCheck, NamesTheLineOfTheProblem) {
  const auto e = xml_error("<a>\n<b>\n</c>\n</a>");
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(contains(*e, "line 3")) << *e;
}

TEST(XmlCheck, CountsStartTagsByName) {
  const std::string t = "<g><circle r=\"1\"/><circles/><circle>\n</circle><circle\n/></g>";
  EXPECT_EQ(count_elements(t, "circle"), 3u);
  EXPECT_EQ(count_elements(t, "circles"), 1u);
  EXPECT_EQ(count_elements(t, "rect"), 0u);
}

// --- ticks and numbers ----------------------------------------------------------------------

TEST(Ticks, NiceStepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(nice_step(1.46), 2);
  EXPECT_DOUBLE_EQ(nice_step(0.186), 0.2);
  EXPECT_DOUBLE_EQ(nice_step(0.2), 0.2);
  EXPECT_DOUBLE_EQ(nice_step(3), 5);
  EXPECT_DOUBLE_EQ(nice_step(7), 10);
  EXPECT_DOUBLE_EQ(nice_step(1000), 1000);
  EXPECT_DOUBLE_EQ(nice_step(0.0013), 0.002);
  EXPECT_THROW((void)nice_step(0), std::invalid_argument);
}

TEST(Ticks, HandCases) {
  const Ticks a = nice_ticks(0, 7.3, 5);
  EXPECT_EQ(a.values, (std::vector<double>{0, 2, 4, 6, 8}));
  EXPECT_EQ(a.lo, 0);
  EXPECT_EQ(a.hi, 8);
  const Ticks b = nice_ticks(0, 0.93, 5);
  EXPECT_EQ(b.values, (std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1.0}));  // exact: k x 2 / 10
  EXPECT_EQ(b.decimals, 1);
  const Ticks c = nice_ticks(-3.2, 4.1, 4);
  EXPECT_EQ(c.values, (std::vector<double>{-4, -2, 0, 2, 4, 6}));
  const Ticks d = ticks_within(0.5, 9.5, 5);
  EXPECT_EQ(d.values, (std::vector<double>{2, 4, 6, 8}));
  EXPECT_EQ(d.lo, 0.5);
  const Ticks e = nice_ticks(0, 0, 5);  // one value: an axis around it
  EXPECT_EQ(e.lo, 0);
  EXPECT_EQ(e.hi, 1);
}

TEST(Ticks, LabelsShowTheStepWithoutNoise) {
  EXPECT_EQ(tick_label(0.6000000000000001, 1), "0.6");
  EXPECT_EQ(tick_label(-0.0, 1), "0");
  EXPECT_EQ(tick_label(10, 0), "10");
  EXPECT_EQ(tick_label(0.05, 2), "0.05");
}

TEST(Ticks, XTickLabelsDoNotOverlapOnANarrowAxis) {
  using namespace workability::plot::detail;
  for (const double length : {120.0, 200.0, 400.0, 700.0}) {
    Extent e;
    e.add(0);
    e.add(1234567);
    const Ticks t = axis_ticks(e, Axis{}, length, true);
    const double step_px = length * t.step / (t.hi - t.lo);
    EXPECT_GE(step_px, widest_tick_label(t)) << length;
    EXPECT_GE(t.values.size(), 2u);
  }
}

TEST(SvgWriter, NumbersHaveAtMostTwoDecimals) {
  EXPECT_EQ(format_number(1.0), "1");
  EXPECT_EQ(format_number(2.5), "2.5");
  EXPECT_EQ(format_number(3.14159), "3.14");
  EXPECT_EQ(format_number(-0.001), "0");
  EXPECT_EQ(format_number(720), "720");
  EXPECT_THROW((void)format_number(not_a_number), std::logic_error);
  EXPECT_THROW((void)format_number(std::numeric_limits<double>::infinity()), std::logic_error);
}

TEST(SvgWriter, EscapesTheFiveCharacters) {
  EXPECT_EQ(xml_escape("Hs < 2 m & more"), "Hs &lt; 2 m &amp; more");
  EXPECT_EQ(xml_escape("a \"b\" 'c' >"), "a &quot;b&quot; &apos;c&apos; &gt;");
  EXPECT_EQ(xml_escape(std::string("bell\x07")), "bell ");
  EXPECT_EQ(xml_error("<t>" + xml_escape("Hs < 2 m & \"more\" 'x'") + "</t>"), std::nullopt);
}

TEST(SvgWriter, RefusesToReturnOpenElements) {
  SvgWriter w;
  w.open("svg");
  EXPECT_THROW((void)w.str(), std::logic_error);
  w.close();
  EXPECT_EQ(w.str(), "<svg>\n</svg>\n");
}

// --- XY chart -------------------------------------------------------------------------------

TEST(XYChart, IsAWellFormedSvgWithTitleAxesAndLegend) {
  const std::string s = svg(cdf_chart());
  expect_well_formed(s);
  EXPECT_TRUE(s.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_TRUE(contains(s, "width=\"720\" height=\"440\" viewBox=\"0 0 720 440\""));
  EXPECT_EQ(first_child_title(s), "Duration of the lift");
  EXPECT_TRUE(contains(s, "font-family=\"sans-serif\""));
  EXPECT_TRUE(contains(s, ">duration [h]</text>"));
  EXPECT_TRUE(contains(s, ">P(duration &lt;= t) [-]</text>"));
  for (const char* label : {">exact</text>", ">Monte Carlo</text>", ">replay</text>"}) EXPECT_TRUE(contains(s, label)) << label;
  EXPECT_FALSE(contains(s, "<?xml"));
  EXPECT_FALSE(contains(s, "<script"));
  EXPECT_FALSE(contains(s, "href"));
  EXPECT_FALSE(contains(s, "url("));
}

TEST(XYChart, HasOneMarkPerSeriesPointAndBubble) {
  const std::string s = svg(cdf_chart());
  EXPECT_EQ(count_elements(s, "path"), 2u);    // the step and the dashed line
  EXPECT_EQ(count_elements(s, "circle"), 3u + 1u);  // replay's points and its legend marker
  EXPECT_TRUE(contains(s, "stroke-dasharray=\"6 4\""));
  // The reference lines: thin grey dashed, labelled in the right margin.
  std::size_t dashed_grey = 0;
  const std::string reference_style = "stroke=\"#888888\" stroke-width=\"1\" stroke-dasharray=\"4 3\"";
  for (auto k = s.find(reference_style); k != std::string::npos; k = s.find(reference_style, k + 1))
    ++dashed_grey;
  EXPECT_EQ(dashed_grey, 2u);
  EXPECT_TRUE(contains(s, ">0.5</text>"));
  EXPECT_TRUE(contains(s, ">0.9</text>"));

  const XYChart scatter = scatter_chart();
  const std::string t = svg(scatter);
  expect_well_formed(t);
  EXPECT_EQ(count_elements(t, "circle"), scatter.bubbles.size() + 1);  // and the legend's bubble
  EXPECT_EQ(count_elements(t, "path"), 1u);
  EXPECT_TRUE(contains(t, ">occurrence (area)</text>"));
}

TEST(XYChart, BubbleAreasAreProportionalToWeight) {
  XYChart c;
  c.x = {"Tz [s]", {}, {}};
  c.y = {"Hs [m]", {}, {}};
  c.bubbles = {{5, 1, 1.0}, {6, 1, 4.0}, {7, 1, 0.0}};
  const std::string s = svg(c);
  const std::regex re(R"re(<circle cx="[-0-9.]+" cy="[-0-9.]+" r="([0-9.]+)")re");
  std::vector<double> r;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), re); it != std::sregex_iterator(); ++it)
    r.push_back(std::stod((*it)[1].str()));
  ASSERT_EQ(r.size(), 2u);  // weight 0 has no circle
  EXPECT_NEAR(r[1] / r[0], 2.0, 0.02);
}

TEST(XYChart, LabelsAreEscaped) {
  XYChart c = cdf_chart();
  c.title = "Hs < 2 m & more";
  c.x.label = "x \"quoted\" 'a'";
  c.series[0].label = "Hs < 2 m & more";
  const std::string s = svg(c);
  expect_well_formed(s);
  EXPECT_EQ(first_child_title(s), "Hs &lt; 2 m &amp; more");
  EXPECT_TRUE(contains(s, ">Hs &lt; 2 m &amp; more</text>"));
  EXPECT_TRUE(contains(s, ">x &quot;quoted&quot; &apos;a&apos;</text>"));
  EXPECT_FALSE(contains(s, "Hs < 2"));
}

TEST(XYChart, NonFinitePointsAreSkippedAndBreakTheLine) {
  XYChart c;
  c.x = {"x [-]", {}, {}};
  c.y = {"y [-]", {}, {}};
  const double inf = std::numeric_limits<double>::infinity();
  c.series.push_back({"broken", {0, 1, 2, 3, 4, 5}, {1, 2, not_a_number, 3, inf, 4}, LineStyle::line, std::nullopt});
  const std::string s = svg(c);
  expect_well_formed(s);
  for (const char* bad : {"nan", "NaN", "inf"}) EXPECT_FALSE(contains(s, bad)) << bad;
  const std::regex re(R"re(<path d="([^"]*)")re");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(s, m, re));
  const std::string d = m[1].str();
  EXPECT_EQ(std::count(d.begin(), d.end(), 'M'), 3);  // three pieces: 0-1, 3, 5
}

TEST(XYChart, CoordinatesHaveAtMostTwoDecimals) {
  for (const std::string& s : {svg(cdf_chart()), svg(scatter_chart()), svg(polar_chart()), svg(bar_chart()),
                               svg(strip_chart()), svg(cdf_chart(), Size{333.333, 271.717})}) {
    const std::regex re(R"(\d\.\d{3,})");
    std::smatch m;
    EXPECT_FALSE(std::regex_search(s, m, re)) << m.str();
  }
}

TEST(XYChart, FixedAxisRangeIsKept) {
  XYChart c = cdf_chart();
  c.x.min = 0;
  c.x.max = 100;
  const std::string s = svg(c);
  EXPECT_TRUE(contains(s, ">100</text>"));
  EXPECT_TRUE(contains(s, ">1.0</text>"));  // y fixed 0..1
  c.x.max = -1;
  EXPECT_THROW((void)svg(c), std::invalid_argument);
}

TEST(XYChart, EmptyOrMismatchedChartsThrow) {
  EXPECT_THROW((void)svg(XYChart{}), std::invalid_argument);
  XYChart c;
  c.series.push_back({"no points", {}, {}, LineStyle::line, std::nullopt});
  EXPECT_THROW((void)svg(c), std::invalid_argument);
  c.series[0] = {"only NaN", {not_a_number, 1}, {1, not_a_number}, LineStyle::line, std::nullopt};
  EXPECT_THROW((void)svg(c), std::invalid_argument);
  c.series[0] = {"mismatched", {1, 2, 3}, {1, 2}, LineStyle::line, std::nullopt};
  EXPECT_THROW((void)svg(c), std::invalid_argument);
  XYChart b;
  b.bubbles = {{1, 1, -1}};
  EXPECT_THROW((void)svg(b), std::invalid_argument);
  EXPECT_THROW((void)svg(cdf_chart(), Size{50, 50}), std::invalid_argument);
}

// --- polar chart ----------------------------------------------------------------------------

TEST(PolarChart, HalfPlaneWithHeadSeasAtTheTop) {
  const std::string s = svg(polar_chart());
  expect_well_formed(s);
  EXPECT_EQ(first_child_title(s), "Workability over headings");
  EXPECT_TRUE(contains(s, ">workability [%]</text>"));
  EXPECT_TRUE(contains(s, ">crane lift</text>"));
  EXPECT_TRUE(contains(s, ">ROV launch</text>"));
  EXPECT_EQ(count_elements(s, "path"), 2u);
  EXPECT_EQ(count_elements(s, "circle"), 14u);  // a marker per heading
  EXPECT_TRUE(contains(s, ">180\xC2\xB0 head</text>"));
  EXPECT_TRUE(contains(s, ">90\xC2\xB0 beam</text>"));
  EXPECT_FALSE(contains(s, ">270\xC2\xB0"));
}

TEST(PolarChart, OrientationFollowsTheHeadingConvention) {
  PolarChart c;
  c.radial_label = "Hs [m]";
  c.series.push_back({"limit", {0, 90, 180}, {2, 2, 2}});
  const auto p = circle_centres(svg(c));
  ASSERT_EQ(p.size(), 3u);
  EXPECT_GT(p[0].y, p[2].y);  // 0 deg below 180 deg (screen y grows downwards)
  EXPECT_NEAR(p[0].x, p[2].x, 0.01);
  EXPECT_GT(p[1].x, p[0].x);  // 90 deg to the right
  EXPECT_NEAR(p[1].y, (p[0].y + p[2].y) / 2, 0.01);
}

TEST(PolarChart, FullCircleWhenAnAngleLiesBeyond180) {
  PolarChart c;
  c.radial_label = "Hs [m]";
  c.r_max = 4;
  c.series.push_back({"limit", {0, 90, 180, 270}, {2, 3, 2, 1}});
  const std::string s = svg(c);
  expect_well_formed(s);
  EXPECT_TRUE(contains(s, ">270\xC2\xB0 beam</text>"));
  EXPECT_TRUE(contains(s, ">4</text>"));  // r_max is the outer ring
  const auto p = circle_centres(s);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_LT(p[3].x, p[0].x);  // 270 deg to the left (port)
}

TEST(PolarChart, EmptyOrMismatchedChartsThrow) {
  EXPECT_THROW((void)svg(PolarChart{}), std::invalid_argument);
  PolarChart c;
  c.series.push_back({"mismatched", {0, 90}, {1}});
  EXPECT_THROW((void)svg(c), std::invalid_argument);
  c.series[0] = {"negative", {0, 90}, {1, -1}};
  EXPECT_THROW((void)svg(c), std::invalid_argument);
  c.series[0] = {"nan", {0, 90}, {not_a_number, not_a_number}};
  EXPECT_THROW((void)svg(c), std::invalid_argument);
}

// --- bar chart ------------------------------------------------------------------------------

TEST(BarChart, OneRectPerFiniteValue) {
  const BarChart c = bar_chart();
  const std::string s = svg(c);
  expect_well_formed(s);
  EXPECT_EQ(first_child_title(s), "Expected duration by start month");
  // The background, 12 + 11 bars (one value is NaN), two legend swatches.
  EXPECT_EQ(count_elements(s, "rect"), 1u + 23u + 2u);
  for (const auto& m : c.categories) EXPECT_TRUE(contains(s, ">" + m + "</text>")) << m;
  EXPECT_TRUE(contains(s, ">mean duration [h]</text>"));
  EXPECT_TRUE(contains(s, ">start month</text>"));
  EXPECT_TRUE(contains(s, ">P50</text>"));
  EXPECT_TRUE(contains(s, ">P90</text>"));
  EXPECT_FALSE(contains(s, "rotate(-45"));  // the months fit upright
}

TEST(BarChart, LongCategoriesAreSlantedNotDropped) {
  BarChart c = bar_chart();
  for (auto& m : c.categories) m = "month of " + m + " (start)";
  const std::string s = svg(c);
  expect_well_formed(s);
  EXPECT_TRUE(contains(s, "rotate(-45"));
  EXPECT_TRUE(contains(s, ">month of Dec (start)</text>"));
}

TEST(BarChart, EmptyOrMismatchedChartsThrow) {
  EXPECT_THROW((void)svg(BarChart{}), std::invalid_argument);
  BarChart c = bar_chart();
  c.series[1].value.pop_back();
  EXPECT_THROW((void)svg(c), std::invalid_argument);
  BarChart d;
  d.categories = {"Jan"};
  d.series.push_back({"all NaN", {not_a_number}});
  EXPECT_THROW((void)svg(d), std::invalid_argument);
}

// --- category strip -------------------------------------------------------------------------

TEST(CategoryStrip, OneCellPerRowAndColumnAndALegendOfCategories) {
  const CategoryStrip c = strip_chart();
  const std::string s = svg(c);
  expect_well_formed(s);
  EXPECT_EQ(first_child_title(s), "Governing criterion");
  // The background, 3 x 7 cells, legend swatches for roll, pitch, crane tip and none.
  EXPECT_EQ(count_elements(s, "rect"), 1u + 21u + 4u);
  for (const char* label : {">roll</text>", ">pitch</text>", ">crane tip</text>", ">none</text>", ">180 deg</text>",
                            ">120 deg</text>", ">Tz [s]</text>"})
    EXPECT_TRUE(contains(s, label)) << label;
}

TEST(CategoryStrip, NoneIsInTheLegendOnlyWhenItOccurs) {
  CategoryStrip c = strip_chart();
  for (auto& row : c.category)
    for (auto& cell : row)
      if (cell.empty()) cell = "roll";
  const std::string s = svg(c);
  EXPECT_FALSE(contains(s, ">none</text>"));
  EXPECT_EQ(count_elements(s, "rect"), 1u + 21u + 3u);
}

TEST(CategoryStrip, BadShapesThrow) {
  EXPECT_THROW((void)svg(CategoryStrip{}), std::invalid_argument);
  CategoryStrip c = strip_chart();
  c.category[1].pop_back();
  EXPECT_THROW((void)svg(c), std::invalid_argument);
  c = strip_chart();
  c.rows.pop_back();
  EXPECT_THROW((void)svg(c), std::invalid_argument);
  c = strip_chart();
  c.x_values[3] = c.x_values[2];
  EXPECT_THROW((void)svg(c), std::invalid_argument);
}

// --- shared layout --------------------------------------------------------------------------

TEST(Legend, EntriesInARowDoNotOverlapAndFitTheWidth) {
  using namespace workability::plot::detail;
  std::vector<LegendEntry> entries;
  for (int i = 0; i < 9; ++i) entries.push_back({"series number " + std::to_string(i), line_colour(0), Swatch::line});
  const double width = 400;
  const LegendLayout l = layout_legend(entries, width);
  ASSERT_EQ(l.x.size(), entries.size());
  EXPECT_GT(l.height, legend_row);  // wrapped
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double right = l.x[i] + 30 + text_width(entries[i].label, label_font);
    EXPECT_LE(right, width) << i;
    if (i > 0 && l.y[i] == l.y[i - 1]) {
      EXPECT_GE(l.x[i], l.x[i - 1] + 30 + text_width(entries[i - 1].label, label_font)) << i;
    }
  }
}

TEST(Palette, OkabeIto) {
  EXPECT_EQ(series_colour(0), "#0072B2");
  EXPECT_EQ(series_colour(1), "#D55E00");
  EXPECT_EQ(series_colour(8), series_colour(0));
}

TEST(Charts, InlineIntoAnXhtmlPage) {
  const std::string page = "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\"><head><meta charset=\"utf-8\"/>"
                           "<title>report</title></head><body>\n" +
                           svg(cdf_chart()) + svg(scatter_chart()) + svg(polar_chart()) + svg(bar_chart()) +
                           svg(strip_chart()) + "</body></html>\n";
  EXPECT_EQ(xml_error(page), std::nullopt);
  EXPECT_EQ(count_elements(page, "svg"), 5u + 4u);  // each chart and the clipping viewport of all but the polar one
}

TEST(XYChart, SeriesMayShareAColourAndDifferInStyle) {
  XYChart c;
  c.title = "P50 and P90";
  c.x = {"Month [-]", 1.0, 12.0};
  c.y = {"Duration [h]", 0.0, std::nullopt};
  c.series.push_back({"a P90", {1, 2, 3}, {3, 4, 5}, LineStyle::line, 1});
  c.series.push_back({"a P50", {1, 2, 3}, {2, 3, 4}, LineStyle::dashed, 1});
  const std::string svg = workability::plot::svg(c);
  const std::string colour = workability::plot::series_colour(1);
  std::size_t count = 0;
  for (auto at = svg.find("stroke=\"" + colour + "\""); at != std::string::npos; at = svg.find("stroke=\"" + colour + "\"", at + 1)) ++count;
  EXPECT_GE(count, 4u) << "two lines and two legend swatches in the one colour";
  EXPECT_EQ(svg.find("stroke=\"" + workability::plot::series_colour(0) + "\""), std::string::npos);
}

TEST(XYChart, BandsShadeTheirSpansOfXInProportionAndAreInTheLegend) {
  XYChart c;
  c.x = {"hours [h]", 0.0, 10.0};
  c.y = {"utilisation [-]", 0.0, 2.0};
  c.series.push_back({"heave", {0, 5, 10}, {0.5, 1.5, 0.5}, LineStyle::line, std::nullopt});
  c.bands = {{2.0, 4.0}, {6.0, 7.0}};
  c.band_label = "workable window";
  const std::string s = svg(c);
  expect_well_formed(s);
  EXPECT_TRUE(contains(s, ">workable window</text>"));
  const auto g = s.find("<g fill=\"#cdeee3\"");
  ASSERT_NE(g, std::string::npos);
  const std::string group = s.substr(g, s.find("</g>", g) - g);
  const std::regex rect("<rect x=\"([0-9.]+)\" y=\"[0-9.]+\" width=\"([0-9.]+)\"");
  std::vector<double> x, width;
  for (auto it = std::sregex_iterator(group.begin(), group.end(), rect); it != std::sregex_iterator(); ++it) {
    x.push_back(std::stod((*it)[1]));
    width.push_back(std::stod((*it)[2]));
  }
  ASSERT_EQ(x.size(), 2u);
  EXPECT_NEAR(width[0] / width[1], 2.0, 1e-3);  // 2 h against 1 h
  EXPECT_NEAR((x[1] - x[0]) / width[1], 4.0, 1e-3);  // from 2 h to 6 h
  c.bands = {{3.0, 3.0}};
  EXPECT_THROW((void)svg(c), std::invalid_argument);
}
