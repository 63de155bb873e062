#include "viewer/script.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "framework/render/render_panel.h"
#include "framework/util/error.h"

namespace stenomap::viewer {
namespace {

const std::vector<std::string> kPanes{"3d", "axial", "coronal", "sagittal", "pcp"};
const std::vector<std::string> kButtons{"left", "right", "middle"};

std::array<double, 2> pair_of(const render::FigureReader& r, const YAML::Node& n, const std::string& key) {
  if (!n[key]) r.fail(n, key, "missing");
  auto v = r.numbers(n, key, {}, 2);
  return {v[0], v[1]};
}

}  // namespace

std::string Script::where(const ScriptAction& a) const { return fmt::format("{}:{}", file, a.line); }

namespace {
Script load_script_unguarded(const std::string& path);
}  // namespace

Script load_script(const std::string& path) {
  return render::FigureReader(path).guard([&] { return load_script_unguarded(path); });
}

namespace {
Script load_script_unguarded(const std::string& path) {
  render::FigureReader r(path);
  const YAML::Node root = r.load("script");
  r.keys(root, "script", {"actions"});
  const YAML::Node list = root["actions"];
  if (!list || !list.IsSequence()) r.fail(root, "actions", "expected a list of actions");
  Script s{path, {}};
  const std::vector<std::string> kinds{"set",    "drag",     "click",  "scroll", "brush",      "roi",       "crosshair",
                                       "invert", "tf_point", "kmeans", "wait",   "save_state", "screenshot", "lesion"};
  for (const auto& item : list) {
    if (!item.IsMap() || item.size() != 1) r.fail(item, "actions", "expected one action per list item, e.g. `- wait: 5`");
    const std::string name = item.begin()->first.as<std::string>();
    const YAML::Node body = item.begin()->second;
    auto it = std::find(kinds.begin(), kinds.end(), name);
    if (it == kinds.end()) {
      std::string hint = closest_name(name, kinds);
      r.fail(item, name, hint.empty() ? "unknown action" : fmt::format("unknown action (did you mean '{}'?)", hint));
    }
    ScriptAction a;
    a.kind = ScriptAction::Kind(it - kinds.begin());
    a.line = item.Mark().line + 1;
    auto pane = [&](const std::vector<std::string>& allowed) {
      std::string p = r.scalar<std::string>(body, "pane", "", "a pane name");
      if (std::find(allowed.begin(), allowed.end(), p) == allowed.end())
        r.fail(body["pane"] ? body["pane"] : body, name + ".pane", fmt::format("expected one of: {}", fmt::join(allowed, ", ")));
      return p;
    };
    auto fractions = [&](const std::string& key) {
      auto v = pair_of(r, body, key);
      if (v[0] < 0 || v[0] > 1 || v[1] < 0 || v[1] > 1) r.fail(body[key], name + "." + key, "expected pane fractions in [0,1]");
      return v;
    };
    auto button = [&] {
      std::string b = r.scalar<std::string>(body, "button", "left", "left, right or middle");
      auto bt = std::find(kButtons.begin(), kButtons.end(), b);
      if (bt == kButtons.end()) r.fail(body["button"], name + ".button", "expected left, right or middle");
      return int(bt - kButtons.begin());
    };
    const std::vector<std::string> mpr{"axial", "coronal", "sagittal"};
    using K = ScriptAction::Kind;
    switch (a.kind) {
      case K::Set:
        if (!body.IsMap() || body.size() == 0) r.fail(body, "set", "expected a map of key: value");
        for (const auto& kv : body) a.set.emplace_back(kv.first.as<std::string>(), render::parameter_text(kv.second));
        break;
      case K::Drag:
        r.keys(body, "drag", {"pane", "from", "to", "button"});
        a.pane = pane(kPanes), a.from = fractions("from"), a.to = fractions("to"), a.button = button();
        break;
      case K::Click:
        r.keys(body, "click", {"pane", "at", "button"});
        a.pane = pane(kPanes), a.from = fractions("at"), a.button = button();
        break;
      case K::Scroll:
        r.keys(body, "scroll", {"pane", "at", "clicks"});
        a.pane = pane(kPanes), a.from = fractions("at");
        a.count = r.scalar<int>(body, "clicks", 1, "an integer");
        break;
      case K::Brush:
        r.keys(body, "brush", {"axis", "from", "to"});
        a.axis = r.scalar<std::string>(body, "axis", "", "a feature axis");
        if (a.axis.empty()) r.fail(body, "brush.axis", "missing");
        a.from[0] = r.scalar<double>(body, "from", 0, "a value in the feature's units");
        a.to[0] = r.scalar<double>(body, "to", 0, "a value in the feature's units");
        break;
      case K::Roi:
        r.keys(body, "roi", {"pane", "from", "to"});
        a.pane = pane(mpr), a.from = pair_of(r, body, "from"), a.to = pair_of(r, body, "to");
        break;
      case K::Crosshair:
        r.keys(body, "crosshair", {"pane", "at"});
        a.pane = pane(mpr), a.from = pair_of(r, body, "at");
        break;
      case K::Invert:
        a.axis = r.scalar<std::string>(item, "invert", "", "an axis name");
        break;
      case K::TfPoint: {
        r.keys(body, "tf_point", {"index", "to"});
        a.count = r.scalar<int>(body, "index", -1, "a control-point index");
        if (a.count < 0) r.fail(body, "tf_point.index", "expected the index of an opacity point (0 = leftmost)");
        a.to = pair_of(r, body, "to");
        if (a.to[1] < 0 || a.to[1] > 1) r.fail(body["to"], "tf_point.to", "expected [x, alpha] with alpha in [0,1]");
        break;
      }
      case K::KMeans:
        r.keys(body, "kmeans", {"k", "cluster"});
        a.count = r.scalar<int>(body, "k", 4, "an integer");
        if (a.count < 2 || a.count > 16) r.fail(body["k"], "kmeans.k", "expected k between 2 and 16");
        a.cluster = r.scalar<int>(body, "cluster", 0, "a cluster rank");
        break;
      case K::Wait:
        a.count = r.scalar<int>(item, "wait", 1, "a number of frames");
        if (a.count < 0 || a.count > 100000) r.fail(body, "wait", "expected 0 to 100000 frames");
        break;
      case K::Lesion:  // a click on the lesion table's row N (1-based)
        a.count = r.scalar<int>(item, "lesion", 0, "a row number of the lesion table");
        if (a.count < 1) r.fail(body, "lesion", "expected a row number from 1");
        break;
      case K::SaveState:
      case K::Screenshot:
        a.path = r.scalar<std::string>(item, name, "", "a path");
        if (a.path.empty()) r.fail(body, name, "expected a file path");
        break;
    }
    s.actions.push_back(a);
  }
  return s;
}
}  // namespace

}  // namespace stenomap::viewer
