// The task file is the contract between `birp fit` / `birp generate` and the robot program: a
// file written by offline's writer must give birp-runtime the frames offline's reader gives the
// generation (the runtime reads it with code of its own: runtime may not use offline).
#include <offline/task.hpp>
#include <runtime_options.hpp>
#include <task_file.hpp>
#include <temp_dir.hpp>

#include <gtest/gtest.h>

namespace birp {
namespace {

template <typename Frame>
void expect_same_frame(const Frame& runtime, const Frame& offline, const std::string& what) {
  EXPECT_LE((runtime.rotation - offline.rotation).norm(), 1e-15) << what;
  EXPECT_LE((runtime.origin - offline.origin).norm(), 1e-15) << what;
}

TEST(RuntimeTaskFile, TheRuntimeTakesTheFramesOfflineTakesFromTheSameFile) {
  const testing::TempDir dir;
  offline::Task task;
  task.dimension = 3;
  task.start = {Eigen::Vector3d(0.62, 0.25, 1.05), Eigen::Vector3d(0.62, -0.25, 1.05)};
  task.end = {Eigen::Vector3d(0.8, 0.15, 1.15), Eigen::Vector3d(0.8, -0.15, 1.15)};
  // A cup turned 90 degrees about the vertical and a box tilted about a skew axis.
  task.objects = {
      {"cup", Eigen::Vector3d(0.75, 0.0, 0.95),
       Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))},
      {"box@end", Eigen::Vector3d(0.7, 0.1, 1.12),
       Eigen::Quaterniond(Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, -2, 0.5).normalized()))}};
  const std::filesystem::path path = dir / "pour.task.json";
  offline::write_task(task, path);

  const auto offline_frames = offline::to_task_parameters<3>(offline::read_task(path));
  runtime::app::RuntimeOptions options;
  std::string error;
  ASSERT_TRUE(runtime::app::read_task_file(path.string(), options, error)) << error;
  const TaskParameters<double, 3> runtime_frames = runtime::app::task_parameters(options);

  ASSERT_EQ(runtime_frames.object_count, offline_frames.object_count);
  for (std::size_t h = 0; h < 2; ++h) {
    expect_same_frame(runtime_frames.start[h], offline_frames.start[h],
                      "start " + std::to_string(h));
    expect_same_frame(runtime_frames.end[h], offline_frames.end[h], "end " + std::to_string(h));
  }
  for (std::size_t i = 0; i < runtime_frames.object_count; ++i)
    expect_same_frame(runtime_frames.objects[i], offline_frames.objects[i], task.objects[i].name);
  // Not the identity: the objects' rotations were carried over.
  EXPECT_GT((runtime_frames.objects[0].rotation - Mat<double, 3, 3>::Identity()).norm(), 1.0);
}

}  // namespace
}  // namespace birp
