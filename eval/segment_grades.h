#pragma once
// Reference stenosis grades per coronary segment (percent diameter reduction), read
// from JSON in either form:
//   {"segments": [{"id": 3, "name": "pLAD", "reference_grade": 70}, ...]}   (the phantom format;
//                 "reference_grade_percent" is accepted for "reference_grade", other keys ignored)
//   {"3": 70, "5": 20}                                                    (segment id -> grade)
// Ids are positive integers (the values of the segments volume), grades in [0, 100]. A
// "segments" entry without a grade is an ungraded segment (not scored); a list with no
// grade at all is an error.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stenomap::eval {

struct SegmentGrade {
  int id = 0;
  std::string name;  // may be empty
  double grade = 0;  // percent
};

struct SegmentGrades {
  std::vector<SegmentGrade> segments;  // ascending id, each id once
};

// Throws a runtime error naming `source` and the offending entry.
SegmentGrades parse_segment_grades(const nlohmann::json& doc, const std::string& source);
SegmentGrades read_segment_grades(const std::string& path);

}  // namespace stenomap::eval
