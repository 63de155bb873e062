// Segment-grade JSON (eval/segment_grades.h), through the file reader.
#include "eval/segment_grades.h"
#include "framework/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  stenomap::fuzz::InputFile f(data, size, ".json");
  try {
    stenomap::eval::read_segment_grades(f.path());
  } catch (const stenomap::Error&) {
  }
  return 0;
}
