#include <catch2/catch.hpp>

#include "reports/froc_curve.h"
#include "tests/reports/sweep_fixture.h"

using namespace stenomap;
using namespace stenomap::test;

TEST_CASE("FROC curves from a threshold sweep pool false positives and truth regions over datasets") {
  TempDir dir;
  write_sweep_folder(dir.path.string(), true);
  const auto curves = froc_curves_from_rows(read_sweep_folder(dir.path.string()));
  REQUIRE(curves.size() == kNoise.size());  // one per T_noise value
  CHECK(curves[1].label == "T_noise=0.0035");
  for (size_t n = 0; n < kNoise.size(); ++n) {
    REQUIRE(curves[n].points.size() == kThresholds.size());
    for (size_t t = 0; t < kThresholds.size(); ++t) {
      const auto& p = curves[n].points[t];
      CHECK(p.threshold == kThresholds[t]);
      // f = (E_FP(a) + E_FP(b)) / 2, s = (detected(a) + detected(b)) / (4 + 4)
      CHECK(p.fp_per_dataset == Approx((kFP[0][n] + kFP[1][n] - 2.0 * t) / 2));
      CHECK(p.sensitivity == Approx((8 - kFN[0][n] - kFN[1][n] - 2.0 * t) / 8));
    }
  }
}

TEST_CASE("a sweep without a threshold axis has no FROC curve from its rows") {
  TempDir dir;
  write_sweep_folder(dir.path.string(), false);
  CHECK(froc_curves_from_rows(read_sweep_folder(dir.path.string())).empty());
}

TEST_CASE("a froc.json curve keeps the points whose sensitivity is defined") {
  const auto froc = nlohmann::json::parse(R"({"points": [
      {"threshold": 0.2, "fp_per_dataset": 3.5, "sensitivity": 1.0},
      {"threshold": 0.4, "fp_per_dataset": 1.0, "sensitivity": null},
      {"threshold": 0.6, "fp_per_dataset": 0.5, "sensitivity": 0.5}], "fp_limit": 10, "area": 0.9})");
  const FrocCurve c = froc_curve_from_json(froc, "froc.json");
  REQUIRE(c.points.size() == 2);
  CHECK(c.points[1].threshold == 0.6);
  CHECK(c.points[1].fp_per_dataset == 0.5);
  CHECK(c.points[1].sensitivity == 0.5);
  CHECK_THROWS_WITH(froc_curve_from_json(nlohmann::json::parse(R"({"points": [{"threshold": "x"}]})"), "f.json"),
                    Catch::Contains("f.json") && Catch::Contains("points[0]"));
}
