// The polar chart in the headings convention: 180 deg (head seas) at the top, 0 deg (following)
// at the bottom, 90 deg (beam, starboard) to the right.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "plot/chart_parts.hpp"

namespace workability::plot {
namespace {

using namespace detail;

bool finite_point(double a, double v) { return std::isfinite(a) && std::isfinite(v); }

void check_data(const PolarChart& chart) {
  bool any = false;
  for (const auto& s : chart.series) {
    if (s.angle_deg.size() != s.value.size())
      throw std::invalid_argument("plot: polar series \"" + s.label + "\" has " + std::to_string(s.angle_deg.size()) +
                                  " angles and " + std::to_string(s.value.size()) + " values");
    for (std::size_t i = 0; i < s.value.size(); ++i) {
      if (!finite_point(s.angle_deg[i], s.value[i])) continue;
      if (s.value[i] < 0) throw std::invalid_argument("plot: polar series \"" + s.label + "\" has a negative value");
      any = true;
    }
  }
  if (!any) throw std::invalid_argument("plot: the polar chart \"" + chart.title + "\" has no finite point");
  if (chart.r_max && !(std::isfinite(*chart.r_max) && *chart.r_max > 0))
    throw std::invalid_argument("plot: the polar chart's r_max must be positive and finite");
}

bool half_plane(const PolarChart& chart) {
  for (const auto& s : chart.series)
    for (std::size_t i = 0; i < s.value.size(); ++i)
      if (finite_point(s.angle_deg[i], s.value[i]) && (s.angle_deg[i] < 0 || s.angle_deg[i] > 180)) return false;
  return true;
}

double largest_value(const PolarChart& chart) {
  double m = 0;
  for (const auto& s : chart.series)
    for (std::size_t i = 0; i < s.value.size(); ++i)
      if (finite_point(s.angle_deg[i], s.value[i])) m = std::max(m, s.value[i]);
  return m;
}

struct Polar {
  double cx = 0, cy = 0, radius = 0, r_max = 1;
  // Screen y grows downwards: 0 deg (cos = 1) is below the centre, 180 deg above it.
  [[nodiscard]] double x(double deg, double r) const { return cx + radius * r / r_max * std::sin(deg * std::numbers::pi / 180); }
  [[nodiscard]] double y(double deg, double r) const { return cy + radius * r / r_max * std::cos(deg * std::numbers::pi / 180); }
};

std::string angle_text(int deg) {
  std::string s = std::to_string(deg) + "\xC2\xB0";  // the degree sign, UTF-8
  if (deg == 180) s += " head";
  if (deg == 0) s += " following";
  if (deg == 90 || deg == 270) s += " beam";
  return s;
}

constexpr double angle_gap = 10;  // between the outer ring and an angle label

void draw_rings(SvgWriter& w, const Polar& p, const Ticks& ticks, bool half) {
  const int last = half ? 180 : 360;
  for (const double r : ticks.values) {
    if (r <= 0) continue;
    std::string points;
    for (int a = 0; a <= last; a += 3)
      points += format_number(p.x(a, r)) + "," + format_number(p.y(a, r)) + " ";
    points.pop_back();
    const bool outer = r >= ticks.hi - 1e-9 * ticks.step;
    w.empty("polyline", {attr("points", points), attr("fill", "none"), attr("stroke", outer ? "#999999" : grid_colour),
                         attr("stroke-width", 1)});
  }
}

void draw_spokes(SvgWriter& w, const Polar& p, double r_outer, bool half) {
  const int last = half ? 180 : 330;
  for (int a = 0; a <= last; a += 30) {
    w.empty("line", {attr("x1", p.cx), attr("y1", p.cy), attr("x2", p.x(a, r_outer)), attr("y2", p.y(a, r_outer)),
                     attr("stroke", grid_colour), attr("stroke-width", 1)});
    const double s = std::sin(a * std::numbers::pi / 180), c = std::cos(a * std::numbers::pi / 180);
    const double lx = p.cx + (p.radius + angle_gap) * s;
    const double ly = p.cy + (p.radius + angle_gap) * c + tick_font * 0.35 + (c > 0.5 ? tick_font * 0.5 : (c < -0.5 ? -tick_font * 0.3 : 0));
    const char* anchor = s > 0.1 ? "start" : (s < -0.1 ? "end" : "middle");
    w.text("text", {attr("x", lx), attr("y", ly), attr("text-anchor", anchor), attr("font-size", tick_font)},
           angle_text(a));
  }
}

// The radial scale as a ruler left of the disc (beside the diameter in the half plane), so that
// its labels never sit on the data.
void draw_ruler(SvgWriter& w, const Polar& p, const Ticks& ticks, double ruler_x, const std::string& label) {
  w.empty("line", {attr("x1", ruler_x), attr("y1", p.cy), attr("x2", ruler_x), attr("y2", p.cy - p.radius),
                   attr("stroke", axis_colour)});
  w.open("g", {attr("font-size", tick_font), attr("text-anchor", "end")});
  for (const double r : ticks.values) {
    const double y = p.y(180, r);
    w.empty("line", {attr("x1", ruler_x - 5), attr("y1", y), attr("x2", ruler_x), attr("y2", y), attr("stroke", axis_colour)});
    w.text("text", {attr("x", ruler_x - 7), attr("y", y + tick_font * 0.35)}, tick_label(r, ticks.decimals));
  }
  w.close();
  const double lx = ruler_x - 7 - widest_tick_label(ticks) - 8 - label_font / 2;
  const double ly = p.cy - p.radius / 2;
  w.text("text", {attr("x", lx), attr("y", ly), attr("text-anchor", "middle"),
                  attr("transform", "rotate(-90 " + format_number(lx) + " " + format_number(ly) + ")")},
         label);
}

void draw_series(SvgWriter& w, const PolarChart& chart, const Polar& p) {
  for (std::size_t k = 0; k < chart.series.size(); ++k) {
    const auto& s = chart.series[k];
    PathData d;
    bool pen_down = false;
    for (std::size_t i = 0; i < s.value.size(); ++i) {
      if (!finite_point(s.angle_deg[i], s.value[i])) {
        pen_down = false;
        continue;
      }
      const double x = p.x(s.angle_deg[i], s.value[i]), y = p.y(s.angle_deg[i], s.value[i]);
      if (pen_down)
        d.line_to(x, y);
      else
        d.move_to(x, y);
      pen_down = true;
    }
    const std::string colour = line_colour(k);
    if (!d.empty())
      w.empty("path", {attr("d", d.str()), attr("fill", "none"), attr("stroke", colour), attr("stroke-width", 2),
                       attr("stroke-linejoin", "round")});
    // Markers: the data are a few headings, and a reader should see which.
    w.open("g", {attr("fill", colour)});
    for (std::size_t i = 0; i < s.value.size(); ++i)
      if (finite_point(s.angle_deg[i], s.value[i]))
        w.empty("circle", {attr("cx", p.x(s.angle_deg[i], s.value[i])), attr("cy", p.y(s.angle_deg[i], s.value[i])),
                           attr("r", 2.5)});
    w.close();
  }
}

std::vector<LegendEntry> legend_entries(const PolarChart& chart) {
  std::vector<LegendEntry> entries;
  for (std::size_t i = 0; i < chart.series.size(); ++i)
    if (!chart.series[i].label.empty()) entries.push_back({chart.series[i].label, line_colour(i), Swatch::line});
  return entries;
}

}  // namespace

std::string svg(const PolarChart& chart, Size size) {
  check_size(size);
  check_data(chart);
  const bool half = half_plane(chart);
  const auto entries = legend_entries(chart);
  const LegendLayout legend = layout_legend(entries, size.width - 40);

  Box area;
  area.left = 10;
  area.top = title_height(chart.title);
  area.width = size.width - 20;
  area.height = size.height - area.top - legend.height - 16;
  const double label_v = 2 * tick_font + angle_gap;  // above and below the disc, for the 180 and 0 deg labels
  const double side_label = text_width(angle_text(90), tick_font) + angle_gap + 4;
  // The ruler's labels are sized for a rough radius first; their width hardly depends on it.
  const double rough_r = (area.height - 2 * label_v) / 2;
  const double r_data = largest_value(chart);
  // About five rings: enough to read a value off, few enough to leave the data in front.
  const Ticks ticks = chart.r_max ? fixed_ticks(0, *chart.r_max, rough_r, false, 5)
                                  : axis_ticks(Extent{0, r_data > 0 ? r_data : 1}, Axis{}, rough_r, false, 5);
  const double ruler_w = widest_tick_label(ticks) + 7 + 8 + label_font + 12;

  Polar p;
  p.r_max = ticks.hi;
  // The full circle has a 270 deg label on the left too, between the ruler and the disc.
  const double left_side = half ? 0.0 : side_label + 6;
  const double free_w = area.width - ruler_w - left_side - side_label;
  p.radius = std::min(rough_r, half ? free_w : free_w / 2);
  check_plot_area(Box{0, 0, p.radius, p.radius});
  p.cy = area.top + area.height / 2;
  const double used_w = ruler_w + left_side + (half ? p.radius : 2 * p.radius) + side_label;
  const double start = area.left + (area.width - used_w) / 2 + ruler_w;
  p.cx = half ? start : start + left_side + p.radius;
  const double ruler_x = half ? p.cx - 8 : start;

  SvgWriter w;
  begin_chart(w, chart.title, size);
  draw_rings(w, p, ticks, half);
  draw_spokes(w, p, ticks.hi, half);
  draw_series(w, chart, p);
  draw_ruler(w, p, ticks, ruler_x, chart.radial_label);
  draw_legend(w, entries, legend, 20, size.height - legend.height - 8);
  w.close();
  return w.str();
}

}  // namespace workability::plot
