#include "reports/line_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace stenomap {

namespace {

constexpr double kWidth = 600, kHeight = 360;
constexpr double kLeft = 64, kRight = 150, kTop = 32, kBottom = 48;  // margins around the plot area

struct Range {
  double lo, hi;
};

// An empty range grows to a visible one: [0, 1] at zero (counts, rates), else +-10 %.
Range widened(Range r) {
  if (r.hi > r.lo) return r;
  if (r.lo == 0) return {0, 1};
  const double pad = std::abs(r.lo) * 0.1;
  return {r.lo - pad, r.hi + pad};
}

Range data_range(const LinePlot& plot, double Point2::*axis, bool include_zero) {
  Range r{include_zero ? 0.0 : INFINITY, include_zero ? 0.0 : -INFINITY};
  for (const auto& s : plot.series)
    for (const auto& p : s.points) r = {std::min(r.lo, p.*axis), std::max(r.hi, p.*axis)};
  if (r.lo > r.hi) r = {0, 1};
  return widened(r);
}

// Maps data coordinates into the plot area (y grows downwards in SVG).
struct Frame {
  Range x, y;
  Point2 at(Point2 p) const {
    return {kLeft + (p.x - x.lo) / (x.hi - x.lo) * (kWidth - kLeft - kRight),
            kHeight - kBottom - (p.y - y.lo) / (y.hi - y.lo) * (kHeight - kTop - kBottom)};
  }
};

std::string tick_text(double v) { return fmt::format("{:g}", std::abs(v) < 1e-12 ? 0.0 : v); }

void draw_axes(SvgWriter& svg, const LinePlot& plot, const Frame& f, const std::vector<std::pair<double, std::string>>& xt,
               const std::vector<double>& yt) {
  const std::string grid = R"(stroke="#dddddd" stroke-width="1")";
  for (double v : yt) {
    svg.line(f.at({f.x.lo, v}), f.at({f.x.hi, v}), grid);
    svg.text({kLeft - 6, f.at({f.x.lo, v}).y + 4}, tick_text(v), R"(text-anchor="end")");
  }
  for (const auto& [v, label] : xt) {
    svg.line(f.at({v, f.y.lo}), f.at({v, f.y.hi}), grid);
    svg.text({f.at({v, f.y.lo}).x, kHeight - kBottom + 16}, label, R"(text-anchor="middle")");
  }
  svg.rect({kLeft, kTop}, kWidth - kLeft - kRight, kHeight - kTop - kBottom, R"(fill="none" stroke="#444444")");
  svg.text({kLeft + (kWidth - kLeft - kRight) / 2, kHeight - 10}, plot.x_label, R"(text-anchor="middle")");
  svg.text({16, kTop + (kHeight - kTop - kBottom) / 2}, plot.y_label,
           fmt::format(R"x(text-anchor="middle" transform="rotate(-90 16 {:.2f})")x", kTop + (kHeight - kTop - kBottom) / 2));
  svg.text({kWidth / 2, 18}, plot.title, R"(text-anchor="middle" font-weight="bold")");
}

void draw_series(SvgWriter& svg, const PlotSeries& s, const Frame& f) {
  std::vector<Point2> pixels;
  for (const auto& p : s.points) pixels.push_back(f.at(p));
  if (!s.emphasised) {
    svg.polyline(pixels, s.label, fmt::format(R"(fill="none" stroke="{}" stroke-width="1" stroke-opacity="0.4")", s.colour));
    return;
  }
  svg.polyline(pixels, s.label,
               fmt::format(R"(fill="none" stroke="{}" stroke-width="2.5"{})", s.colour, s.dashed ? R"( stroke-dasharray="6 4")" : ""));
  if (!s.markers) return;
  for (size_t i = 0; i < pixels.size(); ++i)
    svg.circle(pixels[i], 3.5, i < s.tooltips.size() ? s.tooltips[i] : s.label, fmt::format(R"(fill="{}")", s.colour));
}

void draw_bands(SvgWriter& svg, const LinePlot& plot, const Frame& f) {
  for (const auto& b : plot.bands) {
    const Point2 a = f.at({std::min(b.x0, b.x1), f.y.hi}), c = f.at({std::max(b.x0, b.x1), f.y.lo});
    svg.rect(a, std::max(c.x - a.x, 1.0), c.y - a.y, fmt::format(R"(fill="{}" fill-opacity="0.15" stroke="none")", b.colour));
    svg.text({(a.x + c.x) / 2, a.y + 13}, b.label, fmt::format(R"(text-anchor="middle" font-size="11" fill="{}")", b.colour));
  }
}

void draw_legend(SvgWriter& svg, const LinePlot& plot) {
  double y = kTop + 10;
  for (const auto& s : plot.series) {
    if (!s.emphasised) continue;
    const double x = kWidth - kRight + 12;
    svg.line({x, y}, {x + 20, y},
             fmt::format(R"(stroke="{}" stroke-width="2.5"{})", s.colour, s.dashed ? R"( stroke-dasharray="6 4")" : ""));
    svg.text({x + 26, y + 4}, s.label, "");
    y += 18;
  }
}

}  // namespace

double nice_step(double lo, double hi, int about) {
  const double raw = (hi - lo) / std::max(about, 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * power >= raw * (1 - 1e-9)) return m * power;
  return 10 * power;
}

std::vector<double> nice_ticks(double lo, double hi, int about) {
  const double step = nice_step(lo, hi, about);
  std::vector<double> ticks;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k += 1) ticks.push_back(k * step);
  return ticks;
}

std::string render_svg(const LinePlot& plot) {
  Range x = data_range(plot, &Point2::x, plot.x_from_zero);
  for (const auto& [v, _] : plot.x_ticks) x = {std::min(x.lo, v), std::max(x.hi, v)};
  Range y = plot.y_range ? Range{plot.y_range->first, plot.y_range->second} : data_range(plot, &Point2::y, true);
  if (!plot.y_range) {  // out to round numbers, so that ticks close the axis
    const double step = nice_step(y.lo, y.hi, 5);
    y = {std::floor(y.lo / step + 1e-9) * step, std::ceil(y.hi / step - 1e-9) * step};
  }
  const std::vector<double> yt = nice_ticks(y.lo, y.hi, 5);
  std::vector<std::pair<double, std::string>> xt = plot.x_ticks;
  if (xt.empty())
    for (double v : nice_ticks(x.lo, x.hi, 6)) xt.emplace_back(v, tick_text(v));
  const double pad = (x.hi - x.lo) * 0.04;  // markers at the ends stay inside the frame
  const Frame f{{x.lo - pad, x.hi + pad}, y};

  SvgWriter svg(kWidth, kHeight);
  draw_axes(svg, plot, f, xt, yt);
  draw_bands(svg, plot, f);
  for (const auto& s : plot.series)
    if (!s.emphasised) draw_series(svg, s, f);
  for (const auto& s : plot.series)
    if (s.emphasised) draw_series(svg, s, f);
  draw_legend(svg, plot);
  return svg.str();
}

}  // namespace stenomap
