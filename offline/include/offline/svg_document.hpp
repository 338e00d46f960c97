#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace birp::offline {

struct SvgStyle {
  std::string stroke = "none";
  std::string fill = "none";
  double width = 1.0;
  double opacity = 1.0;
  bool dashed = false;
};

// A minimal SVG 1.1 writer: shapes in pixel coordinates (y down), appended in drawing order.
class SvgDocument {
 public:
  SvgDocument(double width, double height);

  void polyline(const std::vector<Eigen::Vector2d>& points, const SvgStyle& style,
                bool closed = false);
  void circle(const Eigen::Vector2d& center, double radius, const SvgStyle& style);
  void rect(double x, double y, double width, double height, const SvgStyle& style);
  void text(const Eigen::Vector2d& at, const std::string& text, double size,
            const std::string& anchor = "start", const std::string& color = "#222222");

  [[nodiscard]] std::string str() const;

 private:
  double width_;
  double height_;
  std::string body_;
};

}  // namespace birp::offline
