// Figure 3.3 (§3.3.2) on blob_and_line: the line condition of eq. 3.3 alone also fires
// on the boundary of a large bright blob; the eigenvalue-gradient test G_lambda1 < T_G
// is what removes it.
#include <catch2/catch.hpp>

#include <iostream>

#include "phantoms/phantom.h"
#include "tests/methods/measures/measure_test_support.h"

using namespace stenomap;
using namespace stenomap::test;

namespace {

// The geometry blob_and_line builds with its defaults (blob_and_line.cpp): a 12 mm
// sphere 5 mm from the x = 0 face, centred in y and z, and a 2.5 mm line along z
// touching it.
struct BlobAndLine {
  PhantomDataset d = generate_phantoms("blob_and_line", 1, {"noise_hu=0"}).front();
  double blob_r = 6, line_r = 1.25;
  double cx = 5 + blob_r, cy = 0.5 * (d.image.ny() - 1) * d.image.geometry().spacing[1],
         cz = 0.5 * (d.image.nz() - 1) * d.image.geometry().spacing[2], line_x = 5 + 2 * blob_r + line_r;

  double to_blob_centre(const std::array<double, 3>& p) const { return std::hypot(p[0] - cx, p[1] - cy, p[2] - cz); }
  double to_line_axis(const std::array<double, 3>& p) const { return std::hypot(p[0] - line_x, p[1] - cy); }
  // Within 1 mm of the sphere surface and more than 2 mm outside the line tube.
  bool blob_shell(const std::array<double, 3>& p) const {
    return std::abs(to_blob_centre(p) - blob_r) <= 1.0 && to_line_axis(p) > line_r + 2.0;
  }
  // Within 0.5 mm of the line axis and more than 3 mm (in z) beyond the sphere.
  bool line_core(const std::array<double, 3>& p) const {
    return to_line_axis(p) <= 0.5 && std::abs(p[2] - cz) > blob_r + 3.0;
  }
};

const BlobAndLine& blob_and_line() {
  static const BlobAndLine s;
  return s;
}

const std::vector<std::string> kLine{"line_condition=published", "gradient_test=false"};

std::vector<std::string> with(std::vector<std::string> a, const std::string& b) {
  a.push_back(b);
  return a;
}

// Line-mask voxels on the blob shell and on the line core, and their G_lambda1.
struct Detections {
  std::vector<float> g_shell, g_core;
  size_t shell = 0, core = 0;
};

Detections detections(const BlobAndLine& s, const std::vector<std::string>& assignments) {
  const auto line = run_measure("line_similarity", assignments, s.d.image);
  const auto g = run_measure("line_similarity", with(assignments, "output=G_lambda1"), s.d.image);
  Detections d;
  for (size_t i = 0; i < line.voxels(); ++i) {
    const auto p = position(line.geometry(), i);
    if (s.blob_shell(p)) {
      ++d.shell;
      if (line[i]) d.g_shell.push_back(g[i]);
    }
    if (s.line_core(p)) {
      ++d.core;
      if (line[i]) d.g_core.push_back(g[i]);
    }
  }
  return d;
}

// Measured on blob_and_line (defaults, noise 0, sigma_vessel 0.875 mm, window 13), the
// G_lambda1 of the line voxels of the published condition without the gradient test:
//   blob shell (438 voxels): min 1.01e-3, median 9.9e-3, max 1.14e-2 per voxel
//   line core  (126 voxels): min 1.3e-8,  median 3.4e-6, max 1.13e-5 per voxel
// Two decades apart; T_G = 1e-4 (their geometric middle) separates them, and so does the
// published T_G = 1e-3, with a margin of only 1 %.
constexpr const char* kSeparatingTG = "T_G=1e-4";

}  // namespace

TEST_CASE("the published line condition without the gradient test detects the blob boundary as line (Figure 3.3)",
          "[measures][line_similarity][figure3.3]") {
  const BlobAndLine& s = blob_and_line();
  const Detections d = detections(s, kLine);
  std::cout << "[figure 3.3] gradient_test=false: line voxels on the blob shell " << d.g_shell.size() << " of " << d.shell
            << ", on the line core " << d.g_core.size() << " of " << d.core << "\n";
  for (double q : {0.0, 0.05, 0.5, 0.95, 1.0})
    std::cout << "  G_lambda1 quantile " << q << ": shell " << quantile(d.g_shell, q) << ", core " << quantile(d.g_core, q) << "\n";
  CHECK(d.g_shell.size() > 100);
  CHECK(d.g_core.size() > 0);
  // The measured relationship the gradient test relies on.
  CHECK(quantile(d.g_shell, 0.0) > 10 * quantile(d.g_core, 1.0));
}

TEST_CASE("the gradient test removes the blob boundary and keeps the line core (Figure 3.3)",
          "[measures][line_similarity][figure3.3]") {
  const BlobAndLine& s = blob_and_line();
  const Detections without = detections(s, kLine);
  const Detections with_test = detections(s, with(with(kLine, "gradient_test=true"), kSeparatingTG));
  REQUIRE(without.g_shell.size() > 100);
  CHECK(with_test.g_shell.empty());
  CHECK(with_test.g_core.size() == without.g_core.size());
}

TEST_CASE("the published sign condition l1 < 0 loses part of a straight line's core and the cross-section condition keeps it",
          "[measures][line_similarity][figure3.3]") {
  // Along a straight, uniform line l1 is 0 up to float rounding, so the published
  // l1 < 0 is a coin toss there (measured: 126 of 224 core voxels).
  const BlobAndLine& s = blob_and_line();
  const Detections published = detections(s, kLine);
  const Detections cross = detections(s, {"line_condition=cross_section", "gradient_test=false"});
  std::cout << "[figure 3.3] line core detected: published " << published.g_core.size() << ", cross_section "
            << cross.g_core.size() << " of " << cross.core << "\n";
  CHECK(published.g_core.size() < published.core);
  CHECK(cross.g_core.size() == cross.core);
}
