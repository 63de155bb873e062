// The option parsers that several commands share (declared in command.h).
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "app/command.h"
#include "framework/util/error.h"
#include "framework/util/path_queries.h"
#include "framework/util/results.h"

namespace stenomap::cli {

std::array<int64_t, 3> parse_volume_size(const std::string& s) {
  std::array<int64_t, 3> n{};
  if (std::sscanf(s.c_str(), "%ldx%ldx%ld", &n[0], &n[1], &n[2]) != 3 || n[0] < 8 || n[1] < 8 || n[2] < 8)
    throw usage_error("--size", "expected NxNxN with every N >= 8, got '" + s + "'");
  return n;
}

std::array<int, 2> parse_image_size(const std::string& text, int lo, int hi) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') || w < lo || h < lo ||
      w > hi || h > hi)
    throw usage_error("--size", fmt::format("expected WxH with {}..{} pixels each, found '{}'", lo, hi, text));
  return {w, h};
}

std::optional<double> sidecar_t_constrict(const std::string& map_path) {
  const std::string sidecar = map_path + ".json";
  if (map_path.empty() || !path_exists(sidecar)) return std::nullopt;
  const nlohmann::json j = read_json(sidecar);
  if (!j.contains("T_constrict")) return std::nullopt;
  if (!j["T_constrict"].is_number()) throw usage_error(sidecar, "expected T_constrict as a number in [0, 1]");
  return j["T_constrict"].get<double>();
}

}  // namespace stenomap::cli
