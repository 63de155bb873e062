// Declared parameters of every measure: the defaults build a measure, and --set style
// assignments outside a declared range or choice list are refused with the key named.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <filesystem>

#include "framework/io/image_io.h"
#include "framework/util/error.h"
#include "tests/support.h"
#include "tests/methods/measures/measure_test_support.h"

using namespace stenomap;
using namespace stenomap::test;

namespace {

// Assignments that violate `spec`'s declaration (empty for a free string).
std::vector<std::string> invalid_assignments(const ParamSpec& spec) {
  std::vector<std::string> out;
  const auto number = [&](double v) {
    return spec.type == ParamType::Int ? fmt::format("{}={}", spec.name, static_cast<int64_t>(std::floor(v)))
                                       : fmt::format("{}={:g}", spec.name, v);
  };
  switch (spec.type) {
    case ParamType::Int:
    case ParamType::Float:
      if (spec.max) out.push_back(number(*spec.max + 1 + std::abs(*spec.max)));
      if (spec.min) out.push_back(number(*spec.min - 1 - std::abs(*spec.min)));
      out.push_back(spec.name + "=not_a_number");
      break;
    case ParamType::FloatList:
      if (spec.max) out.push_back(fmt::format("{}=1,{:g}", spec.name, *spec.max * 2 + 1));
      if (spec.min) out.push_back(fmt::format("{}={:g}", spec.name, *spec.min - 1 - std::abs(*spec.min)));
      break;
    case ParamType::Choice: out.push_back(spec.name + "=no_such_choice"); break;
    case ParamType::Bool: out.push_back(spec.name + "=maybe"); break;
    case ParamType::String: break;
  }
  return out;
}

}  // namespace

TEST_CASE("every measure's declared defaults resolve and build the measure", "[measures][params]") {
  for (const auto& name : Registry::instance().names(PluginKind::Measure)) {
    INFO("measure " << name);
    const ParamSet p = Registry::instance().resolve(PluginKind::Measure, name, {});
    CHECK(p.values().size() == Registry::instance().get(PluginKind::Measure, name).params.size());
    CHECK_NOTHROW(make_measure(name, p));
  }
}

TEST_CASE("every measure refuses --set values outside the declared range or choices, naming the key",
          "[measures][params]") {
  size_t refused = 0;
  for (const auto& name : Registry::instance().names(PluginKind::Measure)) {
    for (const auto& spec : Registry::instance().get(PluginKind::Measure, name).params) {
      for (const auto& assignment : invalid_assignments(spec)) {
        INFO("measure " << name << ": --set " << assignment);
        try {
          Registry::instance().resolve(PluginKind::Measure, name, {assignment});
          FAIL("accepted");
        } catch (const Error& e) {
          CHECK(e.kind() == ErrorKind::Usage);
          CHECK_THAT(std::string(e.what()), Catch::Contains(spec.name));
          ++refused;
        }
      }
    }
  }
  CHECK(refused > 50);
}

TEST_CASE("an unknown measure parameter is refused", "[measures][params]") {
  CHECK_THROWS_AS(Registry::instance().resolve(PluginKind::Measure, "frangi", {"sigma=1"}), Error);
}

TEST_CASE("even kernel windows are refused when the stenosis map is built", "[measures][params]") {
  for (const char* a : {"vessel_window=12", "stenosis_window=8"}) {
    INFO(a);
    const ParamSet p = Registry::instance().resolve(PluginKind::Measure, "stenosis_map", {a});
    CHECK_THROWS_AS(make_measure("stenosis_map", p), Error);
  }
}

TEST_CASE("stenomap measure refuses an out-of-range --set value with one error line, exit 2 and no output",
          "[measures][params][cli]") {
  TempDir dir;
  write_volume(curved_gaussian_tube(16, 0.5, 1.0, 400), dir / "tube.mha");
  const auto r = run_cli("--quiet measure frangi " + (dir / "tube.mha") + " -o " + (dir / "out.mha") + " --set alpha=20");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::StartsWith("stenomap: error: ") && Catch::Contains("alpha"));
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK_FALSE(std::filesystem::exists(dir / "out.mha"));
}
