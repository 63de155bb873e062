#pragma once
// The report of a sweep folder: <dir>/report.html (self-contained) and <dir>/report.md
// with its plots in <dir>/plots/*.svg, every file written atomically. Deterministic:
// the same folder gives the same bytes (the date shown is the sweep's, from
// summary.json). Throws stenomap runtime errors naming a missing or malformed input,
// before anything is written.
#include <string>
#include <vector>

namespace stenomap {

// `compare`: other sweep folders whose FROC curves are drawn on this report's FROC plot
// (e.g. the seed's map and the lumen-profile detector over the same suite).
// `lesions_dir`: the <dataset>.json files of `stenomap lesions` for the lesion section
// ("": none); their CPR thumbnails go to <dir>/lesions/, their profiles to <dir>/plots/.
void write_report(const std::string& dir, const std::vector<std::string>& compare = {}, const std::string& lesions_dir = "");

}  // namespace stenomap
