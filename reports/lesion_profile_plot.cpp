#include "reports/lesion_profile_plot.h"

#include <fmt/format.h>

#include <cmath>

namespace stenomap {

LinePlot lesion_profile_plot(const ProfileBranch& b, const nlohmann::json& lesions) {
  LinePlot plot;
  plot.title = fmt::format("branch {}: lumen diameter", b.id);
  plot.x_label = "arc length (mm)";
  plot.y_label = "diameter (mm)";
  plot.x_from_zero = true;
  PlotSeries d{"lumen diameter", {}, {}, "#1f77b4"}, ref{"reference", {}, {}, "#2ca02c"};
  d.markers = ref.markers = false;
  ref.dashed = true;
  for (size_t k = 0; k < b.arc_mm.size(); ++k) {
    if (std::isfinite(b.diameter_mm[k])) d.points.push_back({b.arc_mm[k], b.diameter_mm[k]});
    if (std::isfinite(b.reference_mm[k])) ref.points.push_back({b.arc_mm[k], b.reference_mm[k]});
  }
  plot.series = {d, ref};
  for (const auto& l : lesions)
    if (l.value("branch", -1) == b.id)
      plot.bands.push_back({l.value("start_arc_mm", 0.0), l.value("end_arc_mm", 0.0),
                            fmt::format("L{} {:.0f} %, MLD {:.2f}", l.value("id", 0), l.value("degree_percent", 0.0),
                                        l.value("mld_mm", 0.0)),
                            l.value("significant", false) ? "#d62728" : "#ff7f0e"});
  return plot;
}

}  // namespace stenomap
