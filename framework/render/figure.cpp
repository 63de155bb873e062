#include "framework/render/figure.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>

#include "framework/io/image_io.h"
#include "framework/render/cpr_reading.h"
#include "framework/render/figure_file.h"
#include "framework/render/mpr.h"
#include "framework/render/render_panel.h"
#include "framework/render/scene_inputs.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/results.h"

namespace stenomap::render {
namespace {

namespace fs = std::filesystem;

std::string resolve(const std::string& base, const std::string& path) {
  return fs::path(path).is_absolute() ? path : (fs::path(base) / path).lexically_normal().string();
}

struct Loaded {
  std::map<std::string, Volume<float>> volumes, maps;
  const Volume<float>& volume(const std::string& path) {
    auto it = volumes.find(path);
    return it != volumes.end() ? it->second : volumes.emplace(path, read_intensity(path)).first->second;
  }
  // A stenosis map rendered as the volume itself (values in [0,1]).
  const Volume<float>& unit_map(const std::string& path) {
    auto it = maps.find(path);
    return it != maps.end() ? it->second : maps.emplace(path, read_unit_map(path, read_header(path).geometry)).first->second;
  }
  std::map<std::string, Volume<uint8_t>> selections;
  const Volume<uint8_t>& selection(const std::string& path) {
    auto it = selections.find(path);
    return it != selections.end() ? it->second : selections.emplace(path, read_volume<uint8_t>(path)).first->second;
  }
  const Volume<float>& map(const std::string& path, const Geometry& like) {
    auto it = maps.find(path);
    return it != maps.end() ? it->second : maps.emplace(path, read_unit_map(path, like)).first->second;
  }
};

Image render_panel(const FigureReader& r, const FigurePanel& fp, const RenderPanel* panel, const FigureRun& run, Backend backend,
                   Loaded& loaded, std::map<Backend, std::unique_ptr<Renderer>>& renderers, int panel_height) {
  const std::string data = run.data_dir;
  const YAML::Node& p = fp.node;
  const std::string volume_path = resolve(data, fp.volume);
  const Volume<float>& volume = fp.volume_is_map ? loaded.unit_map(volume_path) : loaded.volume(volume_path);
  std::optional<Volume<float>> map;
  if (!fp.map.empty()) map = loaded.map(resolve(data, fp.map), volume.geometry());

  if (fp.kind == "cpr") {  // the reading montage of `stenomap cpr`, at its own size
    const LesionReading reading = read_lesion_files(resolve(data, fp.lesions));
    std::vector<int> ids;
    try {
      ids = chosen_branches(reading, fp.branch, "branch");
    } catch (const Error& e) {
      r.fail(p["branch"] ? p["branch"] : p, "branch", e.reason());
    }
    CprOptions o = fp.cpr;
    o.map = map;
    return render_cpr_montage(volume, reading, ids, o);
  }
  if (fp.kind == "mpr") {
    MprOptions o = fp.mpr;
    o.map = map;
    o.map_style = MprOptions::MapStyle::Degree;
    o.pixel_mm = mpr_pixel_for_height(volume.geometry(), panel_height);
    return render_mpr(volume, o);
  }

  RenderScene scene;
  scene.intensity = volume;
  scene.tf = panel->tf;
  ClassificationInputs inputs;
  inputs.stenosis_map = map;
  if (!panel->selection.empty()) inputs.selection = loaded.selection(panel->selection);
  try {
    scene.strategy = make_strategy(panel->strategy, panel->assignments(), inputs);
  } catch (const Error& e) {
    r.fail(p["strategy"] ? p["strategy"] : p, "strategy", e.what());
  }
  auto& renderer = renderers[backend];
  if (!renderer) renderer = make_renderer(backend);
  renderer->load(scene);
  return renderer->render(panel->view);
}

}  // namespace

Image compose_panels(const std::vector<Image>& panels, const std::vector<std::string>& captions, const std::string& title) {
  const int gap = 8, caption_h = 30, title_h = title.empty() ? 0 : 40;
  int width = gap, height = 0;
  for (const auto& p : panels) width += p.width + gap, height = std::max(height, p.height);
  cv::Mat canvas(title_h + height + caption_h, width, CV_8UC3, cv::Scalar(0, 0, 0));
  auto text = [&](const std::string& s, int x, int y, double scale) {
    cv::putText(canvas, s, {x, y}, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  };
  if (!title.empty()) text(title, gap, 26, 0.6);
  int x = gap;
  for (size_t i = 0; i < panels.size(); ++i) {
    const Image& p = panels[i];
    cv::Mat src(p.height, p.width, CV_8UC3, const_cast<uint8_t*>(p.rgb.data()));
    src.copyTo(canvas(cv::Rect(x, title_h, p.width, p.height)));
    if (i < captions.size()) text(captions[i], x, title_h + height + 20, 0.45);
    x += p.width + gap;
  }
  Image out;
  out.width = canvas.cols;
  out.height = canvas.rows;
  out.rgb.assign(canvas.data, canvas.data + canvas.total() * 3);
  return out;
}

std::string render_figure(const std::string& yaml_path, const std::string& out_dir, const FigureRun& run) {
  FigureReader r(yaml_path);
  // The whole file is read and checked, render panels' presets included, before the
  // first volume is read.
  const FigureFile file = read_figure_file(r);
  Backend backend = run.backend.value_or(Backend::Cpu);
  if (!run.backend && !file.backend.empty()) {
    try {
      backend = parse_backend(file.backend);
    } catch (const Error& e) {
      r.fail(file.root["backend"], "backend", e.reason());
    }
  }
  const std::string yaml_dir = fs::path(yaml_path).parent_path().string();
  std::vector<std::optional<RenderPanel>> settings;
  for (const FigurePanel& fp : file.panels)
    settings.push_back(fp.kind == "render" ? std::optional(read_render_panel(r, fp.node, yaml_dir, run.data_dir, file.panel_size))
                                           : std::nullopt);

  Loaded loaded;
  std::map<Backend, std::unique_ptr<Renderer>> renderers;
  std::vector<Image> images;
  std::vector<std::string> captions;
  for (size_t i = 0; i < file.panels.size(); ++i) {
    captions.push_back(file.panels[i].caption);
    images.push_back(render_panel(r, file.panels[i], settings[i] ? &*settings[i] : nullptr, run, backend, loaded, renderers,
                                  file.panel_size[1]));
  }
  ensure_directory(out_dir);
  std::string out = (fs::path(out_dir) / (fs::path(yaml_path).stem().string() + ".png")).string();
  write_png(compose_panels(images, captions, file.title), out);
  nlohmann::json config{{"figure", fs::absolute(yaml_path).string()}, {"data", fs::absolute(run.data_dir).string()},
                        {"backend", to_string(backend)}, {"yaml", YAML::Dump(file.root)}};
  write_result_json(out + ".json", {{"image", out}, {"captions", captions}}, config);
  return out;
}

}  // namespace stenomap::render
