#include "framework/io/lesion_reading.h"

#include <fmt/format.h>

#include <fstream>
#include <limits>
#include <sstream>

#include "framework/util/error.h"
#include "framework/util/results.h"

namespace stenomap {

std::string lesion_file_beside(const std::string& json_path, const std::string& suffix) {
  std::string stem = json_path;
  if (stem.size() > 5 && stem.compare(stem.size() - 5, 5, ".json") == 0) stem.resize(stem.size() - 5);
  return stem + suffix;
}

LesionReading read_lesion_files(const std::string& lesions_json) {
  LesionReading out;
  const nlohmann::json doc = read_json(lesions_json);
  if (!doc.is_object() || !doc.contains("lesions") || !doc["lesions"].is_array())
    throw runtime_error(lesions_json, "expected the lesions.json of `stenomap lesions` (an object with a lesions list)");
  out.lesions = doc["lesions"];
  if (doc.contains("input") && doc["input"].is_string()) out.input = doc["input"].get<std::string>();
  const std::string csv = lesion_file_beside(lesions_json, ".centrelines.csv");
  std::ifstream in(csv);
  if (!in) throw runtime_error(csv, "no such file (written beside lesions.json by `stenomap lesions`)");
  std::string line;
  std::getline(in, line);
  const std::string header = "branch,parent,point,x,y,z,arc_mm,radius_mm,diameter_mm,reference_mm,degree";
  if (line.rfind(header, 0) != 0) throw runtime_error(csv, "line 1: expected the header " + header + ",...");
  auto number = [](const std::string& cell) {
    return cell.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(cell);
  };
  for (size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    try {
      if (cells.size() < 11) throw std::invalid_argument("short");
      const int id = std::stoi(cells[0]);
      if (id < 0 || id > 100000) throw std::invalid_argument("branch");
      if (static_cast<size_t>(id) >= out.branches.size()) out.branches.resize(id + 1);
      ProfileBranch& b = out.branches[id];
      b.id = id;
      b.parent = std::stoi(cells[1]);
      b.points_mm.push_back({std::stod(cells[3]), std::stod(cells[4]), std::stod(cells[5])});
      b.arc_mm.push_back(std::stod(cells[6]));
      b.diameter_mm.push_back(number(cells[8]));
      b.reference_mm.push_back(number(cells[9]));
      b.degree.push_back(number(cells[10]));
    } catch (const std::exception&) {
      throw runtime_error(csv, fmt::format("line {}: expected branch,parent,point,x,y,z,arc_mm,radius_mm,diameter_mm,"
                                           "reference_mm,degree,... numbers",
                                           n));
    }
  }
  return out;
}

}  // namespace stenomap
