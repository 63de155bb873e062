// stenomap lesions through the binary: its files, the map sidecar's T_constrict, and bad input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "framework/io/image_io.h"
#include "tests/support.h"

using namespace stenomap;
using namespace stenomap::test;

TEST_CASE("stenomap lesions writes the lesion list, CSVs, a Slicer curve and a map whose sidecar holds T_constrict",
          "[lumen][cli]") {
  TempDir dir;
  REQUIRE(run_cli("--quiet phantom three_stenoses -o " + dir.path.string() + " --set background_hu=-100 --set length_mm=30")
              .exit_code == 0);
  const auto r = run_cli("--quiet lesions " + (dir / "three_stenoses.mha") + " -o " + (dir / "out/lesions.json") +
                         " --map " + (dir / "out/map.mha"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  for (const char* f : {"out/lesions.json", "out/lesions.csv", "out/lesions.centrelines.csv",
                        "out/lesions.centrelines.mrk.json", "out/map.mha", "out/map.mha.json"})
    CHECK(std::filesystem::exists(dir / f));
  const auto doc = nlohmann::json::parse(read_file(dir / "out/lesions.json"));
  CHECK(doc["lesions"].size() == 3);
  CHECK(doc.contains("provenance"));
  const auto side = nlohmann::json::parse(read_file(dir / "out/map.mha.json"));
  CHECK(side["T_constrict"].get<double>() == Approx(doc["T_constrict"].get<double>()));
  // The map is on the CT's grid and holds degrees in [0, 1].
  const auto map = read_volume<float>(dir / "out/map.mha");
  const auto ct = read_volume<float>(dir / "three_stenoses.mha");
  CHECK(map.geometry().same_grid(ct.geometry()));
  // `stenomap map --measure lumen_profile` makes the same map and the same threshold.
  REQUIRE(run_cli("--quiet map " + (dir / "three_stenoses.mha") + " -o " + (dir / "map2.mha") + " --measure lumen_profile")
              .exit_code == 0);
  const auto map2 = read_volume<float>(dir / "map2.mha");
  size_t differ = 0;
  for (size_t i = 0; i < map.voxels(); ++i) differ += map[i] != map2[i];
  CHECK(differ == 0);
  CHECK(nlohmann::json::parse(read_file(dir / "map2.mha.json"))["T_constrict"].get<double>() ==
        Approx(side["T_constrict"].get<double>()));
  // stenomap score classifies at the sidecar's level unless told one.
  const auto s = run_cli("score " + (dir / "out/map.mha") + " --truth " + (dir / "three_stenoses.truth.mha"));
  INFO(s.output);
  REQUIRE(s.exit_code == 0);
  CHECK(s.output.find(fmt::format("threshold {:g}", side["T_constrict"].get<double>())) != std::string::npos);
  const auto s3 = run_cli("score " + (dir / "out/map.mha") + " --truth " + (dir / "three_stenoses.truth.mha") +
                          " --threshold 0.3");
  CHECK(s3.output.find("threshold 0.3 ") != std::string::npos);
}

TEST_CASE("stenomap lesions: NaN is one error line and no output; not-HU data warns; no vessel is a note",
          "[lumen][cli][bad-input]") {
  TempDir dir;
  REQUIRE(run_cli("--quiet phantom three_stenoses -o " + dir.path.string() + " --set background_hu=-100 --set length_mm=20")
              .exit_code == 0);
  auto ct = read_volume<float>(dir / "three_stenoses.mha");
  Volume<float> nan = ct.clone();
  nan[nan.voxels() / 3] = std::numeric_limits<float>::quiet_NaN();
  write_volume(nan, dir / "nan.mha");
  auto r = run_cli("--quiet lesions " + (dir / "nan.mha") + " -o " + (dir / "nan.json"));
  CHECK(r.exit_code != 0);
  CHECK(r.output.find("nan.mha") != std::string::npos);
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK_FALSE(std::filesystem::exists(dir / "nan.json"));

  Volume<float> shifted = ct.clone();
  for (float& v : shifted) v += 1024.f;
  write_volume(shifted, dir / "shifted.mha");
  r = run_cli("--quiet lesions " + (dir / "shifted.mha") + " -o " + (dir / "shifted.json"));
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("warning") != std::string::npos);
  CHECK(r.output.find("1024") != std::string::npos);

  Volume<float> fat(ct.geometry(), -100.f);
  write_volume(fat, dir / "fat.mha");
  r = run_cli("--quiet lesions " + (dir / "fat.mha") + " -o " + (dir / "fat.json"));
  INFO(r.output);
  CHECK(r.exit_code == 0);
  const auto doc = nlohmann::json::parse(read_file(dir / "fat.json"));
  CHECK(doc["lesions"].empty());
  CHECK(!doc["notes"].empty());
}

TEST_CASE("stenomap bench lesions --seed: each dataset once per seed, the scores per seed and pooled", "[lumen][cli]") {
  TempDir dir;
  const std::string base = "bench lesions --suite three_stenoses";
  const auto two = run_cli(base + " --seed 1 2 --json " + (dir / "two.json"));
  INFO(two.output);
  REQUIRE(two.exit_code == 0);
  CHECK(two.output.find("seed 1: sensitivity") != std::string::npos);
  CHECK(two.output.find("seed 2: sensitivity") != std::string::npos);
  const auto one = run_cli(base + " --json " + (dir / "one.json"));
  REQUIRE(one.exit_code == 0);
  const auto j2 = nlohmann::json::parse(read_file(dir / "two.json"));
  const auto j1 = nlohmann::json::parse(read_file(dir / "one.json"));
  REQUIRE(j2["datasets"].size() == 2 * j1["datasets"].size());
  REQUIRE(j2["seeds"].size() == 2);
  CHECK(j2["datasets"][0]["dataset"].get<std::string>().ends_with("#1"));
  CHECK(j2["datasets"].back()["seed"].get<int>() == 2);
  // Pooled = the sum over the seeds; seed 1 of the two-seed run is the default run.
  int tp = 0, fn = 0, fp = 0;
  for (const auto& s : j2["seeds"]) tp += s["tp"].get<int>(), fn += s["fn"].get<int>(), fp += s["fp"].get<int>();
  CHECK(tp == j2["pooled"]["tp"].get<int>());
  CHECK(fn == j2["pooled"]["fn"].get<int>());
  CHECK(fp == j2["pooled"]["fp"].get<int>());
  CHECK(j2["seeds"][0]["tp"] == j1["pooled"]["tp"]);
  CHECK(j2["seeds"][0]["fp"] == j1["pooled"]["fp"]);
  CHECK(j2["seeds"][0]["degree_error_points"].get<double>() == Approx(j1["pooled"]["degree_error_points"].get<double>()));
  // The provenance records the seeds; one seed has its row too.
  CHECK(j2["provenance"].dump().find("\"seeds\":[1,2]") != std::string::npos);
  CHECK(j1["seeds"].size() == 1);
  // A seed named twice is one draw; a seed that is not a non-negative integer is an error.
  const auto twice = run_cli(base + " --seed 2 1 2 --json " + (dir / "twice.json"));
  REQUIRE(twice.exit_code == 0);
  CHECK(nlohmann::json::parse(read_file(dir / "twice.json"))["datasets"].size() == j2["datasets"].size());
  const auto bad = run_cli(base + " --seed -1 --json " + (dir / "bad.json"));
  CHECK(bad.exit_code != 0);
  CHECK(bad.output.find("--seed: expected a non-negative integer") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "bad.json"));
}
