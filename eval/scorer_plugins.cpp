// The `regions` (eq. 3.15) and `segments` (eq. 3.16-3.17) scorer plugins.
#include "eval/grid_check.h"
#include "eval/optional_json.h"
#include "eval/scorer.h"
#include "framework/util/conventions.h"
#include "framework/registry/registry.h"
#include "framework/util/error.h"

namespace stenomap::eval {

namespace {

// The detection parameters both scorers declare.
ParamSchema detection_params() {
  return {float_param("threshold", kDefaultTConstrict, 0.0, 1.0, "", "a voxel is detected when map > threshold (strictly); default T_constrict"),
          int_param("connectivity", 26, 6, 26, "", "voxel connectivity of regions: 6, 18 or 26"),
          int_param("min_size", 1, 1, std::nullopt, "voxels", "detected regions smaller than this are dropped"),
          float_param("tolerance_mm", 0.0, 0.0, 20.0, "mm", "a detection this close to a truth region or segment touches it")};
}

DetectionOptions detection_options(const ParamSet& p) {
  return {p.get_float("threshold"), connectivity_from_int(p.get_int("connectivity")), p.get_int("min_size")};
}

}  // namespace

RegionScoreOptions region_score_options(const ParamSet& p) {
  return {detection_options(p), p.get_float("tolerance_mm"), truth_region_mode_from_string(p.get_string("truth_regions"))};
}

SegmentScoreOptions segment_score_options(const ParamSet& p) {
  return {detection_options(p), segment_assignment_from_string(p.get_string("assign")), p.get_float("tolerance_mm")};
}

namespace {

const Volume<float>& require_map(const ScoreInput& in) {
  if (!in.map) throw usage_error("scoring", "no map to score");
  return *in.map;
}

class RegionScorer : public Scorer {
 public:
  explicit RegionScorer(const ParamSet& p) : options_(region_score_options(p)) {}

  Score score(const ScoreInput& in) const override {
    const Volume<float>& map = require_map(in);
    if (!in.truth) throw usage_error("scoring", "the regions scorer needs a truth label volume");
    require_same_grid(map.geometry(), in.map_name, in.truth->geometry(), in.truth_name);
    RegionScore s = score_regions(map, *in.truth, options_);
    return {{{"threshold", s.threshold},
             {"E_FP", s.e_fp},
             {"E_FN", s.e_fn},
             {"detected_count", s.detected.size()},
             {"truth_count", s.truth.size()},
             {"truth_detected", s.truth_detected()}},
            s.to_json()};
  }

 private:
  RegionScoreOptions options_;
};

class SegmentScorer : public Scorer {
 public:
  explicit SegmentScorer(const ParamSet& p) : options_(segment_score_options(p)) {}

  Score score(const ScoreInput& in) const override {
    const Volume<float>& map = require_map(in);
    if (!in.segments || !in.grades) throw usage_error("scoring", "the segments scorer needs a segments volume and grades");
    require_same_grid(map.geometry(), in.map_name, in.segments->geometry(), in.segments_name);
    SegmentScore s = score_segments(map, *in.segments, *in.grades, options_);
    return {{{"threshold", s.threshold},
             {"TP", s.tp},
             {"FP", s.fp},
             {"FN", s.fn},
             {"TN", s.tn},
             {"sensitivity", optional_json(s.sensitivity())},
             {"ppv", optional_json(s.ppv())}},
            s.to_json()};
  }

 private:
  SegmentScoreOptions options_;
};

ParamSchema region_params() {
  ParamSchema s = detection_params();
  s.push_back(choice_param("truth_regions", "labels", {"labels", "components"},
                           "a truth region is one label value, or one connected component of a label"));
  return s;
}

ParamSchema segment_params() {
  ParamSchema s = detection_params();
  s.push_back(choice_param("assign", "peak", {"peak", "any"},
                           "a region lies in the segment of its peak voxel, or in every segment it covers"));
  return s;
}

template <class S>
ScorerFactory factory_of() {
  return [](const ParamSet& p) -> std::unique_ptr<Scorer> { return std::make_unique<S>(p); };
}

}  // namespace

STENOMAP_REGISTER_PLUGIN(regions_scorer,
                         (PluginInfo{PluginKind::Scorer, "regions",
                                     "E_FP and E_FN over connected regions of map > threshold against truth labels, eq. (3.15)",
                                     region_params()}),
                         factory_of<RegionScorer>());
STENOMAP_REGISTER_PLUGIN(segments_scorer,
                         (PluginInfo{PluginKind::Scorer, "segments",
                                     "per-segment sensitivity and PPV against reference grades >= 50 %, eq. (3.16)-(3.17)",
                                     segment_params()}),
                         factory_of<SegmentScorer>());

}  // namespace stenomap::eval
