#pragma once
// ITK's Hessian and eigen-analysis pipeline (HessianRecursiveGaussianImageFilter +
// SymmetricEigenAnalysisImageFilter), the peer that `stenomap bench hessian` times
// ours against, and that tests compare eigenvalues with.
#include "framework/volume/volume.h"
#include "methods/hessian/hessian_eigen.h"

namespace stenomap {

// Eigenvalues sorted l1 >= l2 >= l3 of ITK's scale-normalised recursive-Gaussian
// Hessian at sigma_mm, computed with `threads` ITK work units.
EigenFields itk_eigen_fields(const Volume<float>& image, double sigma_mm, int threads);

}  // namespace stenomap
