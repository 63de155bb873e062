// The stenosis map through an EigenFieldCache equals the streaming path, and a cache
// spares every Hessian a repeated or threshold-only run would compute.
#include <catch2/catch.hpp>

#include "methods/hessian/eigen_cache.h"
#include "methods/measures/stenosis_map.h"
#include "phantoms/phantom.h"
#include "tests/methods/measures/measure_test_support.h"

using namespace stenomap;
using namespace stenomap::test;

namespace {

Volume<float> small_three_stenoses() {
  return generate_phantoms("three_stenoses", 1, {"noise_hu=0", "length_mm=20", "stenosis_length_mm=5"}).front().image;
}

template <class T>
size_t differing_voxels(const Volume<T>& a, const Volume<T>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.voxels(); ++i) n += a[i] != b[i];
  return n;
}

}  // namespace

TEST_CASE("the stenosis map with an eigen-field cache equals the streaming path voxel for voxel",
          "[measures][stenosis_map][cache]") {
  const auto image = small_three_stenoses();
  for (bool published : {false, true}) {
    INFO("published " << published);
    const auto p = StenosisMapParams::from(ParamSet(stenosis_map_params(published)), MapPasses::Both);
    EigenFieldCache cache;
    const auto cached = compute_stenosis_map(image, p, &cache);
    const auto streamed = compute_stenosis_map(image, p, nullptr);
    CHECK(cache.computations() == 2);
    CHECK(differing_voxels(cached.line_mask, streamed.line_mask) == 0);
    CHECK(differing_voxels(cached.search_space, streamed.search_space) == 0);
    CHECK(differing_voxels(cached.map, streamed.map) == 0);
  }
  // The comparison is of a map that found something.
  const auto map = compute_stenosis_map(image, StenosisMapParams::from(ParamSet(stenosis_map_params(false)), MapPasses::Both)).map;
  CHECK(max_of(std::vector<float>(map.begin(), map.end())) > 0.1f);
}

TEST_CASE("a repeated stenosis map run and a run with only another T_blob compute no new Hessian",
          "[measures][stenosis_map][cache]") {
  const auto image = small_three_stenoses();
  EigenFieldCache cache;
  const auto first = run_measure("stenosis_map", {}, image, &cache);
  const size_t after_first = cache.computations();
  CHECK(after_first == 2);  // the vessel and the stenosis scale
  const auto again = run_measure("stenosis_map", {}, image, &cache);
  CHECK(cache.computations() == after_first);
  CHECK(differing_voxels(first, again) == 0);
  const auto other_threshold = run_measure("stenosis_map", {"T_blob=0.6"}, image, &cache);
  CHECK(cache.computations() == after_first);
  CHECK(cache.hits() >= 4);
  // And the cache is keyed by what matters: another scale is computed.
  run_measure("stenosis_map", {"sigma_stenosis_mm=0.5"}, image, &cache);
  CHECK(cache.computations() == after_first + 1);
}
