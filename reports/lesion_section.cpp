#include "reports/lesion_section.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "framework/render/cpr_reading.h"
#include "framework/render/scene_inputs.h"
#include "framework/util/error.h"
#include "reports/lesion_profile_plot.h"

namespace fs = std::filesystem;

namespace stenomap {
namespace {

std::string png_bytes(const render::Image& image, const std::string& what) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.rgb.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<uchar> buffer;
  if (!cv::imencode(".png", bgr, buffer)) throw runtime_error(what, "cannot encode the CPR thumbnail");
  return std::string(buffer.begin(), buffer.end());
}

ReportLesions one_dataset(const fs::path& file) {
  ReportLesions out;
  out.dataset = file.stem().string();
  const LesionReading reading = read_lesion_files(file.string());
  std::string ct = reading.input;
  if (ct.empty()) throw runtime_error(file.string(), "names no \"input\" CT (written by `stenomap lesions`)");
  if (!fs::exists(ct) && fs::exists(file.parent_path() / ct)) ct = (file.parent_path() / ct).string();  // relative to the file
  out.table.header = {"lesion", "branch", "degree (%)", "length (mm)", "MLD (mm)", "reference (mm)", "plaque", "significant"};
  std::vector<int> branches;
  for (const auto& l : reading.lesions) {
    out.table.rows.push_back({fmt::format("L{}", l.value("id", 0)), fmt::format("{}", l.value("branch", -1)),
                              fmt::format("{:.0f}", l.value("degree_percent", 0.0)), fmt::format("{:.1f}", l.value("length_mm", 0.0)),
                              fmt::format("{:.2f}", l.value("mld_mm", 0.0)), fmt::format("{:.2f}", l.value("reference_diameter_mm", 0.0)),
                              l.value("plaque", std::string()), l.value("significant", false) ? "yes" : "no"});
    const int b = l.value("branch", -1);
    if (b >= 0 && size_t(b) < reading.branches.size() && reading.branches[b].points_mm.size() >= 2 &&
        std::find(branches.begin(), branches.end(), b) == branches.end())
      branches.push_back(b);
  }
  std::sort(branches.begin(), branches.end());
  if (branches.empty()) return out;  // no lesion: the table says so, no thumbnail
  const Volume<float> volume = render::read_intensity(ct);
  render::CprOptions o;  // a thumbnail: 0.4 mm a pixel along the vessel, 4 mm either side
  o.pixel_mm = 0.4;
  o.half_width_mm = 4;
  out.cpr.path = "lesions/" + out.dataset + ".cpr.png";
  out.cpr.png = png_bytes(render::render_cpr_montage(volume, reading, branches, o), file.string());
  for (int b : branches) {
    ReportPlot p;
    p.file_stem = fmt::format("lesions_{}_branch_{}", out.dataset, b);
    p.caption = fmt::format("{}: diameter profile of branch {}", out.dataset, b);
    p.svg = render_svg(lesion_profile_plot(reading.branches[b], reading.lesions));
    out.profiles.push_back(std::move(p));
  }
  return out;
}

}  // namespace

std::vector<ReportLesions> lesion_sections(const std::string& lesions_dir) {
  if (!fs::is_directory(lesions_dir)) throw runtime_error(lesions_dir, "no such folder (expected the lesions.json files of `stenomap lesions`)");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(lesions_dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && e.path().extension() == ".json" && name.find(".mrk.json") == std::string::npos &&
        name.find(".provenance.json") == std::string::npos)
      files.push_back(e.path());
  }
  if (files.empty()) throw runtime_error(lesions_dir, "holds no <dataset>.json of `stenomap lesions`");
  std::sort(files.begin(), files.end());
  std::vector<ReportLesions> out;
  for (const auto& f : files) out.push_back(one_dataset(f));
  return out;
}

}  // namespace stenomap
