#include "framework/render/camera.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "framework/render/number_list.h"
#include "framework/util/error.h"

namespace stenomap::render {
namespace {

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 normalized(const Vec3& a) {
  float n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return {a[0] / n, a[1] / n, a[2] / n};
}

}  // namespace

Camera Camera::parse(const std::string& text, const std::string& what) {
  auto v = parse_numbers(text, 3, what, "az,el,zoom in degrees, degrees and a factor");
  if (!(v[2] > 0)) throw usage_error(what, fmt::format("expected az,el,zoom with zoom > 0, found '{}'", text));
  Camera c;
  c.azimuth_deg = v[0];
  c.elevation_deg = v[1];
  c.zoom = v[2];
  return c;
}

std::array<double, 9> orthonormal_direction(const Geometry& g) {
  const auto& d = g.direction;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double dot = d[i] * d[j] + d[3 + i] * d[3 + j] + d[6 + i] * d[6 + j];  // columns i and j
      if (std::abs(dot - (i == j ? 1.0 : 0.0)) > 1e-3) return {1, 0, 0, 0, 1, 0, 0, 0, 1};
    }
  return d;
}

Vec3 volume_extent(const Geometry& g) {
  return {float(g.size[0] * g.spacing[0]), float(g.size[1] * g.spacing[1]), float(g.size[2] * g.spacing[2])};
}

namespace {

// The point the camera orbits: its look_at, else the centre of the volume box.
Vec3 orbit_centre(const Camera& camera, const Vec3& ext) {
  if (camera.look_at) return {float((*camera.look_at)[0]), float((*camera.look_at)[1]), float((*camera.look_at)[2])};
  return {ext[0] / 2, ext[1] / 2, ext[2] / 2};
}

}  // namespace

RayFrame ray_frame(const Camera& camera, const Geometry& g, int width, int height) {
  Vec3 ext = volume_extent(g);
  const Vec3 centre = orbit_centre(camera, ext);
  float radius = 0.5f * std::sqrt(ext[0] * ext[0] + ext[1] * ext[1] + ext[2] * ext[2]);
  double az = camera.azimuth_deg * std::numbers::pi / 180;
  double el = std::clamp(camera.elevation_deg, -89.9, 89.9) * std::numbers::pi / 180;
  RayFrame f;
  // The view in the patient frame, then its vectors in the volume frame: v_volume = D^T v_patient.
  f.forward = normalized({float(-std::sin(az) * std::cos(el)), float(std::cos(az) * std::cos(el)), float(-std::sin(el))});
  f.right = normalized(cross(f.forward, {0, 0, 1}));
  f.up = cross(f.right, f.forward);
  const std::array<double, 9> d = orthonormal_direction(g);
  auto to_volume = [&](const Vec3& v) {
    return Vec3{float(d[0] * v[0] + d[3] * v[1] + d[6] * v[2]), float(d[1] * v[0] + d[4] * v[1] + d[7] * v[2]),
                float(d[2] * v[0] + d[5] * v[1] + d[8] * v[2])};
  };
  f.forward = to_volume(f.forward);
  f.right = to_volume(f.right);
  f.up = to_volume(f.up);
  f.perspective = camera.perspective;
  f.aspect = float(width) / float(height);
  float distance;
  if (camera.perspective) {
    f.half_height = float(std::tan(camera.fov_deg * std::numbers::pi / 360));
    distance = float(radius / std::sin(camera.fov_deg * std::numbers::pi / 360) / camera.zoom);
  } else {
    f.half_height = float(radius / camera.zoom);
    distance = 2 * radius;
  }
  for (int i = 0; i < 3; ++i) f.eye[i] = centre[i] - distance * f.forward[i];
  return f;
}

void RayFrame::ray(float u, float v, Vec3& origin, Vec3& direction) const {
  if (perspective) {
    origin = eye;
    for (int i = 0; i < 3; ++i) direction[i] = forward[i] + (u * right[i] + v * up[i]) * half_height;
    direction = normalized(direction);
  } else {
    for (int i = 0; i < 3; ++i) origin[i] = eye[i] + (u * right[i] + v * up[i]) * half_height;
    direction = forward;
  }
}

double fill_zoom(const Camera& camera, const Geometry& g, int width, int height) {
  Camera unit = camera;
  unit.zoom = 1;
  unit.perspective = false;
  const RayFrame f = ray_frame(unit, g, width, height);
  const Vec3 ext = volume_extent(g);
  const Vec3 centre = orbit_centre(camera, ext);
  double half_u = 0, half_v = 0;
  for (int corner = 0; corner < 8; ++corner) {
    Vec3 q;
    for (int a = 0; a < 3; ++a) q[a] = ((corner >> a) & 1 ? ext[a] : 0.0f) - centre[a];
    half_u = std::max(half_u, double(std::abs(q[0] * f.right[0] + q[1] * f.right[1] + q[2] * f.right[2])));
    half_v = std::max(half_v, double(std::abs(q[0] * f.up[0] + q[1] * f.up[1] + q[2] * f.up[2])));
  }
  const double needed = 1.02 * std::max(half_v, half_u / f.aspect);
  return needed > 0 ? f.half_height / needed : 1.0;
}

}  // namespace stenomap::render
