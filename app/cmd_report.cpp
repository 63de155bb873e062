// stenomap report <dir>: report.html and report.md of a sweep folder.
#include <fmt/format.h>

#include <filesystem>

#include "app/command.h"
#include "reports/report.h"

namespace stenomap::cli {

Command report_command(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "report", "Write report.html (self-contained) and report.md with plots/*.svg for a sweep folder");
  set_example(app, "stenomap report out/table3_8\n  stenomap report out/froc_eval10_lumen_profile --compare out/froc_eval10_stenosis_map --lesions out/lesions");
  auto dir = std::make_shared<std::string>();
  auto compare = std::make_shared<std::vector<std::string>>();
  auto lesions = std::make_shared<std::string>();
  app->add_option("dir", *dir, "Sweep folder (results.jsonl, summary.json; optional figures/*.png, froc.json)")->required();
  app->add_option("--compare", *compare,
                  "Another sweep folder (repeatable) whose FROC curves join this report's FROC plot, named by experiment");
  app->add_option("--lesions", *lesions,
                  "A folder of `stenomap lesions -o <folder>/<dataset>.json` files: a lesion section per dataset (table, "
                  "CPR thumbnail, diameter profiles)");
  return {app, [=] {
            write_report(*dir, *compare, *lesions);
            fmt::print("{}\n", (std::filesystem::path(*dir) / "report.html").string());
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(report, 35, report_command);

}  // namespace stenomap::cli
