#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace birp::offline {

// Figures as data, drawn by render_svg: panels of 2-D or 3-D curves (3-D in a fixed oblique
// view), Gaussians as their one-standard-deviation ellipses (projected for 3-D), and markers.
struct FigureCurve {
  Eigen::MatrixXd points;  // D x n
  std::string color;
  double width = 1.5;
  double opacity = 1.0;
  bool dashed = false;
};

struct FigureGaussian {
  Eigen::VectorXd mean;        // D
  Eigen::MatrixXd covariance;  // D x D
  std::string color;
};

struct FigureMarker {
  Eigen::VectorXd at;
  std::string color;
  std::string label;
};

struct FigurePanel {
  std::string title;
  std::vector<FigureCurve> curves;
  std::vector<FigureGaussian> gaussians;
  std::vector<FigureMarker> markers;
};

struct FigureLegend {
  std::string label;
  std::string color;
  double opacity = 1.0;
};

struct Figure {
  std::string title;
  std::vector<FigurePanel> panels;
  int columns = 4;
  std::vector<FigureLegend> legend;
};

inline const std::string kLeftColor = "#d62728";
inline const std::string kRightColor = "#1f77b4";
inline const std::string kObjectColor = "#2ca02c";
inline const std::array<std::string, 3> kAxisColors{"#e41a1c", "#4daf4a", "#377eb8"};  // x y z

// An SVG document of the figure: panels in a grid, each with equal scales on its axes.
[[nodiscard]] std::string render_svg(const Figure& figure);

}  // namespace birp::offline
