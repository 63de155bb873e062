// The ITK translation unit for connected components in methods/measures.
#include "methods/measures/line_components.h"

#include <itkConnectedComponentImageFilter.h>
#include <itkRelabelComponentImageFilter.h>

#include "framework/io/itk_bridge.h"

namespace stenomap {

void remove_small_components(Volume<uint8_t>& mask, int64_t min_voxels) {
  if (min_voxels <= 1 || mask.empty()) return;
  using Mask = ItkImage<uint8_t>;
  using Labels = itk::Image<uint32_t, 3>;
  auto cc = itk::ConnectedComponentImageFilter<Mask, Labels>::New();
  cc->SetInput(itk_view(mask));
  cc->SetFullyConnected(true);
  auto relabel = itk::RelabelComponentImageFilter<Labels, Labels>::New();
  relabel->SetInput(cc->GetOutput());
  relabel->SetMinimumObjectSize(static_cast<itk::SizeValueType>(min_voxels));
  relabel->Update();
  const uint32_t* l = relabel->GetOutput()->GetBufferPointer();
  for (size_t i = 0; i < mask.voxels(); ++i) mask[i] = l[i] != 0;
}

}  // namespace stenomap
