// The suites: their sizes, what their datasets contain (Table 3.3 rows, per-segment
// grades with occlusions), coronary diameters of about 9-15 voxels, small grids.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "framework/registry/registry.h"
#include "phantoms/embedded_suites.h"
#include "phantoms/phantom.h"
#include "phantoms/spec.h"

using namespace stenomap;
using namespace stenomap::phantoms;

namespace {

std::vector<Scene> suite(const std::string& name) {
  for (const auto& s : embedded_suites())
    if (s.name == name) return parse_spec(s.text, s.file, 1);
  FAIL("no suite " << name);
  return {};
}

}  // namespace

TEST_CASE("built-ins and suites are registered phantoms", "[phantoms][suites]") {
  const auto names = phantom_names();
  for (const char* n : {"blob_and_line", "three_stenoses", "coronary_tree", "brain_tumor_like", "test9", "eval10", "challenge18"})
    CHECK(std::find(names.begin(), names.end(), n) != names.end());
  CHECK(Registry::instance().find(PluginKind::Phantom, "eval10")->params.size() == 2);
}

TEST_CASE("the suites have 9, 10 and 18 small datasets with the grades their tables need", "[phantoms][suites]") {
  const std::map<std::string, size_t> sizes{{"test9", 9}, {"eval10", 10}, {"challenge18", 18}};
  for (const auto& [name, count] : sizes) {
    const auto scenes = suite(name);
    CHECK(scenes.size() == count);
    for (const auto& s : scenes) {
      INFO(s.name);
      CHECK(s.grid.size[0] <= 160);
      CHECK(s.grid.size[1] <= 160);
      CHECK(s.grid.size[2] <= 128);
      CHECK(!s.stenoses.empty());
      CHECK(s.imaging.noise_hu >= 20);
      CHECK(s.imaging.noise_hu <= 30);
      // The main vessels of the view, which start inside it: LAD and LCX on the left, RCA on the right.
      const bool left = std::any_of(s.tubes.begin(), s.tubes.end(), [](const Tube& t) { return t.name == "LM"; });
      for (const auto& t : s.tubes)
        if (left ? (t.name == "LAD" || t.name == "LCX") : t.name == "RCA") {
          // Proximal coronary diameters of about 9-15 voxels (§3.3.2).
          const double voxels = 2 * t.radius_start / s.grid.spacing[0];
          CHECK(voxels >= 8);
          CHECK(voxels <= 15);
        }
    }
  }
  // eval10: every dataset has a significant stenosis (Table 3.3 lists >= 50 % only).
  for (const auto& s : suite("eval10"))
    CHECK(std::any_of(s.stenoses.begin(), s.stenoses.end(), [](const Stenosis& st) { return st.obstruction >= 0.5; }));
  // challenge18: < 50 %, >= 50 % and occluded segments, all three plaque types.
  int below = 0, significant = 0, occluded = 0;
  std::map<PlaqueType, int> plaques;
  for (const auto& s : suite("challenge18"))
    for (const auto& st : s.stenoses) {
      below += st.obstruction < 0.5;
      significant += st.obstruction >= 0.5;
      occluded += st.obstruction == 1.0;
      plaques[st.plaque]++;
    }
  CHECK(below >= 8);
  CHECK(significant >= 12);
  CHECK(occluded >= 2);
  CHECK(plaques.size() == 3);
}

TEST_CASE("a suite dataset generates with its stenoses labelled and its segment grades", "[phantoms][suites]") {
  const auto sets = generate_phantoms("challenge18", 1, {"only=challenge18_03"});
  REQUIRE(sets.size() == 1);
  const auto& d = sets.front();
  CHECK(d.name == "challenge18_03");
  std::map<int, double> grades;
  for (const auto& s : d.meta["segments"]) grades[s["id"].get<int>()] = s["reference_grade_percent"].get<double>();
  CHECK(grades.at(1) == 100);  // the occluded proximal RCA
  CHECK(grades.at(3) == 30);
  CHECK(grades.at(2) == 0);
  // The truth volume holds exactly the labels the JSON gives the significant stenoses.
  std::set<int> in_volume(d.truth.begin(), d.truth.end()), in_json{0};
  for (const auto& st : d.meta["stenoses"])
    if (st["label"].get<int>() > 0) in_json.insert(st["label"].get<int>());
  CHECK(in_volume == in_json);
  CHECK(in_json == std::set<int>{0, 1});
  CHECK(d.image.geometry().size[0] <= 160);
}

TEST_CASE("the spec examples of docs/phantoms.md are valid specs", "[phantoms][suites]") {
  std::ifstream in(std::string(STENOMAP_SOURCE_DIR) + "/docs/phantoms.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), {});
  int examples = 0;
  for (size_t at = doc.find("```yaml\n"); at != std::string::npos; at = doc.find("```yaml\n", at + 1)) {
    const size_t from = at + 8, to = doc.find("```", from);
    CHECK_NOTHROW(parse_spec(doc.substr(from, to - from), "docs/phantoms.md", 1));
    ++examples;
  }
  CHECK(examples == 2);
}

TEST_CASE("a suite lists its datasets without making them, and each source makes the same voxels", "[phantoms][suites]") {
  std::vector<PhantomSource> sources = list_phantoms("eval10", 3);
  REQUIRE(sources.size() == 10);
  const std::vector<PhantomDataset> all = generate_phantoms("eval10", 3);
  // any one, alone and out of order, equals its place in the whole suite
  for (size_t i : {size_t(7), size_t(2)}) {
    CHECK(sources[i].name == all[i].name);
    PhantomDataset one = sources[i].generate();
    REQUIRE(one.image.voxels() == all[i].image.voxels());
    CHECK(std::equal(one.image.begin(), one.image.end(), all[i].image.begin()));
    CHECK(std::equal(one.truth.begin(), one.truth.end(), all[i].truth.begin()));
    CHECK(one.meta == all[i].meta);
  }
  CHECK(list_phantoms("eval10", 3, {"only=" + all[4].name}).size() == 1);
  CHECK_THROWS_WITH(list_phantoms("eval11", 3), Catch::Contains("did you mean 'eval10'"));
}

// The diagnostic suites (docs/lumen-profile.md, "Diagnostic suites") are read only when
// someone runs them: each must stay a valid spec with stenoses to score.
TEST_CASE("the diagnostic suites of experiments/phantoms are valid specs", "[phantoms][suites]") {
  const std::filesystem::path dir = std::filesystem::path(STENOMAP_SOURCE_DIR) / "experiments" / "phantoms";
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    INFO(e.path().filename().string());
    std::vector<Scene> scenes;
    REQUIRE_NOTHROW(scenes = load_spec(e.path().string(), 1));
    CHECK_FALSE(scenes.empty());
    for (const Scene& s : scenes) CHECK_FALSE(s.stenoses.empty());
  }
  CHECK(files >= 8);  // the directory was found and read
  // plaque_hu5 draws the same stenoses with the plaque at five levels, in order.
  const std::vector<Scene> levels = load_spec((dir / "plaque_hu5.yaml").string(), 1);
  REQUIRE(levels.size() == 5);
  const double expected[] = {-90, 0, 45, 80, 120};
  for (size_t i = 0; i < levels.size(); ++i) {
    CHECK(levels[i].plaque.noncalcified_hu == Approx(expected[i]));
    CHECK(levels[i].stenoses.size() == 2);
  }
}
