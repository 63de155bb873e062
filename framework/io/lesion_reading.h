#pragma once
// The lesion files of `stenomap lesions` (docs/lumen-profile.md, "Outputs") read back for
// the reading views (`stenomap cpr`, figure panels of kind cpr, the viewer's lesion
// table): lesions.json and the centrelines CSV beside it. A file format, like results.csv:
// reading it needs nothing of the detector (methods/lumen/lesion_files.h writes it).
#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace stenomap {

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
  std::string input;                    // the CT it was made of, as recorded ("" when not)
};
// Reads lesions.json and the .centrelines.csv beside it; an error names the file and
// line and what was expected.
LesionReading read_lesion_files(const std::string& lesions_json);

}  // namespace stenomap
