#pragma once
// Shared by the renderer tests: small scenes, views, and the GL-against-CPU criterion.
#include <algorithm>
#include <catch2/catch.hpp>

#include "framework/render/renderer.h"
#include "framework/render/tube_scene.h"

namespace stenomap::test {

using namespace stenomap::render;

// Conventional classification written in the test: the interface is open to strategies
// from anywhere.
struct PlainStrategy : ClassificationStrategy {
  std::string glsl() const override { return "vec4 classify(float intensity, vec3 pos) { return tf1d(intensity); }\n"; }
  Rgba classify(float intensity, const Vec3&, const SampleContext& ctx) const override { return ctx.tf1d(intensity); }
};

// Lumen: transparent below 150 HU, opaque red to white over 200-400 HU.
inline TransferFunction1D lumen_tf() {
  TransferFunction1D tf;
  tf.name = "lumen";
  tf.colors = {{150, 0.9f, 0.15f, 0.1f}, {400, 1.0f, 0.95f, 0.9f}};
  tf.opacity = {{150, 0.0f}, {250, 0.3f}, {400, 0.8f}};
  return tf;
}

inline const TubeScene& tubes64() {
  static const TubeScene scene = three_tube_scene(64);
  return scene;
}

inline ViewSettings small_view(double azimuth = 0, double elevation = 20) {
  ViewSettings v;
  v.width = v.height = 96;
  v.camera.azimuth_deg = azimuth;
  v.camera.elevation_deg = elevation;
  v.camera.zoom = 1.2;
  return v;
}

inline Image render_with(Backend b, const RenderScene& scene, const ViewSettings& view) {
  auto r = make_renderer(b);
  r->load(scene);
  return r->render(view);
}

// The agreement criterion between the backends.
inline void require_backends_agree(const RenderScene& scene, const ViewSettings& view) {
  Image gl = render_with(Backend::Gl, scene, view), cpu = render_with(Backend::Cpu, scene, view);
  ImageDifference d = compare(gl, cpu, 8);
  INFO("GL against CPU: " << d.describe());
  CHECK(d.mean_abs <= 2.0 / 255);
  CHECK(d.share_above <= 0.01);
}

// Pixels that differ from the background at all.
inline size_t non_background_pixels(const Image& img, Rgb bg) {
  size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.pixel(x, y);
      if (p[0] != to_unorm8(bg.r) || p[1] != to_unorm8(bg.g) || p[2] != to_unorm8(bg.b)) ++n;
    }
  return n;
}

// Pixels in the constriction colour C_constrict = (0, 0, 1), shaded: blue dominates
// (b > 2 max(r, g) and b > 40).
inline size_t constriction_coloured_pixels(const Image& img) {
  size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.pixel(x, y);
      if (p[2] > 40 && p[2] > 2 * std::max(p[0], p[1])) ++n;
    }
  return n;
}

}  // namespace stenomap::test
