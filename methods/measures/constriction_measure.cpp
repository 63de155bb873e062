// constriction (eq. 3.7-3.9) on every voxel: the second pass without a search space.
#include <algorithm>
#include <cmath>

#include "framework/registry/registry.h"
#include "methods/hessian/eigen_source.h"
#include "methods/hessian/gl_hessian_eigen.h"
#include "methods/measures/eigen_measures_glsl.h"
#include "methods/measures/measure.h"
#include "methods/measures/stenosis_map.h"

namespace stenomap {

namespace {

ParamSchema constriction_params() {
  ParamSchema s = intensity_params();
  s.push_back(bool_param("scale_normalized", true, "multiply second derivatives by sigma^2 (mm)"));
  s.push_back(float_param("vessel_diameter_mm", 3.5, 0.3, 60, "mm", "sigma_stenosis = d/8 unless sigma_stenosis_mm is set"));
  for (auto& p : stenosis_pass_params(false)) s.push_back(p);
  for (auto& p : calcium_params(false)) s.push_back(p);
  return s;
}

class Constriction : public Measure {
 public:
  explicit Constriction(const ParamSet& p) : params_(StenosisMapParams::from(p, MapPasses::Stenosis)) {}
  Volume<float> run(const Volume<float>& image, MeasureContext& ctx) const override {
    const SliceProvider input = preprocessed_slices(image, params_.pre);
    Volume<float> out = image.like<float>(0.f);
    for (double k : params_.stenosis.scales) {
      HessianOptions h = params_.stenosis_hessian(k);
      h.backend = ctx.backend;
      if (h.backend == ComputeBackend::Gl && !ctx.cache) {  // the constriction on the GPU too
        const size_t slice = static_cast<size_t>(image.nx() * image.ny());
        gl_for_each_measure_slab(image.geometry(), input, h, constriction_measure_glsl(params_.stenosis.constriction),
                                 [&](int64_t z0, int64_t z1, const float* v) {
                                   float* o = out.data() + static_cast<size_t>(z0) * slice;
                                   for (size_t i = 0; i < static_cast<size_t>(z1 - z0) * slice; ++i) o[i] = std::max(o[i], v[i]);
                                 });
        continue;
      }
      const auto fields = eigen_fields(image, h, params_.pre.tag(), input, ctx.cache);
      const EigenFields& f = *fields;
      for (size_t i = 0; i < out.voxels(); ++i)
        out[i] = std::max(out[i], constriction(f.l1[i], f.l2[i], f.l3[i], params_.stenosis.constriction));
    }
    return out;
  }

 private:
  StenosisMapParams params_;
};

}  // namespace

STENOMAP_REGISTER_PLUGIN(constriction,
                         (PluginInfo{PluginKind::Measure, "constriction",
                                     "constriction measure M_constrict of eq. 3.7-3.9 on every voxel", constriction_params()}),
                         MeasureFactory([](const ParamSet& p) { return std::make_unique<Constriction>(p); }));

}  // namespace stenomap
