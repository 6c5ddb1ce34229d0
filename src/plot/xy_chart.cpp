// The XY chart: lines, steps, points, optional bubbles behind them and reference lines.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plot/chart_parts.hpp"

namespace workability::plot {
namespace {

using namespace detail;

bool finite_point(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

// Okabe-Ito's bluish green, pale: the workable windows behind the lines.
constexpr const char* band_colour = "#cdeee3";

void check_data(const XYChart& chart) {
  bool any = false;
  for (const auto& s : chart.series) {
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("plot: series \"" + s.label + "\" has " + std::to_string(s.x.size()) + " x and " +
                                  std::to_string(s.y.size()) + " y values");
    for (std::size_t i = 0; i < s.x.size(); ++i) any = any || finite_point(s.x[i], s.y[i]);
  }
  for (const auto& b : chart.bubbles) {
    if (!std::isfinite(b.weight) || b.weight < 0)
      throw std::invalid_argument("plot: a bubble weight must be finite and >= 0");
    any = any || (finite_point(b.x, b.y) && b.weight > 0);
  }
  if (!any) throw std::invalid_argument("plot: the chart \"" + chart.title + "\" has no finite point");
  for (const auto& [from, to] : chart.bands)
    if (!std::isfinite(from) || !std::isfinite(to) || !(from < to))
      throw std::invalid_argument("plot: a band must be finite with from < to");
}

// The smallest gap between distinct values (0 if there is only one): bubbles on a grid get
// half of it as room around them, so that neighbours and the axes do not cut them.
double smallest_gap(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  double gap = 0;
  for (std::size_t i = 1; i < v.size(); ++i) gap = gap == 0 ? v[i] - v[i - 1] : std::min(gap, v[i] - v[i - 1]);
  return gap;
}

struct BubbleGrid {
  std::vector<Bubble> drawn;  // finite, weight > 0
  double gap_x = 0, gap_y = 0, max_weight = 0;
};

BubbleGrid bubble_grid(const std::vector<Bubble>& bubbles) {
  BubbleGrid g;
  std::vector<double> xs, ys;
  for (const auto& b : bubbles) {
    if (!finite_point(b.x, b.y) || b.weight <= 0) continue;
    g.drawn.push_back(b);
    xs.push_back(b.x);
    ys.push_back(b.y);
    g.max_weight = std::max(g.max_weight, b.weight);
  }
  g.gap_x = smallest_gap(xs);
  g.gap_y = smallest_gap(ys);
  return g;
}

void extents(const XYChart& chart, const BubbleGrid& g, Extent& ex, Extent& ey) {
  for (const auto& s : chart.series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (finite_point(s.x[i], s.y[i])) {
        ex.add(s.x[i]);
        ey.add(s.y[i]);
      }
  for (const auto& b : g.drawn) {
    ex.add(b.x - g.gap_x / 2);
    ex.add(b.x + g.gap_x / 2);
    ey.add(b.y - g.gap_y / 2);
    ey.add(b.y + g.gap_y / 2);
  }
  for (const double h : chart.horizontal_lines) ey.add(h);
  for (const auto& [from, to] : chart.bands) {
    ex.add(from);
    ex.add(to);
  }
}

Swatch swatch_of(LineStyle style) {
  switch (style) {
    case LineStyle::line: return Swatch::line;
    case LineStyle::step: return Swatch::step;
    case LineStyle::points: return Swatch::marker;
    case LineStyle::dashed: return Swatch::dashed;
  }
  return Swatch::line;
}

std::vector<LegendEntry> legend_entries(const XYChart& chart) {
  std::vector<LegendEntry> entries;
  if (!chart.bubbles.empty() && !chart.bubble_label.empty())
    entries.push_back({chart.bubble_label, "#999999", Swatch::bubble});
  if (!chart.bands.empty() && !chart.band_label.empty()) entries.push_back({chart.band_label, band_colour, Swatch::box});
  for (std::size_t i = 0; i < chart.series.size(); ++i)
    if (!chart.series[i].label.empty())
      entries.push_back({chart.series[i].label, line_colour(chart.series[i].colour.value_or(i)), swatch_of(chart.series[i].style)});
  return entries;
}

void draw_bubbles(SvgWriter& w, const BubbleGrid& g, const Scale& sx, const Scale& sy) {
  if (g.drawn.empty()) return;
  // Area proportional to weight; the largest as big as the grid lets it be without touching
  // its neighbours.
  double room = 20;
  if (g.gap_x > 0) room = std::min(room, std::abs(sx(g.gap_x) - sx(0)) / 2);
  if (g.gap_y > 0) room = std::min(room, std::abs(sy(g.gap_y) - sy(0)) / 2);
  room = std::max(room, 2.0);
  w.open("g", {attr("fill", "#999999"), attr("fill-opacity", 0.5), attr("stroke", "#777777"), attr("stroke-width", 0.5)});
  for (const auto& b : g.drawn)
    w.empty("circle", {attr("cx", sx(b.x)), attr("cy", sy(b.y)), attr("r", room * std::sqrt(b.weight / g.max_weight))});
  w.close();
}

void draw_bands(SvgWriter& w, const XYChart& chart, const Box& plot, const Scale& sx) {
  if (chart.bands.empty()) return;
  w.open("g", {attr("fill", band_colour), attr("stroke", "none")});
  for (const auto& [from, to] : chart.bands) {
    const double x0 = std::max(plot.left, sx(from)), x1 = std::min(plot.right(), sx(to));
    if (x1 > x0) w.empty("rect", {attr("x", x0), attr("y", plot.top), attr("width", x1 - x0), attr("height", plot.height)});
  }
  w.close();
}

void draw_reference_lines(SvgWriter& w, const XYChart& chart, const Box& plot, const Scale& sy) {
  for (const double h : chart.horizontal_lines) {
    if (!std::isfinite(h)) continue;
    w.empty("line", {attr("x1", plot.left), attr("y1", sy(h)), attr("x2", plot.right()), attr("y2", sy(h)),
                     attr("stroke", "#888888"), attr("stroke-width", 1), attr("stroke-dasharray", "4 3")});
  }
}

// The value of a reference line with the decimals it needs (0.5, 0.95, 10), at most 4.
std::string reference_label(double h) {
  for (int d = 0; d < 4; ++d)
    if (std::abs(std::round(h * std::pow(10.0, d)) - h * std::pow(10.0, d)) < 1e-6) return tick_label(h, d);
  return tick_label(h, 4);
}

double reference_label_width(const XYChart& chart) {
  double w = 0;
  for (const double h : chart.horizontal_lines)
    if (std::isfinite(h)) w = std::max(w, text_width(reference_label(h), tick_font));
  return w;
}

// Their values in the right margin, outside the data; one too close to the previous is left out.
void label_reference_lines(SvgWriter& w, const XYChart& chart, const Box& plot, const Scale& sy, const Ticks& ticks) {
  double last_y = -1e9;
  std::vector<double> hs(chart.horizontal_lines);
  std::erase_if(hs, [&](double h) { return !std::isfinite(h) || h < ticks.lo || h > ticks.hi; });
  std::sort(hs.begin(), hs.end(), std::greater<>());
  for (const double h : hs) {
    const double y = sy(h);
    if (y - last_y < tick_font * 1.2) continue;
    w.text("text", {attr("x", plot.right() + 4), attr("y", y + tick_font * 0.35), attr("font-size", tick_font),
                    attr("fill", "#666666")},
           reference_label(h));
    last_y = y;
  }
}

void draw_line_series(SvgWriter& w, const Series& s, std::size_t index, const Scale& sx, const Scale& sy) {
  PathData d;
  bool pen_down = false, lone = false;
  double prev_y = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!finite_point(s.x[i], s.y[i])) {
      if (lone) d.line_to(sx(s.x[i - 1]), sy(s.y[i - 1]));  // a point between gaps shows as a dot (round cap)
      pen_down = lone = false;
      continue;
    }
    const double px = sx(s.x[i]), py = sy(s.y[i]);
    if (!pen_down) {
      d.move_to(px, py);
      lone = true;
    } else {
      if (s.style == LineStyle::step) d.line_to(px, prev_y);
      d.line_to(px, py);
      lone = false;
    }
    pen_down = true;
    prev_y = py;
  }
  if (lone) d.line_to(sx(s.x.back()), sy(s.y.back()));
  if (d.empty()) return;
  Attributes a{attr("d", d.str()), attr("fill", "none"), attr("stroke", line_colour(s.colour.value_or(index))), attr("stroke-width", 2),
               attr("stroke-linejoin", "round"), attr("stroke-linecap", "round")};
  if (s.style == LineStyle::dashed) a.push_back(attr("stroke-dasharray", "6 4"));
  w.empty("path", a);
}

void draw_points(SvgWriter& w, const Series& s, std::size_t index, const Scale& sx, const Scale& sy) {
  w.open("g", {attr("fill", line_colour(s.colour.value_or(index)))});
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (finite_point(s.x[i], s.y[i])) w.empty("circle", {attr("cx", sx(s.x[i])), attr("cy", sy(s.y[i])), attr("r", 3)});
  w.close();
}

void draw_series(SvgWriter& w, const XYChart& chart, const Scale& sx, const Scale& sy) {
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    if (chart.series[i].style == LineStyle::points)
      draw_points(w, chart.series[i], i, sx, sy);
    else
      draw_line_series(w, chart.series[i], i, sx, sy);
  }
}

}  // namespace

std::string svg(const XYChart& chart, Size size) {
  check_size(size);
  check_data(chart);
  const BubbleGrid grid = bubble_grid(chart.bubbles);
  Extent ex, ey;
  extents(chart, grid, ex, ey);

  const auto entries = legend_entries(chart);
  const LegendLayout legend = layout_legend(entries, size.width - 40);
  Box plot;
  plot.top = title_height(chart.title);
  plot.height = size.height - plot.top - x_axis_height - 6 - legend.height - 8;
  const Ticks ty = axis_ticks(ey, chart.y, plot.height, false);
  const double y_label_x = 10 + label_font / 2 + 2;
  plot.left = y_label_x + label_font / 2 + 8 + widest_tick_label(ty) + 8;
  const double right_margin = std::max(20.0, reference_label_width(chart) + 10);
  plot.width = size.width - plot.left - right_margin;
  check_plot_area(plot);
  const Ticks tx = axis_ticks(ex, chart.x, plot.width, true);
  const Scale sx{tx.lo, tx.hi, plot.left, plot.right()};
  const Scale sy{ty.lo, ty.hi, plot.bottom(), plot.top};

  SvgWriter w;
  begin_chart(w, chart.title, size);
  draw_x_grid(w, plot, sx, tx);
  draw_y_grid(w, plot, sy, ty);
  open_clip(w, plot);
  draw_bands(w, chart, plot, sx);
  draw_bubbles(w, grid, sx, sy);
  draw_reference_lines(w, chart, plot, sy);
  draw_series(w, chart, sx, sy);
  w.close();
  draw_x_axis(w, plot, sx, tx, chart.x.label);
  draw_y_axis(w, plot, sy, ty, chart.y.label, y_label_x);
  label_reference_lines(w, chart, plot, sy, ty);
  draw_legend(w, entries, legend, 20, plot.bottom() + x_axis_height + 6);
  w.close();
  return w.str();
}

}  // namespace workability::plot
