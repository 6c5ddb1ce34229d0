// Grouped bars: one group per category, one bar per series in each group.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plot/chart_parts.hpp"

namespace workability::plot {
namespace {

using namespace detail;

void check_data(const BarChart& chart) {
  if (chart.categories.empty()) throw std::invalid_argument("plot: the bar chart \"" + chart.title + "\" has no category");
  bool any = false;
  for (const auto& s : chart.series) {
    if (s.value.size() != chart.categories.size())
      throw std::invalid_argument("plot: bar series \"" + s.label + "\" has " + std::to_string(s.value.size()) +
                                  " values for " + std::to_string(chart.categories.size()) + " categories");
    any = any || std::any_of(s.value.begin(), s.value.end(), [](double v) { return std::isfinite(v); });
  }
  if (!any) throw std::invalid_argument("plot: the bar chart \"" + chart.title + "\" has no finite value");
}

// Bars start at zero, so the axis holds zero.
Extent value_extent(const BarChart& chart) {
  Extent e;
  e.add(0);
  for (const auto& s : chart.series)
    for (const double v : s.value) e.add(v);
  return e;
}

double widest_category(const BarChart& chart) {
  double w = 0;
  for (const auto& c : chart.categories) w = std::max(w, text_width(c, tick_font));
  return w;
}

std::vector<LegendEntry> legend_entries(const BarChart& chart) {
  std::vector<LegendEntry> entries;
  for (std::size_t i = 0; i < chart.series.size(); ++i) entries.push_back({chart.series[i].label, fill_colour(i), Swatch::box});
  return entries;
}

struct Layout {
  Box plot;
  Ticks ticks;
  double y_label_x = 0;
  double category_height = 0;  // of the category labels below the plot (more when slanted)
  bool slanted = false;
};

Layout layout(const BarChart& chart, Size size, double legend_height, bool slanted) {
  Layout l;
  l.slanted = slanted;
  // Slanted at 45 deg, a label of width w takes w / sqrt(2) downwards.
  l.category_height = slanted ? widest_category(chart) * 0.71 + tick_font : 0.0;
  l.plot.top = title_height(chart.title);
  l.plot.height = size.height - l.plot.top - x_axis_height - l.category_height - 6 - legend_height - 8;
  l.ticks = axis_ticks(value_extent(chart), chart.y, l.plot.height, false);
  l.y_label_x = 10 + label_font / 2 + 2;
  l.plot.left = l.y_label_x + label_font / 2 + 8 + widest_tick_label(l.ticks) + 8;
  l.plot.width = size.width - l.plot.left - 20;
  check_plot_area(l.plot);
  return l;
}

double group_width(const BarChart& chart, const Layout& l) {
  return l.plot.width / static_cast<double>(chart.categories.size());
}

void draw_bars(SvgWriter& w, const BarChart& chart, const Layout& l, const Scale& sy) {
  const double group = group_width(chart, l);
  const double bar = group * 0.8 / static_cast<double>(std::max<std::size_t>(1, chart.series.size()));
  const double zero = sy(0);
  for (std::size_t k = 0; k < chart.series.size(); ++k) {
    w.open("g", {attr("fill", fill_colour(k))});
    for (std::size_t i = 0; i < chart.categories.size(); ++i) {
      const double v = chart.series[k].value[i];
      if (!std::isfinite(v)) continue;
      const double x = l.plot.left + group * static_cast<double>(i) + group * 0.1 + bar * static_cast<double>(k);
      const double top = std::min(sy(v), zero);
      // A 1 px gap between neighbouring bars keeps equal colours apart.
      w.empty("rect", {attr("x", x), attr("y", top), attr("width", std::max(bar - 1, 0.5)),
                       attr("height", std::abs(sy(v) - zero))});
    }
    w.close();
  }
  w.empty("line", {attr("x1", l.plot.left), attr("y1", zero), attr("x2", l.plot.right()), attr("y2", zero),
                   attr("stroke", axis_colour)});
}

void draw_categories(SvgWriter& w, const BarChart& chart, const Layout& l) {
  const double group = group_width(chart, l);
  const double y = l.plot.bottom() + 6 + tick_font;
  w.open("g", {attr("font-size", tick_font), attr("text-anchor", l.slanted ? "end" : "middle")});
  for (std::size_t i = 0; i < chart.categories.size(); ++i) {
    const double x = l.plot.left + group * (static_cast<double>(i) + 0.5);
    Attributes a{attr("x", x), attr("y", y)};
    if (l.slanted) a.push_back(attr("transform", "rotate(-45 " + format_number(x) + " " + format_number(y) + ")"));
    w.text("text", a, chart.categories[i]);
  }
  w.close();
  w.text("text", {attr("x", l.plot.left + l.plot.width / 2),
                  attr("y", l.plot.bottom() + l.category_height + 6 + tick_font + 10 + label_font),
                  attr("text-anchor", "middle")},
         chart.x_label);
}

}  // namespace

std::string svg(const BarChart& chart, Size size) {
  check_size(size);
  check_data(chart);
  const auto entries = legend_entries(chart);
  const LegendLayout legend = layout_legend(entries, size.width - 40);
  Layout l = layout(chart, size, legend.height, false);
  // Category labels that would touch their neighbours are slanted instead of thinned out:
  // every start month must stay named.
  if (widest_category(chart) + 6 > group_width(chart, l)) l = layout(chart, size, legend.height, true);
  const Scale sy{l.ticks.lo, l.ticks.hi, l.plot.bottom(), l.plot.top};

  SvgWriter w;
  begin_chart(w, chart.title, size);
  draw_y_grid(w, l.plot, sy, l.ticks);
  open_clip(w, l.plot);
  draw_bars(w, chart, l, sy);
  w.close();
  w.empty("line", {attr("x1", l.plot.left), attr("y1", l.plot.bottom()), attr("x2", l.plot.right()),
                   attr("y2", l.plot.bottom()), attr("stroke", axis_colour)});
  draw_y_axis(w, l.plot, sy, l.ticks, chart.y.label, l.y_label_x);
  draw_categories(w, chart, l);
  draw_legend(w, entries, legend, 20, l.plot.bottom() + x_axis_height + l.category_height + 6);
  w.close();
  return w.str();
}

}  // namespace workability::plot
