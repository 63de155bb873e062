#pragma once
// The camera orbits a look-at point of the volume. Rendering happens in the volume's own
// frame: the box [0, n_x*s_x] x [0, n_y*s_y] x [0, n_z*s_z] mm (the voxel grid with its
// spacing; the origin does not matter to a view), while the view is set in the patient
// frame: azimuth 0, elevation 0 looks along the patient's +y with +z up and +x to the
// right (for LPS: from anterior, head up, radiological left-right), whatever the image's
// direction matrix D; the ray caster gets the view's vectors as D^T v. Azimuth turns the
// eye about the patient's z, positive elevation raises it towards +z. A direction that is
// not orthonormal (ITK requires one) is taken as the identity. look_at is in mm of the
// volume frame.
#include <array>
#include <optional>
#include <string>

#include "framework/volume/volume.h"

namespace stenomap::render {

using Vec3 = std::array<float, 3>;

struct Camera {
  double azimuth_deg = 0, elevation_deg = 0;
  double zoom = 1;                  // 1: the whole volume fits the image height
  std::optional<std::array<double, 3>> look_at;  // mm in the volume frame; unset: the box centre
  bool perspective = false;
  double fov_deg = 30;              // vertical field of view, perspective only

  // "az,el,zoom" as on the command line; a usage error names `what`.
  static Camera parse(const std::string& text, const std::string& what);
};

// The per-frame ray set-up both ray casters share. A pixel's ray is
//   ortho:        origin = eye + (u*right + v*up) * half_height, direction = forward
//   perspective:  origin = eye, direction = normalize(forward + (u*right + v*up) * half_height)
// with u = ((x + 0.5) / W * 2 - 1) * W/H and v = 1 - (y + 0.5) / H * 2 (y = 0 is the top row).
struct RayFrame {
  Vec3 eye, forward, right, up;
  float half_height;  // ortho: mm; perspective: tan(fov/2)
  bool perspective;
  float aspect;       // W/H

  void ray(float u, float v, Vec3& origin, Vec3& direction) const;
};

// Extent of the volume box in mm.
Vec3 volume_extent(const Geometry& g);
// The image's direction (columns: the index axes in patient coordinates), or the identity
// when it is not orthonormal.
std::array<double, 9> orthonormal_direction(const Geometry& g);
RayFrame ray_frame(const Camera& camera, const Geometry& g, int width, int height);

// The zoom at which the volume box, projected in this camera's (orthographic) view,
// fills a width x height image (its widest projected extent touches the frame, with a 2 %
// margin); zoom 1 fits the box's bounding sphere, whatever the view.
double fill_zoom(const Camera& camera, const Geometry& g, int width, int height);

}  // namespace stenomap::render
