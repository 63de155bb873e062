#include "framework/render/figure.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>

#include "framework/io/image_io.h"
#include "framework/render/cpr_reading.h"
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

Image render_panel(const FigureReader& r, const YAML::Node& p, const std::string& yaml_dir, const FigureRun& run,
                   Backend backend, std::array<int, 2> size, Loaded& loaded, std::map<Backend, std::unique_ptr<Renderer>>& renderers) {
  const std::string data = run.data_dir;
  const std::string volume_path = resolve(data, r.scalar<std::string>(p, "volume", "", "a path"));
  const Volume<float>& volume = r.scalar<bool>(p, "volume_is_map", false, "true or false")
                                    ? loaded.unit_map(volume_path)
                                    : loaded.volume(volume_path);
  std::optional<Volume<float>> map;
  if (p["map"]) map = loaded.map(resolve(data, r.scalar<std::string>(p, "map", "", "a path")), volume.geometry());

  const std::string kind = r.scalar<std::string>(p, "kind", "render", "render, mpr or cpr");
  if (kind == "cpr") {  // the reading montage of `stenomap cpr`, at its own size
    const LesionReading reading = read_lesion_files(resolve(data, r.scalar<std::string>(p, "lesions", "", "a path")));
    std::vector<int> ids;
    try {
      ids = chosen_branches(reading, r.scalar<std::string>(p, "branch", "all", "all or a branch id"), "branch");
    } catch (const Error& e) {
      r.fail(p["branch"] ? p["branch"] : p, "branch", e.reason());
    }
    CprOptions o;
    o.window = r.scalar<double>(p, "window", o.window, "a window width in HU");
    o.level = r.scalar<double>(p, "level", o.level, "a level in HU");
    o.pixel_mm = r.scalar<double>(p, "pixel_mm", o.pixel_mm, "mm per pixel along the vessel");
    o.half_width_mm = r.scalar<double>(p, "half_width_mm", o.half_width_mm, "mm on each side of the centreline");
    if (!(o.pixel_mm >= 0.02 && o.pixel_mm <= 5)) r.fail(p["pixel_mm"], "pixel_mm", "expected 0.02 to 5 mm per pixel");
    if (!(o.half_width_mm >= 1 && o.half_width_mm <= 50)) r.fail(p["half_width_mm"], "half_width_mm", "expected 1 to 50 mm");
    o.map = map;
    return render_cpr_montage(volume, reading, ids, o);
  }
  if (kind == "mpr") {
    MprOptions o;
    auto at = r.numbers(p, "at", {-1, -1, -1}, 3);
    for (int a = 0; a < 3; ++a) o.at[a] = int64_t(at[a]);
    o.window = r.scalar<double>(p, "window", o.window, "a window width in HU");
    o.level = r.scalar<double>(p, "level", o.level, "a level in HU");
    if (p["roi"]) {
      auto roi = r.numbers(p, "roi", {}, 6);
      o.roi = std::array<int64_t, 6>{};
      for (int i = 0; i < 6; ++i) (*o.roi)[i] = int64_t(roi[i]);
    }
    o.map = map;
    o.map_style = MprOptions::MapStyle::Degree;
    o.pixel_mm = mpr_pixel_for_height(volume.geometry(), size[1]);
    return render_mpr(volume, o);
  }

  RenderPanel panel = read_render_panel(r, p, yaml_dir, data, size);
  RenderScene scene;
  scene.intensity = volume;
  scene.tf = panel.tf;
  ClassificationInputs inputs;
  inputs.stenosis_map = map;
  if (!panel.selection.empty()) inputs.selection = loaded.selection(panel.selection);
  try {
    scene.strategy = make_strategy(panel.strategy, panel.assignments(), inputs);
  } catch (const Error& e) {
    r.fail(p["strategy"] ? p["strategy"] : p, "strategy", e.what());
  }
  const ViewSettings& view = panel.view;

  auto& renderer = renderers[backend];
  if (!renderer) renderer = make_renderer(backend);
  renderer->load(scene);
  return renderer->render(view);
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
  const YAML::Node root = r.load("figure");
  // `view` holds what `stenomap view` saves besides its 3D panel; a figure ignores it.
  r.keys(root, "figure", {"title", "panel_size", "backend", "panels", "view"});
  auto size = r.numbers(root, "panel_size", {320, 320}, 2);
  if (size[0] < 8 || size[1] < 8 || size[0] > 8192 || size[1] > 8192)
    r.fail(root["panel_size"], "panel_size", "expected a width and height between 8 and 8192 pixels");
  Backend backend = run.backend.value_or(Backend::Cpu);
  if (!run.backend && root["backend"]) {
    try {
      backend = parse_backend(r.scalar<std::string>(root, "backend", "cpu", "gl or cpu"));
    } catch (const Error& e) {
      r.fail(root["backend"], "backend", e.reason());
    }
  }
  const YAML::Node panels = root["panels"];
  if (!panels || !panels.IsSequence() || panels.size() == 0) r.fail(root, "panels", "expected a list of panels");

  const std::string yaml_dir = fs::path(yaml_path).parent_path().string();
  Loaded loaded;
  std::map<Backend, std::unique_ptr<Renderer>> renderers;
  std::vector<Image> images;
  std::vector<std::string> captions;
  // The whole file is checked before the first panel renders.
  for (size_t i = 0; i < panels.size(); ++i) {
    const YAML::Node p = panels[i];
    std::vector<std::string> allowed{"caption", "kind", "at", "window", "level", "roi", "lesions", "branch", "half_width_mm", "pixel_mm"};
    allowed.insert(allowed.end(), render_panel_keys().begin(), render_panel_keys().end());
    r.keys(p, fmt::format("panels[{}]", i), allowed);
    auto kind = r.scalar<std::string>(p, "kind", "render", "render, mpr or cpr");
    if (kind != "render" && kind != "mpr" && kind != "cpr")
      r.fail(p["kind"], "kind", fmt::format("expected render, mpr or cpr, found '{}'", kind));
    if (kind == "cpr" && !p["lesions"]) r.fail(p, fmt::format("panels[{}].lesions", i), "missing: the lesions.json of `stenomap lesions`");
    if (!p["volume"]) r.fail(p, fmt::format("panels[{}].volume", i), "missing: the intensity volume of the panel");
    if (kind == "render" && !p["tf"]) r.fail(p, fmt::format("panels[{}].tf", i), "missing: a ParaView preset for the 1-D TF");
  }
  for (size_t i = 0; i < panels.size(); ++i) {
    const YAML::Node p = panels[i];
    captions.push_back(r.scalar<std::string>(p, "caption", "", "a caption"));
    images.push_back(render_panel(r, p, yaml_dir, run, backend, {int(size[0]), int(size[1])}, loaded, renderers));
  }
  ensure_directory(out_dir);
  std::string out = (fs::path(out_dir) / (fs::path(yaml_path).stem().string() + ".png")).string();
  write_png(compose_panels(images, captions, r.scalar<std::string>(root, "title", "", "a title")), out);
  nlohmann::json config{{"figure", fs::absolute(yaml_path).string()}, {"data", fs::absolute(run.data_dir).string()},
                        {"backend", to_string(backend)}, {"yaml", YAML::Dump(root)}};
  write_result_json(out + ".json", {{"image", out}, {"captions", captions}}, config);
  return out;
}

}  // namespace stenomap::render
