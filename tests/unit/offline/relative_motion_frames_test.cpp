// The relative-motion model learns the displacement x_left - x_right of the hands. Translating
// the whole scene (both hands and the objects) leaves every displacement as it was, so it must
// leave that model as it was, object frames included: an object frame may rotate the
// displacement, never translate it (it used to subtract the box's position from it).
#include <offline/model_fitting.hpp>
#include <offline/motion_generation.hpp>
#include <offline/synthetic_demonstrations.hpp>
#include <offline/task.hpp>

#include <gtest/gtest.h>

namespace birp::offline {
namespace {

DemonstrationSet translated(DemonstrationSet set, const Eigen::Vector3d& by) {
  for (Demonstration& d : set.demos) {
    for (BodyTrack& hand : d.arm)
      hand.position.colwise() += by;
    for (BodyTrack& object : d.objects)
      object.position.colwise() += by;
  }
  return set;
}

OfflineModel<3> fit(const DemonstrationSet& demos) {
  const FrameLayout layout = make_frame_layout("start,box", "start,box", "box,box@end",
                                               Coordination::Control, kDefaultSigmaRepr, demos);
  FitOptions options;
  options.samples = 40;
  options.em.components = 3;
  OfflineModel<3> model;
  FitReport report;
  EXPECT_EQ(fit_bimanual_model<3>(demos, layout, options, model, report), Status::Ok);
  return model;
}

TEST(RelativeMotionFrames, TranslatingTheWholeSceneLeavesTheRelativeMotionModelAsItWas) {
  const DemonstrationSet demos = box_carrying_demonstrations(4, 11);
  const Eigen::Vector3d by(0.4, -0.3, 0.2);
  const OfflineModel<3> model = fit(demos);
  const OfflineModel<3> moved = fit(translated(demos, by));
  ASSERT_TRUE(model.has_relative_model);
  ASSERT_EQ(model.relative.frames, 2U);
  ASSERT_EQ(model.relative.frame[0].kind, FrameKind::Object);
  for (std::size_t k = 0; k < model.relative.components; ++k) {
    const auto& a = model.relative.component[k];
    const auto& b = moved.relative.component[k];
    EXPECT_NEAR(a.prior, b.prior, 1e-9);
    for (std::size_t j = 0; j < model.relative.frames; ++j) {
      EXPECT_LE((a.in_frame[j].offset - b.in_frame[j].offset).norm(), 1e-9) << k << " " << j;
      EXPECT_LE((a.in_frame[j].covariance - b.in_frame[j].covariance).norm(), 1e-9)
          << k << " " << j;
    }
  }

  // And its targets for a task moved with the scene: the same displacements.
  const auto targets = [](const OfflineModel<3>& m, const DemonstrationSet& set) {
    const FrameLayout layout = make_frame_layout("start,box", "start,box", "box,box@end",
                                                 Coordination::Control, kDefaultSigmaRepr, set);
    PhaseTargets<3> t;
    EXPECT_EQ(
        t.bind(m.relative, to_task_parameters<3>(mean_task(set, layout.objects)), std::nullopt, m),
        Status::Ok);
    std::vector<Vec<double, 6>> means;
    EXPECT_EQ(t.means({}, means), Status::Ok);
    return means;
  };
  const std::vector<Vec<double, 6>> here = targets(model, demos);
  const std::vector<Vec<double, 6>> there = targets(moved, translated(demos, by));
  ASSERT_EQ(here.size(), there.size());
  for (std::size_t t = 0; t < here.size(); ++t)
    EXPECT_LE((here[t] - there[t]).norm(), 1e-9) << "phase step " << t;
}

}  // namespace
}  // namespace birp::offline
