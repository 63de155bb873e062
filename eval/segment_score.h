#pragma once
// Per-segment detection, eq. (3.16)-(3.17), in the style of the MICCAI 2012 coronary
// stenosis challenge:
//   Sensitivity = TP / (TP + FN)      (3.16)
//   PPV         = TP / (TP + FP)      (3.17)
// A segment is positive in the reference when its grade is >= 50 %, and positive for
// the algorithm when a detected region lies in it. "Lies in":
//   assign = peak (default): the region's peak voxel carries the segment's label; when
//            the peak voxel is unlabelled, the nearest labelled voxel within
//            tolerance_mm of it decides (none: the region lies in no segment);
//   assign = any:  any voxel of the region carries the segment's label (no tolerance).
// Only the segments listed in the grades are scored; detections in unlisted segments
// are reported, not counted. A ratio with a zero denominator is undefined (null in JSON).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/detection.h"
#include "eval/segment_grades.h"

namespace stenomap::eval {

constexpr double kPositiveGradePercent = 50;

enum class SegmentAssignment { Peak, Any };
SegmentAssignment segment_assignment_from_string(const std::string& s);  // "peak" or "any"
const char* to_string(SegmentAssignment a);

struct SegmentScoreOptions {
  DetectionOptions detection;
  SegmentAssignment assign = SegmentAssignment::Peak;
  double tolerance_mm = 0;
};

struct SegmentOutcome {
  SegmentGrade reference;
  bool reference_positive = false, algorithm_positive = false;
  std::vector<int> regions;  // ids of the detected regions lying in it
  const char* outcome() const;  // "TP", "FP", "FN" or "TN"
};

struct SegmentScore {
  double threshold = 0;
  int64_t tp = 0, fp = 0, fn = 0, tn = 0;
  std::vector<SegmentOutcome> segments;
  int64_t regions_outside_segments = 0;  // detected regions lying in no segment
  std::vector<int> unscored_segments;    // ungraded segment ids holding a detection

  std::optional<double> sensitivity() const;  // (3.16)
  std::optional<double> ppv() const;          // (3.17)
  std::optional<double> specificity() const;  // TN / (TN + FP)
  nlohmann::json to_json() const;
};

// The segments volume (0 = no segment) must be on the detection's grid.
SegmentScore score_segments(const Detection& detection, const Volume<uint16_t>& segments, const SegmentGrades& grades,
                            const SegmentScoreOptions& options);
SegmentScore score_segments(const Volume<float>& map, const Volume<uint16_t>& segments, const SegmentGrades& grades,
                            const SegmentScoreOptions& options);

}  // namespace stenomap::eval
