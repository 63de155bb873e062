#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/reports/sweep_fixture.h"

using namespace stenomap::test;

TEST_CASE("stenomap report writes the report of a sweep folder and prints its path") {
  TempDir dir;
  write_sweep_folder(dir.path.string());
  const RunResult r = run_cli("report " + dir.path.string());
  CHECK(r.exit_code == 0);
  CHECK(r.output == dir / "report.html" + "\n");
  CHECK(std::filesystem::is_regular_file(dir / "report.html"));
  CHECK(std::filesystem::is_regular_file(dir / "report.md"));
}

TEST_CASE("stenomap report names a missing folder in one error line") {
  TempDir dir;
  const RunResult r = run_cli("report " + dir / "nowhere");
  CHECK(r.exit_code == 1);
  CHECK(r.output == "stenomap: error: " + dir / "nowhere" + ": no such folder\n");
}

TEST_CASE("stenomap report names a missing results.jsonl and writes nothing") {
  TempDir dir;
  const RunResult r = run_cli("report " + dir.path.string());
  CHECK(r.exit_code == 1);
  CHECK(r.output.rfind("stenomap: error: " + dir / "results.jsonl" + ": no such file", 0) == 0);
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK(std::filesystem::is_empty(dir.path));
}

TEST_CASE("stenomap report names a malformed summary.json and leaves no report behind") {
  TempDir dir;
  write_sweep_folder(dir.path.string());
  write_file(dir / "summary.json", R"({"points": 3})");
  const RunResult r = run_cli("report " + dir.path.string());
  CHECK(r.exit_code == 1);
  CHECK(r.output.rfind("stenomap: error: " + dir / "summary.json" + ": expected an object with provenance.config", 0) == 0);
  CHECK_FALSE(std::filesystem::exists(dir / "report.html"));
  CHECK_FALSE(std::filesystem::exists(dir / "report.md"));
}

TEST_CASE("stenomap report names a corrupt row of results.jsonl") {
  TempDir dir;
  write_sweep_folder(dir.path.string());
  write_file(dir / "results.jsonl", "{\"dataset\": \"a\"}\n{\"dataset\": \"b\", \"point_index\": 0}\n");
  const RunResult r = run_cli("report " + dir.path.string());
  CHECK(r.exit_code == 1);
  CHECK(r.output.find(dir / "results.jsonl" + ": row 1 lacks") != std::string::npos);
}

TEST_CASE("stenomap report --lesions adds, per dataset, its lesion table, CPR thumbnail and diameter profiles") {
  TempDir dir;
  std::filesystem::create_directories(dir / "sweep");
  write_sweep_folder(dir / "sweep");
  REQUIRE(run_cli("--quiet phantom three_stenoses -o " + dir / "data" + " --set length_mm=30 --set background_hu=-100").exit_code == 0);
  REQUIRE(run_cli("--quiet lesions " + dir / "data/three_stenoses.mha" + " -o " + dir / "les/three_stenoses.json").exit_code == 0);
  const auto doc = nlohmann::json::parse(read_file(dir / "les/three_stenoses.json"));
  REQUIRE(doc["lesions"].size() == 3);
  const RunResult r = run_cli("report " + dir / "sweep" + " --lesions " + dir / "les");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::string md = read_file(dir / "sweep/report.md");
  CHECK(md.find("## Lesions") != std::string::npos);
  CHECK(md.find("### three_stenoses") != std::string::npos);
  for (const auto& l : doc["lesions"]) {
    CAPTURE(l["id"]);
    CHECK(md.find(fmt::format("| L{} | {} | {:.0f} |", l["id"].get<int>(), l["branch"].get<int>(), l["degree_percent"].get<double>())) !=
          std::string::npos);
    const std::string svg = read_file(dir / fmt::format("sweep/plots/lesions_three_stenoses_branch_{}.svg", l["branch"].get<int>()));
    CHECK(svg.find(R"(data-series="lumen diameter")") != std::string::npos);
  }
  const std::string png = read_file(dir / "sweep/lesions/three_stenoses.cpr.png");
  CHECK(png.rfind("\x89PNG", 0) == 0);
  CHECK(md.find("![three_stenoses: straightened CPR](lesions/three_stenoses.cpr.png)") != std::string::npos);
  CHECK(read_file(dir / "sweep/report.html").find("<h2>Lesions</h2>") != std::string::npos);
  // A folder without lesion files is one error line, and the report is not rewritten.
  std::filesystem::remove(dir / "sweep/report.md");
  std::filesystem::create_directory(dir / "empty");
  const RunResult bad = run_cli("report " + dir / "sweep" + " --lesions " + dir / "empty");
  CHECK(bad.exit_code == 1);
  CHECK(bad.output == "stenomap: error: " + dir / "empty" + ": holds no <dataset>.json of `stenomap lesions`\n");
  CHECK_FALSE(std::filesystem::exists(dir / "sweep/report.md"));
}
