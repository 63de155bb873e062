#include "eval/input_files.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "framework/io/image_io.h"
#include "framework/util/error.h"

namespace stenomap::eval {

Volume<float> read_unit_map(const std::string& path) {
  const std::string type = read_header(path).component_type;  // ITK spells uint8 "unsigned_char"
  if (type == "unsigned_char" || type == "uint8") return dequantize_unit_interval(read_volume<uint8_t>(path));
  Volume<float> map = read_volume<float>(path);
  require_finite(map, path);
  return map;
}

template <class T>
Volume<T> read_labels(const std::string& path) {
  const Volume<float> raw = read_volume<float>(path);  // exact for integers below 2^24
  Volume<T> labels = raw.like<T>();
  const float max = static_cast<float>(std::numeric_limits<T>::max());
  for (size_t i = 0; i < raw.voxels(); ++i) {
    const float v = raw[i];
    if (!(v >= 0 && v <= max && v == std::floor(v)))
      throw runtime_error(path, fmt::format("voxel {} holds {:g}; expected whole-number labels 0..{}", i, v, max));
    labels[i] = static_cast<T>(v);
  }
  return labels;
}

template Volume<uint8_t> read_labels<uint8_t>(const std::string&);
template Volume<uint16_t> read_labels<uint16_t>(const std::string&);

}  // namespace stenomap::eval
