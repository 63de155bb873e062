// frangi against a peer: scikit-image 0.19.3 skimage.filters.frangi (Debian
// python3-skimage) run by peer_frangi.py on the same curved Gaussian tube.
//
// skimage differentiates a Gaussian-smoothed image by finite differences (np.gradient
// twice) and scales by sigma^2; stenomap uses truncated Gaussian derivative kernels, so
// ours gets the widest window (truncate 6) to approach the untruncated Gaussian.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "tests/methods/measures/measure_test_support.h"
#include "tests/support.h"

using namespace stenomap;
using namespace stenomap::test;

namespace {

constexpr const char* kPython = "/usr/bin/python3";  // Debian's, with python3-skimage

void write_raw(const Volume<float>& v, const std::string& path) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.voxels() * sizeof(float)));
}

Volume<float> read_raw(const Geometry& g, const std::string& path) {
  Volume<float> v(g);
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.voxels() * sizeof(float)));
  REQUIRE(in.gcount() == static_cast<std::streamsize>(v.voxels() * sizeof(float)));
  return v;
}

// Pearson correlation over voxels at least `margin` voxels from every face.
double pearson_inside(const Volume<float>& a, const Volume<float>& b, int64_t margin) {
  double n = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (int64_t z = margin; z < a.nz() - margin; ++z)
    for (int64_t y = margin; y < a.ny() - margin; ++y)
      for (int64_t x = margin; x < a.nx() - margin; ++x) {
        const double u = a(x, y, z), v = b(x, y, z);
        n += 1, sa += u, sb += v, saa += u * u, sbb += v * v, sab += u * v;
      }
  const double cov = sab - sa * sb / n, va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  return cov / std::sqrt(va * vb);
}

}  // namespace

TEST_CASE("frangi correlates with scikit-image's frangi (r >= 0.98) on a curved Gaussian tube", "[measures][frangi][peer]") {
  const int has_skimage = std::system(fmt::format("{} -c 'import skimage.filters' >/dev/null 2>&1", kPython).c_str());
  if (has_skimage != 0)
    FAIL(kPython << " cannot import skimage: install the Debian package python3-skimage (scripts/install-deps.sh)");

  const double sigma_max = 2.5, alpha = 0.5, beta = 0.5, gamma = 15;
  const auto tube = curved_gaussian_tube(48, 1.0, 2.0, 100);  // spacing 1: mm = voxels
  TempDir dir;
  write_raw(tube, dir / "volume.raw");
  write_file(dir / "params.json", fmt::format(R"({{"shape": [{}, {}, {}], "sigmas": [1.5, 2.0, 2.5], "alpha": {}, "beta": {}, "gamma": {}}})",
                                              tube.nz(), tube.ny(), tube.nx(), alpha, beta, gamma));
  const std::string script = std::string(STENOMAP_SOURCE_DIR) + "/tests/methods/measures/peer_frangi.py";
  REQUIRE(std::system(fmt::format("{} {} {}", kPython, script, dir.path.string()).c_str()) == 0);
  const auto peer = read_raw(tube.geometry(), dir / "skimage.raw");

  const auto ours = run_measure("frangi", {"sigmas=1.5,2.0,2.5", "truncate=6", "intensity_normalization=none",
                                           fmt::format("alpha={}", alpha), fmt::format("beta={}", beta), fmt::format("c={}", gamma)},
                                tube);
  const auto margin = static_cast<int64_t>(std::ceil(3 * sigma_max));
  const double r = pearson_inside(ours, peer, margin);
  float max_ours = 0, max_peer = 0;
  for (size_t i = 0; i < ours.voxels(); ++i) max_ours = std::max(max_ours, ours[i]), max_peer = std::max(max_peer, peer[i]);
  std::cout << "[frangi peer] Pearson r " << r << " (border " << margin << " voxels excluded); max ours " << max_ours
            << ", skimage " << max_peer << "\n";
  REQUIRE(max_peer > 0.1f);
  CHECK(r >= 0.98);
}
