#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>

#include "reports/report.h"
#include "reports/svg_writer.h"
#include "tests/reports/sweep_fixture.h"

using namespace stenomap;
using namespace stenomap::test;

namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The vertices of the polyline whose data-series is `series`.
std::vector<Point2> polyline(const std::string& svg, const std::string& series) {
  const std::string key = "data-series=\"" + series + "\" points=\"";
  const size_t at = svg.find(key);
  REQUIRE(at != std::string::npos);
  const size_t begin = at + key.size();
  std::istringstream in(svg.substr(begin, svg.find('"', begin) - begin));
  std::vector<Point2> out;
  for (std::string pair; in >> pair;) out.push_back({std::stod(pair), std::stod(pair.substr(pair.find(',') + 1))});
  return out;
}

// A decoder written independently of the report's encoder.
std::string base64_decode(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  int bits = 0, value = 0;
  for (char c : text) {
    if (c == '=') break;
    value = value << 6 | static_cast<int>(alphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((value >> bits) & 0xff);
    }
  }
  return out;
}

struct Report {
  TempDir dir;
  std::string html, md;
  explicit Report(bool with_threshold = false) {
    write_sweep_folder(dir.path.string(), with_threshold);
    write_report(dir.path.string());
    html = read_file(dir / "report.html");
    md = read_file(dir / "report.md");
  }
};

}  // namespace

TEST_CASE("the report's experiment table holds the means over datasets") {
  Report r;
  CHECK(r.html.find("<h1>table_test</h1>") != std::string::npos);
  CHECK(r.html.find("<p>Test table: E_FP / E_FN against T_noise</p>") != std::string::npos);
  CHECK(r.html.find("<tr><th>T_noise</th><th>0.0025</th><th>0.0035</th><th>0.008</th></tr>") != std::string::npos);
  CHECK(r.html.find("<tr><td>E_FP</td><td>3.00</td><td>1.50</td><td>0.50</td></tr>") != std::string::npos);
  CHECK(r.html.find("<tr><td>E_FN</td><td>0.50</td><td>1.00</td><td>2.50</td></tr>") != std::string::npos);
  CHECK(r.md.find("| E_FP | 3.00 | 1.50 | 0.50 |") != std::string::npos);
  CHECK(r.md.find("| E_FN | 0.50 | 1.00 | 2.50 |") != std::string::npos);
}

TEST_CASE("the report plots each metric against the swept parameter, one vertex per value") {
  Report r;
  CHECK(count(r.html, "<svg") == 1);  // one swept parameter, no threshold axis
  const auto fp = polyline(r.html, "mean E_FP"), fn = polyline(r.html, "mean E_FN");
  REQUIRE(fp.size() == 3);
  REQUIRE(fn.size() == 3);
  CHECK(polyline(r.html, "a E_FP").size() == 3);
  CHECK(polyline(r.html, "b E_FN").size() == 3);
  // x is linear in T_noise and y linear in the mean (SVG y grows downwards).
  CHECK((fp[1].x - fp[0].x) / (fp[2].x - fp[1].x) == Approx((0.0035 - 0.0025) / (0.008 - 0.0035)).epsilon(0.01));
  CHECK((fp[0].y - fp[1].y) / (fp[1].y - fp[2].y) == Approx((3.0 - 1.5) / (1.5 - 0.5)).epsilon(0.01));
  CHECK((fn[2].y - fn[1].y) / (fn[1].y - fn[0].y) == Approx((2.5 - 1.0) / (1.0 - 0.5)).epsilon(0.01));
  CHECK(fn[2].y < fn[0].y);  // a larger E_FN is drawn higher
  CHECK(fp[0].x == fn[0].x);
  CHECK(r.html.find("<title>T_noise = 0.0035: mean E_FP 1.5</title>") != std::string::npos);
}

TEST_CASE("a threshold sweep adds a plot for it and a FROC plot with a curve per other value") {
  Report r(true);
  CHECK(count(r.html, "<svg") == 3);  // T_noise, scoring.threshold, FROC
  for (const auto* label : {"T_noise=0.0025", "T_noise=0.0035", "T_noise=0.008"}) CHECK(polyline(r.html, label).size() == 2);
  // T_noise 0.0035, threshold 0.5: E_FP (2-1 + 1-1)/2 = 0.5, sensitivity (4-1-1 + 4-1-1)/8 = 0.5
  CHECK(r.html.find("<title>threshold 0.5: 0.5 FP per dataset, sensitivity 0.5</title>") != std::string::npos);
  CHECK(std::filesystem::is_regular_file(r.dir / "plots/froc.svg"));
  CHECK(std::filesystem::is_regular_file(r.dir / "plots/scoring.threshold.svg"));
}

TEST_CASE("the embedded PNG data URI decodes to the figure's bytes") {
  Report r;
  const std::string key = "src=\"data:image/png;base64,";
  const size_t at = r.html.find(key);
  REQUIRE(at != std::string::npos);
  const size_t begin = at + key.size();
  const std::string png = read_file(r.dir / "figures/tiny.png");
  REQUIRE(png.size() > 8);
  CHECK(base64_decode(r.html.substr(begin, r.html.find('"', begin) - begin)) == png);
}

TEST_CASE("every Markdown link points to a file in the sweep folder and the plot files equal the inline SVG") {
  Report r;
  const std::regex link(R"(\]\(([^)]+)\))");
  std::vector<std::string> targets;
  for (auto it = std::sregex_iterator(r.md.begin(), r.md.end(), link); it != std::sregex_iterator(); ++it)
    targets.push_back((*it)[1]);
  CHECK(std::find(targets.begin(), targets.end(), "plots/T_noise.svg") != targets.end());
  CHECK(std::find(targets.begin(), targets.end(), "figures/tiny.png") != targets.end());
  for (const auto& t : targets) CHECK(std::filesystem::is_regular_file(r.dir / t));
  CHECK(r.html.find(read_file(r.dir / "plots/T_noise.svg")) != std::string::npos);
}

TEST_CASE("the report lists the first point per dataset and the sweep's provenance") {
  Report r;
  // Markdown row "| a | ... |" under the header "| dataset | ... |": E_FP of a and b at T_noise 0.0025.
  const size_t header_at = r.md.find("| dataset |");
  REQUIRE(header_at != std::string::npos);
  auto cells = [&](size_t from) {
    std::vector<std::string> out;
    std::istringstream line(r.md.substr(from, r.md.find('\n', from) - from));
    for (std::string c; std::getline(line, c, '|');)
      if (c.size() > 1) out.push_back(c.substr(1, c.size() - 2));
    return out;
  };
  const auto header = cells(header_at);
  const size_t fp = std::find(header.begin(), header.end(), "E_FP") - header.begin();
  const size_t ppv = std::find(header.begin(), header.end(), "ppv") - header.begin();
  REQUIRE(fp < header.size());
  REQUIRE(ppv < header.size());
  const auto a = cells(r.md.find("| a |")), b = cells(r.md.find("| b |"));
  CHECK(a[fp] == "4");
  CHECK(b[fp] == "2");
  CHECK(a[ppv] == "n/a");
  CHECK(r.md.find("Per dataset at the first point (p0000, T_noise = 0.0025)") != std::string::npos);
  for (const auto* fact : {"v0.1-test", "testhost", "2026-01-02T03:04:05Z", "stenomap sweep exp.yaml -o out", "12.5 s",
                           "eigen 3.4.0, itk 5.2.1"}) {
    CHECK(r.html.find(fact) != std::string::npos);
    CHECK(r.md.find(fact) != std::string::npos);
  }
  CHECK(r.html.find("&quot;measure&quot;: &quot;stenosis_map&quot;") != std::string::npos);  // the config
}

TEST_CASE("the report is byte-identical across runs") {
  Report r(true);
  const std::string svg = read_file(r.dir / "plots/froc.svg");
  write_report(r.dir.path.string());
  CHECK(read_file(r.dir / "report.html") == r.html);
  CHECK(read_file(r.dir / "report.md") == r.md);
  CHECK(read_file(r.dir / "plots/froc.svg") == svg);
}

TEST_CASE("the HTML report is self-contained") {
  Report r;
  CHECK(r.html.find("<script") == std::string::npos);
  CHECK(r.html.find("<link") == std::string::npos);
  CHECK(r.html.find("src=\"http") == std::string::npos);
  CHECK(r.html.find("@import") == std::string::npos);
  CHECK(count(r.html, "src=\"") == count(r.html, "src=\"data:image/png;base64,"));
}

TEST_CASE("a sweep without axes reports the per-dataset table and no plot") {
  TempDir dir;
  write_sweep_folder(dir.path.string());
  nlohmann::json summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  summary["provenance"]["config"]["sweep"]["axes"] = nlohmann::json::array();
  summary["provenance"]["config"]["outputs"]["table"]["column"] = "dataset";
  write_file(dir / "summary.json", summary.dump());
  write_report(dir.path.string());
  const std::string html = read_file(dir / "report.html"), md = read_file(dir / "report.md");
  CHECK(count(html, "<svg") == 0);
  // means over each dataset's three points: a (4+2+1)/3, (0+1+2)/3; b (2+1+0)/3, (1+1+3)/3
  CHECK(md.find("| dataset | E_FP | E_FN |\n|---|---:|---:|\n| a | 2.33 | 1.00 |\n| b | 1.00 | 1.67 |") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "plots"));
}

TEST_CASE("a parameter with text values is plotted as evenly spaced, labelled categories") {
  TempDir dir;
  write_sweep_folder(dir.path.string());
  const std::vector<std::string> names{"low", "mid", "high"};
  std::istringstream rows(read_file(dir / "results.jsonl"));
  std::string jsonl;
  for (std::string line; std::getline(rows, line);) {
    nlohmann::json r = nlohmann::json::parse(line);
    r["T_noise"] = names[std::find(kNoise.begin(), kNoise.end(), r["T_noise"].get<double>()) - kNoise.begin()];
    jsonl += r.dump() + "\n";
  }
  write_file(dir / "results.jsonl", jsonl);
  nlohmann::json summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  summary["provenance"]["config"]["sweep"]["axes"][0]["values"] = names;
  write_file(dir / "summary.json", summary.dump());
  write_report(dir.path.string());
  const std::string html = read_file(dir / "report.html");
  const auto fp = polyline(html, "mean E_FP");
  REQUIRE(fp.size() == 3);
  CHECK(fp[1].x - fp[0].x == Approx(fp[2].x - fp[1].x));
  for (const auto& n : names) CHECK(html.find(">" + n + "</text>") != std::string::npos);
  CHECK(html.find("<title>T_noise = mid: mean E_FP 1.5</title>") != std::string::npos);
  CHECK(html.find("<tr><td>E_FP</td><td>3.00</td><td>1.50</td><td>0.50</td></tr>") != std::string::npos);
}
