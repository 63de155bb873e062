// stenomap score <map> --truth <truth> [--segments <seg> --grades <json>] [--json out.json]:
// scores a [0,1] map with the `regions` (eq. 3.15) and `segments` (eq. 3.16-3.17)
// scorer plugins, and optionally a FROC over a list of thresholds.
#include <fmt/format.h>

#include <optional>

#include "eval/froc.h"
#include "eval/scorer.h"
#include "eval/input_files.h"
#include "app/command.h"
#include "framework/registry/registry.h"
#include "framework/util/error.h"
#include "framework/util/results.h"

namespace stenomap::cli {

namespace {

struct ScoreOptions {
  std::string map, truth, segments, grades, json;
  std::optional<std::string> threshold, connectivity, min_size, tolerance_mm, truth_regions, assign;
  std::vector<double> froc_thresholds;
  double froc_fp_limit = 10;
};

// The declared parameters of scorer `name` with the options given on the command line.
ParamSet scorer_params(const std::string& name, const ScoreOptions& o) {
  ParamSet p = Registry::instance().resolve(PluginKind::Scorer, name, {});
  auto apply = [&](const char* option, const char* key, const std::optional<std::string>& value) {
    if (!value || !p.has(key)) return;
    try {
      p.set_text(key, *value);
    } catch (const ParamProblem& e) {
      throw usage_error(option, e.message);
    }
  };
  apply("--threshold", "threshold", o.threshold);
  apply("--connectivity", "connectivity", o.connectivity);
  apply("--min-size", "min_size", o.min_size);
  apply("--tolerance-mm", "tolerance_mm", o.tolerance_mm);
  apply("--truth-regions", "truth_regions", o.truth_regions);
  apply("--assign", "assign", o.assign);
  return p;
}

std::unique_ptr<eval::Scorer> make_scorer(const std::string& name, const ParamSet& p) {
  return Registry::instance().factory<eval::ScorerFactory>(PluginKind::Scorer, name)(p);
}

eval::Froc single_dataset_froc(const ScoreOptions& o, const ParamSet& region_params, const Volume<float>& map,
                               const Volume<uint8_t>& truth) {
  const eval::RegionScoreOptions r = eval::region_score_options(region_params);
  const eval::RegionTruth prepared(truth, r.tolerance_mm, r.truth_regions, r.detection.connectivity);
  return eval::compute_froc({{&map, &prepared}}, o.froc_thresholds, r.detection, o.froc_fp_limit);
}

// A ratio with three decimals, or "undefined" for null (0/0).
std::string ratio_text(const nlohmann::json& v) { return v.is_null() ? "undefined" : fmt::format("{:.3f}", v.get<double>()); }

void print_summary(const nlohmann::json& r) {
  if (r.contains("regions"))
    fmt::print("regions:  threshold {:g}  E_FP {}  E_FN {}  ({} detected, {} of {} truth regions found)\n",
               r["threshold"].get<double>(), r["E_FP"].get<int64_t>(), r["E_FN"].get<int64_t>(),
               r["detected_count"].get<int64_t>(), r["truth_detected"].get<int64_t>(), r["truth_count"].get<int64_t>());
  if (r.contains("segments"))
    fmt::print("segments: TP {}  FP {}  FN {}  TN {}  sensitivity {}  ppv {}\n", r["TP"].get<int64_t>(),
               r["FP"].get<int64_t>(), r["FN"].get<int64_t>(), r["TN"].get<int64_t>(), ratio_text(r["sensitivity"]),
               ratio_text(r["ppv"]));
  if (r.contains("froc"))
    fmt::print("FROC:     {} thresholds, area up to {:g} FP per dataset: {}\n", r["froc"]["points"].size(),
               r["froc"]["fp_limit"].get<double>(), ratio_text(r["froc"]["area"]));
}

int run_score(ScoreOptions o) {
  // The map's own detection threshold, when its sidecar records one.
  if (!o.threshold)
    if (const auto t = sidecar_t_constrict(o.map)) o.threshold = fmt::format("{}", *t);
  if (o.truth.empty() && o.segments.empty()) throw usage_error("score", "give --truth, or --segments with --grades");
  if (o.segments.empty() != o.grades.empty()) throw usage_error("--segments", "--segments and --grades go together");
  if (!o.froc_thresholds.empty() && o.truth.empty()) throw usage_error("--froc", "a FROC needs --truth");
  if (!(o.froc_fp_limit > 0)) throw usage_error("--froc-fp-limit", "must be > 0");
  const ParamSet region_params = scorer_params("regions", o), segment_params = scorer_params("segments", o);
  auto region_scorer = make_scorer("regions", region_params);
  auto segment_scorer = make_scorer("segments", segment_params);

  eval::ScoreInput in;
  in.map_name = o.map;
  const Volume<float> map = eval::read_unit_map(o.map);
  in.map = &map;
  nlohmann::json result{{"inputs", {{"map", o.map}}}}, config{{"command", "score"}};
  Volume<uint8_t> truth;
  if (!o.truth.empty()) {
    truth = eval::read_labels<uint8_t>(o.truth);
    in.truth = &truth;
    in.truth_name = o.truth;
    eval::Score s = region_scorer->score(in);
    result.update(s.metrics);
    result["regions"] = s.detail;
    result["inputs"]["truth"] = o.truth;
    config["regions"] = region_params.to_json();
  }
  Volume<uint16_t> segments;
  eval::SegmentGrades grades;
  if (!o.segments.empty()) {
    segments = eval::read_labels<uint16_t>(o.segments);
    grades = eval::read_segment_grades(o.grades);
    in.segments = &segments;
    in.segments_name = o.segments;
    in.grades = &grades;
    eval::Score s = segment_scorer->score(in);
    result.update(s.metrics);
    result["segments"] = s.detail;
    result["inputs"]["segments"] = o.segments;
    result["inputs"]["grades"] = o.grades;
    config["segments"] = segment_params.to_json();
  }
  if (!o.froc_thresholds.empty()) {
    result["froc"] = single_dataset_froc(o, region_params, map, truth).to_json();
    config["froc"] = {{"thresholds", o.froc_thresholds}, {"fp_limit", o.froc_fp_limit}};
  }
  print_summary(result);
  if (!o.json.empty()) {
    write_result_json(o.json, result, config);
    fmt::print(stderr, "wrote {}\n", o.json);
  }
  return 0;
}

}  // namespace

Command score_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("score", "Score a [0,1] map against truth regions (E_FP, E_FN) and segment grades (sensitivity, PPV)");
  set_example(app, "stenomap score map.mha --truth truth.mha --segments segments.mha --grades grades.json --json score.json");
  auto o = std::make_shared<ScoreOptions>();
  app->add_option("map", o->map, "Map to score (float in [0,1], or 8-bit 0..255)")->required()->type_name("MAP");
  app->add_option("--truth", o->truth, "Truth label volume (0 = background, 1..n = regions)")->type_name("FILE");
  app->add_option("--segments", o->segments, "Segment label volume (0 = none, id = segment)")->type_name("FILE");
  app->add_option("--grades", o->grades, "Reference grades JSON: {\"segments\": [{\"id\", \"reference_grade\"}]} (the phantom JSON) or {id: grade}")->type_name("JSON");
  app->add_option("--threshold", o->threshold, "Detection threshold: a voxel is detected when map > T (default: the T_constrict of the map's .json sidecar, else of the classification)")->type_name("T");
  app->add_option("--connectivity", o->connectivity, "Region connectivity: 6, 18 or 26 (default 26)")->type_name("6|18|26");
  app->add_option("--min-size", o->min_size, "Drop detected regions smaller than this many voxels (default 1)")->type_name("N");
  app->add_option("--tolerance-mm", o->tolerance_mm, "A detection within this distance touches a truth region or segment (default 0)")->type_name("MM");
  app->add_option("--truth-regions", o->truth_regions, "labels (one region per label value, default) or components")->type_name("labels|components");
  app->add_option("--assign", o->assign, "A region lies in the segment of its peak voxel (peak, default) or in every segment it covers (any)")->type_name("peak|any");
  app->add_option("--froc", o->froc_thresholds, "Also compute a FROC over these thresholds (comma separated)")->delimiter(',')->type_name("T1,T2,...");
  app->add_option("--froc-fp-limit", o->froc_fp_limit, "FROC area up to this many false positives per dataset")->capture_default_str()->type_name("F");
  app->add_option("--json", o->json, "Write the full result with provenance to this JSON file")->type_name("FILE");
  return {app, [o] { return run_score(*o); }};
}

STENOMAP_REGISTER_COMMAND(score, 40, score_command);

}  // namespace stenomap::cli
