#include "methods/measures/stenosis_map.h"

#include <oneapi/tbb/parallel_for.h>

#include "framework/registry/registry.h"
#include "framework/util/conventions.h"
#include "framework/util/error.h"
#include "framework/volume/morphology.h"
#include "methods/hessian/eigen_source.h"
#include "methods/hessian/gl_hessian_eigen.h"
#include "methods/measures/eigen_measures_glsl.h"
#include "methods/measures/line_components.h"
#include "methods/measures/measure.h"

namespace stenomap {

ParamSchema vessel_pass_params(bool published) {
  return {
      float_param("vessel_diameter_mm", 3.5, 0.3, 60, "mm",
                  "diameter of the tubes of interest; sigma_vessel = d/4, sigma_stenosis = d/8 (Table 3.2 mean 3.57)"),
      float_param("sigma_vessel_mm", 0, 0, 20, "mm", "Gaussian scale of the tube pass; 0 = vessel_diameter_mm / 4"),
      int_param("vessel_window", 13, 3, 41, "voxels", "odd kernel support of the tube pass (Table 3.5)"),
      float_param("T_blob", 0.35, 0, 10, "", "eq. 3.3: R_blob < T_blob"),
      float_param("T_sheet", 0.25, 0, 1, "", "eq. 3.3: R_sheet > T_sheet"),
      float_param("T_noise", published ? 0.0035 : 0.012, 0, 10, "", "eq. 3.3: R_noise > T_noise (in the normalised units)"),
      float_param("T_G", 0.001, 0, 10, "per voxel", "eq. 3.3: G_lambda1 < T_G"),
      bool_param("gradient_test", published, "apply the eigenvalue-gradient test G_lambda1 < T_G"),
      choice_param("line_condition", published ? "published" : "cross_section", {"published", "cross_section"},
                   "eq. 3.3 signs: published l3<=l2<=l1<0, or cross_section l3<=l2<0 (l1 free)"),
      int_param("search_dilation", published ? 0 : 2, 0, 10, "voxels", "dilation of the line mask into the search space"),
      int_param("min_line_component", published ? 0 : 100, 0, 100000, "voxels",
                "drop 26-connected line-mask components smaller than this before dilation (0: keep all)"),
  };
}

ParamSchema stenosis_pass_params(bool published) {
  return {
      float_param("sigma_stenosis_mm", 0, 0, 20, "mm", "Gaussian scale of the constriction pass; 0 = vessel_diameter_mm / 8"),
      int_param("stenosis_window", 9, 3, 41, "voxels", "odd kernel support of the constriction pass (Table 3.6)"),
      float_list_param("stenosis_scales", {1.0}, 0.25, 4, "", "multiples of sigma_stenosis (and of the window); the map is the maximum"),
      float_param("alpha", 0.115, 1e-3, 10, "", "eq. 3.8 width of F_L"),
      float_param("beta", 0.185, 1e-3, 10, "", "eq. 3.9 width of F_N"),
      choice_param("lambda1_normalization", published ? "none" : "lambda3", {"none", "norm", "lambda3"},
                   "|l1| in eq. 3.9: as printed, l1/||l||, or l1/|l3|"),
      float_param("T_noise_constriction", published ? 0 : 0.008, 0, 10, "",
                  "noise floor of the constriction pass: M = 0 where R_noise < this at sigma_stenosis (0: off)"),
  };
}

ParamSchema stenosis_map_params(bool published) {
  ParamSchema s = intensity_params();
  s.push_back(bool_param("scale_normalized", true, "multiply second derivatives by sigma^2 (mm)"));
  for (auto& p : vessel_pass_params(published)) s.push_back(p);
  for (auto& p : stenosis_pass_params(published)) s.push_back(p);
  for (auto& p : calcium_params(false)) s.push_back(p);  // measured: suppression lost more than it won
  s.push_back(choice_param("output", "map", {"map", "line_mask", "search_space"}, "which volume the measure returns"));
  return s;
}

VesselPass VesselPass::from(const ParamSet& p) {
  VesselPass v;
  const double d = p.get_float("vessel_diameter_mm");
  v.sigma_mm = p.get_float("sigma_vessel_mm") > 0 ? p.get_float("sigma_vessel_mm") : d / 4.0;
  v.window = static_cast<int>(p.get_int("vessel_window"));
  v.line.t_blob = static_cast<float>(p.get_float("T_blob"));
  v.line.t_sheet = static_cast<float>(p.get_float("T_sheet"));
  v.line.t_noise = static_cast<float>(p.get_float("T_noise"));
  v.line.t_g = static_cast<float>(p.get_float("T_G"));
  v.line.gradient_test = p.get_bool("gradient_test");
  v.line.condition = p.get_string("line_condition") == "published" ? LineCondition::Published : LineCondition::CrossSection;
  v.search_dilation = static_cast<int>(p.get_int("search_dilation"));
  v.min_component = p.get_int("min_line_component");
  if (v.window % 2 == 0) throw usage_error("vessel_window", "must be odd");
  return v;
}

StenosisPass StenosisPass::from(const ParamSet& p) {
  StenosisPass st;
  const double d = p.get_float("vessel_diameter_mm");
  st.sigma_mm = p.get_float("sigma_stenosis_mm") > 0 ? p.get_float("sigma_stenosis_mm") : d / 8.0;
  st.window = static_cast<int>(p.get_int("stenosis_window"));
  st.scales = p.get_floats("stenosis_scales");
  st.constriction.alpha = static_cast<float>(p.get_float("alpha"));
  st.constriction.beta = static_cast<float>(p.get_float("beta"));
  st.constriction.t_noise = static_cast<float>(p.get_float("T_noise_constriction"));
  const std::string& n = p.get_string("lambda1_normalization");
  st.constriction.normalization =
      n == "none" ? Lambda1Normalization::None : n == "norm" ? Lambda1Normalization::Norm : Lambda1Normalization::Lambda3;
  if (st.window % 2 == 0) throw usage_error("stenosis_window", "must be odd");
  return st;
}

StenosisMapParams StenosisMapParams::from(const ParamSet& p, MapPasses passes) {
  StenosisMapParams m;
  // Calcium suppression is a parameter of the constriction pass only.
  m.pre = Preprocessing::from(p, passes != MapPasses::Vessel);
  m.scale_normalized = p.get_bool("scale_normalized");
  if (passes != MapPasses::Stenosis) m.vessel = VesselPass::from(p);
  if (passes != MapPasses::Vessel) m.stenosis = StenosisPass::from(p);
  return m;
}

HessianOptions StenosisMapParams::vessel_hessian() const {
  HessianOptions o = hessian_options(vessel.sigma_mm, vessel.window, scale_normalized, pre.intensity_scale());
  o.gradient = vessel.line.gradient_test;
  return o;
}

HessianOptions StenosisMapParams::stenosis_hessian(double k) const {
  return hessian_options(stenosis.sigma_mm * k, scaled_window(stenosis.window, k), scale_normalized,
                         pre.intensity_scale());
}

namespace {

// eq. 3.3 over the n voxels of a slab (g null: the gradient test is off); the
// thresholds by value and __restrict pointers, so that the loop vectorises.
void line_mask_of(const float* __restrict l1, const float* __restrict l2, const float* __restrict l3,
                  const float* __restrict g, size_t n, LineThresholds t, uint8_t* __restrict out) {
  if (g) {
    for (size_t i = 0; i < n; ++i) out[i] = is_line(l1[i], l2[i], l3[i], g[i], t);
    return;
  }
  t.gradient_test = false;
  for (size_t i = 0; i < n; ++i) out[i] = is_line(l1[i], l2[i], l3[i], 0.f, t);
}

}  // namespace

StenosisMapResult compute_stenosis_map(const Volume<float>& image, const StenosisMapParams& P, EigenFieldCache* cache,
                                       ComputeBackend backend) {
  StenosisMapResult out;
  const size_t slice = static_cast<size_t>(image.nx() * image.ny());
  Preprocessing vessel_pre = P.pre;
  vessel_pre.suppress_calcium = false;  // calcium suppression belongs to the constriction pass
  const LineThresholds line = P.vessel.line;
  const ConstrictionParams cp = P.stenosis.constriction;

  // Pass 1, eq. 3.3: tube detection -> line mask. On the GL engine without a cache the
  // line test runs on the GPU too (eigen_measures_glsl.h) and only the mask comes back.
  const bool gpu_measures = backend == ComputeBackend::Gl && !cache;
  out.line_mask = image.like<uint8_t>(0);
  uint8_t* lm = out.line_mask.data();
  HessianOptions vessel = P.vessel_hessian();
  vessel.backend = backend;
  if (gpu_measures) {
    gl_for_each_measure_slab(image.geometry(), preprocessed_slices(image, vessel_pre), vessel, line_measure_glsl(line),
                             [&](int64_t z0, int64_t z1, const float* v) {
                               const size_t off = static_cast<size_t>(z0) * slice, n = static_cast<size_t>(z1 - z0) * slice;
                               for (size_t i = 0; i < n; ++i) lm[off + i] = v[i] > 0.5f;
                             });
  } else {
    for_each_eigen_part(image, vessel, vessel_pre.tag(), preprocessed_slices(image, vessel_pre), cache, [&](const EigenSlab& s) {
      const size_t off = static_cast<size_t>(s.z0) * slice, n = static_cast<size_t>(s.z1 - s.z0) * slice;
      line_mask_of(s.l1, s.l2, s.l3, s.g, n, line, lm + off);
    });
  }

  // Dilation: the line mask without specks, dilated, is the search space.
  remove_small_components(out.line_mask, P.vessel.min_component);
  out.search_space = out.line_mask.clone();
  dilate_cube(out.search_space, P.vessel.search_dilation);
  const uint8_t* ss = out.search_space.data();

  // Pass 2, eq. 3.7-3.9: constriction inside the search space, the maximum over the scales.
  out.map = image.like<float>(0.f);
  float* map = out.map.data();
  for (double k : P.stenosis.scales) {
    HessianOptions h = P.stenosis_hessian(k);
    h.active = ss;  // the constriction is only needed inside the search space
    h.backend = backend;
    if (gpu_measures) {
      gl_for_each_measure_slab(image.geometry(), preprocessed_slices(image, P.pre), h, constriction_measure_glsl(cp),
                               [&](int64_t z0, int64_t z1, const float* v) {
                                 const size_t off = static_cast<size_t>(z0) * slice, n = static_cast<size_t>(z1 - z0) * slice;
                                 for (size_t i = 0; i < n; ++i)
                                   if (ss[off + i]) map[off + i] = std::max(map[off + i], v[i]);
                               });
      continue;
    }
    for_each_eigen_part(image, h, P.pre.tag(), preprocessed_slices(image, P.pre), cache, [&](const EigenSlab& s) {
      const size_t off = static_cast<size_t>(s.z0) * slice, n = static_cast<size_t>(s.z1 - s.z0) * slice;
      for (size_t i = 0; i < n; ++i)
        if (ss[off + i]) map[off + i] = std::max(map[off + i], constriction(s.l1[i], s.l2[i], s.l3[i], cp));
    });
  }
  return out;
}

namespace {

class StenosisMapMeasure : public Measure {
 public:
  explicit StenosisMapMeasure(const ParamSet& p) : params_(StenosisMapParams::from(p, MapPasses::Both)), output_(p.get_string("output")) {}
  Volume<float> run(const Volume<float>& image, MeasureContext& ctx) const override {
    StenosisMapResult r = compute_stenosis_map(image, params_, ctx.cache, ctx.backend);
    if (output_ == "map") return r.map;
    const Volume<uint8_t>& mask = output_ == "line_mask" ? r.line_mask : r.search_space;
    Volume<float> v = image.like<float>();
    for (size_t i = 0; i < v.voxels(); ++i) v[i] = mask[i];
    return v;
  }

 private:
  StenosisMapParams params_;
  std::string output_;
};

MeasureFactory stenosis_map_factory() {
  return [](const ParamSet& p) { return std::make_unique<StenosisMapMeasure>(p); };
}

}  // namespace

STENOMAP_REGISTER_PLUGIN(stenosis_map,
                         (PluginInfo{PluginKind::Measure, "stenosis_map",
                                     "stenosis map, eq. 3.3-3.9, two passes, with the documented repairs (robust defaults)",
                                     stenosis_map_params(false)}),
                         stenosis_map_factory());
STENOMAP_REGISTER_PLUGIN(stenosis_map_published,
                         (PluginInfo{PluginKind::Measure, "stenosis_map_published",
                                     "stenosis map, eq. 3.3-3.9 as literally published (no repairs)",
                                     stenosis_map_params(true)}),
                         stenosis_map_factory());

}  // namespace stenomap
