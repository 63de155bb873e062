// jerman: Jerman et al., "Enhancement of vascular structures in 3D and 2D angiographic
// images", IEEE TMI 2016 (volume-ratio vesselness, regularised by tau).
#include <algorithm>

#include "framework/registry/registry.h"
#include "methods/measures/eigen_measures.h"
#include "methods/measures/multiscale.h"

namespace stenomap {

namespace {

ParamSchema jerman_params() {
  ParamSchema s = multiscale_params({0.5, 1.0, 1.5});
  s.push_back(float_param("tau", 0.75, 0.01, 1.0, "", "regularisation: l_rho >= tau * max(-l3) per scale"));
  s.push_back(polarity_param());
  return s;
}

class Jerman : public Measure {
 public:
  explicit Jerman(const ParamSet& p)
      : sigmas_(p.get_floats("sigmas")), truncate_(p.get_float("truncate")), pre_(Preprocessing::from(p, false)),
        tau_(static_cast<float>(p.get_float("tau"))), bright_(p.get_bool("bright")) {}

  Volume<float> run(const Volume<float>& image, MeasureContext& ctx) const override {
    return max_over_scales(image, sigmas_, truncate_, pre_, ctx, [this](const ScaleContext& s) {
      float max_m3 = 0.f;
      for (size_t i = 0; i < s.fields.l3.voxels(); ++i)
        max_m3 = std::max(max_m3, -as_bright(bright_, s.fields.l1[i], s.fields.l2[i], s.fields.l3[i]).l3);
      const float tau_max = tau_ * max_m3;
      return [tau_max, b = bright_](float l1, float l2, float l3) {
        const Eigenvalues e = as_bright(b, l1, l2, l3);
        return jerman(e.l2, e.l3, tau_max);
      };
    });
  }

 private:
  std::vector<double> sigmas_;
  double truncate_;
  Preprocessing pre_;
  float tau_;
  bool bright_;
};

}  // namespace

STENOMAP_REGISTER_PLUGIN(jerman,
                         (PluginInfo{PluginKind::Measure, "jerman", "Jerman 2016 vesselness, maximum over sigmas", jerman_params()}),
                         MeasureFactory([](const ParamSet& p) { return std::make_unique<Jerman>(p); }));

}  // namespace stenomap
