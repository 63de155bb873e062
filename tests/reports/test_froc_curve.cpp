#include <catch2/catch.hpp>

#include <filesystem>

#include "reports/froc_curve.h"
#include "reports/sweep_plots.h"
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

TEST_CASE("stenomap report --compare draws the other sweep's FROC curves on the same plot, named by experiment",
          "[report]") {
  TempDir a, b;
  write_sweep_folder(a.path.string(), true);
  write_sweep_folder(b.path.string(), true);
  // The second sweep is another experiment (another detector).
  auto summary = nlohmann::json::parse(read_file(b / "summary.json"));
  summary["provenance"]["config"]["name"] = "other_detector";
  write_file(b / "summary.json", summary.dump());
  SweepFolder folder = read_sweep_folder(a.path.string());
  folder.compared.push_back(read_sweep_folder(b.path.string()));
  const auto plot = froc_plot(folder);
  REQUIRE(plot);
  REQUIRE(plot->series.size() == 2 * kNoise.size());
  CHECK(plot->series[1].label == "table_test: T_noise=0.0035");
  CHECK(plot->series[kNoise.size() + 1].label == "other_detector: T_noise=0.0035");
  // Through the binary: the plot file holds both experiments' series.
  const auto r = run_cli("report " + a.path.string() + " --compare " + b.path.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::string svg = read_file(a / "plots/froc.svg");
  CHECK(svg.find(R"(data-series="table_test: T_noise=0.0035")") != std::string::npos);
  CHECK(svg.find(R"(data-series="other_detector: T_noise=0.0035")") != std::string::npos);
  // A missing compared folder is one error naming it, and no report is written.
  TempDir c;
  write_sweep_folder(c.path.string(), true);
  const auto bad = run_cli("report " + c.path.string() + " --compare " + (c / "nope"));
  CHECK(bad.exit_code == 1);
  CHECK(bad.output.find("nope") != std::string::npos);
  CHECK(!std::filesystem::exists(c / "report.html"));
}
