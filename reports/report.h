#pragma once
// The report of a sweep folder: <dir>/report.html (self-contained) and <dir>/report.md
// with its plots in <dir>/plots/*.svg, every file written atomically. Deterministic:
// the same folder gives the same bytes (the date shown is the sweep's, from
// summary.json). Throws stenomap runtime errors naming a missing or malformed input,
// before anything is written.
#include <string>

namespace stenomap {

void write_report(const std::string& dir);

}  // namespace stenomap
