#pragma once
// Image headers checked before ITK reads them: some malformed headers make ITK's readers
// loop or allocate without end (NDims = -1 with three sizes hung `stenomap info`). For
// MetaImage (.mha, .mhd) and NRRD (.nrrd, .nhdr) files, the text header is read with a
// limit (kMaxHeaderBytes, kMaxHeaderLines) and must say:
//   MetaImage: NDims an integer in [2, 4]; DimSize NDims integers in [1, 2^31 - 1];
//              ElementSpacing / ElementSize, when present, NDims finite numbers > 0;
//   NRRD:      a "NRRD000n" magic line; dimension an integer in [2, 4]; sizes that many
//              integers in [1, 2^31 - 1]; spacings, when present, finite (or nan for a
//              non-spatial axis) numbers, none <= 0.
// Anything else is one runtime_error naming the file and the key and what was expected.
// Other formats pass unchecked (ITK's NIfTI reader checks its fixed binary header).
#include <string>

namespace stenomap {

constexpr size_t kMaxHeaderBytes = 64 * 1024;
constexpr size_t kMaxHeaderLines = 512;

void check_image_header(const std::string& path);

}  // namespace stenomap
