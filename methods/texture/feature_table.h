#pragma once
// The feature table of §4.4-4.5: one row per voxel that the 1D TF selects (its linear
// index in the volume) and one float column per feature. Saved in a compact binary form
// (.sft) or as CSV.
//
// Binary layout (little-endian): "STFT" magic, uint32 version = 1, uint32 header bytes,
// a JSON header {columns, rows, size, spacing, origin, direction, options}, then rows
// uint64 voxel indices, then rows x columns float32 values, row-major.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/volume/volume.h"

namespace stenomap::texture {

struct FeatureTable {
  Geometry geometry;                 // of the volume the voxel indices refer to
  std::vector<std::string> columns;  // feature names
  std::vector<uint64_t> voxels;      // linear voxel indices, ascending
  std::vector<float> values;         // rows x columns, row-major
  nlohmann::json options;            // what computed the features (for caches)

  size_t rows() const { return voxels.size(); }
  size_t column_index(const std::string& name) const;  // usage error naming the columns when unknown
  float at(size_t row, size_t column) const { return values[row * columns.size() + column]; }
  std::vector<float> column(const std::string& name) const;
};

void save_feature_table(const FeatureTable& t, const std::string& path);  // atomic
FeatureTable load_feature_table(const std::string& path);  // runtime error naming the file when invalid
// CSV with columns voxel, x, y, z, then the features (plain, for pandas), and its
// provenance sidecar features.provenance.json.
void write_feature_csv(const FeatureTable& t, const std::string& path, const nlohmann::json& config);

}  // namespace stenomap::texture
