#pragma once
// Zero-copy views between stenomap::Volume<T> and itk::Image<T, 3>. Include only in the
// few translation units that use ITK (each ITK include costs seconds of compile time).
#include <itkImage.h>
#include <itkImportImageContainer.h>

#include "framework/volume/volume.h"

namespace stenomap {

template <class T>
using ItkImage = itk::Image<T, 3>;

// Geometry of an ITK image (the largest possible region).
template <class T>
Geometry geometry_of(const ItkImage<T>* img) {
  Geometry g;
  auto size = img->GetLargestPossibleRegion().GetSize();
  for (int i = 0; i < 3; ++i) {
    g.size[i] = static_cast<int64_t>(size[i]);
    g.spacing[i] = img->GetSpacing()[i];
    g.origin[i] = img->GetOrigin()[i];
    for (int j = 0; j < 3; ++j) g.direction[3 * i + j] = img->GetDirection()[i][j];
  }
  return g;
}

template <class T>
void set_geometry(ItkImage<T>* img, const Geometry& g) {
  typename ItkImage<T>::SpacingType sp;
  typename ItkImage<T>::PointType org;
  typename ItkImage<T>::DirectionType dir;
  for (int i = 0; i < 3; ++i) {
    sp[i] = g.spacing[i];
    org[i] = g.origin[i];
    for (int j = 0; j < 3; ++j) dir[i][j] = g.direction[3 * i + j];
  }
  img->SetSpacing(sp);
  img->SetOrigin(org);
  img->SetDirection(dir);
}

// A Volume that views the image's buffer and keeps the image alive.
template <class T>
Volume<T> view_of(typename ItkImage<T>::Pointer img) {
  Geometry g = geometry_of<T>(img.GetPointer());
  T* data = img->GetBufferPointer();
  auto keep = std::shared_ptr<void>(img.GetPointer(), [img](void*) mutable { img = nullptr; });
  return Volume<T>::view(g, data, keep);
}

// An itk::Image that views the volume's voxels (the volume must outlive the image, or
// the returned image holds no ownership: keep `v` alive while the image is used).
template <class T>
typename ItkImage<T>::Pointer itk_view(const Volume<T>& v) {
  auto img = ItkImage<T>::New();
  typename ItkImage<T>::RegionType region;
  typename ItkImage<T>::SizeType size;
  for (int i = 0; i < 3; ++i) size[i] = static_cast<itk::SizeValueType>(v.geometry().size[i]);
  region.SetSize(size);
  img->SetRegions(region);
  set_geometry<T>(img.GetPointer(), v.geometry());
  img->GetPixelContainer()->SetImportPointer(const_cast<T*>(v.data()), v.voxels(), false);
  return img;
}

}  // namespace stenomap
