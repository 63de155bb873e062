#pragma once
// Reading and writing volumes through ITK.
//
// Read: .mha .mhd .nrrd .nhdr .nii .nii.gz, and DICOM series folders (rescale slope and
// intercept applied, so CT comes out in HU). Any stored pixel type is cast to T.
// Write: .mha (compressed by default), .nrrd, .nii, .nii.gz; spacing, origin and
// direction are kept. Writes go to a temporary file that is renamed when complete.
//
// Every failure is a stenomap::Error naming the file: missing, a directory without a
// DICOM series, empty, truncated, an unknown extension, not 3-D.
#include <cstdint>
#include <string>

#include "framework/volume/volume.h"

namespace stenomap {

struct ImageHeader {
  int dimension = 0;
  int components = 1;
  std::string component_type;  // "float", "int16", "uint8", ...
  Geometry geometry;
  bool dicom = false;
};

ImageHeader read_header(const std::string& path);

// The memory preflight (framework/util/memory_budget.h) from the file's header: throws,
// naming the file, when `what` (bytes_per_voxel of its size, the input included) does not
// fit. read_volume itself checks the read's own need.
void check_memory_for(const std::string& path, double bytes_per_voxel, const std::string& what);

template <class T>
Volume<T> read_volume(const std::string& path);

struct WriteOptions {
  bool compress = true;
};

template <class T>
void write_volume(const Volume<T>& v, const std::string& path, const WriteOptions& opt = {});

// Extensions that can be read / written, for messages and CLI help.
const char* readable_formats();
const char* writable_formats();

extern template Volume<float> read_volume<float>(const std::string&);
extern template Volume<int16_t> read_volume<int16_t>(const std::string&);
extern template Volume<uint8_t> read_volume<uint8_t>(const std::string&);
extern template Volume<uint16_t> read_volume<uint16_t>(const std::string&);
extern template void write_volume<float>(const Volume<float>&, const std::string&, const WriteOptions&);
extern template void write_volume<int16_t>(const Volume<int16_t>&, const std::string&, const WriteOptions&);
extern template void write_volume<uint8_t>(const Volume<uint8_t>&, const std::string&, const WriteOptions&);
extern template void write_volume<uint16_t>(const Volume<uint16_t>&, const std::string&, const WriteOptions&);

}  // namespace stenomap
