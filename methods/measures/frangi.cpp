// frangi: Frangi et al., "Multiscale vessel enhancement filtering", MICCAI 1998.
#include <algorithm>
#include <cmath>

#include "framework/registry/registry.h"
#include "methods/measures/eigen_measures.h"
#include "methods/measures/multiscale.h"

namespace stenomap {

namespace {

ParamSchema frangi_params() {
  ParamSchema s = multiscale_params({0.5, 1.0, 1.5});
  s.push_back(float_param("alpha", 0.5, 1e-3, 10, "", "plate sensitivity (Ra)"));
  s.push_back(float_param("beta", 0.5, 1e-3, 10, "", "blob sensitivity (Rb)"));
  s.push_back(float_param("c", 0, 0, 1e6, "", "structureness sensitivity (S); 0 = half the maximum Hessian norm per scale"));
  s.push_back(polarity_param());
  return s;
}

class Frangi : public Measure {
 public:
  explicit Frangi(const ParamSet& p)
      : sigmas_(p.get_floats("sigmas")), truncate_(p.get_float("truncate")), pre_(Preprocessing::from(p, false)),
        alpha_(static_cast<float>(p.get_float("alpha"))), beta_(static_cast<float>(p.get_float("beta"))),
        c_(static_cast<float>(p.get_float("c"))), bright_(p.get_bool("bright")) {}

  Volume<float> run(const Volume<float>& image, MeasureContext& ctx) const override {
    return max_over_scales(image, sigmas_, truncate_, pre_, ctx, [this](const ScaleContext& s) {
      float c = c_;
      if (c <= 0.f) {
        float max_norm = 0.f;
        for (size_t i = 0; i < s.fields.l1.voxels(); ++i)
          max_norm = std::max(max_norm, r_noise(s.fields.l1[i], s.fields.l2[i], s.fields.l3[i]));
        c = max_norm > 0.f ? 0.5f * max_norm : 1.f;
      }
      const float sign = bright_ ? 1.f : -1.f;
      return [=, this](float l1, float l2, float l3) {
        // Dark tubes: negate, which also reverses the order l1 >= l2 >= l3.
        return frangi(sign * l1, sign * l2, sign * l3, alpha_, beta_, c);
      };
    });
  }

 private:
  std::vector<double> sigmas_;
  double truncate_;
  Preprocessing pre_;
  float alpha_, beta_, c_;
  bool bright_;
};

}  // namespace

STENOMAP_REGISTER_PLUGIN(frangi,
                         (PluginInfo{PluginKind::Measure, "frangi", "Frangi 1998 vesselness, maximum over sigmas", frangi_params()}),
                         MeasureFactory([](const ParamSet& p) { return std::make_unique<Frangi>(p); }));

}  // namespace stenomap
