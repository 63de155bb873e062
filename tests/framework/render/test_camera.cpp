#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "framework/render/camera.h"
#include "framework/util/error.h"

using namespace stenomap;
using namespace stenomap::render;

namespace {
float dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Geometry cube(int n, double s) {
  Geometry g;
  g.size = {n, n, n};
  g.spacing = {s, s, s};
  return g;
}
}  // namespace

TEST_CASE("the default view looks along +y with +z up and +x to the right") {
  RayFrame f = ray_frame(Camera{}, cube(10, 1), 100, 100);
  CHECK(f.forward[1] == Approx(1));
  CHECK(f.up[2] == Approx(1));
  CHECK(f.right[0] == Approx(1));
}

TEST_CASE("azimuth turns the view about z and elevation looks down from above") {
  Camera c;
  c.azimuth_deg = 90;
  RayFrame f = ray_frame(c, cube(10, 1), 64, 64);
  CHECK(f.forward[0] == Approx(-1).margin(1e-6));
  c.azimuth_deg = 0;
  c.elevation_deg = 30;
  f = ray_frame(c, cube(10, 1), 64, 64);
  CHECK(f.forward[2] == Approx(-0.5).margin(1e-6));
  CHECK(dot(f.forward, f.up) == Approx(0).margin(1e-6));
  CHECK(dot(f.forward, f.right) == Approx(0).margin(1e-6));
  CHECK(dot(f.right, f.up) == Approx(0).margin(1e-6));
}

TEST_CASE("the centre ray passes through the look-at point in both projections") {
  for (bool perspective : {false, true}) {
    Camera c;
    c.azimuth_deg = 37;
    c.elevation_deg = -12;
    c.perspective = perspective;
    c.look_at = std::array<double, 3>{3, 4, 5};
    RayFrame f = ray_frame(c, cube(20, 0.5), 80, 60);
    Vec3 o, d;
    f.ray(0, 0, o, d);
    Vec3 to{3 - o[0], 4 - o[1], 5 - o[2]};
    float along = dot(to, d);
    float off = std::sqrt(std::max(0.0f, dot(to, to) - along * along));
    CHECK(off == Approx(0).margin(1e-3));
  }
}

TEST_CASE("zoom narrows the orthographic view in proportion") {
  Camera c;
  float h1 = ray_frame(c, cube(16, 1), 64, 64).half_height;
  c.zoom = 2;
  CHECK(ray_frame(c, cube(16, 1), 64, 64).half_height == Approx(h1 / 2));
}

TEST_CASE("camera text is az,el,zoom and anything else is refused naming the option") {
  Camera c = Camera::parse("30,-10,1.5", "--camera");
  CHECK(c.azimuth_deg == 30);
  CHECK(c.elevation_deg == -10);
  CHECK(c.zoom == 1.5);
  CHECK_THROWS_WITH(Camera::parse("30,10", "--camera"), Catch::Contains("--camera"));
  CHECK_THROWS_WITH(Camera::parse("a,b,c", "--camera"), Catch::Contains("az,el,zoom"));
  CHECK_THROWS_WITH(Camera::parse("0,0,0", "--camera"), Catch::Contains("zoom > 0"));
}

TEST_CASE("the view is set in the patient frame: a flipped direction maps the view's vectors") {
  Geometry g = cube(10, 1);
  g.direction = {-1, 0, 0, 0, -1, 0, 0, 0, 1};  // NIfTI-like RAS data read as LPS: x and y flipped
  RayFrame f = ray_frame(Camera{}, g, 100, 100);
  CHECK(f.forward[1] == Approx(-1));  // looking along the patient's +y is along the index's -y
  CHECK(f.right[0] == Approx(-1));
  CHECK(f.up[2] == Approx(1));
  // a rotation with a mirror (det -1, not symmetric): index x is the patient's +y,
  // index y the patient's -x, index z the patient's -z; D^T, not D, gives these
  g.direction = {0, -1, 0, 1, 0, 0, 0, 0, -1};
  f = ray_frame(Camera{}, g, 100, 100);
  CHECK(f.forward[0] == Approx(1));
  CHECK(f.right[1] == Approx(-1));
  CHECK(f.up[2] == Approx(-1));
  g.direction = {1, 0.5, 0, 0, 1, 0, 0, 0, 1};  // not orthonormal: taken as the identity
  CHECK(ray_frame(Camera{}, g, 100, 100).forward[1] == Approx(1));
}

TEST_CASE("fill_zoom makes the projected volume box touch the frame in its widest direction", "[camera]") {
  Geometry g;  // a flat crop: 125.6 x 314.4 x 85 mm
  g.size = {157, 393, 34};
  g.spacing = {0.8, 0.8, 2.5};
  for (const char* view : {"0,0,1", "30,20,1", "0,89,1"}) {
    CAPTURE(view);
    Camera c = Camera::parse(view, "camera");
    c.zoom = fill_zoom(c, g, 512, 384);
    CHECK(c.zoom > 1);  // the bounding sphere is wider than any projection
    const RayFrame f = ray_frame(c, g, 512, 384);
    const Vec3 ext = volume_extent(g);
    double u = 0, v = 0;
    for (int corner = 0; corner < 8; ++corner) {
      float q[3];
      for (int a = 0; a < 3; ++a) q[a] = ((corner >> a) & 1 ? ext[a] : 0.0f) - ext[a] / 2;
      u = std::max(u, double(std::abs(q[0] * f.right[0] + q[1] * f.right[1] + q[2] * f.right[2])) / (f.half_height * f.aspect));
      v = std::max(v, double(std::abs(q[0] * f.up[0] + q[1] * f.up[1] + q[2] * f.up[2])) / f.half_height);
    }
    CHECK(std::max(u, v) == Approx(1 / 1.02).epsilon(1e-4));  // inside the frame, touching it with the margin
  }
}
