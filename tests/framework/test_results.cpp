#include <catch2/catch.hpp>

#include "framework/util/atomic_file.h"
#include "framework/util/provenance.h"
#include "framework/util/results.h"
#include "tests/support.h"

using namespace stenomap;

TEST_CASE("result JSON carries the config, code version, library versions, host and date", "[results]") {
  test::TempDir tmp;
  write_result_json(tmp / "r.json", {{"E_FP", 2}}, {{"T_noise", 0.0035}});
  auto j = read_json(tmp / "r.json");
  CHECK(j["E_FP"] == 2);
  const auto& p = j["provenance"];
  CHECK(p["config"]["T_noise"] == 0.0035);
  CHECK(p["code_version"].get<std::string>() == code_version());
  for (const char* lib : {"itk", "eigen", "opencv", "tbb", "fmt", "nlohmann_json", "yaml_cpp", "cli11"}) {
    INFO(lib);
    CHECK(!p["libraries"][lib].get<std::string>().empty());
  }
  CHECK(p.contains("host"));
  CHECK(p["date"].get<std::string>().size() == 20);
}

TEST_CASE("CSV takes the union of columns in first-seen order and quotes where needed", "[results]") {
  std::string csv = rows_to_csv({{{"a", 1}, {"b", "x,y"}}, {{"a", 2.5}, {"c", true}}});
  CHECK(csv == "a,b,c\n1,\"x,y\",\n2.5,,true\n");
}

TEST_CASE("a result CSV is plain (header first, no comment lines); its provenance is a sidecar", "[results]") {
  test::TempDir tmp;
  write_result_csv(tmp / "results.csv", {{{"dataset", "d1"}, {"E_FP", 3}}}, {{"name", "exp"}});
  CHECK(test::read_file(tmp / "results.csv") == "E_FP,dataset\n3,d1\n");  // JSON keys sorted
  CHECK(provenance_sidecar(tmp / "results.csv") == tmp / "results.provenance.json");
  const auto side = read_json(tmp / "results.provenance.json");
  CHECK(side["provenance"]["config"]["name"] == "exp");
  CHECK(side["provenance"]["code_version"].get<std::string>() == code_version());
}

TEST_CASE("full_extension keeps .nii.gz whole and temporary siblings keep it", "[results]") {
  CHECK(full_extension("/a/b/ct.NII.GZ") == ".nii.gz");
  CHECK(full_extension("map.mha") == ".mha");
  CHECK(full_extension("noext") == "");
  std::string t = temporary_sibling("/a/b/ct.nii.gz");
  CHECK(t.rfind("/a/b/.ct.tmp", 0) == 0);
  CHECK(full_extension(t) == ".nii.gz");
}
