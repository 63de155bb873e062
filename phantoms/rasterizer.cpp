#include "phantoms/rasterizer.h"

#include <oneapi/tbb/parallel_for.h>

#include <Eigen/Core>
#include <atomic>
#include <cmath>
#include <vector>

#include "framework/util/progress.h"
#include "phantoms/dataset_meta.h"
#include "phantoms/imaging.h"
#include "phantoms/scene_sampler.h"
#include "phantoms/seeds.h"

namespace stenomap::phantoms {

namespace {

// Physical point = origin + D diag(spacing) index (the ITK convention of volume.h).
struct IndexToPhysical {
  Eigen::Matrix3d m;
  Vec3 origin;
  explicit IndexToPhysical(const Geometry& g) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = g.direction[3 * r + c] * g.spacing[c];
    origin = Vec3(g.origin[0], g.origin[1], g.origin[2]);
  }
  Vec3 operator()(double x, double y, double z) const { return origin + m * Vec3(x, y, z); }
};

// One voxel: the scene at its centre, or, where a boundary is within `band`, the mean
// HU of k^3 sub-voxel points (partial volume) with the lumen mask by majority; the
// labels are the centre's, or those of the lumen part when the centre is outside.
PointSample sample_voxel(const SceneSampler& sampler, const IndexToPhysical& to_physical, int64_t x, int64_t y, int64_t z,
                         int k, double band) {
  PointSample v = sampler.at(to_physical(x, y, z));
  if (k == 1 || v.boundary_mm >= band) return v;
  double sum = 0;
  int inside = 0;
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b)
      for (int e = 0; e < k; ++e) {
        const PointSample s = sampler.at(to_physical(x + (e + 0.5) / k - 0.5, y + (b + 0.5) / k - 0.5, z + (a + 0.5) / k - 0.5));
        sum += s.hu;
        inside += s.vessel_lumen;
        if (s.vessel_lumen && v.segment == 0) {
          v.segment = s.segment;
          v.truth = s.truth;
        }
      }
  v.hu = static_cast<float>(sum / (k * k * k));
  v.vessel_lumen = 2 * inside >= k * k * k;
  return v;
}

}  // namespace

PhantomDataset rasterize_scene(const Scene& scene, uint64_t seed) {
  const Geometry& g = scene.grid;
  const IndexToPhysical to_physical(g);
  const double band = 0.5 * Vec3(g.spacing[0], g.spacing[1], g.spacing[2]).norm();
  const SceneSampler sampler(scene, band + 0.1);
  const int k = std::max(1, scene.imaging.supersample);

  PhantomDataset d;
  d.name = scene.name;
  d.image = Volume<float>(g);
  d.truth = Volume<uint8_t>(g);
  d.vessel = Volume<uint8_t>(g);
  d.segments = Volume<uint16_t>(g);
  std::vector<std::atomic<int64_t>> plaque_voxels(scene.stenoses.size()), calcium_voxels(scene.stenoses.size());

  Progress progress("phantom " + scene.name, g.size[2]);
  tbb::parallel_for(int64_t{0}, g.size[2], [&](int64_t z) {
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        const PointSample v = sample_voxel(sampler, to_physical, x, y, z, k, band);
        const size_t i = d.image.index(x, y, z);
        d.image[i] = v.hu;
        d.vessel[i] = v.vessel_lumen;
        d.truth[i] = v.truth;
        d.segments[i] = v.segment;
        if (v.plaque_of >= 0) {
          plaque_voxels[v.plaque_of]++;
          if (v.calcium) calcium_voxels[v.plaque_of]++;
        }
      }
    progress.advance();
  });
  progress.finish();

  gaussian_blur(d.image, scene.imaging.blur_mm);
  // Datasets of a suite get independent noise for one seed.
  add_noise(d.image, scene.imaging.noise_hu, scene.imaging.noise_correlation_mm, mix_seed(seed, name_seed(scene.name)));

  std::vector<int64_t> plaque(plaque_voxels.begin(), plaque_voxels.end()), calcium(calcium_voxels.begin(), calcium_voxels.end());
  d.meta = describe_dataset(scene, sampler, plaque, calcium, seed);
  return d;
}

}  // namespace stenomap::phantoms
