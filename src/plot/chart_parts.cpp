#include "plot/chart_parts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace workability::plot {

std::string series_colour(std::size_t index) { return detail::line_colour(index); }

namespace detail {
namespace {

// Okabe & Ito (2008), "Color Universal Design": told apart with any common colour-vision deficiency.
constexpr std::array<const char*, 8> okabe_ito_lines = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                         "#E69F00", "#56B4E9", "#000000", "#F0E442"};
constexpr std::array<const char*, 8> okabe_ito_fills = {"#E69F00", "#56B4E9", "#009E73", "#F0E442",
                                                         "#0072B2", "#D55E00", "#CC79A7", "#000000"};

// The colour halfway to white, as #rrggbb.
std::string half_tint(const std::string& hex) {
  std::string out = "#";
  for (std::size_t i = 1; i < 7; i += 2) {
    const int c = std::stoi(hex.substr(i, 2), nullptr, 16);
    out += fmt::format("{:02X}", (c + 255) / 2);
  }
  return out;
}

int max_intervals(double length_px, bool horizontal, int target) {
  if (target > 0) return target;
  const double per_interval = horizontal ? 80.0 : 45.0;
  return std::clamp(static_cast<int>(length_px / per_interval), 2, 10);
}

// Whether the tick labels have room: side by side along x, one line height apart along y.
bool labels_fit(const Ticks& t, double length_px, bool horizontal) {
  const double step_px = length_px * t.step / (t.hi - t.lo);
  const double needed = horizontal ? widest_tick_label(t) + 8.0 : tick_font * 1.5;
  return step_px >= needed;
}

// The most ticks up to the target whose labels fit. Then more ticks if that makes the widened
// range markedly tighter (0..120 with steps of 20 rather than 0..150 with steps of 50), as long
// as the ticks stay well apart.
template <class Make>
Ticks fitting_ticks(double length_px, bool horizontal, int target, Make make) {
  const int n0 = max_intervals(length_px, horizontal, target);
  Ticks best;
  bool found = false;
  for (int n = n0; n >= 1 && !found; --n) {
    best = make(n);
    found = labels_fit(best, length_px, horizontal);
  }
  if (!found) {  // not even one interval fits (a tiny chart): keep the ends only
    best.values = {best.lo, best.hi};
    return best;
  }
  const double min_spacing = horizontal ? 40.0 : 25.0;
  for (int n = n0 + 1; n <= 2 * n0; ++n) {
    const Ticks t = make(n);
    const double step_px = length_px * t.step / (t.hi - t.lo);
    if (step_px < min_spacing || !labels_fit(t, length_px, horizontal)) break;
    if (t.hi - t.lo < 0.9 * (best.hi - best.lo)) best = t;
  }
  return best;
}

}  // namespace

std::string line_colour(std::size_t index) { return okabe_ito_lines[index % okabe_ito_lines.size()]; }

std::string fill_colour(std::size_t index) {
  if (index >= 2 * okabe_ito_fills.size())
    throw std::invalid_argument("plot: more than 16 categories cannot be told apart by colour");
  const std::string base = okabe_ito_fills[index % okabe_ito_fills.size()];
  return index < okabe_ito_fills.size() ? base : half_tint(base);
}

double text_width(const std::string& text, double font_size) {
  // Code points, not bytes: UTF-8 continuation bytes (10xxxxxx) do not start a character.
  const auto chars = std::count_if(text.begin(), text.end(),
                                   [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; });
  return static_cast<double>(chars) * 0.6 * font_size;
}

double Scale::operator()(double v) const {
  const double p = p0 + (v - d0) / (d1 - d0) * (p1 - p0);
  return std::clamp(p, -1e5, 1e5);
}

void Extent::add(double v) {
  if (!std::isfinite(v)) return;
  lo = std::min(lo, v);
  hi = std::max(hi, v);
}

Ticks axis_ticks(const Extent& data, const Axis& axis, double length_px, bool horizontal, int target) {
  for (const auto& end : {axis.min, axis.max})
    if (end && !std::isfinite(*end)) throw std::invalid_argument("plot: axis \"" + axis.label + "\": a non-finite min or max");
  if (axis.min && axis.max) {
    if (!(*axis.min < *axis.max)) throw std::invalid_argument("plot: axis \"" + axis.label + "\": min must be below max");
    return fixed_ticks(*axis.min, *axis.max, length_px, horizontal, target);
  }
  if (data.empty()) throw std::invalid_argument("plot: axis \"" + axis.label + "\" has no data");
  const double lo = axis.min.value_or(data.lo);
  const double hi = axis.max.value_or(data.hi);
  if (lo > hi) throw std::invalid_argument("plot: axis \"" + axis.label + "\": the fixed end lies beyond the data");
  return fitting_ticks(length_px, horizontal, target, [&](int n) {
    Ticks t = nice_ticks(lo, hi, n);
    // A fixed end stays where it was asked; only the free end is rounded outwards.
    if (axis.min) t.lo = *axis.min;
    if (axis.max) t.hi = *axis.max;
    std::erase_if(t.values, [&](double v) { return v < t.lo - 1e-9 * t.step || v > t.hi + 1e-9 * t.step; });
    return t;
  });
}

Ticks fixed_ticks(double lo, double hi, double length_px, bool horizontal, int target) {
  return fitting_ticks(length_px, horizontal, target, [&](int n) { return ticks_within(lo, hi, n); });
}

double widest_tick_label(const Ticks& ticks) {
  double w = 0;
  for (const double v : ticks.values) w = std::max(w, text_width(tick_label(v, ticks.decimals), tick_font));
  return w;
}

void check_size(Size size) {
  if (!std::isfinite(size.width) || !std::isfinite(size.height) || size.width < 160 || size.height < 120 ||
      size.width > 20000 || size.height > 20000)
    throw std::invalid_argument("plot: the chart size must be between 160 x 120 and 20000 x 20000 px");
}

void check_plot_area(const Box& plot) {
  if (plot.width < 40 || plot.height < 40)
    throw std::invalid_argument("plot: the chart is too small for its labels and legend");
}

void begin_chart(SvgWriter& w, const std::string& title, Size size) {
  const std::string view = "0 0 " + format_number(size.width) + " " + format_number(size.height);
  w.open("svg", {attr("xmlns", "http://www.w3.org/2000/svg"), attr("version", "1.1"), attr("width", size.width),
                 attr("height", size.height), attr("viewBox", view), attr("role", "img"),
                 attr("font-family", "sans-serif"), attr("font-size", label_font), attr("fill", text_colour)});
  w.text("title", {}, title.empty() ? std::string("chart") : title);
  w.empty("rect", {attr("width", size.width), attr("height", size.height), attr("fill", "#ffffff")});
  if (title.empty()) return;
  // A long title is set smaller rather than cut: it must stay readable in full.
  const double font = std::min(title_font, (size.width - 20) / (text_width(title, 1.0)));
  w.text("text", {attr("x", size.width / 2), attr("y", 10 + font), attr("text-anchor", "middle"), attr("font-size", font),
                  attr("font-weight", "bold")},
         title);
}

double title_height(const std::string& title) { return title.empty() ? 10.0 : 10.0 + title_font + 10.0; }

void draw_x_grid(SvgWriter& w, const Box& plot, const Scale& sx, const Ticks& ticks) {
  for (const double v : ticks.values)
    w.empty("line", {attr("x1", sx(v)), attr("y1", plot.top), attr("x2", sx(v)), attr("y2", plot.bottom()),
                     attr("stroke", grid_colour), attr("stroke-width", 1)});
}

void draw_y_grid(SvgWriter& w, const Box& plot, const Scale& sy, const Ticks& ticks) {
  for (const double v : ticks.values)
    w.empty("line", {attr("x1", plot.left), attr("y1", sy(v)), attr("x2", plot.right()), attr("y2", sy(v)),
                     attr("stroke", grid_colour), attr("stroke-width", 1)});
}

void draw_x_axis(SvgWriter& w, const Box& plot, const Scale& sx, const Ticks& ticks, const std::string& label) {
  const double y = plot.bottom();
  w.empty("line", {attr("x1", plot.left), attr("y1", y), attr("x2", plot.right()), attr("y2", y), attr("stroke", axis_colour)});
  w.open("g", {attr("font-size", tick_font), attr("text-anchor", "middle")});
  for (const double v : ticks.values) {
    w.empty("line", {attr("x1", sx(v)), attr("y1", y), attr("x2", sx(v)), attr("y2", y + 5), attr("stroke", axis_colour)});
    w.text("text", {attr("x", sx(v)), attr("y", y + 6 + tick_font)}, tick_label(v, ticks.decimals));
  }
  w.close();
  w.text("text", {attr("x", plot.left + plot.width / 2), attr("y", y + 6 + tick_font + 10 + label_font),
                  attr("text-anchor", "middle")},
         label);
}

void draw_y_axis(SvgWriter& w, const Box& plot, const Scale& sy, const Ticks& ticks, const std::string& label,
                 double label_x) {
  const double x = plot.left;
  w.empty("line", {attr("x1", x), attr("y1", plot.top), attr("x2", x), attr("y2", plot.bottom()), attr("stroke", axis_colour)});
  w.open("g", {attr("font-size", tick_font), attr("text-anchor", "end")});
  for (const double v : ticks.values) {
    w.empty("line", {attr("x1", x - 5), attr("y1", sy(v)), attr("x2", x), attr("y2", sy(v)), attr("stroke", axis_colour)});
    w.text("text", {attr("x", x - 7), attr("y", sy(v) + tick_font * 0.35)}, tick_label(v, ticks.decimals));
  }
  w.close();
  const double yc = plot.top + plot.height / 2;
  w.text("text", {attr("x", label_x), attr("y", yc), attr("text-anchor", "middle"),
                  attr("transform", "rotate(-90 " + format_number(label_x) + " " + format_number(yc) + ")")},
         label);
}

void open_clip(SvgWriter& w, const Box& plot) {
  const std::string view = format_number(plot.left) + " " + format_number(plot.top) + " " + format_number(plot.width) +
                           " " + format_number(plot.height);
  w.open("svg", {attr("x", plot.left), attr("y", plot.top), attr("width", plot.width), attr("height", plot.height),
                 attr("viewBox", view), attr("overflow", "hidden")});
}

namespace {

constexpr double swatch_width = 24;

double entry_width(const LegendEntry& e) { return swatch_width + 6 + text_width(e.label, label_font) + 18; }

void draw_swatch(SvgWriter& w, const LegendEntry& e, double x, double yc) {
  switch (e.swatch) {
    case Swatch::line:
    case Swatch::dashed:
    case Swatch::step: {
      Attributes a{attr("x1", x), attr("y1", yc), attr("x2", x + swatch_width), attr("y2", yc), attr("stroke", e.colour),
                   attr("stroke-width", 2)};
      if (e.swatch == Swatch::dashed) a.push_back(attr("stroke-dasharray", "6 4"));
      w.empty("line", a);
      break;
    }
    case Swatch::marker:
      w.empty("circle", {attr("cx", x + swatch_width / 2), attr("cy", yc), attr("r", 3.5), attr("fill", e.colour)});
      break;
    case Swatch::bubble:
      w.empty("circle", {attr("cx", x + swatch_width / 2), attr("cy", yc), attr("r", 6), attr("fill", e.colour),
                         attr("fill-opacity", 0.5), attr("stroke", "#777777"), attr("stroke-width", 0.5)});
      break;
    case Swatch::box:
    case Swatch::none_box:
      w.empty("rect", {attr("x", x + 4), attr("y", yc - 6), attr("width", swatch_width - 8), attr("height", 12),
                       attr("fill", e.colour), attr("stroke", e.swatch == Swatch::none_box ? "#bbbbbb" : e.colour)});
      break;
  }
}

}  // namespace

LegendLayout layout_legend(const std::vector<LegendEntry>& entries, double width) {
  LegendLayout layout;
  double x = 0, y = 0;
  for (const auto& e : entries) {
    const double ew = entry_width(e);
    if (x > 0 && x + ew > width) {  // wrap; an entry wider than the chart has a row of its own
      x = 0;
      y += legend_row;
    }
    layout.x.push_back(x);
    layout.y.push_back(y);
    x += ew;
  }
  layout.height = entries.empty() ? 0.0 : y + legend_row;
  return layout;
}

void draw_legend(SvgWriter& w, const std::vector<LegendEntry>& entries, const LegendLayout& layout, double left,
                 double top) {
  if (entries.empty()) return;
  w.open("g", {attr("font-size", label_font)});
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double x = left + layout.x[i];
    const double yc = top + layout.y[i] + legend_row / 2;
    draw_swatch(w, entries[i], x, yc);
    w.text("text", {attr("x", x + swatch_width + 6), attr("y", yc + label_font * 0.35)}, entries[i].label);
  }
  w.close();
}

}  // namespace detail
}  // namespace workability::plot
