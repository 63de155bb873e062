#include <catch2/catch.hpp>
#include <cmath>

#include "framework/render/gl_ray_caster.h"
#include "framework/util/error.h"
#include "tests/framework/render/render_fixtures.h"

using namespace stenomap;
using namespace stenomap::test;

namespace {

// Colours the samples by an 8-bit volume: the interface path a map-driven strategy takes.
struct VolumeTintStrategy : ClassificationStrategy {
  Volume<uint8_t> tint;
  bool linear;
  VolumeTintStrategy(Volume<uint8_t> t, bool l) : tint(std::move(t)), linear(l) {}
  std::vector<AuxiliaryVolume> volumes() const override { return {{"tint", tint, linear}}; }
  std::vector<StrategyUniform> uniforms() const override { return {{"tint_color", {0.f, 1.f, 0.f}}}; }
  std::string glsl() const override {
    return "vec4 classify(float intensity, vec3 pos) {\n"
           "  vec4 c = tf1d(intensity);\n"
           "  return vec4(mix(c.rgb, tint_color, texture(tint, pos).r), c.a);\n}\n";
  }
  Rgba classify(float intensity, const Vec3& pos, const SampleContext& ctx) const override {
    Rgba c = ctx.tf1d(intensity);
    float s = ctx.sample(0, pos);
    return {c.r + s * (0 - c.r), c.g + s * (1 - c.g), c.b + s * (0 - c.b), c.a};
  }
};

RenderScene tube_scene(std::shared_ptr<const ClassificationStrategy> s = std::make_shared<PlainStrategy>()) {
  return {tubes64().intensity, lumen_tf(), std::move(s)};
}

}  // namespace

TEST_CASE("an empty TF renders the background on both backends") {
  TransferFunction1D empty;
  empty.colors = {{0, 1, 1, 1}};
  RenderScene scene{tubes64().intensity, empty, std::make_shared<PlainStrategy>()};
  ViewSettings view = small_view();
  view.background = {0.2f, 0.4f, 0.6f};
  for (Backend b : {Backend::Cpu, Backend::Gl}) {
    INFO(to_string(b));
    Image img = render_with(b, scene, view);
    CHECK(non_background_pixels(img, view.background) == 0);
  }
}

// eq. (3.10) with a constant alpha, step-corrected: after N samples of step s the
// accumulated opacity is 1 - (1 - alpha)^(N s / reference).
TEST_CASE("compositing a homogeneous slab gives the analytic opacity on both backends") {
  Geometry g;
  g.size = {16, 16, 16};
  Volume<float> v(g, 100.0f);
  TransferFunction1D tf;
  tf.colors = {{0, 1, 1, 1}, {200, 1, 1, 1}};
  tf.opacity = {{0, 0.05f}, {200, 0.05f}};
  RenderScene scene{v, tf, std::make_shared<PlainStrategy>()};
  ViewSettings view;
  view.width = view.height = 33;
  view.shading.enabled = false;
  view.termination = 2;  // no early termination
  view.step_voxels = 0.5f;
  const double expected = 1 - std::pow(0.95, 16.0);  // 32 samples of 0.5 voxel through 16 voxels
  for (Backend b : {Backend::Cpu, Backend::Gl}) {
    INFO(to_string(b));
    Image img = render_with(b, scene, view);
    CHECK(int(img.pixel(16, 16)[0]) == Approx(expected * 255).margin(1));
  }
}

TEST_CASE("halving the step keeps the opacity of a slab (step correction)") {
  Geometry g;
  g.size = {16, 16, 16};
  Volume<float> v(g, 100.0f);
  TransferFunction1D tf;
  tf.colors = {{0, 1, 1, 1}};
  tf.opacity = {{0, 0.1f}};
  RenderScene scene{v, tf, std::make_shared<PlainStrategy>()};
  ViewSettings view;
  view.width = view.height = 17;
  view.shading.enabled = false;
  view.termination = 2;
  view.step_voxels = 1;
  int coarse = render_with(Backend::Cpu, scene, view).pixel(8, 8)[0];
  view.step_voxels = 0.25f;
  int fine = render_with(Backend::Cpu, scene, view).pixel(8, 8)[0];
  CHECK(coarse == Approx(fine).margin(1));
}

TEST_CASE("GL and CPU agree on the tube scene with shading, orthographic") {
  require_backends_agree(tube_scene(), small_view());
}

TEST_CASE("GL and CPU agree in perspective from another side with a clip box") {
  ViewSettings view = small_view(60, -25);
  view.camera.perspective = true;
  view.clip = {{0.1f, 0.0f, 0.2f}, {0.9f, 1.0f, 0.8f}};
  view.background = {0.1f, 0.1f, 0.2f};
  require_backends_agree(tube_scene(), view);
}

TEST_CASE("GL and CPU agree on a strategy that samples an extra volume, trilinear and nearest") {
  Volume<uint8_t> tint = quantize_unit_interval(tubes64().map);
  for (bool linear : {true, false}) {
    INFO((linear ? "linear" : "nearest"));
    require_backends_agree(tube_scene(std::make_shared<VolumeTintStrategy>(tint, linear)), small_view());
  }
}

TEST_CASE("a clip box that cuts off the left tube leaves its columns at the background") {
  ViewSettings view = small_view(0, 0);
  view.camera.zoom = 1;
  Image full = render_with(Backend::Cpu, tube_scene(), view);
  view.clip.lo[0] = 0.4f;
  Image clipped = render_with(Backend::Cpu, tube_scene(), view);
  // The left tube sits at x = 1/4 of the extent: left of the image centre.
  size_t left_full = 0, left_clipped = 0, right_full = 0, right_clipped = 0;
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x) {
      bool lit_full = full.pixel(x, y)[0] > 0, lit_clipped = clipped.pixel(x, y)[0] > 0;
      if (x < view.width * 0.45) left_full += lit_full, left_clipped += lit_clipped;
      if (x > view.width * 0.55) right_full += lit_full, right_clipped += lit_clipped;
    }
  CHECK(left_full > 100);
  CHECK(left_clipped < left_full / 10);
  CHECK(right_clipped == right_full);
}

TEST_CASE("early ray termination changes the image by less than a grey level on average") {
  ViewSettings view = small_view();
  Image early = render_with(Backend::Cpu, tube_scene(), view);
  view.termination = 2;
  Image full = render_with(Backend::Cpu, tube_scene(), view);
  ImageDifference d = compare(early, full);
  INFO(d.describe());
  CHECK(d.mean_abs < 1.0 / 255);
}

TEST_CASE("a strategy volume on another grid is refused naming its sampler") {
  Geometry other;
  other.size = {8, 8, 8};
  auto s = std::make_shared<VolumeTintStrategy>(Volume<uint8_t>(other), true);
  auto r = make_renderer(Backend::Cpu);
  CHECK_THROWS_WITH(r->load(tube_scene(s)), Catch::Contains("tint") && Catch::Contains("64x64x64"));
}

TEST_CASE("the GL program splices the strategy's declarations and classify() into the core") {
  Volume<uint8_t> tint(tubes64().intensity.geometry());
  std::string src = fragment_shader_source(VolumeTintStrategy(tint, true));
  CHECK_THAT(src, Catch::Contains("uniform sampler3D tint;") && Catch::Contains("uniform vec3 tint_color;") &&
                      Catch::Contains("vec4 classify(float intensity, vec3 pos)") && Catch::Contains("vec4 tf1d("));
}

TEST_CASE("the GL backend reports a 4.5 context") {
  auto r = make_renderer(Backend::Gl);
  CHECK_THAT(r->describe(), Catch::Contains("4."));
}

TEST_CASE("two GL renderers alive at once both render, and one outlives the other") {
  auto first = make_renderer(Backend::Gl);
  first->load(tube_scene());
  Image before = first->render(small_view());
  {
    auto second = make_renderer(Backend::Gl);
    second->load(tube_scene());
    CHECK(compare(second->render(small_view()), before).max_abs == 0);
  }
  CHECK(compare(first->render(small_view()), before).max_abs == 0);
}

TEST_CASE("an image stored flipped renders as the same patient, on both backends") {
  // A tube along z and a blob near the top: stored once in index order, once with x and z
  // reversed and a direction that says so. Both are the same patient and render alike.
  Geometry g;
  g.size = {32, 24, 28};
  g.spacing = {0.5, 0.6, 0.7};
  Volume<float> plain(g, -100.0f);
  for (int64_t z = 0; z < 28; ++z)
    for (int64_t y = 0; y < 24; ++y)
      for (int64_t x = 0; x < 32; ++x) {
        const double px = (x + 0.5) * 0.5, py = (y + 0.5) * 0.6, pz = (z + 0.5) * 0.7;
        if (std::hypot(px - 5, py - 7) < 1.5) plain(x, y, z) = 400;
        if (std::hypot(px - 11, py - 7, pz - 15) < 2.5) plain(x, y, z) = 400;
      }
  Geometry fg = g;
  fg.direction = {-1, 0, 0, 0, 1, 0, 0, 0, -1};
  Volume<float> flipped(fg);
  for (int64_t z = 0; z < 28; ++z)
    for (int64_t y = 0; y < 24; ++y)
      for (int64_t x = 0; x < 32; ++x) flipped(31 - x, y, 27 - z) = plain(x, y, z);
  // The same patient stored with a mirroring rotation (det -1, not symmetric): index a runs
  // along the patient's +y, b along -x, c along -z.
  Geometry rg;
  rg.size = {24, 32, 28};
  rg.spacing = {0.6, 0.5, 0.7};
  rg.direction = {0, -1, 0, 1, 0, 0, 0, 0, -1};
  Volume<float> rotated(rg);
  for (int64_t c = 0; c < 28; ++c)
    for (int64_t b = 0; b < 32; ++b)
      for (int64_t a = 0; a < 24; ++a) rotated(a, b, c) = plain(31 - b, a, 27 - c);
  for (Backend b : {Backend::Cpu, Backend::Gl}) {
    INFO("backend " << to_string(b));
    ViewSettings view = small_view(30, 20);
    auto render = [&](const Volume<float>& v) {
      RenderScene scene{v, lumen_tf(), std::make_shared<test::PlainStrategy>()};
      return render_with(b, scene, view);
    };
    Image a = render(plain), c = render(flipped), r = render(rotated);
    ImageDifference same = compare(a, c, 8), also = compare(a, r, 8);
    INFO("plain against flipped: " << same.describe() << "; against rotated: " << also.describe());
    CHECK(same.mean_abs <= 1.0 / 255);
    CHECK(same.share_above <= 0.005);
    CHECK(also.mean_abs <= 1.0 / 255);
    CHECK(also.share_above <= 0.005);
    // and the test can fail: without its direction the flipped image is another view
    Volume<float> wrong = flipped;
    wrong.geometry().direction = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    CHECK(compare(a, render(wrong), 8).share_above > 0.05);
  }
}
