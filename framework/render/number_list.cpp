#include "framework/render/number_list.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "framework/util/error.h"

namespace stenomap::render {

std::vector<double> parse_numbers(const std::string& text, size_t count, const std::string& what, const std::string& expected) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  bool ok = true;
  while (ok && std::getline(ss, item, ',')) {
    size_t used = 0;
    try {
      v.push_back(std::stod(item, &used));
    } catch (const std::exception&) {
    }
    ok = used > 0 && used == item.size() && std::isfinite(v.back());
  }
  if (!ok || v.size() != count) throw usage_error(what, fmt::format("expected {}, found '{}'", expected, text));
  return v;
}

std::vector<int64_t> parse_integers(const std::string& text, size_t count, const std::string& what) {
  const std::string expected = fmt::format("{} comma-separated voxel indices", count);
  std::vector<int64_t> out;
  for (double d : parse_numbers(text, count, what, expected)) {
    if (d != std::floor(d)) throw usage_error(what, fmt::format("expected {}, found '{}'", expected, text));
    out.push_back(static_cast<int64_t>(d));
  }
  return out;
}

}  // namespace stenomap::render
