#include "framework/render/scene_inputs.h"

#include <fmt/format.h>

#include "framework/io/image_io.h"
#include "framework/util/error.h"

namespace stenomap::render {

Volume<float> read_intensity(const std::string& path) {
  Volume<float> v = read_volume<float>(path);
  require_finite(v, path);
  return v;
}

Volume<float> read_unit_map(const std::string& path, const Geometry& like) {
  ImageHeader h = read_header(path);
  const bool eight_bit = h.component_type == "unsigned_char" || h.component_type == "uint8";
  Volume<float> map = eight_bit ? dequantize_unit_interval(read_volume<uint8_t>(path))
                                                  : read_volume<float>(path);
  if (map.geometry().size != like.size)
    throw runtime_error(path, fmt::format("the map is {} but the volume is {}: expected the same grid",
                                          map.geometry().describe(), like.describe()));
  VolumeStatistics s = statistics(map);
  if (s.nan_count || s.min < -1e-6 || s.max > 1 + 1e-6)
    throw runtime_error(path, fmt::format("expected map values in [0,1] (or an 8-bit map), found [{:g}, {:g}]", s.min, s.max));
  return map;
}

}  // namespace stenomap::render
