// stenomap map <in> -o <map.mha> [--config file.yaml] [--set key=value]... [--u8]
#include <fmt/format.h>

#include <chrono>

#include "app/backend_option.h"
#include "app/command.h"
#include "framework/config/experiment.h"
#include "framework/io/image_io.h"
#include "framework/util/memory_budget.h"
#include "framework/registry/registry.h"
#include "framework/volume/hu_check.h"
#include "framework/util/conventions.h"
#include "framework/util/error.h"
#include "framework/util/progress.h"
#include "framework/util/results.h"
#include "methods/measures/measure.h"

namespace stenomap::cli {

Command map_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("map", "Compute the stenosis map of a CT volume (in HU): the lumen-profile lesion map, or the seed's stenosis map");
  set_example(app, "stenomap map ccta.nii.gz -o ccta.map.mha --u8 --set vessel_diameter_mm=3.0");
  struct Opts {
    std::string in, out, config, measure = kDefaultMapMeasure, backend = "auto";
    std::vector<std::string> set;
    bool u8 = false;
  };
  auto o = std::make_shared<Opts>();
  app->add_option("input", o->in, "CT volume in HU")->required();
  app->add_option("-o,--output", o->out, "Output map (.mha, .nrrd, .nii.gz)")->required();
  app->add_option("--config", o->config, "Experiment YAML whose pipeline section gives the measure and parameters");
  app->add_option("--measure", o->measure, "lumen_profile (lesions, the default), stenosis_map (the seed's method, robust defaults) or stenosis_map_published")->capture_default_str();
  add_set_option(app, o->set);
  app->add_flag("--u8", o->u8, "Store the 8-bit map of §3.5 (0..255 for [0,1])");
  add_backend_option(app, o->backend);
  return {app, [o] {
            std::string measure = o->measure;
            ParamSet params;
            if (!o->config.empty()) {
              Experiment ex = load_experiment(o->config);
              measure = ex.pipeline.plugin;
              params = ex.pipeline.params;
              for (const auto& a : o->set) {
                try {
                  params.apply_assignment(a);
                } catch (const ParamProblem& e) {
                  throw usage_error("--set " + e.key, e.message);
                }
              }
            } else {
              params = Registry::instance().resolve(PluginKind::Measure, measure, o->set);
            }
            if (measure != "stenosis_map" && measure != "stenosis_map_published" && measure != "lumen_profile")
              throw usage_error(measure, "`stenomap map` runs lumen_profile, stenosis_map or stenosis_map_published; use `stenomap measure` for others");
            // The detection threshold: a detector that declares T_constrict sets it.
            const double t_constrict = params.has("T_constrict") ? params.get_float("T_constrict") : kDefaultTConstrict;
            check_memory_for(o->in, kMapBytesPerVoxel, "`stenomap map`");
            Volume<float> image = read_volume<float>(o->in);
            require_finite(image, o->in);
            if (const std::string w = hu_warning(image); !w.empty()) fmt::print(stderr, "stenomap: warning: {}: {}\n", o->in, w);
            const ComputeBackend backend = resolve_backend(o->backend);
            auto t0 = std::chrono::steady_clock::now();
            Progress progress("stenosis map", 1);
            MeasureContext ctx;
            ctx.backend = backend;
            Volume<float> map = make_measure(measure, params)->run(image, ctx);
            progress.finish();
            double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (o->u8) write_volume(quantize_unit_interval(map), o->out);
            else write_volume(map, o->out);
            size_t above = 0;
            for (float v : map) above += v > t_constrict;
            nlohmann::json config{{"measure", measure}, {"params", params.to_json()}, {"u8", o->u8}, {"backend", to_string(backend)},
                                  {"classification", {{"T_constrict", t_constrict}}}};
            write_result_json(o->out + ".json",
                              {{"input", o->in}, {"map", o->out}, {"measure", measure}, {"params", params.to_json()},
                               {"T_constrict", t_constrict}, {"voxels_above_T_constrict", above},
                               {"seconds", secs}, {"size", image.geometry().size}, {"spacing", image.geometry().spacing}},
                              config);
            fmt::print(stderr, "wrote {} and {}.json ({:.2f} s)\n", o->out, o->out, secs);
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(map, 21, map_command);

}  // namespace stenomap::cli
