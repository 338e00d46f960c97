#include <offline/model_figures.hpp>

namespace birp::offline {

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
  }
  if (meet != nullptr) panel.markers.push_back({*meet, "#ffdd00", "meet"});
  return panel;
}

}  // namespace birp::offline
