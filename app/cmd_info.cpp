// stenomap info <image>: header and voxel statistics of an image.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "app/command.h"
#include "framework/io/image_io.h"

namespace stenomap::cli {

Command info_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("info", "Print size, spacing, origin, direction, pixel type and statistics of an image");
  set_example(app, "stenomap info ct.nii.gz");
  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  app->add_option("image", *path, "Image file or DICOM folder")->required();
  app->add_flag("--json", *json, "Print JSON instead of text");
  return {app, [=] {
            ImageHeader h = read_header(*path);
            Volume<float> v = read_volume<float>(*path);
            VolumeStatistics s = statistics(v);
            const Geometry& g = v.geometry();
            if (*json) {
              nlohmann::json j{{"file", *path},       {"size", g.size},         {"spacing", g.spacing},
                               {"origin", g.origin},  {"direction", g.direction}, {"pixel_type", h.component_type},
                               {"min", s.min},        {"max", s.max},           {"mean", s.mean},
                               {"std", s.std},        {"nan_count", s.nan_count}, {"dicom", h.dicom}};
              fmt::print("{}\n", j.dump(2));
              return 0;
            }
            fmt::print("file:       {}\n", *path);
            fmt::print("size:       {} x {} x {} ({} voxels)\n", g.size[0], g.size[1], g.size[2], g.voxels());
            fmt::print("spacing:    {:g} {:g} {:g} mm\n", g.spacing[0], g.spacing[1], g.spacing[2]);
            fmt::print("origin:     {:g} {:g} {:g} mm\n", g.origin[0], g.origin[1], g.origin[2]);
            fmt::print("direction:  {:g} {:g} {:g} / {:g} {:g} {:g} / {:g} {:g} {:g}\n", g.direction[0], g.direction[1],
                       g.direction[2], g.direction[3], g.direction[4], g.direction[5], g.direction[6], g.direction[7],
                       g.direction[8]);
            fmt::print("pixel type: {}{}\n", h.component_type, h.dicom ? " (DICOM series, rescaled)" : "");
            fmt::print("min/max:    {:g} / {:g}\n", s.min, s.max);
            fmt::print("mean/std:   {:g} / {:g}\n", s.mean, s.std);
            fmt::print("NaN count:  {}\n", s.nan_count);
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(info, 10, info_command);

}  // namespace stenomap::cli
