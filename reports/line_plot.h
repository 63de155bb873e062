#pragma once
// A line plot in data coordinates, drawn as a standalone SVG: axes with round-number
// ticks, shaded labelled bands of x, one polyline per series, markers with hover
// tooltips on emphasised series and a legend listing them.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reports/svg_writer.h"

namespace stenomap {

struct PlotSeries {
  std::string label;                  // legend text (emphasised series) and data-series attribute
  std::vector<Point2> points;         // data coordinates, drawn in this order
  std::vector<std::string> tooltips;  // one per point, for emphasised series
  std::string colour = "#1f77b4";
  bool emphasised = true;             // thick with markers and a legend entry; otherwise a thin faint line
  bool markers = true;                // emphasised: a marker (with its tooltip) per point
  bool dashed = false;
};

// A shaded range of x (a lesion along a vessel) with a label at the top of the plot.
struct PlotBand {
  double x0 = 0, x1 = 0;
  std::string label;
  std::string colour = "#d62728";
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::vector<std::pair<double, std::string>> x_ticks;  // fixed ticks (categories); empty: round numbers
  std::optional<std::pair<double, double>> y_range;     // empty: from the data, 0 included
  bool x_from_zero = false;                             // the x axis starts at 0 (counts, rates)
  std::vector<PlotBand> bands;                          // drawn under the series
};

// A round tick step (1, 2 or 5 times a power of ten) giving about `about` steps over [lo, hi].
double nice_step(double lo, double hi, int about);
// Round-number tick positions (steps 1, 2 or 5 times a power of ten) covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int about);

std::string render_svg(const LinePlot& plot);

}  // namespace stenomap
