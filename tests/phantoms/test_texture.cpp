// brain_tumor_like (Chapter 4): the region has the surroundings' mean intensity but a
// different texture, so intensity alone cannot separate it.
#include <catch2/catch.hpp>

#include <cmath>

#include "phantoms/phantom.h"

using namespace stenomap;

TEST_CASE("brain_tumor_like: same mean intensity as the surroundings, a stronger texture", "[phantoms][texture]") {
  const auto d = generate_phantoms("brain_tumor_like", 3).front();
  double s[2] = {0, 0}, s2[2] = {0, 0};
  int64_t n[2] = {0, 0};
  for (size_t i = 0; i < d.image.voxels(); ++i) {
    if (!d.segments[i]) continue;  // outside the head
    const int inside = d.truth[i] ? 1 : 0;
    s[inside] += d.image[i], s2[inside] += double(d.image[i]) * d.image[i], n[inside]++;
  }
  REQUIRE(n[1] > 1000);
  const double mean_in = s[1] / n[1], mean_out = s[0] / n[0];
  const double sd_in = std::sqrt(s2[1] / n[1] - mean_in * mean_in), sd_out = std::sqrt(s2[0] / n[0] - mean_out * mean_out);
  INFO("inside " << mean_in << " +- " << sd_in << ", outside " << mean_out << " +- " << sd_out);
  CHECK(std::abs(mean_in - mean_out) < 0.15 * sd_out + 1.5);
  CHECK(sd_in > 2 * sd_out);
  // The region's volume matches the nominal radius (14 mm, +-12 % outline variation).
  const double volume = n[1] * d.image.geometry().spacing[0] * d.image.geometry().spacing[1] * d.image.geometry().spacing[2];
  CHECK(volume == Approx(4.0 / 3.0 * 3.14159 * 14 * 14 * 14).epsilon(0.2));
}
