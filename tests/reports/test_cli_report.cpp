#include <catch2/catch.hpp>

#include <filesystem>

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
