// three_stenoses (Figure 3.5): straight parallel tubes of one diameter along z, bright
// in a dark background, each with one stenosis in the middle (50, 70 and 90 % by
// default), for the constriction measure.
#include <fmt/format.h>

#include <cmath>

#include "framework/registry/registry.h"
#include "framework/util/error.h"
#include "phantoms/builtin_params.h"
#include "phantoms/phantom.h"
#include "phantoms/centreline.h"
#include "phantoms/rasterizer.h"

namespace stenomap::phantoms {

namespace {

Scene three_stenoses(const ParamSet& p) {
  const auto spacing = read_spacing(p);
  const double diameter = p.get_float("diameter_mm"), length = p.get_float("length_mm");
  const auto& obstructions = p.get_floats("obstructions");
  if (obstructions.empty() || obstructions.size() > 8)
    throw usage_error("three_stenoses: obstructions", "give 1 to 8 obstruction fractions, one tube each");
  if (p.get_float("stenosis_length_mm") > length - 2 * diameter)
    throw usage_error("three_stenoses: stenosis_length_mm", "the stenosis must be shorter than the tube length minus two diameters");
  const double pitch = std::max(3 * diameter, diameter + 6);  // tube centre to centre
  Scene s;
  s.name = "three_stenoses";
  s.background_hu = p.get_float("background_hu");
  s.imaging = read_imaging(p);
  s.grid.spacing = spacing;
  s.grid.size = {static_cast<int64_t>(std::ceil(obstructions.size() * pitch / spacing[0])),
                 static_cast<int64_t>(std::ceil(pitch / spacing[1])), static_cast<int64_t>(std::ceil(length / spacing[2]))};
  const double y = 0.5 * (s.grid.size[1] - 1) * spacing[1], z_end = (s.grid.size[2] - 1) * spacing[2];
  for (size_t i = 0; i < obstructions.size(); ++i) {
    Tube t;
    t.name = fmt::format("tube{}", i + 1);
    const double x = (i + 0.5) * pitch;
    t.centreline = straight_line(Vec3(x, y, 0), Vec3(x, y, z_end));
    t.radius_start = t.radius_end = diameter / 2;
    t.hu_start = t.hu_end = p.get_float("lumen_hu");
    t.segments = {{static_cast<int>(i + 1), fmt::format("tube {} ({:g} %)", i + 1, 100 * obstructions[i]), 0, 1}};
    s.tubes.push_back(t);
    Stenosis st;
    st.vessel = t.name;
    st.at = 0.5;
    st.obstruction = obstructions[i];
    st.length_mm = p.get_float("stenosis_length_mm");
    st.profile = stenosis_profile_from_string(p.get_string("profile"));
    st.plaque = plaque_type_from_string(p.get_string("plaque"));
    st.eccentricity = p.get_float("eccentricity");
    s.stenoses.push_back(st);
  }
  return s;
}

const ParamSchema kParams = concat(
    concat({float_param("diameter_mm", 3.5, 0.5, 20, "mm", "tube (reference lumen) diameter"),
            float_list_param("obstructions", {0.5, 0.7, 0.9}, 0, 1, "", "diameter obstruction of each tube's stenosis (fraction)"),
            float_param("stenosis_length_mm", 6, 0.5, 100, "mm", "stenosed length"),
            float_param("length_mm", 30, 5, 500, "mm", "tube length (the z extent)"),
            choice_param("profile", "cosine", {"cosine", "gaussian", "flat"}, "narrowing profile along the tube"),
            choice_param("plaque", "noncalcified", {"noncalcified", "calcified", "mixed"}, "plaque filling the narrowing"),
            float_param("eccentricity", 0, 0, 1, "", "0: concentric lumen, 1: lumen against the wall"),
            float_param("lumen_hu", 400, -1024, 3071, "HU", "tube intensity"),
            float_param("background_hu", 0, -1024, 3071, "HU", "background intensity")},
           spacing_params(0.35, 0.45)),
    imaging_params(0, 0));

STENOMAP_REGISTER_PLUGIN(three_stenoses,
                         (PluginInfo{PluginKind::Phantom, "three_stenoses",
                                     "Figure 3.5: parallel tubes with 50/70/90 % stenoses, bright on dark", kParams}),
                         PhantomFactory([](const ParamSet& p, uint64_t seed) {
                           return std::vector<PhantomDataset>{rasterize_scene(three_stenoses(p), seed)};
                         }));

}  // namespace

}  // namespace stenomap::phantoms
