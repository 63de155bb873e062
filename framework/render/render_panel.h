#pragma once
// One ray-cast panel of a figure, as a value: what `stenomap figure` reads from a panel
// of its YAML and what `stenomap view` saves as its state, so that both read one
// description through one function and render it through the same strategy factory and
// ray caster. The keys of a render panel (docs/rendering.md):
//
//   volume: ct.mha            # relative to the data folder (--data), or absolute
//   volume_is_map: false      # true: the volume is a [0,1] map (8-bit 0..255 read as [0,1])
//   map: map.mha              # stenosis map, [0,1] float or 8-bit
//   selection: sel.mha        # voxel selection (uint8 labels) for strategies that use one
//   tf: ../tf/ccta.json       # a ParaView preset relative to the YAML file, or inline:
//   tf: {name: ccta, colors: [[x, r, g, b], ...], opacity: [[x, alpha], ...]}
//   strategy: stenosis        # a registered tf plugin
//   set: {delta: 0.3}         # its parameters
//   camera: [0, 20, 1.0]      # azimuth, elevation (degrees), zoom
//   look_at: [16, 16, 16]     # mm from the volume's first corner (default: its centre)
//   perspective: false
//   fov: 30                   # vertical field of view (degrees), perspective only
//   background: [0, 0, 0]
//   clip: [0, 0, 0, 1, 1, 1]  # fractions of the extent
//   step: 0.5                 # voxels
//   shading: true             # Blinn-Phong
#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "framework/render/renderer.h"
#include "framework/util/error.h"

namespace stenomap::render {

// Typed reading of figure YAML with errors "file:line: key: message".
class FigureReader {
 public:
  explicit FigureReader(std::string file) : file_(std::move(file)) {}

  // Parses the file; "no such <what> file" or "file:line: YAML syntax error: ...".
  YAML::Node load(const std::string& what) const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& why) const;
  // Runs `parse`; a yaml-cpp error it lets out (a bad conversion) becomes
  // "file:line: YAML: ...", a usage error, not an internal one.
  template <class F>
  auto guard(F&& parse) const -> decltype(parse()) {
    try {
      return parse();
    } catch (const YAML::Exception& e) {
      throw usage_error(file_ + ":" + std::to_string(e.mark.line + 1), "YAML: " + e.msg);
    }
  }
  void keys(const YAML::Node& n, const std::string& where, const std::vector<std::string>& allowed) const;
  template <class T>
  T scalar(const YAML::Node& n, const std::string& key, T fallback, const char* expected) const {
    if (!n[key]) return fallback;
    try {
      return n[key].as<T>();
    } catch (const YAML::Exception&) {
      fail(n[key], key, std::string("expected ") + expected);
    }
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& key, std::vector<double> fallback, size_t count) const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

struct RenderPanel {
  std::string volume;          // paths as resolved (absolute when written by the viewer)
  bool volume_is_map = false;
  std::string map, selection;  // "" = none
  TransferFunction1D tf;
  std::string strategy = "tf1d";
  std::vector<std::pair<std::string, std::string>> set;  // parameter = value text, in order
  ViewSettings view;           // the size comes from the figure's panel_size

  std::vector<std::string> assignments() const;  // "key=value"
};

// A YAML parameter value as `--set` text: scalars as written, lists joined with commas.
std::string parameter_text(const YAML::Node& n);

// The keys a render panel may have (besides caption and kind).
const std::vector<std::string>& render_panel_keys();

// Reads a render panel; paths are resolved against `data_dir` (volumes) and `yaml_dir`
// (a TF preset). Errors name the file, the line and the key.
RenderPanel read_render_panel(const FigureReader& r, const YAML::Node& p, const std::string& yaml_dir,
                              const std::string& data_dir, std::array<int, 2> size);

// The shortest decimal text that reads back as the same value (for YAML writers).
std::string shortest_text(double v);
std::string shortest_text(float v);
std::vector<std::string> shortest_texts(const std::vector<double>& v);

// Writes the panel's keys into the map being emitted (the TF inline, every view setting
// explicit), so that read_render_panel gives back the same panel.
void emit_render_panel(YAML::Emitter& out, const RenderPanel& panel);

}  // namespace stenomap::render
