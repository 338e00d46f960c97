#include <offline/model_figures.hpp>

namespace birp::offline {

namespace {
constexpr int kTriadEvery = 10;  // samples between triads
}  // namespace

void add_triads(const Eigen::MatrixXd& positions,
                const std::vector<Eigen::Quaterniond>& orientations, int every, double length,
                FigurePanel& panel) {
  if (positions.rows() != 3) return;  // orientations are 3-D only
  for (Eigen::Index t = 0; t < positions.cols(); t += every) {
    const Eigen::Matrix3d axes = orientations[static_cast<std::size_t>(t)].toRotationMatrix();
    for (int a = 0; a < 3; ++a) {
      Eigen::MatrixXd segment(3, 2);
      segment << positions.col(t), positions.col(t) + length * axes.col(a);
      panel.curves.push_back({segment, kAxisColors[static_cast<std::size_t>(a)], 1.0, 0.9, false});
    }
  }
}

FigurePanel rotation_panel(const DemonstrationSet& set, const std::string& title) {
  FigurePanel panel;
  panel.title = title;
  for (const Demonstration& demo : set.demos) {
    for (std::size_t h = 0; h < 2; ++h) {
      const std::vector<Eigen::Quaterniond>& q = demo.arm[h].orientation;
      if (q.size() < 2) continue;
      Eigen::MatrixXd curve(2, static_cast<Eigen::Index>(q.size()));
      for (std::size_t t = 0; t < q.size(); ++t) {
        curve(0, static_cast<Eigen::Index>(t)) =
            (demo.time[t] - demo.time.front()) / demo.duration();
        curve(1, static_cast<Eigen::Index>(t)) = q.front().angularDistance(q[t]);
      }
      panel.curves.push_back({curve, h == 0 ? kLeftColor : kRightColor, 1.5, 0.9, false});
    }
  }
  return panel;
}

FigurePanel demonstrations_panel(const DemonstrationSet& set, const std::string& title) {
  FigurePanel panel;
  panel.title = title;
  for (const Demonstration& demo : set.demos) {
    panel.curves.push_back({demo.arm[0].position, kLeftColor, 1.2, 0.8, false});
    panel.curves.push_back({demo.arm[1].position, kRightColor, 1.2, 0.8, false});
    for (const BodyTrack& o : demo.objects)
      panel.curves.push_back({o.position, kObjectColor, 1.0, 0.6, true});
  }
  return panel;
}

FigurePanel motion_panel(const std::string& title, const MotionPair& motion,
                         const MotionPair* baseline, const Eigen::VectorXd* meet) {
  FigurePanel panel;
  panel.title = title;
  if (baseline != nullptr) {
    panel.curves.push_back({baseline->positions[0], kLeftColor, 2.0, 0.3, false});
    panel.curves.push_back({baseline->positions[1], kRightColor, 2.0, 0.3, false});
  }
  panel.curves.push_back({motion.positions[0], kLeftColor, 2.0, 1.0, false});
  panel.curves.push_back({motion.positions[1], kRightColor, 2.0, 1.0, false});
  for (std::size_t h = 0; h < 2; ++h) {
    panel.markers.push_back({motion.positions[h].col(0), h == 0 ? kLeftColor : kRightColor, ""});
    if (!motion.orientations[h].empty()) {
      add_triads(motion.positions[h], motion.orientations[h], kTriadEvery, kTriadLength, panel);
    }
  }
  if (meet != nullptr) panel.markers.push_back({*meet, "#ffdd00", "meet"});
  return panel;
}

}  // namespace birp::offline
