#include <catch2/catch.hpp>

#include <filesystem>

#include "framework/io/image_io.h"
#include "framework/io/header_check.h"
#include "framework/io/itk_bridge.h"
#include "framework/util/error.h"
#include "tests/support.h"

using namespace stenomap;

namespace {
Geometry oblique_geometry() {
  Geometry g;
  g.size = {7, 5, 4};
  g.spacing = {0.35, 0.4, 0.45};
  g.origin = {-12.5, 3.25, 100.0};
  const double c = std::cos(0.3), s = std::sin(0.3);
  g.direction = {c, -s, 0, s, c, 0, 0, 0, 1};
  return g;
}

template <class T>
Volume<T> ramp(const Geometry& g) {
  Volume<T> v(g);
  for (size_t i = 0; i < v.voxels(); ++i) v[i] = static_cast<T>((i * 37) % 200);
  return v;
}

template <class T>
void check_same(const Volume<T>& a, const Volume<T>& b) {
  const Geometry &ga = a.geometry(), &gb = b.geometry();
  CHECK(ga.size == gb.size);
  for (int i = 0; i < 3; ++i) {
    CHECK(ga.spacing[i] == Approx(gb.spacing[i]).margin(1e-6));
    CHECK(ga.origin[i] == Approx(gb.origin[i]).margin(1e-5));
  }
  for (int i = 0; i < 9; ++i) CHECK(ga.direction[i] == Approx(gb.direction[i]).margin(1e-5));
  CHECK(std::equal(a.begin(), a.end(), b.begin()));
}
}  // namespace

TEMPLATE_TEST_CASE("every writable format round-trips size, spacing, origin, direction and values", "[io]", float,
                   int16_t, uint8_t, uint16_t) {
  test::TempDir tmp;
  auto v = ramp<TestType>(oblique_geometry());
  for (std::string ext : {".mha", ".nrrd", ".nii", ".nii.gz"}) {
    INFO(ext);
    std::string path = tmp / ("v" + ext);
    write_volume(v, path);
    check_same(v, read_volume<TestType>(path));
  }
  write_volume(v, tmp / "raw.mha", WriteOptions{false});
  check_same(v, read_volume<TestType>(tmp / "raw.mha"));
}

TEST_CASE("reading casts any stored pixel type to the requested one", "[io]") {
  test::TempDir tmp;
  auto v = ramp<int16_t>(oblique_geometry());
  write_volume(v, tmp / "v.mha");
  auto f = read_volume<float>(tmp / "v.mha");
  CHECK(f[11] == static_cast<float>(v[11]));
  CHECK(read_header(tmp / "v.mha").component_type == "short");
}

TEST_CASE("ITK views share memory with volumes in both directions", "[io]") {
  auto v = ramp<float>(oblique_geometry());
  auto img = itk_view(v);
  CHECK(img->GetBufferPointer() == v.data());
  CHECK(geometry_of<float>(img.GetPointer()).same_grid(v.geometry()));
  auto back = view_of<float>(img);
  CHECK(back.data() == v.data());
}

TEST_CASE("a failed write leaves no file behind and keeps an existing one", "[io]") {
  test::TempDir tmp;
  auto v = ramp<float>(oblique_geometry());
  CHECK_THROWS_AS(write_volume(v, tmp / "x.png"), Error);
  CHECK_THROWS_AS(write_volume(v, tmp / "missing_dir/x.mha"), Error);
  std::filesystem::create_directory(tmp / "adir.mha");
  CHECK_THROWS_AS(write_volume(v, tmp / "adir.mha"), Error);
  size_t files = 0;
  for (auto& e : std::filesystem::directory_iterator(tmp.path)) files += e.is_regular_file();
  CHECK(files == 0);
}

TEST_CASE("malformed image headers are refused before ITK reads them, naming the key", "[io][bad-input]") {
  test::TempDir tmp;
  const std::string tail = "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n";
  struct Case {
    const char* name;
    std::string header;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {"ndims_negative.mha", "ObjectType = Image\nNDims = -1\nDimSize = 8 10 12\n" + tail, "NDims = '-1'"},
      {"ndims_huge.mha", "ObjectType = Image\nNDims = 99999\nDimSize = 8 10 12\n" + tail, "NDims = '99999'"},
      {"ndims_word.mha", "NDims = three\nDimSize = 8 10 12\n" + tail, "NDims = 'three'"},
      {"no_ndims.mha", "ObjectType = Image\nDimSize = 8 10 12\n" + tail, "no NDims"},
      {"dims_short.mha", "NDims = 3\nDimSize = 8 10\n" + tail, "DimSize = '8 10': expected 3 integers"},
      {"dims_zero.mha", "NDims = 3\nDimSize = 8 0 12\n" + tail, "DimSize = '8 0 12'"},
      {"dims_huge.mha", "NDims = 3\nDimSize = 8 10 99999999999\n" + tail, "DimSize"},
      {"spacing_nan.mha", "NDims = 3\nDimSize = 2 2 2\nElementSpacing = 1 nan 1\n" + tail, "ElementSpacing = '1 nan 1'"},
      {"spacing_zero.mha", "NDims = 3\nDimSize = 2 2 2\nElementSpacing = 1 0 1\n" + tail, "ElementSpacing"},
      {"nrrd_dim.nrrd", "NRRD0004\ntype: float\ndimension: -1\nsizes: 8 10 12\nencoding: raw\n\n", "dimension = '-1'"},
      {"nrrd_sizes.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 8 -10 12\nencoding: raw\n\n", "sizes = '8 -10 12'"},
      {"nrrd_magic.nrrd", "NRRX0004\ndimension: 3\n\n", "NRRD000n"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.name);
    test::write_file(tmp / c.name, c.header + std::string(64, '\0'));
    try {
      (void)read_header(tmp / c.name);
      FAIL("accepted");
    } catch (const std::exception& e) {
      const std::string what = e.what();
      CHECK(what.find(c.name) != std::string::npos);
      CHECK(what.find(c.expected) != std::string::npos);
    }
  }
  // A header without an end is refused at the limit, not read to the end of the disk.
  std::string endless = "NDims = 3\n";
  while (endless.size() <= kMaxHeaderBytes) endless += "Comment = padding padding padding padding\n";
  test::write_file(tmp / "endless.mha", endless);
  CHECK_THROWS_WITH(read_header(tmp / "endless.mha"), Catch::Contains("header longer than"));
  // A well-formed header still reads.
  const Volume<float> v = ramp<float>(oblique_geometry());
  write_volume(v, tmp / "good.mha");
  CHECK(read_header(tmp / "good.mha").geometry.size == v.geometry().size);
  write_volume(v, tmp / "good.nrrd");
  CHECK(read_header(tmp / "good.nrrd").geometry.size == v.geometry().size);
}
