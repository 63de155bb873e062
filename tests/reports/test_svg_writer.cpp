#include <catch2/catch.hpp>

#include "reports/svg_writer.h"

using namespace stenomap;

TEST_CASE("xml_escape escapes markup characters and keeps the rest") {
  CHECK(xml_escape("a<b & \"c\">d") == "a&lt;b &amp; &quot;c&quot;&gt;d");
  CHECK(xml_escape("E_FP 0.35 mm") == "E_FP 0.35 mm");
}

TEST_CASE("an SVG document holds its shapes in drawing order with two-decimal coordinates") {
  SvgWriter svg(200, 100);
  svg.polyline({{1, 2}, {3.456, 4}}, "mean <E_FP>", R"(fill="none")");
  svg.circle({5, 6}, 2, "T = 0.3", R"(fill="red")");
  svg.text({7, 8}, "a & b", "");
  const std::string s = svg.str();
  CHECK(s.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"100\"", 0) == 0);
  CHECK(s.find(R"(<polyline data-series="mean &lt;E_FP&gt;" points="1.00,2.00 3.46,4.00" fill="none"/>)") != std::string::npos);
  CHECK(s.find("<title>T = 0.3</title>") != std::string::npos);
  CHECK(s.find(">a &amp; b</text>") != std::string::npos);
  CHECK(s.find("<polyline") < s.find("<circle"));
  CHECK(s.substr(s.size() - 7) == "</svg>\n");
}
