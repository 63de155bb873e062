#pragma once
// The report's lesion section (`stenomap report DIR --lesions LESIONS_DIR`): per dataset,
// from LESIONS_DIR/<dataset>.json (the files of `stenomap lesions -o LESIONS_DIR/<dataset>.json`,
// whose "input" names the CT), its lesion table, a CPR thumbnail of the branches with
// lesions (framework/render/cpr_reading.h) and each such branch's diameter profile.
#include <string>
#include <vector>

#include "reports/report_content.h"

namespace stenomap {

// Runtime errors name the lesions file or the CT it names; an empty folder is an error.
std::vector<ReportLesions> lesion_sections(const std::string& lesions_dir);

}  // namespace stenomap
