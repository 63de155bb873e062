// coronary_tree: the whole LM/LAD/D1/D2/LCX/OM1/RCA tree of coronary_anatomy.h with five
// stenoses of the three plaque types, three of them significant.
#include <fmt/format.h>

#include <algorithm>

#include "framework/registry/registry.h"
#include "framework/util/error.h"
#include "phantoms/builtin_params.h"
#include "phantoms/coronary_anatomy.h"
#include "phantoms/phantom.h"
#include "phantoms/rasterizer.h"

namespace stenomap::phantoms {

namespace {

struct PlannedStenosis {
  const char* vessel;
  int segment;
  double at, obstruction, length_mm, eccentricity;
  PlaqueType plaque;
};

const PlannedStenosis kStenoses[] = {
    {"LAD", 6, 0.5, 0.7, 6, 0.0, PlaqueType::NonCalcified}, {"LCX", 11, 0.5, 0.5, 5, 0.6, PlaqueType::Calcified},
    {"RCA", 2, 0.5, 0.9, 8, 0.3, PlaqueType::Mixed},        {"LAD", 7, 0.6, 0.3, 5, 0.5, PlaqueType::NonCalcified},
    {"D1", 9, 0.45, 0.4, 4, 0.0, PlaqueType::Mixed}};

Scene coronary_tree(const ParamSet& p, uint64_t seed) {
  std::optional<std::array<int64_t, 3>> size;
  if (const auto& v = p.get_floats("size"); !v.empty()) {
    if (v.size() != 3) throw usage_error("coronary_tree: size", "give three voxel counts nx,ny,nz (or nothing for the tree's box)");
    size = std::array<int64_t, 3>{static_cast<int64_t>(v[0]), static_cast<int64_t>(v[1]), static_cast<int64_t>(v[2])};
  }
  Scene s = coronary_scene(CoronaryView::Tree, read_spacing(p), seed, size);
  s.name = "coronary_tree";
  s.imaging = read_imaging(p);
  for (const auto& planned : kStenoses) {
    const auto tube = std::find_if(s.tubes.begin(), s.tubes.end(), [&](const Tube& t) { return t.name == planned.vessel; });
    const auto at = tube == s.tubes.end() ? std::nullopt : segment_fraction(*tube, planned.segment, planned.at);
    if (!at)
      throw usage_error("coronary_tree: size", fmt::format("the grid cuts off segment {} of {}; use a larger size", planned.segment,
                                                           planned.vessel));
    Stenosis st;
    st.vessel = planned.vessel;
    st.at = *at;
    st.obstruction = planned.obstruction;
    st.length_mm = planned.length_mm;
    st.eccentricity = planned.eccentricity;
    st.plaque = planned.plaque;
    s.stenoses.push_back(st);
  }
  return s;
}

const ParamSchema kParams =
    concat(concat({float_list_param("size", {}, 1, 4096, "voxels",
                                    "grid nx,ny,nz centred on the tree (empty: the tree's 84x52x60 mm box)")},
                  spacing_params(0.35, 0.45)),
           imaging_params(25, 0.3));

STENOMAP_REGISTER_PLUGIN(coronary_tree,
                         (PluginInfo{PluginKind::Phantom, "coronary_tree",
                                     "LM/LAD/LCX/RCA tree with side branches on a heart, aorta, chambers; 5 stenoses, 3 plaque types", kParams}),
                         PhantomFactory([](const ParamSet& p, uint64_t seed) {
                           return std::vector<PhantomDataset>{rasterize_scene(coronary_tree(p, seed), seed)};
                         }));

}  // namespace

}  // namespace stenomap::phantoms
