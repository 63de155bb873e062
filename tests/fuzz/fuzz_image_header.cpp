// Image headers through the project's header check (framework/io/header_check.h), the
// stage that stands between a file and ITK's MetaImage and NRRD readers. The first byte
// picks the extension. (ITK itself is not under this fuzzer: Debian's ITK 5.2 headers do
// not build with clang.)
#include "framework/io/header_check.h"
#include "framework/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const char* ext = (data[0] & 1) ? ".nrrd" : ".mha";
  stenomap::fuzz::InputFile f(data + 1, size - 1, ext);
  try {
    stenomap::check_image_header(f.path());
  } catch (const stenomap::Error&) {
  }
  return 0;
}
