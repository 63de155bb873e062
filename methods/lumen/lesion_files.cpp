#include "methods/lumen/lesion_files.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "framework/util/error.h"
#include "framework/util/results.h"

namespace stenomap {

nlohmann::json lesion_to_json(const Lesion& l) {
  return {{"id", l.id},
          {"branch", l.branch},
          {"start_mm", l.start_mm},
          {"end_mm", l.end_mm},
          {"centre_mm", l.centre_mm},
          {"start_arc_mm", l.start_arc_mm},
          {"end_arc_mm", l.end_arc_mm},
          {"centre_arc_mm", l.centre_arc_mm},
          {"length_mm", l.length_mm},
          {"mld_mm", l.mld_mm},
          {"mla_mm2", l.mla_mm2},
          {"reference_diameter_mm", l.reference_diameter_mm},
          {"degree_percent", 100.0 * l.degree},
          {"area_stenosis_percent", 100.0 * l.area_degree},
          {"plaque", l.plaque},
          {"calcium_fraction", l.calcium_fraction},
          {"confidence", l.confidence},
          {"significant", l.significant}};
}

nlohmann::json lesions_document(const LumenProfileResult& r) {
  nlohmann::json lesions = nlohmann::json::array();
  for (const Lesion& l : r.lesions) lesions.push_back(lesion_to_json(l));
  nlohmann::json branches = nlohmann::json::array();
  for (const Branch& b : r.tree.branches)
    branches.push_back({{"id", b.id},
                        {"parent", b.parent},
                        {"parent_point", b.parent_point},
                        {"length_mm", b.length_mm()},
                        {"points", b.points.size()},
                        {"bridged", b.bridged}});
  return {{"frame", "patient (the image's physical space, LPS for DICOM and ITK), mm"},
          {"intensity_model",
           {{"tissue_hu", r.model.tissue_hu},
            {"lumen_hu", r.model.lumen_hu},
            {"threshold_hu", r.model.threshold_hu},
            {"calcium_hu", r.model.calcium_hu}}},
          {"psf_sigma_mm", r.psf_sigma_mm},
          {"branches", branches},
          {"bridges", r.tree.bridges},
          {"lesions", lesions},
          {"notes", r.notes}};
}

std::string lesions_csv(const LumenProfileResult& r) {
  std::string out =
      "id,branch,centre_x_mm,centre_y_mm,centre_z_mm,start_arc_mm,end_arc_mm,length_mm,mld_mm,mla_mm2,"
      "reference_diameter_mm,degree_percent,area_stenosis_percent,plaque,calcium_fraction,confidence,significant\n";
  for (const Lesion& l : r.lesions) {
    const nlohmann::json row[] = {l.id,           l.branch,          l.centre_mm[0],         l.centre_mm[1],
                                  l.centre_mm[2], l.start_arc_mm,    l.end_arc_mm,           l.length_mm,
                                  l.mld_mm,       l.mla_mm2,         l.reference_diameter_mm, 100.0 * l.degree,
                                  100.0 * l.area_degree, l.plaque,   l.calcium_fraction,     l.confidence,
                                  l.significant};
    for (size_t i = 0; i < std::size(row); ++i) out += (i ? "," : "") + csv_cell(row[i]);
    out += "\n";
  }
  return out;
}

std::string centrelines_csv(const LumenProfileResult& r) {
  std::string out =
      "branch,parent,point,x,y,z,arc_mm,radius_mm,diameter_mm,reference_mm,degree,lumen_hu,"
      "background_hu,calcium_mm2,masked_share\n";
  for (size_t b = 0; b < r.tree.branches.size(); ++b) {
    const Branch& br = r.tree.branches[b];
    for (size_t k = 0; k < br.points.size(); ++k) {
      const auto& p = br.points[k];
      const bool has = b < r.profiles.size() && k < r.profiles[b].diameter_mm.size();
      out += fmt::format("{},{},{},{},{},{},{},{}", br.id, br.parent, k, csv_cell(p.position_mm[0]),
                         csv_cell(p.position_mm[1]), csv_cell(p.position_mm[2]), csv_cell(p.arc_mm),
                         csv_cell(p.radius_mm));
      if (has) {
        const BranchProfile& pr = r.profiles[b];
        out += fmt::format(",{},{},{},{},{},{},{}\n", csv_cell(pr.diameter_mm[k]),
                           csv_cell(pr.reference_mm[k]), csv_cell(pr.degree[k]), csv_cell(pr.sections[k].lumen_hu),
                           csv_cell(pr.sections[k].background_hu), csv_cell(pr.sections[k].calcium_mm2),
                           csv_cell(pr.sections[k].masked_share));
      } else {
        out += ",,,,,,,\n";
      }
    }
  }
  return out;
}

nlohmann::json slicer_markups(const CentrelineTree& tree) {
  nlohmann::json markups = nlohmann::json::array();
  for (const Branch& b : tree.branches) {
    nlohmann::json points = nlohmann::json::array();
    for (size_t k = 0; k < b.points.size(); ++k)
      points.push_back({{"id", std::to_string(k + 1)},
                        {"label", fmt::format("B{}-{}", b.id, k + 1)},
                        {"position", b.points[k].position_mm},
                        {"positionStatus", "defined"}});
    markups.push_back({{"type", "Curve"},
                       {"name", fmt::format("branch {}", b.id)},
                       {"coordinateSystem", "LPS"},
                       {"coordinateUnits", "mm"},
                       {"locked", true},
                       {"controlPoints", points}});
  }
  return {{"@schema",
           "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/"
           "markups-schema-v1.0.3.json#"},
          {"markups", markups}};
}

}  // namespace stenomap
