// Bad input, table-driven: each case must give exactly one line
//   stenomap: error: <what>: <why>
// naming the file or key, the documented exit code, and no output file.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "eval/segment_grades.h"
#include "framework/io/image_io.h"
#include "framework/render/paraview_preset.h"
#include "framework/util/error.h"
#include "tests/support.h"

using namespace stenomap;

namespace {

struct BadInput {
  const char* name;
  std::string args;       // after `stenomap`
  int exit_code;
  std::string mentions;   // the error line must contain this
};

std::string mha_header(const std::string& dims, int ndims, const char* type = "MET_FLOAT") {
  return "ObjectType = Image\nNDims = " + std::to_string(ndims) + "\nBinaryData = True\nBinaryDataByteOrderMSB = False\n" +
         "DimSize = " + dims + "\nElementType = " + type + "\nElementDataFile = LOCAL\n";
}

}  // namespace

TEST_CASE("every bad input gives one clear error line, a non-zero exit and no output file", "[cli][errors]") {
  test::TempDir t;
  const std::string d = t.path.string();
  test::write_file(t / "empty.mha", "");
  test::write_file(t / "truncated.mha", mha_header("10 10 10", 3) + std::string(100, '\0'));
  test::write_file(t / "image.xyz", "not an image");
  test::write_file(t / "flat.mha", mha_header("8 8", 2) + std::string(8 * 8 * 4, '\0'));
  {
    Geometry g;
    g.size = {3, 3, 3};
    Volume<float> v(g, 1.f);
    v[4] = std::nanf("");
    write_volume(v, t / "nan.mha");
  }
  // scripts/fuzz-readers.py's findings: MetaIO printed its own lines, then failed without saying what.
  test::write_file(t / "no_data_line.mha", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_FLOAT\n");
  test::write_file(t / "inf_matrix.mha", "ObjectType = Image\nNDims = 3\nTransformMatrix = 1 0 0 0 1 0 0 0 inf\nDimSize = 2 2 2\n"
                                         "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n" + std::string(32, '\0'));
  test::write_file(t / "ndims.mha", "ObjectType = Image\nNDims = -1\nDimSize = 8 10 12\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n");
  test::write_file(t / "ndims_huge.mha", "ObjectType = Image\nNDims = 99999\nDimSize = 8 10 12\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n");
  // A header that claims 1600^3 floats over 16 bytes of "compressed" data.
  test::write_file(t / "huge.mha", "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
                                   "CompressedData = True\nCompressedDataSize = 16\nDimSize = 1600 1600 1600\n"
                                   "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n0123456789abcdef");
  {
    // A compressed volume whose header promises twice the voxels its stream holds.
    Geometry g;
    g.size = {4, 4, 4};
    write_volume(Volume<float>(g, 1.f), t / "short_stream.mha");
    std::string text = test::read_file(t / "short_stream.mha");
    text.replace(text.find("DimSize = 4 4 4"), 15, "DimSize = 4 4 8");
    test::write_file(t / "short_stream.mha", text);
  }
  std::filesystem::create_directory(t / "folder");
  test::write_file(t / "syntax.yaml", "datasets: [a\n");
  test::write_file(t / "unknown_key.yaml", "datasets: [a]\npipline: {}\n");
  test::write_file(t / "wrong_type.yaml", "seed: many\n");
  test::write_file(t / "empty.yaml", "");
  test::write_file(t / "out_of_range.yaml", "datasets: [three_stenoses]\npipeline: {measure: stenosis_map, params: {T_noise: 20}}\n");
  test::write_file(t / "unknown_plugin.yaml", "datasets: [three_stenoses]\npipeline: {measure: stenosis_mapp}\n");

  const std::vector<BadInput> cases{
      {"missing file", "info " + d + "/nope.mha", 1, d + "/nope.mha: no such file"},
      {"directory given as a file", "info " + d + "/folder", 1, "is a directory without a DICOM series"},
      // fuzz_figure's finding: a folder opened as a preset failed on its first read,
      // outside the JSON parser, as "internal: basic_filebuf::underflow error".
      {"MetaImage header without its ElementDataFile line", "info " + d + "/no_data_line.mha", 1, "header has no ElementDataFile line"},
      {"MetaImage header with a non-finite direction", "info " + d + "/inf_matrix.mha", 1,
       "header TransformMatrix = '1 0 0 0 1 0 0 0 inf': expected 9 finite numbers"},
      {"directory given as a TF preset", "render " + d + "/short_stream.mha --tf " + d + "/folder -o " + d + "/out.png", 1,
       "folder: is a directory, expected a ParaView JSON colormap preset"},
      {"directory given as a phantom spec", "phantom " + d + "/folder -o " + d + "/out", 2, "is a directory, expected a phantom spec"},
      {"empty file", "info " + d + "/empty.mha", 1, "empty.mha: empty file"},
      {"truncated .mha", "convert " + d + "/truncated.mha " + d + "/out.mha", 1, "truncated.mha: truncated: the header promises 4000 bytes"},
      {"unknown extension", "info " + d + "/image.xyz", 1, "unknown image extension '.xyz'"},
      {"2-D image where 3-D is needed", "info " + d + "/flat.mha", 1, "expected a 3-D volume"},
      {"NaN voxels into an integer type", "convert " + d + "/nan.mha " + d + "/out.mha --type int16", 1, "1 voxels are NaN"},
      {"unknown output extension", "convert " + d + "/nan.mha " + d + "/out.png", 2, "cannot write '.png' files"},
      {"YAML syntax error", "validate " + d + "/syntax.yaml", 2, "syntax.yaml:2:1: YAML syntax error"},
      {"unknown key", "validate " + d + "/unknown_key.yaml", 2, "unknown_key.yaml:2:1: unknown key 'pipline'"},
      {"wrong type", "validate " + d + "/wrong_type.yaml", 2, "wrong_type.yaml:1:7: 'seed' must be an integer"},
      {"empty config", "validate " + d + "/empty.yaml", 2, "empty experiment file"},
      {"out-of-range value", "validate " + d + "/out_of_range.yaml", 2, "out_of_range.yaml:2:53: T_noise: value 20 is out of range"},
      {"unknown plugin", "validate " + d + "/unknown_plugin.yaml", 2, "unknown measure plugin 'stenosis_mapp' (did you mean 'stenosis_map'?)"},
      {"out-of-range --set", "map " + d + "/nan.mha -o " + d + "/out.mha --measure stenosis_map --set T_blob=-1", 2,
       "--set T_blob: value -1 is out of range"},
      {"out-of-range --set of the default detector", "map " + d + "/nan.mha -o " + d + "/out.mha --set T_constrict=2", 2,
       "--set T_constrict: value 2 is out of range"},
      {"missing config", "validate " + d + "/nope.yaml", 2, "nope.yaml: no such file"},
      {"bad option value", "convert a.mha b.mha --type double", 2, "--type"},
      {"unknown subcommand", "frobnicate", 2, "unknown command 'frobnicate'"},
      {"mistyped subcommand", "mapp " + d + "/nan.mha", 2, "unknown command 'mapp' (did you mean 'map'?)"},
      {"mistyped subcommand asking for help", "mpa --help", 2, "unknown command 'mpa'"},
      {"mistyped subcommand of a command group", "bench lesons", 2, "lesons"},
      {"header NDims = -1 (hung ITK's reader)", "info " + d + "/ndims.mha", 1, "ndims.mha: header NDims = '-1': expected an integer from 2 to 4"},
      {"a header claiming 1600^3 floats: refused by the memory preflight", "--max-memory 8G map " + d + "/huge.mha -o " + d + "/out.mha", 1,
       "huge.mha: `stenomap map` needs about 61.0 GB (1600x1600x1600 voxels x 16 bytes), 8.0 GB is available"},
      {"the same, read by info", "info " + d + "/huge.mha --max-memory 8G", 1, "huge.mha: reading it needs about 45.8 GB"},
      {"the same with the preflight planning for 1 TB: the stream is not zlib", "--max-memory 1T info " + d + "/huge.mha", 1,
       "huge.mha: corrupt compressed voxel data"},
      {"a compressed stream shorter than its header", "convert " + d + "/short_stream.mha " + d + "/out.mha", 1,
       "short_stream.mha: compressed voxel data inflates to 256 bytes, the header promises 512"},
      {"a bad --max-memory", "--max-memory 2x info " + d + "/nan.mha", 2, "--max-memory: '2x' is not a memory size"},
      {"header NDims = 99999 into map", "map " + d + "/ndims_huge.mha -o " + d + "/out.mha", 1, "header NDims = '99999'"},
  };
  for (const auto& c : cases) {
    INFO(c.name << ": stenomap " << c.args);
    auto r = test::run_cli(c.args);
    INFO(r.output);
    CHECK(r.exit_code == c.exit_code);
    CHECK(r.output.rfind("stenomap: error: ", 0) == 0);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    CHECK(r.output.find(c.mentions) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(t / "out.mha"));
  }
}

TEST_CASE("the memory preflight refuses at once, from the header, what the machine cannot hold", "[cli][errors]") {
  test::TempDir t;
  test::write_file(t / "huge.mha", "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
                                   "CompressedData = True\nCompressedDataSize = 16\nDimSize = 1600 1600 1600\n"
                                   "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n0123456789abcdef");
  for (const std::string command : {"map", "lesions"}) {
    const auto t0 = std::chrono::steady_clock::now();
    auto r = test::run_cli("--max-memory 4G " + command + " " + (t / "huge.mha") + " -o " + (t / "out.mha"));
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("needs about 61.0 GB") != std::string::npos);
    CHECK(secs < 1.0);
  }
  // A volume that fits still runs, under a budget it fits.
  {
    Geometry g;
    g.size = {16, 16, 16};
    write_volume(Volume<float>(g, -100.f), t / "small.mha");
  }
  auto fits = test::run_cli("--max-memory 64M map " + (t / "small.mha") + " --measure stenosis_map -o " + (t / "map.mha"));
  INFO(fits.output);
  CHECK(fits.exit_code == 0);
  CHECK(std::filesystem::exists(t / "map.mha"));
  auto tight = test::run_cli("--max-memory 32k map " + (t / "small.mha") + " --measure stenosis_map -o " + (t / "map2.mha"));
  CHECK(tight.exit_code == 1);
  CHECK(tight.output.find("`stenomap map` needs about 64.0 kB (16x16x16 voxels x 16 bytes), 32.0 kB is available") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(t / "map2.mha"));
}

TEST_CASE("the fuzzers' findings stay fixed: each kept input is one clean error line", "[cli][errors][fuzz]") {
  // tests/fuzz/regressions/<harness>/: inputs that once crashed or escaped as internal
  // errors (docs/reliability.md), fed to the command that reads that kind of file.
  const std::filesystem::path root = std::filesystem::path(STENOMAP_SOURCE_DIR) / "tests/fuzz/regressions";
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(root / "experiment")) {
    ++n;
    auto r = test::run_cli("validate " + e.path().string());
    INFO(e.path() << ": " << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.rfind("stenomap: error: " + e.path().string() + ":", 0) == 0);
    CHECK(r.output.find("internal") == std::string::npos);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  }
  CHECK(n >= 2);
  // JSON inputs, through the readers the commands use.
  auto replay = [&](const char* harness, const std::function<void(const std::string&)>& read) {
    size_t count = 0;
    for (const auto& e : std::filesystem::directory_iterator(root / harness)) {
      ++count;
      INFO(e.path());
      try {
        read(e.path().string());
        FAIL("accepted");
      } catch (const Error& err) {
        CHECK(err.subject() == e.path().string());
      }
    }
    CHECK(count >= 2);
  };
  // Figures, through `stenomap figure`: one error line, never an internal one.
  size_t figures = 0;
  test::TempDir out;
  for (const auto& e : std::filesystem::directory_iterator(root / "figure")) {
    ++figures;
    auto r = test::run_cli("figure " + e.path().string() + " --data " + out.path.string() + " -o " + (out / "fig"));
    INFO(e.path() << ": " << r.output);
    CHECK(r.exit_code != 0);
    CHECK(r.output.rfind("stenomap: error: ", 0) == 0);
    CHECK(r.output.find("internal") == std::string::npos);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  }
  CHECK(figures >= 1);
  replay("segment_grades", [](const std::string& p) { eval::read_segment_grades(p); });
  replay("paraview_preset", [](const std::string& p) { render::read_paraview_preset(p); });
}

TEST_CASE("info reports geometry, pixel type, statistics and NaN count", "[cli]") {
  test::TempDir t;
  Geometry g;
  g.size = {3, 3, 3};
  g.spacing = {0.5, 0.5, 1.25};
  Volume<float> v(g, 2.f);
  v[4] = std::nanf("");
  write_volume(v, t / "v.nrrd");
  auto r = test::run_cli("info --json " + (t / "v.nrrd"));
  REQUIRE(r.exit_code == 0);
  auto j = nlohmann::json::parse(r.output);
  CHECK(j["size"] == std::vector<int>{3, 3, 3});
  CHECK(j["spacing"][2] == 1.25);
  CHECK(j["nan_count"] == 1);
  CHECK(j["mean"] == 2.0);
  CHECK(j["pixel_type"] == "float");
}

TEST_CASE("every subcommand's help lists its options and an example", "[cli]") {
  auto top = test::run_cli("--help");
  CHECK(top.exit_code == 0);
  for (const char* cmd : {"info", "convert", "list", "validate", "demo"}) {
    INFO(cmd);
    CHECK(top.output.find(cmd) != std::string::npos);
    auto r = test::run_cli(std::string(cmd) + " --help");
    CHECK(r.exit_code == 0);
    CHECK(r.output.find("Example:") != std::string::npos);
  }
}

TEST_CASE("a write cut short (disk full, a file size limit) is an error and leaves no file behind", "[cli][errors]") {
  test::TempDir t;
  REQUIRE(test::run_cli("--quiet phantom three_stenoses -o " + t.path.string()).exit_code == 0);
  // A 100 KB file size limit, with SIGXFSZ ignored so that write() fails with EFBIG as on
  // a full disk: ITK's NIfTI writer only prints "NWAD: wrote only ..." and returns.
  // Uncompressed, none of these fit (748 KB of floats); compressed they may, and then read.
  for (const std::string out : {"x.nii", "x.nii.gz", "x.mha", "x.nrrd"}) {
    for (const std::string flags : {"", " --no-compress"}) {
      INFO(out << flags);
      const auto c = test::run_command("ulimit -f 100; trap '' XFSZ; " + std::string(STENOMAP_BIN) + " convert " +
                                       (t / "three_stenoses.mha") + " " + (t / out) + flags);
      INFO(c.output);
      const bool compressed = out == "x.nii.gz" || (flags.empty() && out != "x.nii");
      // ITK's NRRD writer throws ("cannot write image"); the others return silently.
      const bool said = c.output.find(out + ": write incomplete") != std::string::npos ||
                        c.output.find(out + ": cannot write image") != std::string::npos;
      if (!compressed) {
        CHECK(c.exit_code == 1);
        CHECK(said);
      }
      if (c.exit_code != 0) {
        CHECK(said);
        CHECK_FALSE(std::filesystem::exists(t / out));
      } else {
        CHECK(test::run_cli("info " + (t / out)).exit_code == 0);  // it fitted: it reads
      }
      std::filesystem::remove(t / out);
    }
  }
}

TEST_CASE("map and sweep warn in one line on a volume that is not in HU; convert --intensity-offset fixes it",
          "[cli][errors]") {
  test::TempDir t;
  REQUIRE(test::run_cli("--quiet phantom three_stenoses -o " + t.path.string() + " --set length_mm=20 --set background_hu=-100")
              .exit_code == 0);
  // Unsigned storage without the rescale intercept: every value 1024 higher.
  REQUIRE(test::run_cli("--quiet convert " + (t / "three_stenoses.mha") + " " + (t / "raw.mha") + " --intensity-offset 1024")
              .exit_code == 0);
  const auto map = test::run_cli("--quiet map " + (t / "raw.mha") + " -o " + (t / "m.mha"));
  INFO(map.output);
  CHECK(map.exit_code == 0);
  CHECK(map.output.find("stenomap: warning: " + (t / "raw.mha") + ": the volume does not look like CT in HU") !=
        std::string::npos);
  CHECK(map.output.find("--intensity-offset -1024") != std::string::npos);
  CHECK(std::count(map.output.begin(), map.output.end(), '\n') == 2);  // the warning and the "wrote" line
  test::write_file(t / "sweep.yaml", "name: nonhu\ndatasets: [{image: '" + (t / "raw.mha") +
                                         "'}]\npipeline: {measure: lumen_profile}\nscoring: {scorer: regions}\n");
  const auto sweep = test::run_cli("--quiet sweep " + (t / "sweep.yaml") + " -o " + (t / "sw"));
  INFO(sweep.output);
  CHECK(sweep.output.find("raw.mha: the volume does not look like CT in HU") != std::string::npos);
  // Back to HU: the same voxels as the phantom, and no warning.
  REQUIRE(test::run_cli("--quiet convert " + (t / "raw.mha") + " " + (t / "hu.mha") + " --intensity-offset -1024")
              .exit_code == 0);
  const auto a = read_volume<float>(t / "three_stenoses.mha"), b = read_volume<float>(t / "hu.mha");
  REQUIRE(a.voxels() == b.voxels());
  double worst = 0;
  for (size_t i = 0; i < a.voxels(); ++i) worst = std::max(worst, double(std::abs(a[i] - b[i])));
  CHECK(worst < 1e-3);
  const auto ok = test::run_cli("--quiet map " + (t / "hu.mha") + " -o " + (t / "m2.mha"));
  CHECK(ok.output.find("warning") == std::string::npos);
}
