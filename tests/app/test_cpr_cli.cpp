// stenomap cpr through the binary: the CPR montage, the diameter profiles, bad input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sstream>

#include "framework/render/image.h"
#include "tests/support.h"

using namespace stenomap;
using namespace stenomap::test;

namespace {

// The median lumen diameter of a branch's points with degree below 5 % (healthy).
double healthy_diameter(const std::string& csv, int branch) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<double> d;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    if (c.size() < 11 || std::stoi(c[0]) != branch || c[8].empty() || c[10].empty()) continue;
    if (std::stod(c[10]) < 0.05) d.push_back(std::stod(c[8]));
  }
  if (d.empty()) return 0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

}  // namespace

TEST_CASE("stenomap cpr draws each branch with its lesions and writes diameter profiles", "[cpr][cli]") {
  TempDir dir;
  REQUIRE(run_cli("--quiet phantom three_stenoses -o " + dir.path.string() + " --set background_hu=-100 --set length_mm=30")
              .exit_code == 0);
  REQUIRE(run_cli("--quiet lesions " + (dir / "three_stenoses.mha") + " -o " + (dir / "out/lesions.json") + " --map " +
                  (dir / "out/map.mha"))
              .exit_code == 0);
  const auto r = run_cli("cpr " + (dir / "three_stenoses.mha") + " --lesions " + (dir / "out/lesions.json") + " --map " +
                         (dir / "out/map.mha") + " -o " + (dir / "out/cpr.png") + " --profile " + (dir / "out/profiles"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const render::Image png = render::read_png(dir / "out/cpr.png");
  const auto doc = nlohmann::json::parse(read_file(dir / "out/lesions.json"));
  const auto meta = nlohmann::json::parse(read_file(dir / "three_stenoses.json"));
  // Three tubes of 30 mm at 0.2 mm per pixel: the strips are 150 rows high.
  CHECK(png.height >= 150);
  const std::string csv = read_file(dir / "out/lesions.centrelines.csv");
  for (const auto& l : doc["lesions"]) {
    const int b = l["branch"].get<int>();
    const std::string svg = read_file(dir / fmt::format("out/profiles/branch_{}.svg", b));
    CHECK(svg.find(R"(data-series="lumen diameter")") != std::string::npos);
    CHECK(svg.find(R"(data-series="reference")") != std::string::npos);
    CHECK(svg.find(fmt::format("L{} {:.0f} %", l["id"].get<int>(), l["degree_percent"].get<double>())) != std::string::npos);
    // The profile's healthy diameter is the tube's (the phantom's reference) within 10 %.
    double truth = 0, nearest = 1e9;
    for (const auto& s : meta["stenoses"]) {
      double d2 = 0;
      for (int a = 0; a < 3; ++a) d2 += std::pow(s["centre_mm"][a].get<double>() - l["centre_mm"][a].get<double>(), 2);
      if (d2 < nearest) nearest = d2, truth = s["reference_diameter_mm"].get<double>();
    }
    CHECK(healthy_diameter(csv, b) == Approx(truth).epsilon(0.10));
  }
  // The same montage as a figure panel (kind cpr) beside a render panel: pixel for pixel
  // the PNG of `stenomap cpr` (figure: panels from x = 8, y = 0 without a title).
  write_file(dir / "fig.yaml", fmt::format(R"(panel_size: [96, 96]
panels:
  - {{kind: cpr, volume: three_stenoses.mha, map: out/map.mha, lesions: out/lesions.json, caption: CPR}}
  - {{kind: mpr, volume: three_stenoses.mha, map: out/map.mha, caption: MPR}}
)"));
  const auto f = run_cli("figure " + (dir / "fig.yaml") + " --data " + dir.path.string() + " -o " + (dir / "figs"));
  INFO(f.output);
  REQUIRE(f.exit_code == 0);
  const render::Image fig = render::read_png(dir / "figs/fig.png");
  REQUIRE(fig.width >= png.width + 8);
  REQUIRE(fig.height >= png.height);
  size_t differing = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x)
      differing += !std::equal(png.pixel(x, y), png.pixel(x, y) + 3, fig.pixel(x + 8, y));
  CHECK(differing == 0);
  // A cpr panel without its lesions file is refused before anything renders.
  write_file(dir / "bad.yaml", "panels:\n  - {kind: cpr, volume: three_stenoses.mha}\n");
  const auto bad = run_cli("figure " + (dir / "bad.yaml") + " --data " + dir.path.string() + " -o " + (dir / "figs"));
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("panels[0].lesions: missing") != std::string::npos);
}

TEST_CASE("stenomap cpr: a missing lesions file or an unknown branch is one error line and no PNG", "[cpr][cli][bad-input]") {
  TempDir dir;
  const auto r = run_cli("cpr " + (dir / "ct.mha") + " --lesions " + (dir / "nope.json") + " -o " + (dir / "cpr.png"));
  CHECK(r.exit_code != 0);
  CHECK(r.output.find("nope.json: no such file") != std::string::npos);
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK(!std::filesystem::exists(dir / "cpr.png"));
  REQUIRE(run_cli("--quiet phantom three_stenoses -o " + dir.path.string() + " --set length_mm=20").exit_code == 0);
  REQUIRE(run_cli("--quiet lesions " + (dir / "three_stenoses.mha") + " -o " + (dir / "l.json")).exit_code == 0);
  const auto b = run_cli("cpr " + (dir / "three_stenoses.mha") + " --lesions " + (dir / "l.json") + " --branch 99 -o " +
                         (dir / "cpr.png"));
  CHECK(b.exit_code != 0);
  CHECK(b.output.find("--branch") != std::string::npos);
  CHECK(!std::filesystem::exists(dir / "cpr.png"));
}
