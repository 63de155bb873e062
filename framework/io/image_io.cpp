// The one translation unit that reads and writes images through ITK.
#include "framework/io/image_io.h"

#include <fmt/format.h>

#include <cstring>
#include <itkCastImageFilter.h>
#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkImageIOFactory.h>
#include <itkImageSeriesReader.h>
#include <itkMetaImageIOFactory.h>
#include <itkNiftiImageIOFactory.h>
#include <itkNrrdImageIOFactory.h>
#include <itkGDCMImageIOFactory.h>

#include <filesystem>
#include <fstream>
#include <mutex>

#include "framework/io/itk_bridge.h"
#include "framework/io/header_check.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"

namespace fs = std::filesystem;

namespace stenomap {

namespace {

void register_factories() {
  static std::once_flag once;
  std::call_once(once, [] {
    itk::Object::GlobalWarningDisplayOff();  // failures become stenomap errors instead
    itk::MetaImageIOFactory::RegisterOneFactory();
    itk::NrrdImageIOFactory::RegisterOneFactory();
    itk::NiftiImageIOFactory::RegisterOneFactory();
    itk::GDCMImageIOFactory::RegisterOneFactory();
  });
}

const std::vector<std::string> kReadable{".mha", ".mhd", ".nrrd", ".nhdr", ".nii", ".nii.gz"};
const std::vector<std::string> kWritable{".mha", ".nrrd", ".nii", ".nii.gz"};

// The first line of an ITK exception, without the source location prefix.
std::string itk_reason(const itk::ExceptionObject& e) {
  std::string d = e.GetDescription();
  auto nl = d.find('\n');
  if (nl != std::string::npos) d = d.substr(0, nl);
  while (!d.empty() && (d.back() == ' ' || d.back() == '.')) d.pop_back();
  return d.empty() ? "ITK could not read it" : d;
}

std::string component_name(itk::IOComponentEnum c) {
  return itk::ImageIOBase::GetComponentTypeAsString(c);
}

std::vector<std::string> dicom_series_files(const std::string& dir) {
  auto names = itk::GDCMSeriesFileNames::New();
  names->SetUseSeriesDetails(true);
  names->SetDirectory(dir);
  const auto& uids = names->GetSeriesUIDs();
  if (uids.empty()) throw runtime_error(dir, "is a directory without a DICOM series, expected an image file or a DICOM folder");
  return names->GetFileNames(uids.front());
}

void check_readable_file(const std::string& path) {
  if (!fs::exists(path)) throw runtime_error(path, "no such file");
  if (fs::is_directory(path)) return;  // a DICOM folder, checked later
  if (fs::file_size(path) == 0) throw runtime_error(path, "empty file");
  std::string ext = full_extension(path);
  if (std::find(kReadable.begin(), kReadable.end(), ext) == kReadable.end() && ext != ".dcm" && ext != "")
    throw runtime_error(path, fmt::format("unknown image extension '{}', expected one of {} or a DICOM folder", ext,
                                          readable_formats()));
}

// ITK's MetaImage reader only warns when the data is shorter than the header promises,
// and returns a partly filled image. Check the promise against the file first.
void check_metaimage_complete(const std::string& path, const itk::ImageIOBase& io) {
  std::string ext = full_extension(path);
  if (ext != ".mha" && ext != ".mhd") return;
  std::ifstream in(path, std::ios::binary);
  std::string line, data_file;
  bool compressed = false;
  long long compressed_size = -1;
  std::streamoff header_end = 0;
  while (std::getline(in, line)) {
    auto eq = line.find('=');
    if (eq == std::string::npos) break;
    std::string key = line.substr(0, line.find_first_of(" =")), value = line.substr(eq + 1);
    value.erase(0, value.find_first_not_of(" \t"));
    while (!value.empty() && (value.back() == '\r' || value.back() == ' ')) value.pop_back();
    if (key == "CompressedData") compressed = (value == "True" || value == "true");
    if (key == "CompressedDataSize") compressed_size = std::atoll(value.c_str());
    if (key == "ElementDataFile") {
      data_file = value;
      header_end = in.tellg();
      break;
    }
  }
  if (data_file.empty()) return;
  uintmax_t available = 0;
  std::string where = path;
  if (data_file == "LOCAL") {
    available = fs::file_size(path) - static_cast<uintmax_t>(header_end);
  } else {
    fs::path raw = fs::path(path).parent_path() / data_file;
    if (!fs::exists(raw)) return;  // lists and patterns: left to ITK
    available = fs::file_size(raw);
    where = raw.string();
  }
  uintmax_t expected = compressed ? (compressed_size > 0 ? static_cast<uintmax_t>(compressed_size) : 0)
                                  : static_cast<uintmax_t>(io.GetImageSizeInBytes());
  if (available < expected)
    throw runtime_error(where, fmt::format("truncated: the header promises {} bytes of voxel data, the file holds {}",
                                           expected, available));
}

itk::ImageIOBase::Pointer open_io(const std::string& path) {
  check_image_header(path);  // before ITK: some malformed headers make its readers hang
  auto io = itk::ImageIOFactory::CreateImageIO(path.c_str(), itk::IOFileModeEnum::ReadMode);
  if (!io) throw runtime_error(path, "not a readable image (no ITK reader recognises it)");
  io->SetFileName(path);
  try {
    io->ReadImageInformation();
  } catch (const itk::ExceptionObject& e) {
    throw runtime_error(path, "cannot read header: " + itk_reason(e));
  }
  check_metaimage_complete(path, *io);
  return io;
}

}  // namespace

const char* readable_formats() { return ".mha, .mhd, .nrrd, .nhdr, .nii, .nii.gz"; }
const char* writable_formats() { return ".mha, .nrrd, .nii, .nii.gz"; }

ImageHeader read_header(const std::string& path) {
  register_factories();
  check_readable_file(path);
  ImageHeader h;
  std::string file = path;
  if (fs::is_directory(path)) {
    file = dicom_series_files(path).front();
    h.dicom = true;
  }
  auto io = open_io(file);
  h.dimension = static_cast<int>(io->GetNumberOfDimensions());
  h.components = static_cast<int>(io->GetNumberOfComponents());
  h.component_type = component_name(io->GetComponentType());
  for (int i = 0; i < std::min(3, h.dimension); ++i) {
    h.geometry.size[i] = static_cast<int64_t>(io->GetDimensions(i));
    h.geometry.spacing[i] = io->GetSpacing(i);
    h.geometry.origin[i] = io->GetOrigin(i);
    auto d = io->GetDirection(i);
    for (int j = 0; j < std::min(3, h.dimension); ++j) h.geometry.direction[3 * j + i] = d[j];
  }
  if (h.dicom) h.geometry.size[2] = static_cast<int64_t>(dicom_series_files(path).size());
  return h;
}

template <class T>
Volume<T> read_volume(const std::string& path) {
  register_factories();
  check_readable_file(path);
  using Image = ItkImage<T>;
  try {
    if (fs::is_directory(path)) {
      auto files = dicom_series_files(path);
      auto reader = itk::ImageSeriesReader<Image>::New();
      auto gdcm = itk::GDCMImageIO::New();  // applies rescale slope/intercept: HU for CT
      reader->SetImageIO(gdcm);
      reader->SetFileNames(files);
      reader->Update();
      return view_of<T>(reader->GetOutput());
    }
    auto io = open_io(path);
    if (io->GetNumberOfDimensions() != 3 || io->GetDimensions(2) < 1)
      throw runtime_error(path, fmt::format("is a {}-D image, expected a 3-D volume", io->GetNumberOfDimensions()));
    if (io->GetNumberOfDimensions() == 3 && io->GetDimensions(2) == 1)
      throw runtime_error(path, "is a single slice (2-D), expected a 3-D volume");
    if (io->GetNumberOfComponents() != 1)
      throw runtime_error(path, fmt::format("has {} components per voxel, expected a scalar image", io->GetNumberOfComponents()));
    auto reader = itk::ImageFileReader<Image>::New();
    reader->SetFileName(path);
    reader->Update();
    return view_of<T>(reader->GetOutput());
  } catch (const itk::ExceptionObject& e) {
    throw runtime_error(path, "cannot read image data: " + itk_reason(e));
  }
}

// ITK's writers report a short write (a full disk, a file size limit) only on stderr
// ("NWAD: wrote only ...") and return. An uncompressed file must hold at least the voxel
// data; a compressed one is read back and compared.
template <class T>
void check_written(const Volume<T>& v, const std::string& tmp, const std::string& path, bool compressed) {
  const uintmax_t data = v.voxels() * sizeof(T);
  std::error_code ec;
  const uintmax_t size = fs::file_size(tmp, ec);
  if (ec || size < (compressed ? 1 : data))
    throw runtime_error(path, fmt::format("write incomplete: {} of at least {} bytes reached the disk (disk full or a "
                                          "file size limit?); nothing was written",
                                          ec ? 0 : size, compressed ? 1 : data));
  if (!compressed) return;
  try {
    auto reader = itk::ImageFileReader<ItkImage<T>>::New();
    reader->SetFileName(tmp);
    reader->Update();
    const auto* back = reader->GetOutput();
    // Bitwise: NaN voxels must compare equal to themselves.
    if (back->GetBufferedRegion().GetNumberOfPixels() == v.voxels() &&
        std::memcmp(&*v.begin(), back->GetBufferPointer(), v.voxels() * sizeof(T)) == 0)
      return;
  } catch (const itk::ExceptionObject&) {
  }
  throw runtime_error(path, "write incomplete: the compressed file does not read back as written (disk full or a file "
                            "size limit?); nothing was written");
}

template <class T>
void write_volume(const Volume<T>& v, const std::string& path, const WriteOptions& opt) {
  register_factories();
  std::string ext = full_extension(path);
  if (std::find(kWritable.begin(), kWritable.end(), ext) == kWritable.end())
    throw usage_error(path, fmt::format("cannot write '{}' files, expected one of {}", ext, writable_formats()));
  write_atomically(path, [&](const std::string& tmp) {
    auto img = itk_view(v);
    auto writer = itk::ImageFileWriter<ItkImage<T>>::New();
    writer->SetFileName(tmp);
    writer->SetInput(img);
    writer->SetUseCompression(opt.compress);
    try {
      writer->Update();
    } catch (const itk::ExceptionObject& e) {
      throw runtime_error(path, "cannot write image: " + itk_reason(e));
    }
    check_written(v, tmp, path, ext == ".nii.gz" || (opt.compress && ext != ".nii"));
  });
}

template Volume<float> read_volume<float>(const std::string&);
template Volume<int16_t> read_volume<int16_t>(const std::string&);
template Volume<uint8_t> read_volume<uint8_t>(const std::string&);
template Volume<uint16_t> read_volume<uint16_t>(const std::string&);
template void write_volume<float>(const Volume<float>&, const std::string&, const WriteOptions&);
template void write_volume<int16_t>(const Volume<int16_t>&, const std::string&, const WriteOptions&);
template void write_volume<uint8_t>(const Volume<uint8_t>&, const std::string&, const WriteOptions&);
template void write_volume<uint16_t>(const Volume<uint16_t>&, const std::string&, const WriteOptions&);

}  // namespace stenomap
