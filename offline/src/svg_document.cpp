#include <cstdio>
#include <offline/svg_document.hpp>

namespace birp::offline {

namespace {

std::string number(double v) {
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.2f", v);
  return buffer.data();
}

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '&') {
      out += "&amp;";
    } else if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '"') {
      out += "&quot;";
    } else {
      out += c;
    }
  }
  return out;
}

std::string attributes(const SvgStyle& s) {
  std::string out = " stroke=\"" + s.stroke + "\" fill=\"" + s.fill + "\" stroke-width=\"" +
                    number(s.width) + "\"";
  if (s.opacity < 1.0) out += " opacity=\"" + number(s.opacity) + "\"";
  if (s.dashed) out += " stroke-dasharray=\"5,3\"";
  return out;
}

}  // namespace

SvgDocument::SvgDocument(double width, double height) : width_(width), height_(height) {}

void SvgDocument::polyline(const std::vector<Eigen::Vector2d>& points, const SvgStyle& style,
                           bool closed) {
  body_ += closed ? "<polygon points=\"" : "<polyline points=\"";
  for (const Eigen::Vector2d& p : points) {
    // Appended piece by piece: GCC 12 -O2 misreports `a + "," + b` here as overlapping
    // (-Wrestrict).
    body_ += number(p.x());
    body_ += ',';
    body_ += number(p.y());
    body_ += ' ';
  }
  body_ += '"';
  body_ += attributes(style);
  body_ += " stroke-linejoin=\"round\"/>\n";
}

void SvgDocument::circle(const Eigen::Vector2d& center, double radius, const SvgStyle& style) {
  body_ += "<circle cx=\"" + number(center.x()) + "\" cy=\"" + number(center.y()) + "\" r=\"" +
           number(radius) + "\"" + attributes(style) + "/>\n";
}

void SvgDocument::rect(double x, double y, double width, double height, const SvgStyle& style) {
  body_ += "<rect x=\"" + number(x) + "\" y=\"" + number(y) + "\" width=\"" + number(width) +
           "\" height=\"" + number(height) + "\"" + attributes(style) + "/>\n";
}

void SvgDocument::text(const Eigen::Vector2d& at, const std::string& text, double size,
                       const std::string& anchor, const std::string& color) {
  body_ += "<text x=\"" + number(at.x()) + "\" y=\"" + number(at.y()) + "\" font-size=\"" +
           number(size) + "\" font-family=\"sans-serif\" text-anchor=\"" + anchor + "\" fill=\"" +
           color + "\">" + escaped(text) + "</text>\n";
}

std::string SvgDocument::str() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
         number(width_) + "\" height=\"" + number(height_) + "\" viewBox=\"0 0 " + number(width_) +
         " " + number(height_) + "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n" +
         body_ + "</svg>\n";
}

}  // namespace birp::offline
