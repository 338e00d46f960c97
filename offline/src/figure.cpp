#include <algorithm>
#include <cmath>
#include <numbers>
#include <offline/figure.hpp>
#include <offline/svg_document.hpp>

#include <Eigen/Eigenvalues>

namespace birp::offline {

namespace {

constexpr double kPanelSize = 300.0;
constexpr double kGap = 24.0;
constexpr double kTitleHeight = 40.0;
constexpr double kLegendHeight = 28.0;

// Data coordinates to the page: 2-D as is, 3-D by an orthographic view from azimuth -60 degrees
// and elevation 30 degrees (matplotlib's default 3-D view, as in the paper's figures).
Eigen::MatrixXd projection(Eigen::Index dimension) {
  if (dimension == 2) return Eigen::Matrix2d::Identity();
  const double az = -std::numbers::pi / 3;
  const double el = std::numbers::pi / 6;
  Eigen::MatrixXd p(2, 3);
  p << -std::sin(az), std::cos(az), 0,  //
      -std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el);
  return p;
}

// One standard deviation around the mean as a polygon, in projected coordinates.
std::vector<Eigen::Vector2d> ellipse_points(const Eigen::Vector2d& mean,
                                            const Eigen::Matrix2d& cov) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Matrix2d axes =
      eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < 48; ++i) {
    const double a = 2 * std::numbers::pi * i / 48;
    out.emplace_back(mean + axes * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return out;
}

struct PanelContent {
  std::vector<std::vector<Eigen::Vector2d>> curves;
  std::vector<std::vector<Eigen::Vector2d>> ellipses;
  std::vector<Eigen::Vector2d> markers;
};

PanelContent project(const FigurePanel& panel) {
  PanelContent out;
  for (const FigureCurve& c : panel.curves) {
    const Eigen::MatrixXd p = projection(c.points.rows()) * c.points;
    std::vector<Eigen::Vector2d> points;
    for (Eigen::Index i = 0; i < p.cols(); ++i)
      points.emplace_back(p.col(i));
    out.curves.push_back(std::move(points));
  }
  for (const FigureGaussian& g : panel.gaussians) {
    const Eigen::MatrixXd p = projection(g.mean.size());
    out.ellipses.push_back(ellipse_points(p * g.mean, p * g.covariance * p.transpose()));
  }
  for (const FigureMarker& m : panel.markers)
    out.markers.emplace_back(projection(m.at.size()) * m.at);
  return out;
}

void draw_panel(SvgDocument& svg, const FigurePanel& panel, double x0, double y0) {
  const PanelContent content = project(panel);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300);
  Eigen::Vector2d hi = Eigen::Vector2d::Constant(-1e300);
  const auto include = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& c : content.curves)
    std::for_each(c.begin(), c.end(), include);
  for (const auto& e : content.ellipses)
    std::for_each(e.begin(), e.end(), include);
  std::for_each(content.markers.begin(), content.markers.end(), include);
  svg.rect(x0, y0, kPanelSize, kPanelSize, {"#bbbbbb", "none", 1.0, 1.0, false});
  svg.text({x0 + kPanelSize / 2, y0 - 6}, panel.title, 13, "middle");
  if (!(lo.x() <= hi.x())) return;  // nothing to draw
  const double margin = 14.0;
  const double span = std::max((hi - lo).maxCoeff(), 1e-9);
  const double scale = (kPanelSize - 2 * margin) / span;
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  const auto page = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(x0 + kPanelSize / 2 + scale * (p.x() - centre.x()),
                           y0 + kPanelSize / 2 - scale * (p.y() - centre.y()));
  };
  const auto on_page = [&](const std::vector<Eigen::Vector2d>& points) {
    std::vector<Eigen::Vector2d> out;
    for (const Eigen::Vector2d& p : points)
      out.push_back(page(p));
    return out;
  };
  for (std::size_t i = 0; i < content.ellipses.size(); ++i) {
    const std::string& color = panel.gaussians[i].color;
    svg.polyline(on_page(content.ellipses[i]), {color, color, 1.0, 0.25, false}, true);
  }
  for (std::size_t i = 0; i < content.curves.size(); ++i) {
    const FigureCurve& c = panel.curves[i];
    svg.polyline(on_page(content.curves[i]), {c.color, "none", c.width, c.opacity, c.dashed});
  }
  for (std::size_t i = 0; i < content.markers.size(); ++i) {
    const FigureMarker& m = panel.markers[i];
    const Eigen::Vector2d at = page(content.markers[i]);
    svg.circle(at, 4.0, {"#000000", m.color, 1.0, 1.0, false});
    if (!m.label.empty()) svg.text(at + Eigen::Vector2d(6, -6), m.label, 11);
  }
  if (!panel.curves.empty() && panel.curves.front().points.rows() == 3) {
    // An axis triad, so that the oblique view can be read.
    const Eigen::MatrixXd p = projection(3);
    const Eigen::Vector2d origin(x0 + 26, y0 + 30);
    const char* names[] = {"x", "y", "z"};
    for (Eigen::Index a = 0; a < 3; ++a) {
      const Eigen::Vector2d tip = origin + 18.0 * Eigen::Vector2d(p(0, a), -p(1, a));
      svg.polyline({origin, tip}, {"#555555", "none", 1.0, 1.0, false});
      svg.text(tip + Eigen::Vector2d(2, 4), names[a], 10);
    }
  }
}

}  // namespace

std::string render_svg(const Figure& figure) {
  const int columns =
      std::max(1, std::min<int>(figure.columns, static_cast<int>(figure.panels.size())));
  const int rows = static_cast<int>((figure.panels.size() + static_cast<std::size_t>(columns) - 1) /
                                    static_cast<std::size_t>(columns));
  const double width = kGap + columns * (kPanelSize + kGap);
  const double height = kTitleHeight + kLegendHeight + rows * (kPanelSize + kGap + 14) + kGap;
  SvgDocument svg(width, height);
  svg.text({width / 2, 24}, figure.title, 16, "middle");
  double legend_x = kGap;
  for (const FigureLegend& entry : figure.legend) {
    const double y = kTitleHeight + 8;
    svg.polyline({{legend_x, y}, {legend_x + 24, y}},
                 {entry.color, "none", 2.5, entry.opacity, false});
    svg.text({legend_x + 30, y + 4}, entry.label, 12);
    legend_x += 40 + 7.0 * static_cast<double>(entry.label.size());
  }
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const auto column = static_cast<double>(i % static_cast<std::size_t>(columns));
    const auto row = static_cast<double>(i / static_cast<std::size_t>(columns));
    draw_panel(svg, figure.panels[i], kGap + column * (kPanelSize + kGap),
               kTitleHeight + kLegendHeight + 14 + row * (kPanelSize + kGap + 14));
  }
  return svg.str();
}

}  // namespace birp::offline
