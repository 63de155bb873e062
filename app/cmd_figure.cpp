// stenomap figure <figure.yaml>: panels side by side with captions (see figure.h).
#include <fmt/format.h>

#include "app/command.h"
#include "framework/render/figure.h"

namespace stenomap::cli {

Command figure_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("figure", "Render a figure: rendering and MPR panels side by side with captions");
  set_example(app, "stenomap figure experiments/figures/fig3_6_opacity_modulation.yaml --data out/data -o out/figures");
  auto yaml = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto data = std::make_shared<std::string>(".");
  auto backend = std::make_shared<std::string>();
  app->add_option("figure", *yaml, "Figure YAML (schema: docs/rendering.md)")->required();
  app->add_option("--data", *data, "Folder the panels' volume and map paths start from")->capture_default_str();
  app->add_option("--backend", *backend, "gl or cpu, overriding the file's backend");
  app->add_option("-o,--output", *out, "Output folder")->required();
  return {app, [=] {
            render::FigureRun run;
            run.data_dir = *data;
            if (!backend->empty()) run.backend = render::parse_backend(*backend);
            fmt::print("wrote {}\n", render::render_figure(*yaml, *out, run));
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(figure, 52, figure_command);

}  // namespace stenomap::cli
