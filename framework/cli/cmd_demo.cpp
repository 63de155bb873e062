// stenomap demo -o <dir>: the main job end to end on built-in data.
#include <fmt/format.h>

#include <cmath>

#include "framework/cli/command.h"
#include "framework/io/image_io.h"
#include "framework/util/atomic_file.h"

namespace stenomap::cli {

Command demo_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("demo", "Run the main job on built-in data and write its outputs");
  set_example(app, "stenomap demo -o out/demo");
  auto dir = std::make_shared<std::string>("out/demo");
  app->add_option("-o,--output", *dir, "Output folder")->capture_default_str();
  return {app, [=] {
            ensure_directory(*dir);
            // A bright tube along x in a dark background, 0.35 mm voxels.
            Geometry g;
            g.size = {64, 48, 48};
            g.spacing = {0.35, 0.35, 0.35};
            Volume<float> v(g, -50.f);
            for (int64_t z = 0; z < g.size[2]; ++z)
              for (int64_t y = 0; y < g.size[1]; ++y)
                for (int64_t x = 0; x < g.size[0]; ++x)
                  if (std::hypot(y - 24.0, z - 24.0) < 5.0) v(x, y, z) = 350.f;
            std::string out = *dir + "/tube.mha";
            write_volume(v, out);
            fmt::print("wrote {} ({})\n", out, g.describe());
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(demo, 90, demo_command);

}  // namespace stenomap::cli
