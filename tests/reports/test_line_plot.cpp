#include <catch2/catch.hpp>

#include <cmath>

#include "reports/line_plot.h"

using namespace stenomap;

namespace {

bool is_round(double step) {
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
  for (double m : {1.0, 2.0, 5.0})
    if (std::abs(mantissa - m) < 1e-9) return true;
  return false;
}

}  // namespace

TEST_CASE("nice ticks are evenly spaced round numbers inside the range, about as many as asked") {
  for (auto [lo, hi] : {std::pair{0.0, 3.2}, {0.0025, 0.016}, {-7.0, 13.0}, {0.0, 1.0}, {100.0, 100.5}}) {
    const auto ticks = nice_ticks(lo, hi, 5);
    REQUIRE(ticks.size() >= 3);
    CHECK(ticks.size() <= 11);
    const double step = ticks[1] - ticks[0];
    CHECK(is_round(step));
    for (size_t i = 1; i < ticks.size(); ++i) CHECK(ticks[i] - ticks[i - 1] == Approx(step));
    CHECK(ticks.front() >= lo - 1e-9);
    CHECK(ticks.back() <= hi + 1e-9);
    CHECK(ticks.front() - lo < step);
    CHECK(hi - ticks.back() < step);
  }
}

TEST_CASE("a line plot draws one polyline per series and markers only on emphasised ones") {
  LinePlot plot{"t", "x", "y", {}, {}, {}, false};
  plot.series.push_back({"thin", {{0, 1}, {1, 2}}, {}, "#000000", false});
  plot.series.push_back({"thick", {{0, 1}, {1, 3}, {2, 2}}, {"p0", "p1", "p2"}, "#ff0000", true});
  const std::string svg = render_svg(plot);
  auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  CHECK(count("<polyline") == 2);
  CHECK(count("<circle") == 3);
  CHECK(count("<title>p1</title>") == 1);
  CHECK(svg.find(">thick</text>") != std::string::npos);  // legend
  CHECK(svg.find(">thin</text>") == std::string::npos);
}

TEST_CASE("an x axis from zero shows no negative ticks even when every x is zero") {
  LinePlot plot{"FROC", "FP per dataset", "sensitivity", {}, {}, std::pair{0.0, 1.0}, true};
  plot.series.push_back({"curve", {{0, 0.2}, {0, 0.6}}, {"a", "b"}, "#ff0000", true});
  const std::string svg = render_svg(plot);
  CHECK(svg.find(">-") == std::string::npos);
  CHECK(svg.find(">0</text>") != std::string::npos);
  CHECK(svg.find(">1</text>") != std::string::npos);
}
