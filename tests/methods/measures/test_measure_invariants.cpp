// Invariants every registered measure must satisfy, and the polarity of frangi.
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/methods/measures/measure_test_support.h"

using namespace stenomap;
using namespace stenomap::test;

namespace {

std::vector<std::string> measure_names() { return Registry::instance().names(PluginKind::Measure); }

float max_abs(const Volume<float>& v) {
  float m = 0.f;
  for (float x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

TEST_CASE("the seed's measures, its published form and the vesselness baselines are registered", "[measures][registry]") {
  const auto names = measure_names();
  for (const char* n : {"line_similarity", "constriction", "stenosis_map", "stenosis_map_published", "frangi", "sato",
                        "jerman", "itk_objectness"})
    CHECK(std::find(names.begin(), names.end(), n) != names.end());
}

TEST_CASE("every measure maps an all-zero image to an all-zero response", "[measures][invariant]") {
  const auto zeros = field({20, 20, 20}, 0.5, [](double, double, double) { return 0.0; });
  for (const auto& name : measure_names()) {
    INFO("measure " << name);
    const auto out = run_measure(name, {}, zeros);
    REQUIRE(out.geometry().same_grid(zeros.geometry()));
    CHECK(max_abs(out) == 0.f);
  }
}

TEST_CASE("every measure gives no response on a constant image", "[measures][invariant]") {
  const auto constant = field({20, 20, 20}, 0.5, [](double, double, double) { return 300.0; });
  for (const auto& name : measure_names()) {
    INFO("measure " << name);
    CHECK(max_abs(run_measure(name, {}, constant)) < 1e-6f);
  }
}

TEST_CASE("frangi for dark tubes on the negated image equals frangi for bright tubes on the image",
          "[measures][frangi][invariant]") {
  const auto tube = curved_gaussian_tube(32, 0.5, 1.0, 400);
  Volume<float> negated = tube.clone();
  for (float& v : negated) v = -v;
  for (const char* c : {"c=0", "c=0.02"}) {
    INFO(c);
    const auto bright = run_measure("frangi", {c}, tube);
    const auto dark = run_measure("frangi", {c, "bright=false"}, negated);
    REQUIRE(max_abs(bright) > 0.1f);  // the tube is found at all
    float worst = 0.f;
    for (size_t i = 0; i < bright.voxels(); ++i) worst = std::max(worst, std::abs(bright[i] - dark[i]));
    CHECK(worst < 1e-5f);
  }
}
