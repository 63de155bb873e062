// The ITK translation unit of methods/hessian.
#include "methods/hessian/itk_reference.h"

#include <itkHessianRecursiveGaussianImageFilter.h>
#include <itkMultiThreaderBase.h>
#include <itkSymmetricEigenAnalysisImageFilter.h>

#include "framework/io/itk_bridge.h"

namespace stenomap {

EigenFields itk_eigen_fields(const Volume<float>& image, double sigma_mm, int threads) {
  using Image = ItkImage<float>;
  using HessianFilter = itk::HessianRecursiveGaussianImageFilter<Image>;
  using Hessian = HessianFilter::OutputImageType;
  using EigenImage = itk::Image<itk::FixedArray<float, 3>, 3>;
  using EigenFilter = itk::SymmetricEigenAnalysisImageFilter<Hessian, EigenImage>;
  itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(threads);
  auto hessian = HessianFilter::New();
  hessian->SetInput(itk_view(image));
  hessian->SetSigma(sigma_mm);
  hessian->SetNormalizeAcrossScale(true);
  hessian->SetNumberOfWorkUnits(threads);
  auto eigen = EigenFilter::New();
  eigen->SetInput(hessian->GetOutput());
  eigen->SetDimension(3);
  eigen->OrderEigenValuesBy(itk::EigenValueOrderEnum::OrderByValue);  // ascending
  eigen->SetNumberOfWorkUnits(threads);
  eigen->Update();
  EigenFields f{image.like<float>(), image.like<float>(), image.like<float>(), {}};
  const auto* e = eigen->GetOutput()->GetBufferPointer();
  for (size_t i = 0; i < image.voxels(); ++i) {
    f.l1[i] = e[i][2];
    f.l2[i] = e[i][1];
    f.l3[i] = e[i][0];
  }
  return f;
}

}  // namespace stenomap
