#include "eval/segment_score.h"

#include <algorithm>
#include <map>
#include <set>

#include "eval/grid_check.h"
#include "eval/optional_json.h"
#include "eval/physical_ball.h"
#include "framework/util/error.h"

namespace stenomap::eval {

SegmentAssignment segment_assignment_from_string(const std::string& s) {
  if (s == "peak") return SegmentAssignment::Peak;
  if (s == "any") return SegmentAssignment::Any;
  throw usage_error("assign", "expected peak or any, got '" + s + "'");
}

const char* to_string(SegmentAssignment a) { return a == SegmentAssignment::Peak ? "peak" : "any"; }

const char* SegmentOutcome::outcome() const {
  if (reference_positive) return algorithm_positive ? "TP" : "FN";
  return algorithm_positive ? "FP" : "TN";
}

namespace {

std::optional<double> ratio(int64_t num, int64_t den) {
  if (den == 0) return std::nullopt;
  return static_cast<double>(num) / static_cast<double>(den);
}

// The segment holding a region's peak voxel, else the nearest labelled voxel within the
// tolerance ball (sorted by distance), else 0.
uint16_t segment_at_peak(const DetectedRegion& r, const Volume<uint16_t>& seg, const std::vector<BallOffset>& ball) {
  for (const BallOffset& o : ball) {
    const int64_t x = r.peak_voxel[0] + o.dx, y = r.peak_voxel[1] + o.dy, z = r.peak_voxel[2] + o.dz;
    if (seg.inside(x, y, z) && seg(x, y, z)) return seg(x, y, z);
  }
  return 0;
}

// For each detected region, the segment ids it lies in.
std::vector<std::set<uint16_t>> segments_of_regions(const Detection& d, const Volume<uint16_t>& seg,
                                                    const SegmentScoreOptions& o) {
  std::vector<std::set<uint16_t>> in(d.regions.size());
  if (o.assign == SegmentAssignment::Peak) {
    const std::vector<BallOffset> ball = physical_ball(o.tolerance_mm, seg.geometry().spacing);
    for (size_t i = 0; i < d.regions.size(); ++i)
      if (uint16_t s = segment_at_peak(d.regions[i], seg, ball)) in[i].insert(s);
    return in;
  }
  const RunImage& r = d.components.runs;
  for (int64_t row = 0; row + 1 < static_cast<int64_t>(r.row_start.size()); ++row)
    for (uint64_t i = r.row_start[row]; i < r.row_start[row + 1]; ++i) {
      const int region = d.region_of_component[d.components.run_component[i]];
      if (region < 0) continue;
      const uint16_t* line = seg.data() + static_cast<size_t>(row) * static_cast<size_t>(seg.nx());
      for (int32_t x = r.runs[i].x_begin; x < r.runs[i].x_end; ++x)
        if (line[x]) in[region].insert(line[x]);
    }
  return in;
}

}  // namespace

SegmentScore score_segments(const Detection& d, const Volume<uint16_t>& seg, const SegmentGrades& grades,
                            const SegmentScoreOptions& o) {
  require_same_grid(d.geometry, "the map", seg.geometry(), "the segments");
  if (!(o.tolerance_mm >= 0)) throw usage_error("tolerance_mm", "must be >= 0");
  SegmentScore s;
  s.threshold = d.options.threshold;
  std::map<int, size_t> index;  // segment id -> entry
  for (const SegmentGrade& g : grades.segments) {
    index[g.id] = s.segments.size();
    s.segments.push_back({g, g.grade >= kPositiveGradePercent, false, {}});
  }
  std::set<int> unscored;
  const auto in = segments_of_regions(d, seg, o);
  for (size_t r = 0; r < in.size(); ++r) {
    if (in[r].empty()) ++s.regions_outside_segments;
    for (uint16_t id : in[r]) {
      auto it = index.find(id);
      if (it == index.end()) {
        unscored.insert(id);
        continue;
      }
      s.segments[it->second].algorithm_positive = true;
      s.segments[it->second].regions.push_back(d.regions[r].id);
    }
  }
  s.unscored_segments.assign(unscored.begin(), unscored.end());
  for (const SegmentOutcome& e : s.segments) {
    s.tp += e.reference_positive && e.algorithm_positive;
    s.fn += e.reference_positive && !e.algorithm_positive;
    s.fp += !e.reference_positive && e.algorithm_positive;
    s.tn += !e.reference_positive && !e.algorithm_positive;
  }
  return s;
}

SegmentScore score_segments(const Volume<float>& map, const Volume<uint16_t>& seg, const SegmentGrades& grades,
                            const SegmentScoreOptions& o) {
  return score_segments(detect_regions(map, o.detection), seg, grades, o);
}

std::optional<double> SegmentScore::sensitivity() const { return ratio(tp, tp + fn); }
std::optional<double> SegmentScore::ppv() const { return ratio(tp, tp + fp); }
std::optional<double> SegmentScore::specificity() const { return ratio(tn, tn + fp); }

nlohmann::json SegmentScore::to_json() const {
  nlohmann::json list = nlohmann::json::array();
  for (const SegmentOutcome& e : segments)
    list.push_back({{"id", e.reference.id},
                    {"name", e.reference.name},
                    {"reference_grade", e.reference.grade},
                    {"reference_positive", e.reference_positive},
                    {"algorithm_positive", e.algorithm_positive},
                    {"outcome", e.outcome()},
                    {"regions", e.regions}});
  return {{"threshold", threshold},
          {"TP", tp},
          {"FP", fp},
          {"FN", fn},
          {"TN", tn},
          {"sensitivity", optional_json(sensitivity())},
          {"ppv", optional_json(ppv())},
          {"specificity", optional_json(specificity())},
          {"regions_outside_segments", regions_outside_segments},
          {"unscored_segments", unscored_segments},
          {"segments", list}};
}

}  // namespace stenomap::eval
