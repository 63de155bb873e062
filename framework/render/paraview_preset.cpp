#include "framework/render/paraview_preset.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/path_queries.h"

namespace stenomap::render {
namespace {

using nlohmann::json;

std::vector<double> numbers(const json& preset, const std::string& key, size_t stride, const std::string& path) {
  if (!preset.contains(key)) return {};
  const json& a = preset[key];
  if (!a.is_array() || a.size() % stride != 0)
    throw runtime_error(path, fmt::format("\"{}\": expected an array of numbers in groups of {}", key, stride));
  std::vector<double> v;
  for (const json& e : a) {
    if (!e.is_number()) throw runtime_error(path, fmt::format("\"{}\": expected numbers, found {}", key, e.dump()));
    v.push_back(e.get<double>());
  }
  for (size_t i = stride; i < v.size(); i += stride)
    if (v[i] < v[i - stride]) throw runtime_error(path, fmt::format("\"{}\": x values must not decrease", key));
  return v;
}

void check_unit(double v, const std::string& key, const std::string& path) {
  if (v < 0 || v > 1) throw runtime_error(path, fmt::format("\"{}\": colour and opacity values must lie in [0, 1], found {}", key, v));
}

// A text field of a preset ("Name", "ColorSpace"): `fallback` when absent.
std::string text_field(const json& preset, const std::string& key, const std::string& fallback, const std::string& path) {
  if (!preset.contains(key)) return fallback;
  if (!preset[key].is_string()) throw runtime_error(path, fmt::format("\"{}\": expected a string, found {}", key, preset[key].dump()));
  return preset[key].get<std::string>();
}

TransferFunction1D from_json(const json& preset, const std::string& path) {
  if (!preset.is_object()) throw runtime_error(path, "expected a ParaView preset object with \"RGBPoints\"");
  TransferFunction1D tf;
  tf.name = text_field(preset, "Name", "", path);
  std::string space = text_field(preset, "ColorSpace", "RGB", path);
  if (space != "RGB" && space != "Diverging" && space != "Lab" && space != "HSV")
    throw runtime_error(path, fmt::format("\"ColorSpace\": unknown colour space '{}'", space));
  auto rgb = numbers(preset, "RGBPoints", 4, path);
  if (rgb.empty()) throw runtime_error(path, "\"RGBPoints\": missing or empty; expected [x, r, g, b, ...]");
  for (size_t i = 0; i < rgb.size(); i += 4) {
    for (int c = 1; c < 4; ++c) check_unit(rgb[i + c], "RGBPoints", path);
    tf.colors.push_back({rgb[i], float(rgb[i + 1]), float(rgb[i + 2]), float(rgb[i + 3])});
  }
  auto pts = numbers(preset, "Points", 4, path);
  for (size_t i = 0; i < pts.size(); i += 4) {
    check_unit(pts[i + 1], "Points", path);
    tf.opacity.push_back({pts[i], float(pts[i + 1])});
  }
  return tf;
}

}  // namespace

TransferFunction1D read_paraview_preset(const std::string& path, const std::string& name) {
  // A folder opens as a stream and then fails on the first read, outside json::parse.
  if (is_directory_path(path)) throw runtime_error(path, "is a directory, expected a ParaView JSON colormap preset");
  std::ifstream in(path);
  if (!in) throw runtime_error(path, "no such file (expected a ParaView JSON colormap preset)");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {  // a syntax error, or a number too large for a double
    throw runtime_error(path, fmt::format("not valid JSON: {}", e.what()));
  }
  if (doc.is_object()) doc = json::array({doc});
  if (!doc.is_array() || doc.empty()) throw runtime_error(path, "expected a JSON array of ParaView presets");
  for (const json& preset : doc)
    if (name.empty() || (preset.is_object() && text_field(preset, "Name", "", path) == name)) return from_json(preset, path);
  throw runtime_error(path, fmt::format("no preset named '{}'", name));
}

std::string to_paraview_json(const TransferFunction1D& tf) {
  json rgb = json::array(), pts = json::array();
  for (const auto& c : tf.colors) rgb.insert(rgb.end(), {c.x, c.r, c.g, c.b});
  for (const auto& p : tf.opacity) pts.insert(pts.end(), {p.x, p.alpha, 0.5, 0.0});
  json preset{{"Name", tf.name}, {"ColorSpace", "RGB"}, {"RGBPoints", rgb}, {"Points", pts}};
  return json::array({preset}).dump(2) + "\n";
}

void write_paraview_preset(const TransferFunction1D& tf, const std::string& path) {
  write_text_atomically(path, to_paraview_json(tf));
}

}  // namespace stenomap::render
