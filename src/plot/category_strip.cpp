// The category strip: rows x columns of cells, each coloured by a category name.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plot/chart_parts.hpp"

namespace workability::plot {
namespace {

using namespace detail;

void check_data(const CategoryStrip& chart) {
  if (chart.rows.empty() || chart.x_values.empty())
    throw std::invalid_argument("plot: the category strip \"" + chart.title + "\" has no row or no column");
  if (chart.category.size() != chart.rows.size())
    throw std::invalid_argument("plot: the category strip has " + std::to_string(chart.rows.size()) + " rows but " +
                                std::to_string(chart.category.size()) + " rows of categories");
  for (const auto& row : chart.category)
    if (row.size() != chart.x_values.size())
      throw std::invalid_argument("plot: a row of the category strip has " + std::to_string(row.size()) +
                                  " cells for " + std::to_string(chart.x_values.size()) + " x values");
  for (std::size_t i = 0; i < chart.x_values.size(); ++i)
    if (!std::isfinite(chart.x_values[i]) || (i > 0 && !(chart.x_values[i] > chart.x_values[i - 1])))
      throw std::invalid_argument("plot: the category strip's x values must be finite and strictly increasing");
}

// Cell edges halfway between neighbouring x values; the end cells as wide as their neighbour.
std::vector<double> cell_edges(const std::vector<double>& x) {
  if (x.size() == 1) return {x[0] - 0.5, x[0] + 0.5};
  std::vector<double> e;
  e.push_back(x[0] - (x[1] - x[0]) / 2);
  for (std::size_t i = 1; i < x.size(); ++i) e.push_back((x[i - 1] + x[i]) / 2);
  e.push_back(x.back() + (x.back() - x[x.size() - 2]) / 2);
  return e;
}

struct Palette {
  std::vector<std::string> names;  // in order of first appearance, "" (none) excluded
  bool has_none = false;
  [[nodiscard]] std::string colour(const std::string& name) const {
    if (name.empty()) return "#ffffff";
    const auto at = std::find(names.begin(), names.end(), name) - names.begin();
    return fill_colour(static_cast<std::size_t>(at));
  }
};

Palette palette(const CategoryStrip& chart) {
  Palette p;
  for (const auto& row : chart.category)
    for (const auto& name : row) {
      if (name.empty())
        p.has_none = true;
      else if (std::find(p.names.begin(), p.names.end(), name) == p.names.end())
        p.names.push_back(name);
    }
  if (p.names.size() > 16) (void)fill_colour(p.names.size() - 1);  // throws: too many to tell apart
  return p;
}

std::vector<LegendEntry> legend_entries(const Palette& p) {
  std::vector<LegendEntry> entries;
  for (const auto& name : p.names) entries.push_back({name, p.colour(name), Swatch::box});
  if (p.has_none) entries.push_back({"none", "#ffffff", Swatch::none_box});
  return entries;
}

double widest_row_label(const CategoryStrip& chart) {
  double w = 0;
  for (const auto& r : chart.rows) w = std::max(w, text_width(r, tick_font));
  return w;
}

void draw_cells(SvgWriter& w, const CategoryStrip& chart, const Palette& p, const Box& plot, const Scale& sx,
                const std::vector<double>& edges) {
  const double row_h = plot.height / static_cast<double>(chart.rows.size());
  w.open("g", {attr("stroke-width", 1)});
  for (std::size_t r = 0; r < chart.rows.size(); ++r) {
    const double y = plot.top + row_h * static_cast<double>(r);
    for (std::size_t c = 0; c < chart.x_values.size(); ++c) {
      const std::string& name = chart.category[r][c];
      // Coloured cells are parted by white lines; "none" cells by a light grey border.
      w.empty("rect", {attr("x", sx(edges[c])), attr("y", y), attr("width", sx(edges[c + 1]) - sx(edges[c])),
                       attr("height", row_h), attr("fill", p.colour(name)),
                       attr("stroke", name.empty() ? "#cccccc" : "#ffffff")});
    }
  }
  w.close();
}

void draw_row_labels(SvgWriter& w, const CategoryStrip& chart, const Box& plot) {
  const double row_h = plot.height / static_cast<double>(chart.rows.size());
  w.open("g", {attr("font-size", tick_font), attr("text-anchor", "end")});
  for (std::size_t r = 0; r < chart.rows.size(); ++r)
    w.text("text", {attr("x", plot.left - 6), attr("y", plot.top + row_h * (static_cast<double>(r) + 0.5) + tick_font * 0.35)},
           chart.rows[r]);
  w.close();
}

}  // namespace

std::string svg(const CategoryStrip& chart, Size size) {
  check_size(size);
  check_data(chart);
  const Palette p = palette(chart);
  const auto entries = legend_entries(p);
  const LegendLayout legend = layout_legend(entries, size.width - 40);
  const std::vector<double> edges = cell_edges(chart.x_values);

  Box plot;
  plot.top = title_height(chart.title);
  plot.height = size.height - plot.top - x_axis_height - 6 - legend.height - 8;
  // The rows share the height given (a caller sizes the strip to its rows); each needs a line of text.
  if (plot.height < tick_font * 1.3 * static_cast<double>(chart.rows.size()))
    throw std::invalid_argument("plot: the category strip is too small for its rows");
  plot.left = 10 + widest_row_label(chart) + 8;
  plot.width = size.width - plot.left - 20;
  check_plot_area(Box{0, 0, plot.width, std::max(plot.height, 40.0)});
  // The range is the cells' own unless the axis fixes it.
  const double lo = chart.x.min.value_or(edges.front()), hi = chart.x.max.value_or(edges.back());
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
    throw std::invalid_argument("plot: axis \"" + chart.x.label + "\": min must be below max");
  const Ticks tx = fixed_ticks(lo, hi, plot.width, true);
  const Scale sx{lo, hi, plot.left, plot.right()};

  SvgWriter w;
  begin_chart(w, chart.title, size);
  open_clip(w, plot);
  draw_cells(w, chart, p, plot, sx, edges);
  w.close();
  draw_row_labels(w, chart, plot);
  draw_x_axis(w, plot, sx, tx, chart.x.label);
  draw_legend(w, entries, legend, 20, plot.bottom() + x_axis_height + 6);
  w.close();
  return w.str();
}

}  // namespace workability::plot
