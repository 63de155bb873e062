#pragma once
// A figure YAML read and checked as a whole before any volume is read or any panel
// rendered: the top-level keys, panel_size, backend, the panel list, each panel's kind,
// its required keys and the typed options of mpr and cpr panels (render panels are read
// by read_render_panel, which resolves files). Every error names the file, the line
// and the key (FigureReader). Holds no ITK and no GL, so the fuzzer reads it as the
// figure command does (tests/fuzz/fuzz_figure.cpp).
#include <yaml-cpp/yaml.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "framework/render/cpr.h"
#include "framework/render/mpr.h"
#include "framework/render/render_panel.h"

namespace stenomap::render {

struct FigurePanel {
  YAML::Node node;
  std::string kind = "render";  // render, mpr or cpr
  std::string caption, volume, map;
  bool volume_is_map = false;
  MprOptions mpr;            // kind mpr: at, window, level, roi
  CprOptions cpr;            // kind cpr: window, level, pixel_mm, half_width_mm
  std::string lesions, branch = "all";  // kind cpr
};

struct FigureFile {
  YAML::Node root;
  std::string title, backend;  // backend "" when the file names none
  std::array<int, 2> panel_size{320, 320};
  std::vector<FigurePanel> panels;
};

FigureFile read_figure_file(const FigureReader& r);

}  // namespace stenomap::render
