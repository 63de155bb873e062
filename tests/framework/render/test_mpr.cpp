#include <catch2/catch.hpp>

#include "framework/render/mpr.h"
#include "framework/util/error.h"
#include "tests/framework/render/render_fixtures.h"

using namespace stenomap;
using namespace stenomap::render;

namespace {
Volume<float> anisotropic() {
  Geometry g;
  g.size = {20, 10, 5};
  g.spacing = {0.5, 1.0, 2.0};
  return Volume<float>(g, 0.0f);
}
}  // namespace

TEST_CASE("MPR panels are laid out at one physical scale") {
  MprOptions o;
  o.gap = 4;
  Image img = render_mpr(anisotropic(), o);
  // pixel 0.5 mm: axial 20x20, coronal 20x20, sagittal 20x20 (10 mm wide, 10 mm high)
  CHECK(img.width == 20 + 20 + 20 + 2 * 4);
  CHECK(img.height == 20);
  o.pixel_mm = 1;
  Image coarse = render_mpr(anisotropic(), o);
  CHECK(coarse.width == 10 + 10 + 10 + 2 * 4);
}

TEST_CASE("the window maps level - width/2 to black and level + width/2 to white") {
  Volume<float> v = anisotropic();
  for (int64_t x = 10; x < 20; ++x)
    for (int64_t y = 0; y < 10; ++y)
      for (int64_t z = 0; z < 5; ++z) v(x, y, z) = 600;
  for (int64_t x = 0; x < 10; ++x)
    for (int64_t y = 0; y < 10; ++y)
      for (int64_t z = 0; z < 5; ++z) v(x, y, z) = -200;
  MprOptions o;
  o.window = 800;
  o.level = 200;
  Image img = render_mpr(v, o);
  CHECK(int(img.pixel(2, 5)[0]) == 0);     // axial, x < 10
  CHECK(int(img.pixel(17, 5)[0]) == 255);  // axial, x >= 10
}

TEST_CASE("the map overlay colours constricted voxels green by degree and leaves the rest grey") {
  const TubeScene& s = test::tubes64();
  MprOptions o;
  o.map = s.map;
  o.map_style = MprOptions::MapStyle::Degree;
  Image plain = render_mpr(s.intensity, MprOptions{});
  Image tinted = render_mpr(s.intensity, o);
  size_t green = 0, changed = 0;
  for (int y = 0; y < tinted.height; ++y)
    for (int x = 0; x < tinted.width; ++x) {
      const uint8_t *t = tinted.pixel(x, y), *p = plain.pixel(x, y);
      if (t[0] == p[0] && t[1] == p[1] && t[2] == p[2]) continue;
      ++changed;
      if (t[1] > t[0] && t[1] > t[2]) ++green;
    }
  CHECK(changed > 20);
  CHECK(green == changed);
  CHECK(changed < size_t(tinted.width) * tinted.height / 10);  // only the narrowings
  CHECK(degree_color(0.9f).g > degree_color(0.3f).g);           // brighter for a higher degree
}

TEST_CASE("the tint overlay blends its colour in with opacity growing with the map value") {
  Volume<float> v = anisotropic();
  Volume<float> map = v.like<float>();
  for (int64_t x = 10; x < 20; ++x)
    for (int64_t y = 0; y < 10; ++y)
      for (int64_t z = 0; z < 5; ++z) map(x, y, z) = x < 15 ? 0.5f : 1.0f;
  MprOptions o;
  o.window = 2;
  o.level = 1;  // 0 HU is black
  o.map = map;
  o.map_color = {1, 0, 0};
  o.map_opacity = 0.8f;
  Image img = render_mpr(v, o);
  CHECK(int(img.pixel(2, 5)[0]) == 0);                                   // no map
  CHECK(int(img.pixel(12, 5)[0]) == Approx(0.4 * 255).margin(1));         // S = 0.5
  CHECK(int(img.pixel(17, 5)[0]) == Approx(0.8 * 255).margin(1));         // S = 1
}

TEST_CASE("an MPR scaled for a panel height fills it") {
  MprOptions o;
  o.pixel_mm = mpr_pixel_for_height(anisotropic().geometry(), 100);
  CHECK(render_mpr(anisotropic(), o).height == 100);
}

TEST_CASE("an ROI outline is drawn around the box in the slice through it") {
  Volume<float> v = anisotropic();
  MprOptions o;
  o.at = {5, 5, 2};
  o.roi = std::array<int64_t, 6>{4, 2, 1, 8, 6, 3};
  o.roi_color = {1, 0, 0};
  Image img = render_mpr(v, o);
  auto red = [&](int x, int y) { return img.pixel(x, y)[0] == 255 && img.pixel(x, y)[1] == 0; };
  // axial panel at 0.5 mm per pixel: voxel x 4..8 -> pixels 4..8, voxel y 2..6 (1 mm) -> pixels 4..13
  CHECK(red(4, 8));    // left edge of the box
  CHECK(red(6, 4));    // top edge
  CHECK(red(8, 13));   // bottom-right corner
  CHECK(!red(6, 8));   // inside
  CHECK(!red(2, 2));   // outside
  CHECK(!red(9, 8));   // just right of it
}

TEST_CASE("an MPR position outside the volume is refused naming --at") {
  MprOptions o;
  o.at = {5, 50, 2};
  CHECK_THROWS_WITH(render_mpr(anisotropic(), o), Catch::Contains("--at"));
  CHECK_THROWS_WITH(parse_integers("1,2", 3, "--at"), Catch::Contains("expected 3"));
  CHECK_THROWS_WITH(parse_integers("1,x,2", 3, "--at"), Catch::Contains("--at"));
  CHECK_THROWS_WITH(parse_integers("1,2.5,2", 3, "--at"), Catch::Contains("voxel indices"));
  CHECK(parse_integers("1,-2,3", 3, "--at") == std::vector<int64_t>{1, -2, 3});
}

TEST_CASE("the reading layout scales each plane to one height, fills it and letters its edges", "[mpr]") {
  // The shape of a real abdominal crop that left 67 % of the one-scale montage black.
  Geometry g;
  g.size = {157, 393, 34};
  g.spacing = {0.8, 0.8, 2.5};
  Volume<float> v(g, 300.f);
  MprOptions o;
  const Image img = render_mpr_panes(v, o, 200);
  REQUIRE(img.height == 200);
  // Widths from the aspect of each plane: axial 157*0.8 by 393*0.8, coronal 157*0.8 by
  // 34*2.5, sagittal 393*0.8 by 34*2.5 mm.
  const int axial = int(std::lround(200 * 157 * 0.8 / (393 * 0.8))), coronal = int(std::lround(200 * 157 * 0.8 / (34 * 2.5))),
            sagittal = int(std::lround(200 * 393 * 0.8 / (34 * 2.5)));
  CHECK(std::abs(img.width - (axial + coronal + sagittal + 2 * o.gap)) <= 3);
  size_t black = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) black += img.pixel(x, y)[0] == 0 && img.pixel(x, y)[1] == 0;
  CHECK(double(black) / (img.width * img.height) <= double(2 * o.gap) / img.width + 0.01);  // only the gaps
  using L = std::array<char, 4>;  // left, right, top, bottom
  CHECK(orientation_letters(g, MprPlane::Axial) == L{'R', 'L', 'A', 'P'});
  CHECK(orientation_letters(g, MprPlane::Coronal) == L{'R', 'L', 'S', 'I'});
  CHECK(orientation_letters(g, MprPlane::Sagittal) == L{'A', 'P', 'S', 'I'});
  Geometry flipped = g;  // x runs to the patient's right, y to anterior (as some scanners store it)
  flipped.direction = {-1, 0, 0, 0, -1, 0, 0, 0, 1};
  CHECK(orientation_letters(flipped, MprPlane::Axial) == L{'L', 'R', 'P', 'A'});
  CHECK(orientation_letters(flipped, MprPlane::Sagittal) == L{'P', 'A', 'S', 'I'});
}
