// brain_tumor_like (Chapter 4): an MR-like head in which a tumour-like region has the
// same mean intensity as the tissue around it but a coarser, stronger texture, so that
// only statistical or texture features (not the intensity) can separate it.
#include <oneapi/tbb/parallel_for.h>

#include <cmath>
#include <numbers>
#include <random>

#include "framework/registry/registry.h"
#include "framework/util/provenance.h"
#include "phantoms/builtin_params.h"
#include "phantoms/dataset_meta.h"
#include "phantoms/imaging.h"
#include "phantoms/phantom.h"
#include "phantoms/seeds.h"

namespace stenomap::phantoms {

namespace {

constexpr double kTissueMean = 100;

// Zero-mean Gaussian texture of standard deviation `std` and correlation length `sigma_mm`.
Volume<float> texture(const Geometry& g, double std, double sigma_mm, uint64_t seed) {
  Volume<float> v(g, 0.0f);
  add_noise(v, std, sigma_mm, seed);
  return v;
}

PhantomDataset brain_tumor_like(const ParamSet& p, uint64_t seed) {
  Geometry g;
  g.spacing = read_spacing(p);
  const Vec3 extent(96, 96, 72), head_radii(40, 44, 32), tumour_centre(58, 40, 38);
  for (int a = 0; a < 3; ++a) {
    g.size[a] = static_cast<int64_t>(std::ceil(extent[a] / g.spacing[a]));
    g.origin[a] = 0.5 * g.spacing[a];
  }
  const double radius = p.get_float("tumour_radius_mm");
  // An irregular outline: r(theta, phi) = R (1 + 0.12 sin(2 theta + a) cos(phi + b)).
  std::mt19937_64 rng(mix_seed(seed, name_seed("brain_tumor_like/outline")));
  std::uniform_real_distribution<double> phase(0, 2 * std::numbers::pi);
  const double a = phase(rng), b = phase(rng);

  const Volume<float> fine = texture(g, p.get_float("tissue_std"), p.get_float("tissue_correlation_mm"), mix_seed(seed, 1));
  const Volume<float> coarse = texture(g, p.get_float("tumour_std"), p.get_float("tumour_correlation_mm"), mix_seed(seed, 2));
  PhantomDataset d;
  d.name = "brain_tumor_like";
  d.image = Volume<float>(g, 0.0f);
  d.truth = Volume<uint8_t>(g);
  d.vessel = Volume<uint8_t>(g);
  d.segments = Volume<uint16_t>(g);
  const Vec3 head_centre = extent / 2;
  tbb::parallel_for(int64_t{0}, g.size[2], [&](int64_t z) {
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        const Vec3 pos(g.origin[0] + x * g.spacing[0], g.origin[1] + y * g.spacing[1], g.origin[2] + z * g.spacing[2]);
        const size_t i = d.image.index(x, y, z);
        if (((pos - head_centre).array() / head_radii.array()).matrix().norm() >= 1) continue;
        const Vec3 q = pos - tumour_centre;
        const double theta = std::acos(std::clamp(q.z() / std::max(q.norm(), 1e-9), -1.0, 1.0)), phi = std::atan2(q.y(), q.x());
        const bool tumour = q.norm() < radius * (1 + 0.12 * std::sin(2 * theta + a) * std::cos(phi + b));
        d.image[i] = static_cast<float>(kTissueMean + (tumour ? coarse[i] : fine[i]));
        d.truth[i] = tumour;
        d.segments[i] = tumour ? 2 : 1;
      }
  });
  gaussian_blur(d.image, p.get_float("blur_mm"));
  add_noise(d.image, p.get_float("noise_hu"), 0, mix_seed(seed, 3));

  d.meta = dataset_header(d.name, g, seed, "arbitrary (MR-like)");
  d.meta["regions"] = {{{"label", 1}, {"segment", 2}, {"name", "tumour"}, {"mean", kTissueMean},
                        {"texture_std", p.get_float("tumour_std")},
                        {"texture_correlation_mm", p.get_float("tumour_correlation_mm")}, {"radius_mm", radius},
                        {"centre_mm", {tumour_centre.x(), tumour_centre.y(), tumour_centre.z()}}},
                       {{"label", 0}, {"segment", 1}, {"name", "tissue"}, {"mean", kTissueMean},
                        {"texture_std", p.get_float("tissue_std")},
                        {"texture_correlation_mm", p.get_float("tissue_correlation_mm")}}};
  d.meta["segments"] = {{{"id", 1}, {"name", "tissue"}}, {{"id", 2}, {"name", "tumour"}}};
  d.meta["stenoses"] = nlohmann::json::array();
  return d;
}

const ParamSchema kParams = concat(
    {float_param("tumour_radius_mm", 14, 3, 30, "mm", "mean radius of the tumour-like region"),
     float_param("tumour_std", 22, 0, 200, "", "texture standard deviation inside the region"),
     float_param("tumour_correlation_mm", 2.0, 0, 10, "mm", "texture correlation length inside the region"),
     float_param("tissue_std", 8, 0, 200, "", "texture standard deviation of the surrounding tissue"),
     float_param("tissue_correlation_mm", 0.6, 0, 10, "mm", "texture correlation length of the surrounding tissue"),
     float_param("blur_mm", 0.5, 0, 5, "mm", "scanner PSF, Gaussian sigma"),
     float_param("noise_hu", 2, 0, 100, "", "white noise added after the blur")},
    spacing_params(1.0, 1.0));

STENOMAP_REGISTER_PLUGIN(brain_tumor_like,
                         (PluginInfo{PluginKind::Phantom, "brain_tumor_like",
                                     "Chapter 4: a region of the same mean intensity but a different texture", kParams}),
                         PhantomFactory([](const ParamSet& p, uint64_t seed) {
                           return std::vector<PhantomDataset>{brain_tumor_like(p, seed)};
                         }));

}  // namespace

}  // namespace stenomap::phantoms
