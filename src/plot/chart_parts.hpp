// What the four charts share: palette, text metrics, the frame (root <svg>, <title>, heading),
// scales, axes with ticks and the legend. Internal to plot/.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "plot/charts.hpp"
#include "plot/svg_writer.hpp"
#include "plot/ticks.hpp"

namespace workability::plot::detail {

inline constexpr double title_font = 15;
inline constexpr double label_font = 12;  // axis labels and legend
inline constexpr double tick_font = 11;
inline constexpr double legend_row = 18;  // height of one legend row
inline constexpr const char* grid_colour = "#dddddd";
inline constexpr const char* axis_colour = "#333333";
inline constexpr const char* text_colour = "#222222";

/// Okabe-Ito, ordered for lines on white (blue first, yellow last: it is faint as a line).
[[nodiscard]] std::string line_colour(std::size_t index);
/// Okabe-Ito in its own order for filled areas (bars, cells), then the same at half tint;
/// std::invalid_argument beyond 16.
[[nodiscard]] std::string fill_colour(std::size_t index);

/// An estimate of the rendered width of text in a sans-serif font (no font metrics here: 0.6 em
/// per character is a little wider than Arial, DejaVu Sans and Liberation Sans on average, so
/// that layouts made with it do not overlap).
[[nodiscard]] double text_width(const std::string& text, double font_size);

struct Box {
  double left = 0, top = 0, width = 0, height = 0;
  [[nodiscard]] double right() const { return left + width; }
  [[nodiscard]] double bottom() const { return top + height; }
};

/// Data to pixels along one axis; pixels are clamped to +-1e5 so that a point far outside a
/// fixed range is still a short number (it is clipped anyway).
struct Scale {
  double d0 = 0, d1 = 1, p0 = 0, p1 = 1;
  [[nodiscard]] double operator()(double v) const;
};

/// The finite values seen along one axis.
struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v);
  [[nodiscard]] bool empty() const { return lo > hi; }
};

/// Ticks for an axis: the fixed ends of `axis` where given, else the data widened to nice
/// values; as many ticks as fit along length_px without their labels overlapping, up to
/// target intervals (0: one per 80 px along x, 45 px along y).
[[nodiscard]] Ticks axis_ticks(const Extent& data, const Axis& axis, double length_px, bool horizontal, int target = 0);
/// Ticks for a range that must stay as it is (the cells of a strip, a fixed polar radius).
[[nodiscard]] Ticks fixed_ticks(double lo, double hi, double length_px, bool horizontal, int target = 0);
[[nodiscard]] double widest_tick_label(const Ticks& ticks);

void check_size(Size size);
void check_plot_area(const Box& plot);

/// Opens the root <svg> with its <title> first, a white background and the visible title.
void begin_chart(SvgWriter& w, const std::string& title, Size size);
/// Height taken by the visible title (and the gap below it).
[[nodiscard]] double title_height(const std::string& title);

/// Gridlines at the ticks (under the data).
void draw_x_grid(SvgWriter& w, const Box& plot, const Scale& sx, const Ticks& ticks);
void draw_y_grid(SvgWriter& w, const Box& plot, const Scale& sy, const Ticks& ticks);
/// Axis line, tick marks, tick labels and the axis label below the plot.
void draw_x_axis(SvgWriter& w, const Box& plot, const Scale& sx, const Ticks& ticks, const std::string& label);
/// Axis line, tick marks, tick labels and the rotated axis label at label_x.
void draw_y_axis(SvgWriter& w, const Box& plot, const Scale& sy, const Ticks& ticks, const std::string& label,
                 double label_x);
/// Height below the plot that draw_x_axis uses.
inline constexpr double x_axis_height = 6 + tick_font + 10 + label_font + 8;

/// A nested <svg> viewport over the plot area: it clips what is drawn inside to the plot without
/// a clipPath, whose id would clash between charts inlined in one page.
void open_clip(SvgWriter& w, const Box& plot);

enum class Swatch { line, dashed, step, marker, box, none_box, bubble };
struct LegendEntry {
  std::string label;
  std::string colour;
  Swatch swatch = Swatch::line;
};
/// Entries laid out in rows left to right, wrapping at width; each is a swatch and its label.
struct LegendLayout {
  std::vector<double> x, y;  // of each entry, relative to the legend's top left
  double height = 0;
};
[[nodiscard]] LegendLayout layout_legend(const std::vector<LegendEntry>& entries, double width);
void draw_legend(SvgWriter& w, const std::vector<LegendEntry>& entries, const LegendLayout& layout, double left,
                 double top);

}  // namespace workability::plot::detail
