#pragma once
// What a sweep report says, independent of its format (report.html, report.md):
// title and description, the experiment tables, the plots as SVG, the rendered
// figures, the per-dataset table of the first point and the provenance.
#include <string>
#include <utility>
#include <vector>

#include "reports/sweep_folder.h"
#include "reports/tables.h"

namespace stenomap {

struct ReportPlot {
  std::string file_stem;  // plots/<file_stem>.svg next to report.md
  std::string caption;
  std::string svg;
};

struct ReportFigure {
  std::string path;  // relative to the sweep folder
  std::string png;   // the file's bytes
};

// One dataset of the lesion section (reports/lesion_section.h).
struct ReportLesions {
  std::string dataset;
  Table table;                        // one row per lesion
  ReportFigure cpr;                   // path: lesions/<dataset>.cpr.png beside report.md
  std::vector<ReportPlot> profiles;   // one per branch with lesions
};

struct ReportContent {
  std::string title, description;
  std::vector<Table> tables;
  std::vector<ReportPlot> plots;
  std::vector<ReportFigure> figures;
  std::vector<ReportLesions> lesions;                       // from --lesions, else empty
  Table first_point;                                        // one row per dataset
  std::vector<std::pair<std::string, std::string>> facts;   // provenance and timings, in order
  std::string config;                                       // the resolved experiment, pretty JSON
};

ReportContent report_content(const SweepFolder& folder);

}  // namespace stenomap
