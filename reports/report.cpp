#include "reports/report.h"

#include <filesystem>

#include "framework/util/atomic_file.h"
#include "reports/html_report.h"
#include "reports/lesion_section.h"
#include "reports/markdown_report.h"
#include "reports/report_content.h"

namespace fs = std::filesystem;

namespace stenomap {

void write_report(const std::string& dir, const std::vector<std::string>& compare, const std::string& lesions_dir) {
  SweepFolder folder = read_sweep_folder(dir);
  for (const auto& other : compare) folder.compared.push_back(read_sweep_folder(other));
  ReportContent content = report_content(folder);
  if (!lesions_dir.empty()) content.lesions = lesion_sections(lesions_dir);  // everything read before anything is written
  bool any_plot = !content.plots.empty();
  for (const auto& d : content.lesions) any_plot = any_plot || !d.profiles.empty();
  if (any_plot) ensure_directory((fs::path(dir) / "plots").string());
  for (const auto& p : content.plots) write_text_atomically((fs::path(dir) / plot_file(p)).string(), p.svg);
  for (const auto& d : content.lesions) {
    for (const auto& p : d.profiles) write_text_atomically((fs::path(dir) / plot_file(p)).string(), p.svg);
    if (d.cpr.png.empty()) continue;
    ensure_directory((fs::path(dir) / "lesions").string());
    write_text_atomically((fs::path(dir) / d.cpr.path).string(), d.cpr.png);
  }
  write_text_atomically((fs::path(dir) / "report.md").string(), markdown_report(content));
  write_text_atomically((fs::path(dir) / "report.html").string(), html_report(content));
}

}  // namespace stenomap
