#include <fstream>
#include <offline/figure.hpp>
#include <offline/model_figures.hpp>
#include <offline/paper_experiments.hpp>
#include <sstream>

#include <gtest/gtest.h>

#include "python_script.hpp"
#include "temp_dir.hpp"

namespace birp::offline {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

// One panel with two curves, one Gaussian and a marker, and a title that needs escaping.
TEST(Figure, DrawsCurvesGaussiansAndMarkersAsWellFormedSvg) {
  Figure figure;
  figure.title = "left & right <test>";
  FigurePanel panel;
  panel.title = "panel";
  Eigen::MatrixXd line(2, 3);
  line << 0, 1, 2, 0, 1, 0;
  panel.curves.push_back({line, kLeftColor});
  panel.curves.push_back({-line, kRightColor, 1.0, 0.3});
  panel.gaussians.push_back({Eigen::Vector2d(1, 0.5),
                             Eigen::Matrix2d(Eigen::Vector2d(0.2, 0.05).asDiagonal()), kLeftColor});
  panel.markers.push_back({Eigen::Vector2d(2, 0), "#ffdd00", "meet"});
  figure.panels.push_back(panel);
  const std::string svg = render_svg(figure);
  EXPECT_EQ(count(svg, "<polyline"), 2U);
  EXPECT_EQ(count(svg, "<polygon"), 1U);
  EXPECT_EQ(count(svg, "<circle"), 1U);
  EXPECT_NE(svg.find("left &amp; right &lt;test&gt;"), std::string::npos);
  // The ellipse is one standard deviation: its polygon spans 2 sqrt(0.2) by 2 sqrt(0.05) in data
  // units, i.e. a 2:1 aspect on the page.
  // The polygon's points="x,y x,y ..." read as numbers (std::regex trips GCC 12's
  // -Wmaybe-uninitialized in the sanitizer build).
  const std::size_t start = svg.find("<polygon");
  ASSERT_NE(start, std::string::npos);
  const std::size_t open = svg.find("points=\"", start) + 8;
  std::istringstream points(svg.substr(open, svg.find('"', open) - open));
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  double x = 0.0, y = 0.0;
  char comma = 0;
  while (points >> x >> comma >> y) {
    xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y),
    ymax = std::max(ymax, y);
  }
  EXPECT_NEAR((xmax - xmin) / (ymax - ymin), 2.0, 0.02);
}

// The paper's figures parse as XML (Python's parser as the independent reader) and hold the
// panels of Fig. 3: demonstrations, the model in each frame, the motions beside `none`.
TEST(Figure, PaperFiguresAreValidSvgWithEveryPanel) {
  PaperOutput out;
  ASSERT_EQ(run_paper_experiments(default_paper_settings(), {}, out), Status::Ok);
  const testing::TempDir dir;
  for (const auto& [stem, figure] : out.figures) {
    std::ofstream(dir / (stem + ".svg")) << render_svg(figure);
    // bezier: demonstrations + 2 arms x 3 frames + 3 methods; leader-follower: 1 + 2 + 2 + 1.
    EXPECT_EQ(figure.panels.size(), stem.rfind("bezier", 0) == 0 ? 10U : 6U) << stem;
  }
  const std::string script = R"(
import glob, os, sys
import xml.etree.ElementTree as ET
files = glob.glob(os.path.join(os.path.dirname(sys.argv[0]), '*.svg'))
assert len(files) == 4, files
for f in files:
    root = ET.parse(f).getroot()
    assert root.tag == '{http://www.w3.org/2000/svg}svg', root.tag
    assert len(root.findall('{http://www.w3.org/2000/svg}polygon')) > 10, f
)";
  EXPECT_EQ(testing::run_python(dir / "check.py", script), 0);
}

}  // namespace
}  // namespace birp::offline
