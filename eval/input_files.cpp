#include "eval/unit_map.h"

#include "framework/io/image_io.h"

namespace stenomap::eval {

Volume<float> read_unit_map(const std::string& path) {
  const std::string type = read_header(path).component_type;  // ITK spells uint8 "unsigned_char"
  if (type == "unsigned_char" || type == "uint8") return dequantize_unit_interval(read_volume<uint8_t>(path));
  Volume<float> map = read_volume<float>(path);
  require_finite(map, path);
  return map;
}

}  // namespace stenomap::eval
