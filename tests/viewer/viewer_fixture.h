#pragma once
// A data folder for the viewer tests: the three-tube scene, its stenosis map, a TF
// preset and a feature table over the lumen voxels with columns intensity, z and map.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>

#include "framework/io/image_io.h"
#include "framework/render/image.h"
#include "framework/render/paraview_preset.h"
#include "framework/render/tube_scene.h"
#include "methods/texture/feature_table.h"
#include "tests/support.h"

namespace stenomap::test {

inline render::TransferFunction1D viewer_tf() {
  render::TransferFunction1D tf;
  tf.name = "lumen";
  tf.colors = {{150, 0.9f, 0.15f, 0.1f}, {400, 1.0f, 0.95f, 0.9f}};
  tf.opacity = {{150, 0.0f}, {250, 0.3f}, {400, 0.8f}};
  return tf;
}

// The w x h block of `image` at (x, y).
inline render::Image crop(const render::Image& image, int x, int y, int w, int h) {
  REQUIRE(x + w <= image.width);
  REQUIRE(y + h <= image.height);
  render::Image out(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) std::memcpy(out.pixel(i, j), image.pixel(x + i, y + j), 3);
  return out;
}

// Pixels clearly green (the test's highlight colour).
inline size_t green_pixels(const render::Image& a) {
  size_t n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) n += a.pixel(x, y)[1] > 2 * a.pixel(x, y)[0] + 20;
  return n;
}

struct ViewerData {
  TempDir dir;
  render::TubeScene scene = render::three_tube_scene(32);
  size_t lumen_rows = 0;

  ViewerData() {
    write_volume(scene.intensity, dir / "volume.mha");
    write_volume(quantize_unit_interval(scene.map), dir / "map.mha");
    render::write_paraview_preset(viewer_tf(), dir / "lumen.json");
    texture::FeatureTable t;
    t.geometry = scene.intensity.geometry();
    t.columns = {"intensity", "z", "map"};
    const int64_t nx = t.geometry.size[0], ny = t.geometry.size[1];
    for (size_t i = 0; i < scene.intensity.voxels(); ++i)
      if (scene.intensity[i] > 150) {
        t.voxels.push_back(i);
        t.values.insert(t.values.end(), {scene.intensity[i], float(int64_t(i) / (nx * ny)), scene.map[i]});
      }
    lumen_rows = t.rows();
    texture::save_feature_table(t, dir / "features.sft");
  }
  std::string path(const std::string& name) const { return dir / name; }
};

}  // namespace stenomap::test
