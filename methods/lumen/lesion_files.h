#pragma once
// The detector's files (docs/lumen-profile.md, "Outputs"):
//   lesions.json  every lesion (patient-frame mm), the intensity model, notes, provenance
//   lesions.csv   one row per lesion, plain (provenance in the JSON)
//   centrelines.csv          branch, parent, point, x, y, z, radius, diameter, reference, degree
//   centrelines.mrk.json     a 3D Slicer Markups document: one open curve per branch (LPS)
#include <nlohmann/json.hpp>
#include <array>
#include <string>
#include <vector>

#include "methods/lumen/lumen_profile.h"

namespace stenomap {

nlohmann::json lesion_to_json(const Lesion& l);
nlohmann::json lesions_document(const LumenProfileResult& r);
std::string lesions_csv(const LumenProfileResult& r);
std::string centrelines_csv(const LumenProfileResult& r);
nlohmann::json slicer_markups(const CentrelineTree& tree);

// "lesions.json" -> "lesions" + suffix, beside it (".csv", ".centrelines.csv", ...).
std::string lesion_file_beside(const std::string& json_path, const std::string& suffix);

// The files read back, for the reading views (stenomap cpr): each branch's points with
// their profile, and the lesions as written.
struct ProfileBranch {
  int id = 0, parent = -1;
  std::vector<std::array<double, 3>> points_mm;
  std::vector<double> arc_mm, diameter_mm, reference_mm, degree;  // NaN where not measured
};
struct LesionReading {
  std::vector<ProfileBranch> branches;  // by id
  nlohmann::json lesions;               // the "lesions" array of lesions.json
};
// Reads lesions.json and the .centrelines.csv beside it; an error names the file and
// line and what was expected.
LesionReading read_lesion_files(const std::string& lesions_json);

}  // namespace stenomap
