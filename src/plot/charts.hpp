// SVG charts for the readable report (docs/plots.md): plain SVG 1.1 text, well-formed XML, no
// scripts, no external resources, so that the same string is a standalone .svg file and an
// element inlined into report.html.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace workability::plot {

/// The chart's size in CSS pixels (also its viewBox).
struct Size {
  double width = 720, height = 440;
};

/// label includes the unit, e.g. "Tz [s]"; min/max: a fixed range, else from the data with nice
/// rounding (either end may be fixed alone).
struct Axis {
  std::string label;
  std::optional<double> min, max;
};

enum class LineStyle { line, step, points, dashed };

/// x[i], y[i] is a point; a NaN or infinite coordinate breaks the line there and is not drawn.
/// step: y[i] holds from x[i] to x[i+1] (a CDF or a histogram outline).
struct Series {
  std::string label;
  std::vector<double> x, y;
  LineStyle style = LineStyle::line;
  /// The palette entry (series_colour) to draw it in; empty: its index among the series. Two
  /// series of one thing (a vessel's P50 and P90) share a colour and differ in style.
  std::optional<std::size_t> colour;
};

/// Background weights drawn as grey-shaded circles whose area is proportional to weight (e.g. a
/// scatter diagram's occurrences at (Tz, Hs)).
struct Bubble {
  double x = 0, y = 0, weight = 0;
};

struct XYChart {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  std::vector<Bubble> bubbles;           // optional background
  std::string bubble_label;              // legend entry for the bubbles, e.g. "occurrence (area)"
  std::vector<double> horizontal_lines;  // optional reference lines (e.g. P = 0.5, 0.9 on a CDF), thin grey dashed
  /// Optional shaded spans of x (e.g. a forecast's workable windows), [from, to] each, drawn
  /// light green behind everything, in the legend as `band_label` when it is not empty.
  std::vector<std::pair<double, double>> bands;
  std::string band_label;
};

/// Throws std::invalid_argument for a chart without any finite point or bubble, x and y of
/// different sizes, a band that is not finite with from < to, a negative or non-finite weight, a fixed axis with min >= max, a size too
/// small to hold the chart.
[[nodiscard]] std::string svg(const XYChart& chart, Size size = {});

/// Values against angle in degrees, in the headings convention (docs/conventions.md): 180 deg
/// (head seas) at the top, 0 deg at the bottom, 90 deg to the right (starboard). The half plane
/// 0..180 when all angles lie in 0..180, else the full circle. Radial axis 0..r_max.
struct PolarSeries {
  std::string label;
  std::vector<double> angle_deg, value;
};
struct PolarChart {
  std::string title;
  std::string radial_label;
  std::optional<double> r_max;
  std::vector<PolarSeries> series;
};
/// Throws std::invalid_argument for no finite point, mismatched sizes, a negative value.
[[nodiscard]] std::string svg(const PolarChart& chart, Size size = {});

/// Grouped bars: one group per category (e.g. start months "Jan".."Dec"), one bar per series in
/// each group; a legend. value[i] is for category i; a NaN value has no bar.
struct BarSeries {
  std::string label;
  std::vector<double> value;
};
struct BarChart {
  std::string title;
  std::vector<std::string> categories;
  Axis y;
  std::string x_label;
  std::vector<BarSeries> series;
};
/// Throws std::invalid_argument for no category, no finite value, value sizes other than the
/// number of categories.
[[nodiscard]] std::string svg(const BarChart& chart, Size size = {});

/// A categorical strip: rows (e.g. headings "180 deg"), columns at x positions (e.g. Tz [s]),
/// each cell coloured by a category name (e.g. the governing criterion), with a legend of the
/// categories in order of first appearance; an empty name means "none" (white with a light
/// border, in the legend as "none" only if it occurs).
struct CategoryStrip {
  std::string title;
  Axis x;
  std::vector<double> x_values;  // strictly increasing, finite
  std::vector<std::string> rows;
  std::vector<std::vector<std::string>> category;  // [row][column]
};
/// Throws std::invalid_argument for no row or column, sizes that do not match, x values not
/// strictly increasing, more categories than the palette tells apart (16).
[[nodiscard]] std::string svg(const CategoryStrip& chart, Size size = {});

/// Text escaped for XML character data and attribute values (& < > " '); control characters
/// that XML 1.0 forbids become spaces.
[[nodiscard]] std::string xml_escape(const std::string& text);

/// The Okabe-Ito colour used for series `index` of a chart ("#0072B2", ...), for report text
/// that refers to a series by colour.
[[nodiscard]] std::string series_colour(std::size_t index);

}  // namespace workability::plot
