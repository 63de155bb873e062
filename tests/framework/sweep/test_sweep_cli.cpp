// The sweep end to end through the CLI on small built-in phantoms: Hessians computed
// once per dataset for a threshold sweep, resume after a kill, shards merged.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "framework/sweep/sweep_runner.h"
#include "framework/util/results.h"
#include "tests/support.h"

using namespace stenomap;

namespace {

const char* kExperiment = R"(name: sweep_cli_test
datasets:
  - {phantom: three_stenoses}
  - {phantom: blob_and_line}
pipeline: {measure: stenosis_map}
scoring: {scorer: regions}
sweep:
  axes:
    - {param: T_blob, values: [0.3, 0.35, 0.4]}
    - {param: scoring.threshold, values: [0.2, 0.3]}
outputs: {table: {column: T_blob, rows: [E_FP, E_FN]}}
)";

// Rows without anything that may differ between runs of the same config.
std::vector<nlohmann::json> rows_of(const std::string& dir) { return read_result_rows(dir + "/results.jsonl"); }

}  // namespace

TEST_CASE("a threshold sweep computes each dataset's Hessians once and writes every row", "[sweep][cli]") {
  test::TempDir t;
  test::write_file(t / "exp.yaml", kExperiment);
  auto r = test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "out"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  auto summary = read_json(t / "out/summary.json");
  CHECK(summary["points"] == 6);
  CHECK(summary["datasets"] == 2);
  CHECK(summary["rows"] == 12);
  // Two passes (tube and constriction scales) per dataset, whatever the thresholds.
  CHECK(summary["hessian_computations"] == 4);
  auto rows = rows_of(t / "out");
  REQUIRE(rows.size() == 12);
  CHECK(rows[0]["dataset"] == "three_stenoses");
  CHECK(rows[0].contains("E_FP"));
  CHECK(test::read_file(t / "out/table.md").find("| T_blob | 0.3 | 0.35 | 0.4 |") != std::string::npos);
  // A second run into the same folder is refused unless resumed.
  auto again = test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "out"));
  CHECK(again.exit_code == 2);
  CHECK(again.output.find("--resume") != std::string::npos);
}

TEST_CASE("an interrupted sweep resumes without recomputing or losing rows", "[sweep][cli]") {
  test::TempDir t;
  test::write_file(t / "exp.yaml", kExperiment);
  REQUIRE(test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "full")).exit_code == 0);
  const auto full = rows_of(t / "full");

  // Kill the process as soon as it has written its first row.
  const std::string cmd = "bash -c '" + std::string(STENOMAP_BIN) + " --quiet sweep " + (t / "exp.yaml") + " -o " +
                          (t / "cut") + " >/dev/null 2>&1 & pid=$!; while [ ! -s " + (t / "cut/results.jsonl") +
                          " ]; do sleep 0.02; done; kill -9 $pid; wait $pid 2>/dev/null; true'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const size_t before = rows_of(t / "cut").size();
  INFO("rows before the kill: " << before);
  CHECK(before >= 1);
  // A torn last line (as a kill mid-write leaves) is dropped and its pair runs again.
  { std::ofstream(t / "cut/results.jsonl", std::ios::app) << "{\"dataset\":\"three_st"; }

  auto r = test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "cut") + " --resume");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  auto summary = read_json(t / "cut/summary.json");
  CHECK(summary["rows_run"] == 12 - before);
  CHECK(rows_of(t / "cut") == full);
}

TEST_CASE("a full disk stops a sweep with one error line; the rows written are kept and --resume completes them",
          "[sweep][cli]") {
  test::TempDir t;
  std::string experiment = kExperiment;
  experiment.replace(experiment.find("[0.3, 0.35, 0.4]"), 16, "[0.3, 0.32, 0.34, 0.36, 0.38, 0.4, 0.42, 0.44]");
  test::write_file(t / "exp.yaml", experiment);
  REQUIRE(test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "full")).exit_code == 0);
  const auto full = rows_of(t / "full");
  REQUIRE(full.size() == 32);
  // A 4 KB file size limit (SIGXFSZ ignored, so write() fails as on a full disk): the
  // started-record fits, the 32 rows (~6.5 KB) do not.
  auto r = test::run_command("ulimit -f 4; trap '' XFSZ; " + std::string(STENOMAP_BIN) + " --quiet sweep " + (t / "exp.yaml") +
                             " -o " + (t / "cut"));
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("results.jsonl: cannot write the row of") != std::string::npos);
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  const auto kept = rows_of(t / "cut");  // a torn last row is dropped on reading
  CHECK(kept.size() >= 10);
  CHECK(kept.size() < 32);
  CHECK_FALSE(std::filesystem::exists(t / "cut/summary.json"));
  auto again = test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "cut") + " --resume");
  INFO(again.output);
  REQUIRE(again.exit_code == 0);
  auto sorted = [](std::vector<nlohmann::json> v) {
    std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.dump() < b.dump(); });
    return v;
  };
  CHECK(sorted(rows_of(t / "cut")) == sorted(full));
  // The eigen-field cache only saves time: a cache file that does not fit is said once a
  // file and left out, and the sweep completes (64 KB limit; the fields are megabytes).
  auto cached = test::run_command("ulimit -f 64; trap '' XFSZ; " + std::string(STENOMAP_BIN) + " --quiet sweep " +
                                  (t / "exp.yaml") + " -o " + (t / "cached") + " --cache-dir " + (t / "cache"));
  INFO(cached.output);
  CHECK(cached.exit_code == 0);
  CHECK(cached.output.find("continuing without caching it") != std::string::npos);
  CHECK(sorted(rows_of(t / "cached")) == sorted(full));
  for (const auto& e : std::filesystem::directory_iterator(t / "cache")) CHECK(e.path().extension() != ".eig");
}

TEST_CASE("merged shards give the rows and table of a single run", "[sweep][cli]") {
  test::TempDir t;
  test::write_file(t / "exp.yaml", kExperiment);
  REQUIRE(test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "full")).exit_code == 0);
  for (int i = 1; i <= 3; ++i)
    REQUIRE(test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / ("s" + std::to_string(i))) + " --shard " +
                          std::to_string(i) + "/3")
                .exit_code == 0);
  CHECK(rows_of(t / "s1").size() == 4);
  auto r = test::run_cli("merge " + (t / "s1") + " " + (t / "s2") + " " + (t / "s3") + " -o " + (t / "merged"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(rows_of(t / "merged") == rows_of(t / "full"));
  CHECK(test::read_file(t / "merged/table.md") == test::read_file(t / "full/table.md"));
}

TEST_CASE("a failed shard rerun with --resume leaves no duplicates; merge refuses missing, unfinished and "
          "mismatched shards", "[sweep][cli]") {
  test::TempDir t;
  test::write_file(t / "exp.yaml", kExperiment);
  auto sweep = [&](const std::string& args) { return test::run_cli("--quiet sweep " + (t / "exp.yaml") + " " + args); };
  REQUIRE(sweep("-o " + (t / "full")).exit_code == 0);
  REQUIRE(sweep("-o " + (t / "s1") + " --shard 1/3").exit_code == 0);
  REQUIRE(sweep("-o " + (t / "s3") + " --shard 3/3").exit_code == 0);
  // Shard 2 "fails" after its first row: a torn tail and no summary.json, as a killed task leaves.
  REQUIRE(sweep("-o " + (t / "s2") + " --shard 2/3").exit_code == 0);
  {
    auto rows = rows_of(t / "s2");
    REQUIRE(rows.size() == 4);
    std::ofstream(t / "s2/results.jsonl") << rows[0].dump() << "\n{\"dataset\":\"three_st";
    std::filesystem::remove(t / "s2/summary.json");
  }
  auto unfinished = test::run_cli("merge " + (t / "s1") + " " + (t / "s2") + " " + (t / "s3") + " -o " + (t / "m"));
  CHECK(unfinished.exit_code == 1);
  CHECK(unfinished.output.find("s2: holds no summary.json: its sweep did not finish") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(t / "m/results.jsonl"));
  // Resumed with another shard or config: refused; with its own: completed without duplicates.
  auto wrong_shard = sweep("-o " + (t / "s2") + " --shard 1/3 --resume");
  CHECK(wrong_shard.exit_code == 2);
  CHECK(wrong_shard.output.find("was begun as shard 2/3, not 1/3") != std::string::npos);
  test::write_file(t / "other.yaml", std::string(kExperiment).replace(std::string(kExperiment).find("0.3, 0.35, 0.4"), 14, "0.3, 0.35, 0.5"));
  auto wrong_config = test::run_cli("--quiet sweep " + (t / "other.yaml") + " -o " + (t / "s2") + " --shard 2/3 --resume");
  CHECK(wrong_config.exit_code == 2);
  CHECK(wrong_config.output.find("was begun by another experiment config") != std::string::npos);
  REQUIRE(sweep("-o " + (t / "s2") + " --shard 2/3 --resume").exit_code == 0);
  CHECK(rows_of(t / "s2").size() == 4);
  // Missing: a shard left out is named, and nothing is written.
  auto missing = test::run_cli("merge " + (t / "s1") + " " + (t / "s3") + " -o " + (t / "m"));
  INFO(missing.output);
  CHECK(missing.exit_code == 1);
  CHECK(missing.output.find("the shards hold 8 of the 12 (dataset, point) pairs") != std::string::npos);
  CHECK(missing.output.find("(shard 2/3)") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(t / "m/results.jsonl"));
  auto partial = test::run_cli("merge " + (t / "s1") + " " + (t / "s3") + " -o " + (t / "m") + " --allow-incomplete");
  CHECK(partial.exit_code == 0);
  CHECK(rows_of(t / "m").size() == 8);
  // Mismatched: a shard of another config, or a row that differs for the same pair.
  REQUIRE(test::run_cli("--quiet sweep " + (t / "other.yaml") + " -o " + (t / "o2") + " --shard 2/3").exit_code == 0);
  auto other = test::run_cli("merge " + (t / "s1") + " " + (t / "o2") + " " + (t / "s3") + " -o " + (t / "m2"));
  CHECK(other.exit_code == 1);
  CHECK(other.output.find("was made by another experiment config") != std::string::npos);
  {
    auto rows = rows_of(t / "full");
    rows[0]["E_FP"] = rows[0]["E_FP"].get<double>() + 1;
    std::ofstream out(t / "full/results.jsonl");
    for (const auto& r : rows) out << r.dump() << "\n";
  }
  auto conflict = test::run_cli("merge " + (t / "s1") + " " + (t / "s2") + " " + (t / "s3") + " " + (t / "full") + " -o " + (t / "m3"));
  CHECK(conflict.exit_code == 1);
  CHECK(conflict.output.find("differs from the one in") != std::string::npos);
  // All three, complete: the single run's rows.
  auto ok = test::run_cli("merge " + (t / "s1") + " " + (t / "s2") + " " + (t / "s3") + " -o " + (t / "m4"));
  INFO(ok.output);
  REQUIRE(ok.exit_code == 0);
  CHECK(rows_of(t / "m4").size() == 12);
}

TEST_CASE("datasets run two at a time give the outputs of one at a time", "[sweep][cli]") {
  test::TempDir t;
  test::write_file(t / "exp.yaml", kExperiment);
  REQUIRE(test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "one")).exit_code == 0);
  auto r = test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "two") + " --jobs 2");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(rows_of(t / "two") == rows_of(t / "one"));
  CHECK(test::read_file(t / "two/table.md") == test::read_file(t / "one/table.md"));
  CHECK(read_json(t / "two/summary.json")["hessian_computations"] == 4);
}

TEST_CASE("eigen fields cached on disk are reused by a later sweep", "[sweep][cli]") {
  test::TempDir t;
  test::write_file(t / "exp.yaml", kExperiment);
  const std::string cache = " --cache-dir " + (t / "cache");
  REQUIRE(test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "a") + cache).exit_code == 0);
  REQUIRE(test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "b") + cache).exit_code == 0);
  CHECK(read_json(t / "a/summary.json")["hessian_computations"] == 4);
  CHECK(read_json(t / "b/summary.json")["hessian_computations"] == 0);
  CHECK(rows_of(t / "a") == rows_of(t / "b"));
}

TEST_CASE("a sweep reads image datasets one at a time, and a shard only those it scores", "[sweep][cli]") {
  test::TempDir t;
  REQUIRE(test::run_cli("phantom three_stenoses -o " + (t / "gen")).exit_code == 0);
  std::filesystem::create_directories(t / "data");
  std::filesystem::create_directories(t / "truth");
  for (const char* name : {"img_a", "img_b"}) {
    std::filesystem::copy_file(t / "gen/three_stenoses.mha", t / (std::string("data/") + name + ".mha"));
    std::filesystem::copy_file(t / "gen/three_stenoses.truth.mha", t / (std::string("truth/") + name + ".mha"));
  }
  // img_b is broken: its voxels are cut off after the header.
  std::string b = test::read_file(t / "data/img_b.mha");
  test::write_file(t / "data/img_b.mha", b.substr(0, b.find("ElementDataFile")) + "ElementDataFile = LOCAL\n");
  test::write_file(t / "exp.yaml", "name: lazy\ndatasets:\n  - {image: \"" + (t / "data/img_*.mha") +
                                       "\", truth: \"{dir}/../truth/{stem}.mha\"}\npipeline: {measure: stenosis_map}\n"
                                       "scoring: {scorer: regions}\nsweep:\n  axes:\n    - {param: T_blob, values: [0.3, 0.35]}\n");
  // The first shard's pairs are img_a's: the broken file is never opened.
  auto first = test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "s1") + " --shard 1/2");
  INFO(first.output);
  CHECK(first.exit_code == 0);
  CHECK(rows_of(t / "s1").size() == 2);
  // The second shard reads img_b and stops with one line naming it.
  auto second = test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "s2") + " --shard 2/2");
  CHECK(second.exit_code != 0);
  CHECK_THAT(second.output, Catch::Contains("img_b.mha"));
  // Run two at a time, the broken file's error still stops the sweep with its name.
  auto both = test::run_cli("--quiet sweep " + (t / "exp.yaml") + " -o " + (t / "j2") + " --jobs 2");
  CHECK(both.exit_code != 0);
  CHECK_THAT(both.output, Catch::Contains("img_b.mha"));
  // The plan names both without reading either.
  auto plan = test::run_cli("sweep " + (t / "exp.yaml") + " -o " + (t / "p") + " --dry-run");
  CHECK(plan.exit_code == 0);
  CHECK_THAT(plan.output, Catch::Contains("img_a") && Catch::Contains("img_b"));
}

TEST_CASE("a second sweep into a folder that a live sweep holds is refused; a stale lock is taken over", "[sweep][cli]") {
  test::TempDir dir;
  test::write_file(dir / "exp.yaml", kExperiment);
  std::filesystem::create_directories(dir / "out");
  // A live holder: this test's own process.
  test::write_file(dir / "out/.stenomap.lock", std::to_string(::getpid()) + "\n");
  auto r = test::run_cli("--quiet sweep " + (dir / "exp.yaml") + " -o " + (dir / "out"));
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find(fmt::format("another stenomap (pid {}) is writing this folder", ::getpid())) != std::string::npos);
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK_FALSE(std::filesystem::exists(dir / "out/results.jsonl"));
  // A stale holder: a process that has ended.
  const auto child = test::run_command("sh -c 'echo $$'");
  test::write_file(dir / "out/.stenomap.lock", child.output);
  r = test::run_cli("--quiet sweep " + (dir / "exp.yaml") + " -o " + (dir / "out"));
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(rows_of(dir / "out").size() == 12);
  CHECK_FALSE(std::filesystem::exists(dir / "out/.stenomap.lock"));  // released at the end
}
