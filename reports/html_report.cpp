#include "reports/html_report.h"

#include <fmt/format.h>

#include "reports/base64.h"
#include "reports/svg_writer.h"

namespace stenomap {

namespace {

const char* const kStyle = R"(body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.8em}
table{border-collapse:collapse;margin:.8em 0}th,td{border:1px solid #bbb;padding:.25em .6em}
td{text-align:right}td:first-child{text-align:left}th{background:#f0f0f0}caption{font-weight:bold;text-align:left;padding:.3em 0}
figure{margin:1em 0}figcaption{color:#555;font-size:.9em}img{max-width:100%;border:1px solid #ddd}
pre{background:#f6f6f6;padding:.8em;overflow-x:auto;font-size:.85em}dt{font-weight:bold}dd{margin:0 0 .4em 1.5em})";

std::string html_table(const Table& t) {
  std::string s = "<table>\n";
  if (!t.title.empty()) s += "<caption>" + xml_escape(t.title) + "</caption>\n";
  s += "<tr>";
  for (const auto& h : t.header) s += "<th>" + xml_escape(h) + "</th>";
  s += "</tr>\n";
  for (const auto& row : t.rows) {
    s += "<tr>";
    for (const auto& cell : row) s += "<td>" + xml_escape(cell) + "</td>";
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

std::string plots_section(const ReportContent& c) {
  std::string s;
  for (const auto& p : c.plots)
    s += fmt::format("<figure>\n{}<figcaption>{}</figcaption>\n</figure>\n", p.svg, xml_escape(p.caption));
  return s;
}

std::string figures_section(const ReportContent& c) {
  std::string s;
  for (const auto& f : c.figures)
    s += fmt::format("<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{0}</figcaption></figure>\n",
                     xml_escape(f.path), base64_encode(f.png));
  return s;
}

// Per dataset: its lesion table, the CPR thumbnail, the diameter profiles.
std::string lesions_section(const ReportContent& c) {
  std::string s;
  for (const auto& d : c.lesions) {
    s += "<h3>" + xml_escape(d.dataset) + "</h3>\n";
    if (d.table.rows.empty()) s += "<p>No lesion.</p>\n";
    else s += html_table(d.table);
    if (!d.cpr.png.empty())
      s += fmt::format("<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{0}: straightened CPR of the "
                       "branches with lesions</figcaption></figure>\n",
                       xml_escape(d.dataset), base64_encode(d.cpr.png));
    for (const auto& p : d.profiles) s += "<figure>" + p.svg + "<figcaption>" + xml_escape(p.caption) + "</figcaption></figure>\n";
  }
  return s;
}

std::string provenance_section(const ReportContent& c) {
  std::string s = "<dl>\n";
  for (const auto& [key, value] : c.facts) s += fmt::format("<dt>{}</dt><dd>{}</dd>\n", xml_escape(key), xml_escape(value));
  return s + "</dl>\n<p>Resolved experiment:</p>\n<pre>" + xml_escape(c.config) + "</pre>\n";
}

}  // namespace

std::string html_report(const ReportContent& c) {
  std::string s = fmt::format("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>\n{}\n</style>\n</head>\n<body>\n<h1>{}</h1>\n",
                              xml_escape(c.title), kStyle, xml_escape(c.title));
  if (!c.description.empty()) s += "<p>" + xml_escape(c.description) + "</p>\n";
  s += "<h2>Experiment tables</h2>\n";
  for (const auto& t : c.tables) s += html_table(t);
  if (!c.plots.empty()) s += "<h2>Plots</h2>\n" + plots_section(c);
  if (!c.figures.empty()) s += "<h2>Figures</h2>\n" + figures_section(c);
  if (!c.lesions.empty()) s += "<h2>Lesions</h2>\n" + lesions_section(c);
  s += "<h2>Per dataset</h2>\n" + html_table(c.first_point);
  s += "<h2>Provenance</h2>\n" + provenance_section(c);
  return s + "</body>\n</html>\n";
}

}  // namespace stenomap
