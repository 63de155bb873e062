#pragma once
// A small SVG writer: shapes and text appended in drawing order. Coordinates are
// printed with two decimals, so the same drawing gives the same bytes on every run.
// Attributes are passed as raw attribute text, e.g. R"(stroke="#d62728" fill="none")".
#include <string>
#include <vector>

namespace stenomap {

// Text with &, <, >, " escaped, safe inside XML/HTML elements and attribute values.
std::string xml_escape(const std::string& text);

struct Point2 {
  double x = 0, y = 0;
};

class SvgWriter {
 public:
  SvgWriter(double width, double height);
  void line(Point2 a, Point2 b, const std::string& attributes);
  void rect(Point2 corner, double width, double height, const std::string& attributes);
  // `label` goes into a data-series attribute (lets readers and tests find the series).
  void polyline(const std::vector<Point2>& points, const std::string& label, const std::string& attributes);
  // A marker whose `tooltip` shows on hover.
  void circle(Point2 centre, double radius, const std::string& tooltip, const std::string& attributes);
  void text(Point2 at, const std::string& text, const std::string& attributes);
  // The whole document, a standalone <svg> element.
  std::string str() const;

 private:
  double width_, height_;
  std::string body_;
};

}  // namespace stenomap
