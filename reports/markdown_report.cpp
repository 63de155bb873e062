#include "reports/markdown_report.h"

#include <fmt/format.h>

namespace stenomap {

std::string plot_file(const ReportPlot& plot) { return "plots/" + plot.file_stem + ".svg"; }

std::string markdown_report(const ReportContent& c) {
  std::string s = "# " + c.title + "\n\n";
  if (!c.description.empty()) s += c.description + "\n\n";
  s += "## Experiment tables\n\n";
  for (const auto& t : c.tables) s += t.to_markdown() + "\n";
  if (!c.plots.empty()) s += "## Plots\n\n";
  for (const auto& p : c.plots) s += fmt::format("![{0}]({1})\n\n*{0}*\n\n", p.caption, plot_file(p));
  if (!c.figures.empty()) s += "## Figures\n\n";
  for (const auto& f : c.figures) s += fmt::format("![{0}]({0})\n\n", f.path);
  if (!c.lesions.empty()) s += "## Lesions\n\n";
  for (const auto& d : c.lesions) {
    s += "### " + d.dataset + "\n\n" + (d.table.rows.empty() ? std::string("No lesion.\n") : d.table.to_markdown()) + "\n";
    if (!d.cpr.png.empty()) s += fmt::format("![{0}: straightened CPR]({1})\n\n", d.dataset, d.cpr.path);
    for (const auto& p : d.profiles) s += fmt::format("![{0}]({1})\n\n", p.caption, plot_file(p));
  }
  s += "## Per dataset\n\n" + c.first_point.to_markdown() + "\n";
  s += "## Provenance\n\n";
  for (const auto& [key, value] : c.facts) s += fmt::format("- **{}**: {}\n", key, value);
  return s + "\nResolved experiment:\n\n```json\n" + c.config + "\n```\n";
}

}  // namespace stenomap
