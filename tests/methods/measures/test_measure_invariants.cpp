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

TEST_CASE("frangi, sato and jerman for dark tubes on the negated image equal them for bright tubes on the image",
          "[measures][invariant]") {
  const auto tube = curved_gaussian_tube(32, 0.5, 1.0, 400);
  Volume<float> negated = tube.clone();
  for (float& v : negated) v = -v;
  for (const std::vector<std::string>& m : std::vector<std::vector<std::string>>{
           {"frangi", "c=0"}, {"frangi", "c=0.02"}, {"sato"}, {"jerman"}}) {
    const std::string name = m[0];
    std::vector<std::string> set(m.begin() + 1, m.end());
    INFO(name << (set.empty() ? "" : " " + set[0]));
    const auto bright = run_measure(name, set, tube);
    set.push_back("bright=false");
    const auto dark = run_measure(name, set, negated);
    REQUIRE(max_abs(bright) > 0.01f);  // the tube is found at all
    float worst = 0.f;
    for (size_t i = 0; i < bright.voxels(); ++i) worst = std::max(worst, std::abs(bright[i] - dark[i]));
    CHECK(worst <= 1e-5f * std::max(1.f, max_abs(bright)));
  }
}

TEST_CASE("ten times the contrast: frangi (automatic c) and jerman are unchanged, sato scales by ten",
          "[measures][invariant]") {
  const auto tube = curved_gaussian_tube(32, 0.5, 1.0, 400);
  Volume<float> ten = tube.clone();
  for (float& v : ten) v *= 10.f;
  for (const auto& [name, factor] : std::vector<std::pair<std::string, float>>{{"frangi", 1.f}, {"jerman", 1.f}, {"sato", 10.f}}) {
    INFO(name);
    const auto once = run_measure(name, {}, tube), tenfold = run_measure(name, {}, ten);
    REQUIRE(max_abs(once) > 0.01f);
    float worst = 0.f;
    for (size_t i = 0; i < once.voxels(); ++i) worst = std::max(worst, std::abs(factor * once[i] - tenfold[i]));
    CHECK(worst <= 1e-3f * factor * max_abs(once));
  }
}
