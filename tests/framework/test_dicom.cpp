// Reading a DICOM series folder: a CT volume in HU is written here with ITK/GDCM as a
// series with rescale intercept -1024 (GDCM stores HU + 1024) and must read back in HU
// with its geometry. (Checked once with gdcmraw: the written pixel data are HU + 1024, so
// the HU read back come from the reader applying the rescale.)
#include <catch2/catch.hpp>

#include <itkGDCMImageIO.h>
#include <itkImageSeriesWriter.h>
#include <itkMetaDataObject.h>
#include <itkNumericSeriesFileNames.h>

#include <fmt/format.h>

#include <filesystem>

#include "framework/io/image_io.h"
#include "framework/io/itk_bridge.h"
#include "tests/support.h"

using namespace stenomap;

TEST_CASE("a DICOM series folder reads in HU with its spacing and origin", "[io][dicom]") {
  test::TempDir t;
  const std::string dir = t / "series";
  std::filesystem::create_directory(dir);
  Geometry g;
  g.size = {8, 6, 4};
  g.spacing = {0.5, 0.5, 1.25};
  g.origin = {-10, 20, 30};
  Volume<int16_t> stored(g);  // HU, from air to contrast
  for (size_t i = 0; i < stored.voxels(); ++i) stored[i] = static_cast<int16_t>(-1000 + 7 * i);

  using Image3 = ItkImage<int16_t>;
  using Image2 = itk::Image<int16_t, 2>;
  auto io = itk::GDCMImageIO::New();
  auto names = itk::NumericSeriesFileNames::New();
  names->SetSeriesFormat(dir + "/slice%03d.dcm");
  names->SetStartIndex(0);
  names->SetEndIndex(g.size[2] - 1);
  auto writer = itk::ImageSeriesWriter<Image3, Image2>::New();
  writer->SetInput(itk_view(stored));
  writer->SetImageIO(io);
  writer->SetFileNames(names->GetFileNames());
  // Per-slice headers: CT with a rescale, one series, positions along z.
  itk::ImageSeriesWriter<Image3, Image2>::DictionaryArrayType dicts;
  std::vector<std::unique_ptr<itk::MetaDataDictionary>> keep;
  for (int64_t z = 0; z < g.size[2]; ++z) {
    auto d = std::make_unique<itk::MetaDataDictionary>();
    itk::EncapsulateMetaData<std::string>(*d, "0008|0060", "CT");
    itk::EncapsulateMetaData<std::string>(*d, "0008|0016", "1.2.840.10008.5.1.4.1.1.2");  // CT Image Storage
    itk::EncapsulateMetaData<std::string>(*d, "0020|000e", "1.2.826.0.1.3680043.2.1125.1.42");
    itk::EncapsulateMetaData<std::string>(*d, "0020|0013", std::to_string(z + 1));
    itk::EncapsulateMetaData<std::string>(*d, "0020|0032", fmt::format("{}\\{}\\{}", g.origin[0], g.origin[1], g.origin[2] + z * g.spacing[2]));
    itk::EncapsulateMetaData<std::string>(*d, "0020|0037", "1\\0\\0\\0\\1\\0");
    itk::EncapsulateMetaData<std::string>(*d, "0028|0030", "0.5\\0.5");
    itk::EncapsulateMetaData<std::string>(*d, "0018|0050", "1.25");
    itk::EncapsulateMetaData<std::string>(*d, "0028|1052", "-1024");
    itk::EncapsulateMetaData<std::string>(*d, "0028|1053", "1");
    dicts.push_back(d.get());
    keep.push_back(std::move(d));
  }
  writer->SetMetaDataDictionaryArray(&dicts);
  writer->Update();

  ImageHeader h = read_header(dir);
  CHECK(h.dicom);
  Volume<float> hu = read_volume<float>(dir);
  REQUIRE(hu.geometry().size == g.size);
  CHECK(hu.geometry().spacing[0] == Approx(0.5));
  CHECK(hu.geometry().spacing[2] == Approx(1.25));
  CHECK(hu.geometry().origin[0] == Approx(-10));
  CHECK(hu.geometry().origin[2] == Approx(30));
  for (size_t i = 0; i < hu.voxels(); ++i) REQUIRE(hu[i] == Approx(stored[i]));
  CHECK(statistics(hu).min == -1000);
}
