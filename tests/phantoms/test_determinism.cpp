// Determinism: the same spec and seed give byte-identical files whatever the thread
// count; another seed changes the noise and the tortuosity and nothing else.
#include <catch2/catch.hpp>

#include <cmath>

#include "phantoms/phantom.h"
#include "tests/support.h"

using namespace stenomap;

namespace {

const char* kSpec = R"(name: two_vessels
size: [80, 60, 70]
spacing: [0.35, 0.35, 0.45]
background_hu: -100
imaging: {noise_hu: 25, noise_correlation_mm: 0.3, blur_mm: 0.4}
vessels:
  - name: straight
    centreline: {type: straight, from: [7, 10.5, 0], to: [7, 10.5, 31]}
    radius_mm: 1.6
    lumen_hu: [420, 380]
  - name: wavy
    centreline: {type: tortuous, from: [19, 10.5, 0], to: [19, 10.5, 31], amplitude_mm: 1.5, wavelength_mm: 12}
    radius_mm: [1.8, 1.2]
stenoses:
  - {vessel: straight, at: 0.5, obstruction: 0.6, length_mm: 5, plaque: mixed}
  - {vessel: wavy, at: 0.5, obstruction: 0.4, length_mm: 5}
)";

const char* kFiles[] = {".mha", ".truth.mha", ".vessel.mha", ".segments.mha", ".json"};

}  // namespace

TEST_CASE("the same spec and seed give byte-identical files whatever the thread count", "[phantoms][determinism]") {
  test::TempDir t;
  test::write_file(t / "spec.yaml", kSpec);
  for (auto [threads, dir] : {std::pair{"1", "out1"}, std::pair{"2", "out2"}, std::pair{"2", "out2b"}}) {
    auto r = test::run_cli(std::string("--quiet --threads ") + threads + " phantom " + (t / "spec.yaml") + " --seed 7 -o " + (t / dir));
    REQUIRE(r.exit_code == 0);
  }
  for (const char* ext : kFiles)
    for (const char* other : {"out2", "out2b"}) {
      const std::string a = test::read_file(t / (std::string("out1/two_vessels") + ext));
      INFO(ext << " vs " << other);
      CHECK(!a.empty());
      CHECK(a == test::read_file(t / (std::string(other) + "/two_vessels" + ext)));
    }
}

TEST_CASE("a different seed changes the noise and the tortuosity only", "[phantoms][determinism]") {
  test::TempDir t;
  test::write_file(t / "spec.yaml", kSpec);
  const auto a = generate_phantoms(t / "spec.yaml", 1).front();
  const auto b = generate_phantoms(t / "spec.yaml", 2).front();
  CHECK(!std::equal(a.image.begin(), a.image.end(), b.image.begin()));

  // Grades, labels, plaque and lengths are the same; only the tortuous vessel moved.
  for (size_t i = 0; i < 2; ++i) {
    const auto &sa = a.meta["stenoses"][i], &sb = b.meta["stenoses"][i];
    for (const char* key : {"label", "obstruction_percent", "plaque", "length_mm", "segment", "reference_diameter_mm"})
      CHECK(sa[key] == sb[key]);
  }
  CHECK(a.meta["stenoses"][0]["centre_mm"] == b.meta["stenoses"][0]["centre_mm"]);
  CHECK(a.meta["stenoses"][1]["centre_mm"] != b.meta["stenoses"][1]["centre_mm"]);

  // The straight vessel's voxels (segment 1) are identical; the tortuous one's are not.
  int64_t straight_differs = 0, wavy_differs = 0;
  for (size_t i = 0; i < a.segments.voxels(); ++i) {
    const bool differs = a.vessel[i] != b.vessel[i] || a.truth[i] != b.truth[i] || a.segments[i] != b.segments[i];
    if (a.segments[i] == 1 || b.segments[i] == 1) straight_differs += differs;
    if (a.segments[i] == 2 || b.segments[i] == 2) wavy_differs += differs;
  }
  CHECK(straight_differs == 0);
  CHECK(wavy_differs > 100);
}

TEST_CASE("the added noise has the requested standard deviation, white or correlated", "[phantoms][determinism]") {
  for (const char* corr : {"0", "0.3", "0.6"}) {
    const auto d = generate_phantoms("three_stenoses", 5, {"noise_hu=25", std::string("noise_correlation_mm=") + corr, "blur_mm=0"})
                       .front();
    // Background between the first two tubes (x 8.75-12.25 mm), away from the borders.
    double sum = 0, sum2 = 0;
    int64_t n = 0;
    for (int64_t z = 6; z < d.image.nz() - 6; ++z)
      for (int64_t y = 6; y < d.image.ny() - 6; ++y)
        for (int64_t x = 25; x <= 35; ++x) {
          const double v = d.image(x, y, z);
          sum += v, sum2 += v * v, ++n;
        }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    INFO("correlation " << corr << " mm: mean " << mean << ", sd " << sd);
    CHECK(mean == Approx(0).margin(3));
    CHECK(sd == Approx(25).epsilon(0.12));
  }
}
