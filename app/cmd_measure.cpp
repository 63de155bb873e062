// stenomap measure <plugin> <in> -o <out> [--set key=value]...: run one measure.
#include <fmt/format.h>

#include "app/backend_option.h"
#include "app/command.h"
#include "framework/io/image_io.h"
#include "framework/registry/registry.h"
#include "framework/util/results.h"
#include "methods/measures/measure.h"

namespace stenomap::cli {

Command measure_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("measure", "Run one registered measure (see `stenomap list measures`) on an image");
  set_example(app, "stenomap measure frangi ct.mha -o vesselness.mha --set sigmas=0.5,1.0");
  struct Opts {
    std::string plugin, in, out, backend = "auto";
    std::vector<std::string> set;
  };
  auto o = std::make_shared<Opts>();
  app->add_option("plugin", o->plugin, "Measure plugin name")->required();
  app->add_option("input", o->in, "Input image (CT in HU)")->required();
  app->add_option("-o,--output", o->out, "Output image (float)")->required();
  add_set_option(app, o->set);
  add_backend_option(app, o->backend);
  return {app, [o] {
            ParamSet params = Registry::instance().resolve(PluginKind::Measure, o->plugin, o->set);
            Volume<float> image = read_volume<float>(o->in);
            require_finite(image, o->in);
            MeasureContext ctx;
            ctx.backend = resolve_backend(o->backend);
            Volume<float> out = make_measure(o->plugin, params)->run(image, ctx);
            write_volume(out, o->out);
            write_result_json(o->out + ".json", {{"measure", o->plugin}, {"input", o->in}, {"output", o->out}},
                              {{"measure", o->plugin}, {"params", params.to_json()}, {"backend", to_string(ctx.backend)}});
            fmt::print(stderr, "wrote {}\n", o->out);
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(measure, 20, measure_command);

}  // namespace stenomap::cli
