#include "framework/config/experiment.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/config/yaml_reader.h"
#include "framework/registry/registry.h"
#include "framework/util/error.h"

namespace stenomap {

namespace {

class Reader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  PluginUse plugin_use(const YAML::Node& node, const std::string& where, const std::string& plugin_key, PluginKind kind) const {
    keys(node, where, {plugin_key, "params"});
    if (!node[plugin_key]) fail(node, fmt::format("{} needs '{}'", where, plugin_key));
    std::string name = text(node[plugin_key], plugin_key);
    const PluginInfo* info = Registry::instance().find(kind, name);
    if (!info) {
      std::string hint = closest_name(name, Registry::instance().names(kind));
      fail(node[plugin_key], fmt::format("unknown {} plugin '{}'{}", to_string(kind), name,
                                         hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
    }
    PluginUse use{name, ParamSet(info->params)};
    if (const YAML::Node params = node["params"]) {
      std::vector<std::string> names;
      for (const auto& s : info->params) names.push_back(s.name);
      keys(params, fmt::format("the parameters of {}", name), names);
      for (const auto& kv : params) {
        std::string k = kv.first.as<std::string>();
        const ParamSpec& spec = *std::find_if(info->params.begin(), info->params.end(), [&](auto& s) { return s.name == k; });
        use.params.set(k, param(spec, kv.second));
      }
    }
    return use;
  }
};

}  // namespace

nlohmann::json Experiment::resolved() const {
  nlohmann::json j;
  j["name"] = name;
  if (!description.empty()) j["description"] = description;
  j["seed"] = seed;
  for (const auto& d : datasets) {
    nlohmann::json e;
    e[d.source] = d.name;
    if (!d.truth.empty()) e["truth"] = d.truth;
    if (!d.segments.empty()) e["segments"] = d.segments;
    if (!d.grades.empty()) e["grades"] = d.grades;
    j["datasets"].push_back(e);
  }
  j["pipeline"] = {{"measure", pipeline.plugin}, {"params", pipeline.params.to_json()}};
  if (has_scoring) j["scoring"] = {{"scorer", scoring.plugin}, {"params", scoring.params.to_json()}};
  j["sweep"]["mode"] = sweep_mode;
  j["sweep"]["axes"] = nlohmann::json::array();
  for (const auto& a : axes) {
    nlohmann::json vals = nlohmann::json::array();
    for (const auto& v : a.values) vals.push_back(param_to_json(v));
    j["sweep"]["axes"].push_back({{"param", a.target == "scoring" ? "scoring." + a.param : a.param}, {"values", vals}});
  }
  j["outputs"] = {{"table", {{"column", outputs.table_column}, {"rows", outputs.table_rows}}},
                  {"save_maps", outputs.save_maps},
                  {"report", outputs.report}};
  return j;
}

namespace {
Experiment parse_experiment_unguarded(const Reader& r, const std::string& text, const std::string& file);
}  // namespace

Experiment parse_experiment(const std::string& text, const std::string& file) {
  const Reader r(file);
  return r.guard([&] { return parse_experiment_unguarded(r, text, file); });
}

namespace {
Experiment parse_experiment_unguarded(const Reader& r, const std::string& text, const std::string& file) {
  const YAML::Node root = r.parse(text);
  if (!root || root.IsNull()) throw usage_error(file, "empty experiment file, expected a map with datasets and pipeline");
  r.keys(root, "the experiment", {"name", "description", "seed", "datasets", "pipeline", "sweep", "scoring", "outputs"});

  Experiment ex;
  ex.path = file;
  ex.name = root["name"] ? r.text(root["name"], "name") : std::filesystem::path(file).stem().string();
  if (root["description"]) ex.description = r.text(root["description"], "description");
  if (root["seed"]) ex.seed = r.integer(root["seed"], "seed");

  if (!root["datasets"]) r.fail(root, "missing 'datasets' (a list of suites, phantoms or images)");
  const YAML::Node ds = root["datasets"];
  if (!ds.IsSequence() || ds.size() == 0) r.fail(ds, "'datasets' must be a non-empty list");
  for (const auto& item : ds) {
    DatasetSpec d;
    if (item.IsScalar()) {
      d.source = "suite";
      d.name = item.Scalar();
    } else {
      r.keys(item, "a dataset", {"suite", "phantom", "image", "truth", "segments", "grades"});
      int sources = !!item["suite"] + !!item["phantom"] + !!item["image"];
      if (sources != 1) r.fail(item, "a dataset names exactly one of suite, phantom or image");
      d.source = item["suite"] ? "suite" : item["phantom"] ? "phantom" : "image";
      d.name = r.text(item[d.source], d.source);
      if (d.source != "image" && (item["truth"] || item["segments"] || item["grades"]))
        r.fail(item, "truth, segments and grades belong to an 'image' dataset (phantoms bring their own)");
      if (item["truth"]) d.truth = r.text(item["truth"], "truth");
      if (item["segments"]) d.segments = r.text(item["segments"], "segments");
      if (item["grades"]) d.grades = r.text(item["grades"], "grades");
    }
    if (d.source != "image" && !Registry::instance().find(PluginKind::Phantom, d.name)) {
      std::string hint = closest_name(d.name, Registry::instance().names(PluginKind::Phantom));
      r.fail(item.IsScalar() ? item : item[d.source],
             fmt::format("unknown phantom or suite '{}'{}", d.name, hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
    }
    ex.datasets.push_back(d);
  }

  if (!root["pipeline"]) r.fail(root, "missing 'pipeline' (measure and params)");
  ex.pipeline = r.plugin_use(root["pipeline"], "pipeline", "measure", PluginKind::Measure);
  if (root["scoring"]) {
    ex.has_scoring = true;
    ex.scoring = r.plugin_use(root["scoring"], "scoring", "scorer", PluginKind::Scorer);
  }

  if (const YAML::Node sw = root["sweep"]) {
    r.keys(sw, "sweep", {"mode", "axes"});
    if (sw["mode"]) {
      ex.sweep_mode = r.text(sw["mode"], "mode");
      if (ex.sweep_mode != "grid" && ex.sweep_mode != "zip") r.fail(sw["mode"], fmt::format("sweep mode '{}' is not grid or zip", ex.sweep_mode));
    }
    if (sw["axes"]) {
      if (!sw["axes"].IsSequence()) r.fail(sw["axes"], "'axes' must be a list");
      for (const auto& ax : sw["axes"]) {
        r.keys(ax, "a sweep axis", {"param", "values", "from", "to", "step"});
        if (!ax["param"]) r.fail(ax, "a sweep axis needs 'param'");
        SweepAxis a;
        std::string p = r.text(ax["param"], "param");
        a.target = "pipeline";
        if (p.rfind("scoring.", 0) == 0) {
          if (!ex.has_scoring) r.fail(ax["param"], "sweeps a scoring parameter but there is no 'scoring' section");
          a.target = "scoring";
          p = p.substr(8);
        } else if (p.rfind("pipeline.", 0) == 0) {
          p = p.substr(9);
        }
        a.param = p;
        const PluginUse& use = a.target == "scoring" ? ex.scoring : ex.pipeline;
        const auto& schema = use.params.schema();
        auto it = std::find_if(schema.begin(), schema.end(), [&](auto& s) { return s.name == p; });
        if (it == schema.end()) {
          std::vector<std::string> names;
          for (const auto& s : schema) names.push_back(s.name);
          std::string hint = closest_name(p, names);
          r.fail(ax["param"], fmt::format("{} has no parameter '{}'{}", use.plugin, p, hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
        }
        if (ax["values"]) {
          if (ax["from"] || ax["to"] || ax["step"]) r.fail(ax, "give either values or from/to/step, not both");
          if (!ax["values"].IsSequence() || ax["values"].size() == 0) r.fail(ax["values"], "'values' must be a non-empty list");
          for (const auto& v : ax["values"]) a.values.push_back(r.param(*it, v));
        } else {
          if (!ax["from"] || !ax["to"] || !ax["step"]) r.fail(ax, "a sweep axis needs 'values' or all of from, to, step");
          const double from = r.number(ax["from"], "from"), to = r.number(ax["to"], "to"), step = r.number(ax["step"], "step");
          if (step <= 0 || to < from) r.fail(ax["step"], "need step > 0 and to >= from");
          long count = std::lround(std::floor((to - from) / step + 1e-9)) + 1;
          if (count > 10000) r.fail(ax["step"], "the range gives more than 10000 values");
          for (long i = 0; i < count; ++i) {
            double v = from + static_cast<double>(i) * step;
            try {
              a.values.push_back(parse_param(*it, fmt::format("{:.12g}", v)));
            } catch (const ParamProblem& pr) {
              r.fail(ax, fmt::format("{}: {}", pr.key, pr.message));
            }
          }
        }
        ex.axes.push_back(std::move(a));
      }
    }
    if (ex.sweep_mode == "zip")
      for (const auto& a : ex.axes)
        if (a.values.size() != ex.axes.front().values.size())
          r.fail(sw["axes"], "zip sweep axes must all have the same number of values");
  }

  if (const YAML::Node out = root["outputs"]) {
    r.keys(out, "outputs", {"table", "save_maps", "report"});
    if (const YAML::Node t = out["table"]) {
      r.keys(t, "outputs.table", {"column", "rows"});
      if (t["column"]) {
        ex.outputs.table_column = r.text(t["column"], "column");
        bool swept = std::any_of(ex.axes.begin(), ex.axes.end(), [&](auto& a) {
          return a.param == ex.outputs.table_column || "scoring." + a.param == ex.outputs.table_column;
        });
        if (!swept && ex.outputs.table_column != "dataset")
          r.fail(t["column"], fmt::format("table column '{}' is neither a swept parameter nor 'dataset'", ex.outputs.table_column));
      }
      if (t["rows"]) ex.outputs.table_rows = r.texts(t["rows"], "rows");
    }
    if (out["save_maps"]) ex.outputs.save_maps = r.boolean(out["save_maps"], "save_maps");
    if (out["report"]) ex.outputs.report = r.boolean(out["report"], "report");
  }
  return ex;
}
}  // namespace

Experiment load_experiment(const std::string& path) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) throw usage_error(path, "no such file");
  if (fs::is_directory(path)) throw usage_error(path, "is a directory, expected an experiment .yaml file");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_experiment(ss.str(), path);
}

}  // namespace stenomap
