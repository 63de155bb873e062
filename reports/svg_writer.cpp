#include "reports/svg_writer.h"

#include <fmt/format.h>

namespace stenomap {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgWriter::SvgWriter(double width, double height) : width_(width), height_(height) {}

void SvgWriter::line(Point2 a, Point2 b, const std::string& attributes) {
  body_ += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" {}/>\n", a.x, a.y, b.x, b.y, attributes);
}

void SvgWriter::rect(Point2 corner, double width, double height, const std::string& attributes) {
  body_ += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" {}/>\n", corner.x, corner.y, width,
                       height, attributes);
}

void SvgWriter::polyline(const std::vector<Point2>& points, const std::string& label, const std::string& attributes) {
  std::string coords;
  for (const Point2& p : points) coords += fmt::format("{}{:.2f},{:.2f}", coords.empty() ? "" : " ", p.x, p.y);
  body_ += fmt::format("<polyline data-series=\"{}\" points=\"{}\" {}/>\n", xml_escape(label), coords, attributes);
}

void SvgWriter::circle(Point2 centre, double radius, const std::string& tooltip, const std::string& attributes) {
  body_ += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" {}><title>{}</title></circle>\n", centre.x, centre.y,
                       radius, attributes, xml_escape(tooltip));
}

void SvgWriter::text(Point2 at, const std::string& text, const std::string& attributes) {
  body_ += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" {}>{}</text>\n", at.x, at.y, attributes, xml_escape(text));
}

std::string SvgWriter::str() const {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n{2}</svg>\n",
      width_, height_, body_);
}

}  // namespace stenomap
