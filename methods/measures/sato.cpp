// sato: Sato et al., "Three-dimensional multi-scale line filter", Med. Image Anal. 1998.
#include "framework/registry/registry.h"
#include "methods/measures/eigen_measures.h"
#include "methods/measures/multiscale.h"

namespace stenomap {

namespace {

ParamSchema sato_params() {
  ParamSchema s = multiscale_params({0.5, 1.0, 1.5});
  s.push_back(float_param("alpha1", 0.5, 0.01, 10, "", "penalty on l1 < 0 (sheet-like)"));
  s.push_back(float_param("alpha2", 2.0, 0.01, 10, "", "penalty on l1 > 0 (blob-like)"));
  s.push_back(polarity_param());
  return s;
}

class Sato : public Measure {
 public:
  explicit Sato(const ParamSet& p)
      : sigmas_(p.get_floats("sigmas")), truncate_(p.get_float("truncate")), pre_(Preprocessing::from(p, false)),
        a1_(static_cast<float>(p.get_float("alpha1"))), a2_(static_cast<float>(p.get_float("alpha2"))),
        bright_(p.get_bool("bright")) {}

  Volume<float> run(const Volume<float>& image, MeasureContext& ctx) const override {
    return max_over_scales(image, sigmas_, truncate_, pre_, ctx, [this](const ScaleContext&) {
      return [a1 = a1_, a2 = a2_, b = bright_](float l1, float l2, float l3) {
        const Eigenvalues e = as_bright(b, l1, l2, l3);
        return sato(e.l1, e.l2, e.l3, a1, a2);
      };
    });
  }

 private:
  std::vector<double> sigmas_;
  double truncate_;
  Preprocessing pre_;
  float a1_, a2_;
  bool bright_;
};

}  // namespace

STENOMAP_REGISTER_PLUGIN(sato, (PluginInfo{PluginKind::Measure, "sato", "Sato 1998 line filter, maximum over sigmas", sato_params()}),
                         MeasureFactory([](const ParamSet& p) { return std::make_unique<Sato>(p); }));

}  // namespace stenomap
