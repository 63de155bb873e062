// itk_objectness against a direct ITK pipeline written here with the same parameters.
#include <catch2/catch.hpp>

#include <itkHessianRecursiveGaussianImageFilter.h>
#include <itkHessianToObjectnessMeasureImageFilter.h>

#include <iostream>

#include "framework/io/itk_bridge.h"
#include "tests/methods/measures/measure_test_support.h"

using namespace stenomap;
using namespace stenomap::test;

namespace {

// The maximum over sigmas of ITK's objectness (Antiga 2007) on HessianRecursiveGaussian
// normalised across scale, of the image in ct12bit units (HU / 4096; the offset does not
// change a Hessian).
Volume<float> direct_itk_objectness(const Volume<float>& image, const std::vector<double>& sigmas, double alpha,
                                    double beta, double gamma) {
  using Image = ItkImage<float>;
  using HessianFilter = itk::HessianRecursiveGaussianImageFilter<Image>;
  using Objectness = itk::HessianToObjectnessMeasureImageFilter<HessianFilter::OutputImageType, Image>;
  Volume<float> scaled = image.clone();
  for (float& v : scaled) v /= 4096.f;
  auto input = itk_view(scaled);
  Volume<float> out = image.like<float>(0.f);
  for (double sigma : sigmas) {
    auto hessian = HessianFilter::New();
    hessian->SetInput(input);
    hessian->SetSigma(sigma);
    hessian->SetNormalizeAcrossScale(true);
    auto objectness = Objectness::New();
    objectness->SetInput(hessian->GetOutput());
    objectness->SetAlpha(alpha);
    objectness->SetBeta(beta);
    objectness->SetGamma(gamma);
    objectness->SetObjectDimension(1);
    objectness->SetBrightObject(true);
    objectness->SetScaleObjectnessMeasure(true);
    objectness->Update();
    const float* r = objectness->GetOutput()->GetBufferPointer();
    for (size_t i = 0; i < out.voxels(); ++i) out[i] = std::max(out[i], r[i]);
  }
  return out;
}

}  // namespace

TEST_CASE("itk_objectness equals a direct ITK objectness run within 1e-5 per voxel", "[measures][itk_objectness][peer]") {
  const auto tube = curved_gaussian_tube(40, 0.4, 0.8, 400);
  const auto ours = run_measure("itk_objectness", {"sigmas=0.6,1.0", "alpha=0.4", "beta=0.6", "gamma=0.01"}, tube);
  const auto direct = direct_itk_objectness(tube, {0.6, 1.0}, 0.4, 0.6, 0.01);
  float worst = 0.f, peak = 0.f;
  for (size_t i = 0; i < ours.voxels(); ++i) {
    worst = std::max(worst, std::abs(ours[i] - direct[i]));
    peak = std::max(peak, direct[i]);
  }
  std::cout << "[itk_objectness] largest difference " << worst << " at a peak response of " << peak << "\n";
  REQUIRE(peak > 1e-3f);  // the tube responds, so the comparison is not of zeros
  CHECK(worst <= 1e-5f);
}
