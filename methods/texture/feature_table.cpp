#include "methods/texture/feature_table.h"

#include <fmt/format.h>

#include <cstring>
#include <fstream>

#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/provenance.h"
#include "framework/util/results.h"

namespace stenomap::texture {

namespace {
constexpr char kMagic[4] = {'S', 'T', 'F', 'T'};
constexpr uint32_t kVersion = 1;
}  // namespace

size_t FeatureTable::column_index(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  std::string known;
  for (auto& c : columns) known += (known.empty() ? "" : ", ") + c;
  throw usage_error("feature '" + name + "'", "unknown; the table has " + known);
}

std::vector<float> FeatureTable::column(const std::string& name) const {
  size_t c = column_index(name);
  std::vector<float> out(rows());
  for (size_t r = 0; r < rows(); ++r) out[r] = at(r, c);
  return out;
}

void save_feature_table(const FeatureTable& t, const std::string& path) {
  nlohmann::json header{{"columns", t.columns},
                        {"rows", t.rows()},
                        {"size", t.geometry.size},
                        {"spacing", t.geometry.spacing},
                        {"origin", t.geometry.origin},
                        {"direction", t.geometry.direction},
                        {"options", t.options}};
  std::string text = header.dump();
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    uint32_t bytes = uint32_t(text.size());
    out.write(kMagic, 4);
    out.write(reinterpret_cast<const char*>(&kVersion), 4);
    out.write(reinterpret_cast<const char*>(&bytes), 4);
    out.write(text.data(), bytes);
    out.write(reinterpret_cast<const char*>(t.voxels.data()), std::streamsize(t.voxels.size() * sizeof(uint64_t)));
    out.write(reinterpret_cast<const char*>(t.values.data()), std::streamsize(t.values.size() * sizeof(float)));
    if (!out) throw runtime_error(path, "cannot write the feature table");
  });
}

FeatureTable load_feature_table(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw runtime_error(path, "cannot open the feature table");
  char magic[4];
  uint32_t version = 0, bytes = 0;
  in.read(magic, 4);
  in.read(reinterpret_cast<char*>(&version), 4);
  in.read(reinterpret_cast<char*>(&bytes), 4);
  if (!in || std::memcmp(magic, kMagic, 4) != 0) throw runtime_error(path, "not a stenomap feature table (.sft)");
  if (version != kVersion) throw runtime_error(path, "feature table version " + std::to_string(version) + ", expected 1");
  std::string text(bytes, '\0');
  in.read(text.data(), bytes);
  FeatureTable t;
  try {
    auto h = nlohmann::json::parse(text);
    t.columns = h.at("columns").get<std::vector<std::string>>();
    t.geometry.size = h.at("size");
    t.geometry.spacing = h.at("spacing");
    t.geometry.origin = h.at("origin");
    t.geometry.direction = h.at("direction");
    t.options = h.at("options");
    t.voxels.resize(h.at("rows").get<size_t>());
  } catch (const nlohmann::json::exception& e) {
    throw runtime_error(path, std::string("bad feature table header: ") + e.what());
  }
  t.values.resize(t.voxels.size() * t.columns.size());
  in.read(reinterpret_cast<char*>(t.voxels.data()), std::streamsize(t.voxels.size() * sizeof(uint64_t)));
  in.read(reinterpret_cast<char*>(t.values.data()), std::streamsize(t.values.size() * sizeof(float)));
  if (!in) throw runtime_error(path, "truncated feature table");
  return t;
}

// Written directly rather than through JSON rows: tables have millions of rows.
void write_feature_csv(const FeatureTable& t, const std::string& path, const nlohmann::json& config) {
  write_json(provenance_sidecar(path), {{"provenance", provenance(config)}});
  std::string text = "voxel,x,y,z";
  for (auto& c : t.columns) text += "," + csv_cell(c);
  text += "\n";
  int64_t nx = t.geometry.size[0], ny = t.geometry.size[1];
  for (size_t r = 0; r < t.rows(); ++r) {
    int64_t v = int64_t(t.voxels[r]);
    text += fmt::format("{},{},{},{}", v, v % nx, (v / nx) % ny, v / (nx * ny));
    for (size_t c = 0; c < t.columns.size(); ++c) text += fmt::format(",{}", t.at(r, c));
    text += "\n";
  }
  write_text_atomically(path, text);
}

}  // namespace stenomap::texture
