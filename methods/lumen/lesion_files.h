#pragma once
// The detector's files (docs/lumen-profile.md, "Outputs"), written; framework/io/lesion_reading.h
// reads them back for the reading views:
//   lesions.json  every lesion (patient-frame mm), the intensity model, notes, provenance
//   lesions.csv   one row per lesion, plain (provenance in the JSON)
//   centrelines.csv          branch, parent, point, x, y, z, arc, radius, diameter, reference, degree,
//                            lumen and background HU, calcium area, masked share of the rays
//   centrelines.mrk.json     a 3D Slicer Markups document: one open curve per branch (LPS)
#include <nlohmann/json.hpp>
#include <array>
#include <string>
#include <vector>

#include "framework/io/lesion_reading.h"  // lesion_file_beside, and the files read back
#include "methods/lumen/lumen_profile.h"

namespace stenomap {

nlohmann::json lesion_to_json(const Lesion& l);
nlohmann::json lesions_document(const LumenProfileResult& r);
std::string lesions_csv(const LumenProfileResult& r);
std::string centrelines_csv(const LumenProfileResult& r);
nlohmann::json slicer_markups(const CentrelineTree& tree);



}  // namespace stenomap
