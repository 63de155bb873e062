#include "phantoms/dataset_meta.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "framework/util/provenance.h"
#include "phantoms/centreline.h"
#include "phantoms/phantom.h"

namespace stenomap::phantoms {

namespace {

// v rounded to `decimals` decimals, as the shortest double that prints so.
double round_to(double v, int decimals) { return std::stod(fmt::format("{:.{}f}", v, decimals)); }

nlohmann::json rounded(const Vec3& v, int decimals) {
  return nlohmann::json::array({round_to(v.x(), decimals), round_to(v.y(), decimals), round_to(v.z(), decimals)});
}

size_t tube_index(const Scene& scene, const std::string& name) {
  return std::find_if(scene.tubes.begin(), scene.tubes.end(), [&](const Tube& t) { return t.name == name; }) -
         scene.tubes.begin();
}

// The centreline sample at the stenosis centre.
const TubeModel::Sample& centre_sample(const Scene& scene, const SceneSampler& sampler, const Stenosis& st) {
  const Tube& t = scene.tubes[tube_index(scene, st.vessel)];
  const int last = static_cast<int>(t.centreline.size()) - 1;
  return sampler.tubes()[tube_index(scene, st.vessel)].sample(static_cast<int>(std::lround(st.at * last)));
}

nlohmann::json describe_stenosis(const Scene& scene, const SceneSampler& sampler, size_t k, int64_t plaque_voxels,
                                 int64_t calcium_voxels) {
  const Stenosis& st = scene.stenoses[k];
  const auto& s = centre_sample(scene, sampler, st);
  const Tube& tube = scene.tubes[tube_index(scene, st.vessel)];
  std::string segment_name;
  for (const auto& seg : tube.segments)
    if (seg.id == s.segment) segment_name = seg.name;
  const auto index = scene.grid.to_index({s.position.x(), s.position.y(), s.position.z()});
  const double reference_radius = tube.radius_start + st.at * (tube.radius_end - tube.radius_start);
  return {{"label", sampler.labels()[k]},
          {"vessel", st.vessel},
          {"segment", s.segment},
          {"segment_name", segment_name},
          {"obstruction_percent", round_to(100 * st.obstruction, 2)},
          {"significant", st.obstruction >= kSignificantObstruction},
          {"plaque", to_string(st.plaque)},
          {"plaque_voxels", plaque_voxels},
          {"calcium_fraction", plaque_voxels ? round_to(double(calcium_voxels) / plaque_voxels, 3) : 0.0},
          {"length_mm", st.length_mm},
          {"profile", to_string(st.profile)},
          {"eccentricity", st.eccentricity},
          {"centre_mm", rounded(s.position, 3)},
          {"centre_voxel", rounded(Vec3(index[0], index[1], index[2]), 3)},
          {"direction", rounded(s.tangent, 4)},
          {"reference_diameter_mm", round_to(2 * reference_radius, 3)},
          {"lumen_diameter_mm", round_to(2 * reference_radius * (1 - st.obstruction), 3)}};
}

}  // namespace

nlohmann::json dataset_header(const std::string& name, const Geometry& g, uint64_t seed, const std::string& units) {
  return {{"name", name},       {"generator_version", kPhantomGeneratorVersion},
          {"code_version", code_version()}, {"seed", seed},
          {"size", g.size},     {"spacing", g.spacing},
          {"origin", g.origin}, {"direction", g.direction},
          {"units", units}};
}

nlohmann::json describe_dataset(const Scene& scene, const SceneSampler& sampler, const std::vector<int64_t>& plaque_voxels,
                                const std::vector<int64_t>& calcium_voxels, uint64_t seed) {
  const Geometry& g = scene.grid;
  nlohmann::json j = dataset_header(scene.name, g, seed, "HU");
  j["imaging"] = {{"blur_mm", scene.imaging.blur_mm},
                  {"noise_hu", scene.imaging.noise_hu},
                  {"noise_correlation_mm", scene.imaging.noise_correlation_mm},
                  {"supersample", scene.imaging.supersample}};
  j["tissues"] = {{"background_hu", scene.background_hu},
                  {"noncalcified_plaque_hu", scene.plaque.noncalcified_hu},
                  {"calcium_hu", scene.plaque.calcium_hu}};
  if (scene.heart) {
    j["tissues"]["myocardium_hu"] = scene.heart->myocardium_hu;
    j["tissues"]["cavity_hu"] = scene.heart->cavity_hu;
  }

  j["vessels"] = nlohmann::json::array();
  j["segments"] = nlohmann::json::array();
  for (const Tube& t : scene.tubes) {
    const double length = arc_length(t.centreline);
    j["vessels"].push_back({{"name", t.name},
                            {"of_interest", t.of_interest},
                            {"length_mm", round_to(length, 3)},
                            {"diameter_start_mm", 2 * t.radius_start},
                            {"diameter_end_mm", 2 * t.radius_end},
                            {"lumen_hu_start", round_to(t.hu_start, 1)},
                            {"lumen_hu_end", round_to(t.hu_end, 1)}});
    for (const auto& seg : t.segments) {
      double grade = 0;
      for (const auto& st : scene.stenoses)
        if (st.vessel == t.name && centre_sample(scene, sampler, st).segment == seg.id) grade = std::max(grade, st.obstruction);
      j["segments"].push_back({{"id", seg.id},
                               {"name", seg.name},
                               {"vessel", t.name},
                               {"from_mm", round_to(seg.from * length, 3)},
                               {"to_mm", round_to(seg.to * length, 3)},
                               {"reference_grade_percent", round_to(100 * grade, 2)}});
    }
  }
  j["stenoses"] = nlohmann::json::array();
  for (size_t k = 0; k < scene.stenoses.size(); ++k)
    j["stenoses"].push_back(describe_stenosis(scene, sampler, k, plaque_voxels[k], calcium_voxels[k]));
  // Calcified nodules in the wall that narrow nothing (spec key calcium_nodules): not
  // stenoses; a lesion reported on one is a false positive.
  j["calcium_nodules"] = nlohmann::json::array();
  const std::string prefix = "calcium_nodule:";
  for (const auto& b : scene.blobs)
    if (b.name.rfind(prefix, 0) == 0)
      j["calcium_nodules"].push_back({{"vessel", b.name.substr(prefix.size())},
                                      {"centre_mm", {round_to(b.centre.x(), 3), round_to(b.centre.y(), 3), round_to(b.centre.z(), 3)}},
                                      {"diameter_mm", 2 * b.radii.x()},
                                      {"hu", b.hu}});
  return j;
}

}  // namespace stenomap::phantoms
