// stenomap lesions <ct> -o lesions.json [--map map.mha] [--seed x,y,z]... [--set key=value]...
#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "app/backend_option.h"
#include "app/command.h"
#include "framework/io/image_io.h"
#include "framework/util/memory_budget.h"
#include "framework/registry/registry.h"
#include "framework/volume/hu_check.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/progress.h"
#include "framework/util/results.h"
#include "methods/lumen/intensity_model.h"
#include "methods/lumen/lesion_files.h"
#include "methods/lumen/lumen_profile.h"

namespace stenomap::cli {

Command lesions_command(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "lesions", "Find coronary lesions with the lumen-profile detector: centrelines, lumen areas, reference diameters");
  set_example(app, "stenomap lesions ccta.nii.gz -o out/lesions.json --map out/map.mha --seed 12.5,-40,88");
  struct Opts {
    std::string in, out, map, backend = "auto";
    std::vector<std::string> seeds, set;
  };
  auto o = std::make_shared<Opts>();
  app->add_option("input", o->in, "CT volume in HU")->required();
  app->add_option("-o,--output", o->out,
                  "lesions.json; lesions.csv, .centrelines.csv and .centrelines.mrk.json (3D Slicer) go beside it")
      ->required();
  app->add_option("--map", o->map, "Also write the [0,1] lesion map (.mha, .nrrd, .nii.gz) with its .json sidecar");
  app->add_option("--seed", o->seeds, "A point on a coronary, x,y,z in mm (patient frame; repeatable)")
      ->type_name("X,Y,Z");
  add_set_option(app, o->set);
  add_backend_option(app, o->backend);
  return {app, [o] {
            std::vector<std::string> set = o->set;
            if (!o->seeds.empty()) {
              std::string all;
              for (const auto& s : o->seeds) all += (all.empty() ? "" : ",") + s;
              set.push_back("seeds_mm=" + all);
            }
            const ParamSet params = Registry::instance().resolve(PluginKind::Measure, "lumen_profile", set);
            LumenProfileParams p = LumenProfileParams::from(params);
            p.mask.backend = resolve_backend(o->backend);
            check_memory_for(o->in, kMapBytesPerVoxel, "`stenomap lesions`");
            Volume<float> image = read_volume<float>(o->in);
            require_finite(image, o->in);
            const std::string warning = hu_warning(image);
            if (!warning.empty()) fmt::print(stderr, "stenomap: warning: {}: {}\n", o->in, warning);
            const auto t0 = std::chrono::steady_clock::now();
            Progress progress("lumen profile", 1);
            LumenProfileResult r = detect_lesions(image, p);
            progress.finish();
            const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (!warning.empty()) r.notes.push_back(warning);
            const nlohmann::json config{{"measure", "lumen_profile"}, {"params", params.to_json()}, {"input", o->in},
                                        {"backend", to_string(p.mask.backend)}};
            const std::filesystem::path dir = std::filesystem::path(o->out).parent_path();
            if (!dir.empty()) ensure_directory(dir.string());
            nlohmann::json doc = lesions_document(r);
            doc["input"] = o->in;
            doc["T_constrict"] = p.lesions.significant_degree;
            doc["seconds"] = secs;
            write_result_json(o->out, doc, config);
            write_text_atomically(lesion_file_beside(o->out, ".csv"), lesions_csv(r));
            write_text_atomically(lesion_file_beside(o->out, ".centrelines.csv"), centrelines_csv(r));
            write_json(lesion_file_beside(o->out, ".centrelines.mrk.json"), slicer_markups(r.tree));
            if (!o->map.empty()) {
              write_volume(r.map, o->map);
              write_result_json(o->map + ".json",
                                {{"input", o->in}, {"map", o->map}, {"measure", "lumen_profile"},
                                 {"params", params.to_json()}, {"T_constrict", p.lesions.significant_degree}},
                                config);
            }
            size_t significant = 0;
            for (const auto& l : r.lesions) significant += l.significant;
            for (const auto& n : r.notes) fmt::print(stderr, "note: {}\n", n);
            fmt::print(stderr, "{} branches, {} lesions ({} significant, degree >= {:g} %); wrote {} ({:.2f} s)\n",
                       r.tree.branches.size(), r.lesions.size(), significant, 100 * p.lesions.significant_degree,
                       o->out, secs);
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(lesions, 22, lesions_command);

}  // namespace stenomap::cli
