// Every Hessian measure with the GL engine (llvmpipe in CI) against the CPU engine on a
// phantom with stenoses and noise: maps within 1e-3, and the stenosis map's thresholded
// regions voxel for voxel the same. (Noise-free, a straight tube has l1 = 0 to within
// 1e-10, and the sign test l1 < 0 of the published line condition then flips on
// rounding alone: 256 of 4210 line voxels did.)
#include <catch2/catch.hpp>

#include "methods/hessian/eigen_cache.h"
#include "phantoms/phantom.h"
#include "tests/methods/measures/measure_test_support.h"

using namespace stenomap;

namespace {

const Volume<float>& phantom() {
  static const Volume<float> v = generate_phantoms("three_stenoses", 1, {"length_mm=30", "noise_hu=20"}).front().image;
  return v;
}

double max_difference(const Volume<float>& a, const Volume<float>& b) {
  double d = 0;
  for (size_t i = 0; i < a.voxels(); ++i) d = std::max(d, double(std::abs(a[i] - b[i])));
  return d;
}

}  // namespace

TEST_CASE("the stenosis map from the GL engine equals the CPU's within 1e-3 and thresholds to the same voxels", "[measures][gl]") {
  const Volume<float>& v = phantom();
  for (const char* measure : {"stenosis_map", "stenosis_map_published"}) {
    INFO(measure);
    const Volume<float> cpu = test::run_measure(measure, {}, v);
    const Volume<float> gl = test::run_measure(measure, {}, v, nullptr, ComputeBackend::Gl);
    CHECK(max_difference(cpu, gl) < 1e-3);
    size_t above = 0, differ = 0;
    for (size_t i = 0; i < v.voxels(); ++i) {
      above += cpu[i] > 0.45f;
      differ += (cpu[i] > 0.45f) != (gl[i] > 0.45f);
    }
    if (std::string(measure) == "stenosis_map") CHECK(above > 0);
    CHECK(differ == 0);
  }
}

TEST_CASE("the vesselness measures from the GL engine equal the CPU's within 1e-3", "[measures][gl]") {
  const Volume<float>& v = phantom();
  for (const char* measure : {"constriction", "frangi", "sato", "jerman"}) {
    INFO(measure);
    CHECK(max_difference(test::run_measure(measure, {}, v), test::run_measure(measure, {}, v, nullptr, ComputeBackend::Gl)) < 1e-3);
  }
  // The line test of eq. 3.3 is 0/1: a voxel whose ratios lie within float rounding of a
  // threshold may flip; the stenosis map above is where that must not matter.
  const Volume<float> cpu = test::run_measure("line_similarity", {}, v);
  const Volume<float> gl = test::run_measure("line_similarity", {}, v, nullptr, ComputeBackend::Gl);
  size_t line = 0, flipped = 0;
  for (size_t i = 0; i < v.voxels(); ++i) line += cpu[i] > 0.5f, flipped += cpu[i] != gl[i];
  CHECK(line > 1000);
  CHECK(flipped * 1000 <= line);
}

TEST_CASE("the stenosis map's GPU line test and constriction equal the GL eigen fields' CPU measures", "[measures][gl]") {
  // Without a cache the per-voxel measures run on the GPU (eigen_measures_glsl.h); with
  // one, the GL engine's eigen fields are kept and the CPU measures them.
  const Volume<float>& v = phantom();
  EigenFieldCache cache;
  const Volume<float> fused = test::run_measure("stenosis_map", {}, v, nullptr, ComputeBackend::Gl);
  const Volume<float> cached = test::run_measure("stenosis_map", {}, v, &cache, ComputeBackend::Gl);
  CHECK(max_difference(fused, cached) < 1e-5);
  for (const char* published : {"line_condition=published", "line_condition=cross_section"})
    for (const char* norm : {"lambda1_normalization=none", "lambda1_normalization=norm", "lambda1_normalization=lambda3"}) {
      INFO(published << " " << norm);
      const std::vector<std::string> set{published, norm, "gradient_test=true", "T_G=0.01"};
      CHECK(max_difference(test::run_measure("stenosis_map", set, v, nullptr, ComputeBackend::Gl),
                           test::run_measure("stenosis_map", set, v)) < 1e-3);
    }
}

TEST_CASE("a cache keeps the GL engine's fields apart from the CPU engine's", "[measures][gl]") {
  const Volume<float>& v = phantom();
  EigenFieldCache cache;
  test::run_measure("constriction", {}, v, &cache);
  const size_t after_cpu = cache.computations();
  test::run_measure("constriction", {}, v, &cache, ComputeBackend::Gl);
  CHECK(cache.computations() == after_cpu + 1);
  test::run_measure("constriction", {}, v, &cache, ComputeBackend::Gl);
  CHECK(cache.computations() == after_cpu + 1);
}
