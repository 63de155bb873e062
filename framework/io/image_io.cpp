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
#include <optional>
#include <vector>

#include <zlib.h>

#include "framework/io/itk_bridge.h"
#include "framework/io/header_check.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/memory_budget.h"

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

// Where a MetaImage's voxel data lies, from its header.
struct MetaImageData {
  std::string where;             // the file holding the data
  std::streamoff offset = 0;     // of the data in it
  uintmax_t available = 0;       // bytes from there to the end
  bool compressed = false;
  long long compressed_size = -1;
};

std::optional<MetaImageData> metaimage_data(const std::string& path) {
  std::string ext = full_extension(path);
  if (ext != ".mha" && ext != ".mhd") return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  std::string line, data_file;
  MetaImageData d;
  std::streamoff header_end = 0;
  while (std::getline(in, line)) {
    auto eq = line.find('=');
    if (eq == std::string::npos) break;
    std::string key = line.substr(0, line.find_first_of(" =")), value = line.substr(eq + 1);
    value.erase(0, value.find_first_not_of(" \t"));
    while (!value.empty() && (value.back() == '\r' || value.back() == ' ')) value.pop_back();
    if (key == "CompressedData") d.compressed = (value == "True" || value == "true");
    if (key == "CompressedDataSize") d.compressed_size = std::atoll(value.c_str());
    if (key == "ElementDataFile") {
      data_file = value;
      header_end = in.tellg();
      break;
    }
  }
  if (data_file.empty()) return std::nullopt;
  d.where = path;
  if (data_file == "LOCAL") {
    d.offset = header_end;
    d.available = fs::file_size(path) - static_cast<uintmax_t>(header_end);
  } else {
    fs::path raw = fs::path(path).parent_path() / data_file;
    if (!fs::exists(raw)) return std::nullopt;  // lists and patterns: left to ITK
    d.available = fs::file_size(raw);
    d.where = raw.string();
  }
  return d;
}

// ITK's MetaImage reader only warns when the data is shorter than the header promises,
// and returns a partly filled image. Check the promise against the file first.
void check_metaimage_complete(const std::string& path, const itk::ImageIOBase& io) {
  const auto d = metaimage_data(path);
  if (!d) return;
  uintmax_t expected = d->compressed ? (d->compressed_size > 0 ? static_cast<uintmax_t>(d->compressed_size) : 0)
                                     : static_cast<uintmax_t>(io.GetImageSizeInBytes());
  if (d->available < expected)
    throw runtime_error(d->where, fmt::format("truncated: the header promises {} bytes of voxel data, the file holds {}",
                                              expected, d->available));
}

// ITK's MetaImage reader prints "Uncompress failed" when compressed data is corrupt or
// short, and returns an image of zeros. Inflate the stream once into a small buffer
// (nothing is kept) and require exactly the voxel bytes the header promises; a stream
// that would inflate to more stops there.
void check_metaimage_inflates(const std::string& path, const itk::ImageIOBase& io) {
  const auto d = metaimage_data(path);
  if (!d || !d->compressed) return;
  const uintmax_t expected = static_cast<uintmax_t>(io.GetImageSizeInBytes());
  std::ifstream in(d->where, std::ios::binary);
  in.seekg(d->offset);
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) throw runtime_error(d->where, "cannot start decompression (zlib)");
  std::vector<unsigned char> input(1 << 16), output(1 << 20);
  uintmax_t produced = 0;
  int rc = Z_OK;
  const uintmax_t limit = d->compressed_size > 0 ? static_cast<uintmax_t>(d->compressed_size) : d->available;
  uintmax_t consumed = 0;
  while (rc != Z_STREAM_END && produced <= expected) {
    if (z.avail_in == 0) {
      const std::streamsize want = static_cast<std::streamsize>(std::min<uintmax_t>(input.size(), limit - consumed));
      if (want <= 0) break;
      in.read(reinterpret_cast<char*>(input.data()), want);
      const std::streamsize got = in.gcount();
      if (got <= 0) break;
      consumed += static_cast<uintmax_t>(got);
      z.next_in = input.data();
      z.avail_in = static_cast<uInt>(got);
    }
    z.next_out = output.data();
    z.avail_out = static_cast<uInt>(output.size());
    rc = inflate(&z, Z_NO_FLUSH);
    produced += output.size() - z.avail_out;
    if (rc != Z_OK && rc != Z_STREAM_END) break;
  }
  inflateEnd(&z);
  if (rc != Z_STREAM_END && rc != Z_OK)
    throw runtime_error(d->where, fmt::format("corrupt compressed voxel data (zlib: {}), after {} of the {} bytes the header promises",
                                              z.msg ? z.msg : "stream error", produced, expected));
  if (produced != expected)
    throw runtime_error(d->where, fmt::format("compressed voxel data inflates to {}{} bytes, the header promises {}",
                                              produced > expected ? "more than " : "", produced, expected));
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

void check_memory_for(const std::string& path, double bytes_per_voxel, const std::string& what) {
  check_memory(path, read_header(path).geometry.size, bytes_per_voxel, what);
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
    // Before a byte of voxel data is read or decompressed.
    check_memory(path, {static_cast<int64_t>(io->GetDimensions(0)), static_cast<int64_t>(io->GetDimensions(1)), static_cast<int64_t>(io->GetDimensions(2))},
                 read_bytes_per_voxel(static_cast<double>(io->GetComponentSize())), "reading it");
    check_metaimage_inflates(path, *io);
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
