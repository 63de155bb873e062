#pragma once
// report.html: one self-contained page (inline CSS, plots as inline SVG, figures as
// base64 PNG data URIs; no scripts, no external files).
#include <string>

#include "reports/report_content.h"

namespace stenomap {

std::string html_report(const ReportContent& content);

}  // namespace stenomap
