#pragma once
// report.md: the same content as report.html in Markdown; the plots are files
// plots/<stem>.svg and the figures stay in figures/, both linked by relative path.
#include <string>

#include "reports/report_content.h"

namespace stenomap {

std::string markdown_report(const ReportContent& content);

// The path of a plot's SVG file relative to the report.
std::string plot_file(const ReportPlot& plot);

}  // namespace stenomap
