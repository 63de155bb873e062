#include "reports/report.h"

#include <filesystem>

#include "framework/util/atomic_file.h"
#include "reports/html_report.h"
#include "reports/markdown_report.h"
#include "reports/report_content.h"

namespace fs = std::filesystem;

namespace stenomap {

void write_report(const std::string& dir, const std::vector<std::string>& compare) {
  SweepFolder folder = read_sweep_folder(dir);
  for (const auto& other : compare) folder.compared.push_back(read_sweep_folder(other));
  const ReportContent content = report_content(folder);
  if (!content.plots.empty()) ensure_directory((fs::path(dir) / "plots").string());
  for (const auto& p : content.plots) write_text_atomically((fs::path(dir) / plot_file(p)).string(), p.svg);
  write_text_atomically((fs::path(dir) / "report.md").string(), markdown_report(content));
  write_text_atomically((fs::path(dir) / "report.html").string(), html_report(content));
}

}  // namespace stenomap
