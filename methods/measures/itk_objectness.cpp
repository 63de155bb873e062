// itk_objectness: ITK's HessianToObjectnessMeasureImageFilter (Antiga's generalisation
// of Frangi to M-dimensional objects; ObjectDimension 1 = tubes) on
// HessianRecursiveGaussianImageFilter at each sigma (normalised across scale), maximum
// over sigmas. The ITK translation unit of methods/measures.
#include <itkHessianRecursiveGaussianImageFilter.h>
#include <itkHessianToObjectnessMeasureImageFilter.h>

#include <algorithm>

#include "framework/io/itk_bridge.h"
#include "framework/registry/registry.h"
#include "methods/measures/measure.h"
#include "methods/measures/multiscale.h"

namespace stenomap {

namespace {

ParamSchema objectness_params() {
  ParamSchema s = multiscale_params({0.5, 1.0, 1.5});
  s.erase(std::remove_if(s.begin(), s.end(), [](auto& p) { return p.name == "truncate"; }), s.end());  // recursive filter: no window
  s.push_back(float_param("alpha", 0.5, 1e-3, 10, "", "ITK Alpha (plate/line)"));
  s.push_back(float_param("beta", 0.5, 1e-3, 10, "", "ITK Beta (blob)"));
  s.push_back(float_param("gamma", 5.0, 1e-6, 1e6, "", "ITK Gamma (structureness), in the normalised intensity units"));
  s.push_back(int_param("object_dimension", 1, 0, 2, "", "0 blob, 1 tube, 2 sheet"));
  s.push_back(bool_param("bright", true, "bright objects on a dark background"));
  s.push_back(bool_param("scale_objectness", true, "ITK ScaleObjectnessMeasure (multiply by the Hessian norm term)"));
  return s;
}

class ItkObjectness : public Measure {
 public:
  explicit ItkObjectness(const ParamSet& p) : p_(p), pre_(Preprocessing::from(p, false)) {}

  Volume<float> run(const Volume<float>& image, MeasureContext&) const override {
    using Image = ItkImage<float>;
    using HessianFilter = itk::HessianRecursiveGaussianImageFilter<Image>;
    using Objectness = itk::HessianToObjectnessMeasureImageFilter<HessianFilter::OutputImageType, Image>;
    Volume<float> scaled = image.clone();
    const float scale = static_cast<float>(pre_.intensity_scale());
    for (float& v : scaled) v *= scale;
    auto input = itk_view(scaled);
    Volume<float> out = image.like<float>(0.f);
    for (double sigma : p_.get_floats("sigmas")) {
      auto hessian = HessianFilter::New();
      hessian->SetInput(input);
      hessian->SetSigma(sigma);
      hessian->SetNormalizeAcrossScale(true);
      auto obj = Objectness::New();
      obj->SetInput(hessian->GetOutput());
      obj->SetAlpha(p_.get_float("alpha"));
      obj->SetBeta(p_.get_float("beta"));
      obj->SetGamma(p_.get_float("gamma"));
      obj->SetObjectDimension(static_cast<unsigned>(p_.get_int("object_dimension")));
      obj->SetBrightObject(p_.get_bool("bright"));
      obj->SetScaleObjectnessMeasure(p_.get_bool("scale_objectness"));
      obj->Update();
      const float* r = obj->GetOutput()->GetBufferPointer();
      for (size_t i = 0; i < out.voxels(); ++i) out[i] = std::max(out[i], r[i]);
    }
    return out;
  }

 private:
  ParamSet p_;
  Preprocessing pre_;
};

}  // namespace

STENOMAP_REGISTER_PLUGIN(itk_objectness,
                         (PluginInfo{PluginKind::Measure, "itk_objectness",
                                     "ITK HessianToObjectnessMeasureImageFilter (tubes), maximum over sigmas", objectness_params()}),
                         MeasureFactory([](const ParamSet& p) { return std::make_unique<ItkObjectness>(p); }));

}  // namespace stenomap
