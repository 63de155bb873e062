// blob_and_line (Figure 3.3): a bright sphere and a thin bright line along z beside it,
// touching it by default (gap 0), for the blob-boundary removal of §3.3.2.
#include <cmath>

#include "framework/registry/registry.h"
#include "phantoms/builtin_params.h"
#include "phantoms/centreline.h"
#include "phantoms/phantom.h"
#include "phantoms/rasterizer.h"

namespace stenomap::phantoms {

namespace {

Scene blob_and_line(const ParamSet& p) {
  const auto spacing = read_spacing(p);
  const double blob_d = p.get_float("blob_diameter_mm"), line_d = p.get_float("line_diameter_mm"), gap = p.get_float("gap_mm");
  const double margin = 5, hu = p.get_float("hu");
  const Vec3 extent(margin + blob_d + gap + line_d + margin, blob_d + 2 * margin, blob_d + 4 * margin);
  Scene s;
  s.name = "blob_and_line";
  s.background_hu = p.get_float("background_hu");
  s.imaging = read_imaging(p);
  s.grid.spacing = spacing;
  for (int a = 0; a < 3; ++a) s.grid.size[a] = static_cast<int64_t>(std::ceil(extent[a] / spacing[a]));
  const double y = 0.5 * (s.grid.size[1] - 1) * spacing[1], z_mid = 0.5 * (s.grid.size[2] - 1) * spacing[2];
  s.blobs.push_back({"blob", Vec3(margin + blob_d / 2, y, z_mid), Vec3::Constant(blob_d / 2), hu});
  Tube line;
  line.name = "line";
  const double x = margin + blob_d + gap + line_d / 2;
  line.centreline = straight_line(Vec3(x, y, 0), Vec3(x, y, (s.grid.size[2] - 1) * spacing[2]));
  line.radius_start = line.radius_end = line_d / 2;
  line.hu_start = line.hu_end = hu;
  line.segments = {{1, "line", 0, 1}};
  s.tubes.push_back(line);
  return s;
}

const ParamSchema kParams =
    concat(concat({float_param("blob_diameter_mm", 12, 1, 100, "mm", "sphere diameter"),
                   float_param("line_diameter_mm", 2.5, 0.3, 20, "mm", "line (tube) diameter"),
                   float_param("gap_mm", 0, -5, 50, "mm", "sphere surface to line surface (0: touching, < 0: overlapping)"),
                   float_param("hu", 400, -1024, 3071, "HU", "intensity of the sphere and the line"),
                   float_param("background_hu", 0, -1024, 3071, "HU", "background intensity")},
                  spacing_params(0.35, 0.45)),
           imaging_params(0, 0));

STENOMAP_REGISTER_PLUGIN(blob_and_line,
                         (PluginInfo{PluginKind::Phantom, "blob_and_line",
                                     "Figure 3.3: a bright sphere with a thin bright line touching it", kParams}),
                         PhantomFactory([](const ParamSet& p, uint64_t seed) {
                           return std::vector<PhantomDataset>{rasterize_scene(blob_and_line(p), seed)};
                         }));

}  // namespace

}  // namespace stenomap::phantoms
