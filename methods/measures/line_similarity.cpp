// line_similarity (eq. 3.3-3.6): the tube-detection pass alone, or one of its terms.
#include "framework/registry/registry.h"
#include "methods/hessian/eigen_source.h"
#include "methods/hessian/gl_hessian_eigen.h"
#include "methods/measures/eigen_measures_glsl.h"
#include "methods/measures/measure.h"
#include "methods/measures/stenosis_map.h"

namespace stenomap {

namespace {

ParamSchema line_similarity_params() {
  ParamSchema s = intensity_params();
  s.push_back(bool_param("scale_normalized", true, "multiply second derivatives by sigma^2 (mm)"));
  for (auto& p : vessel_pass_params(true)) s.push_back(p);
  s.push_back(choice_param("output", "line", {"line", "R_blob", "R_sheet", "R_noise", "G_lambda1"},
                           "SM_line (0/1) or one of its terms, for debugging"));
  return s;
}

class LineSimilarity : public Measure {
 public:
  explicit LineSimilarity(const ParamSet& p) : params_(StenosisMapParams::from(p, MapPasses::Vessel)), output_(p.get_string("output")) {}
  Volume<float> run(const Volume<float>& image, MeasureContext& ctx) const override {
    HessianOptions h = params_.vessel_hessian();
    h.gradient = h.gradient || output_ == "G_lambda1";
    h.backend = ctx.backend;
    Volume<float> out = image.like<float>();
    if (output_ == "line" && h.backend == ComputeBackend::Gl && !ctx.cache) {  // the line test on the GPU too
      const size_t slice = static_cast<size_t>(image.nx() * image.ny());
      gl_for_each_measure_slab(image.geometry(), preprocessed_slices(image, params_.pre), h, line_measure_glsl(params_.vessel.line),
                               [&](int64_t z0, int64_t z1, const float* v) {
                                 std::copy(v, v + static_cast<size_t>(z1 - z0) * slice, out.data() + static_cast<size_t>(z0) * slice);
                               });
      return out;
    }
    const auto fields = eigen_fields(image, h, params_.pre.tag(), preprocessed_slices(image, params_.pre), ctx.cache);
    const EigenFields& f = *fields;
    const LineThresholds& t = params_.vessel.line;
    for (size_t i = 0; i < out.voxels(); ++i) {
      const float l1 = f.l1[i], l2 = f.l2[i], l3 = f.l3[i], g = h.gradient ? f.g[i] : 0.f;
      if (output_ == "line") out[i] = is_line(l1, l2, l3, g, t);
      else if (output_ == "R_blob") out[i] = r_blob(l1, l2, l3);
      else if (output_ == "R_sheet") out[i] = r_sheet(l2, l3);
      else if (output_ == "R_noise") out[i] = r_noise(l1, l2, l3);
      else out[i] = g;
    }
    return out;
  }

 private:
  StenosisMapParams params_;
  std::string output_;
};

}  // namespace

STENOMAP_REGISTER_PLUGIN(line_similarity,
                         (PluginInfo{PluginKind::Measure, "line_similarity",
                                     "line similarity SM_line of eq. 3.3-3.6 (tube detection), or R_blob/R_sheet/R_noise/G_lambda1",
                                     line_similarity_params()}),
                         MeasureFactory([](const ParamSet& p) { return std::make_unique<LineSimilarity>(p); }));

}  // namespace stenomap
