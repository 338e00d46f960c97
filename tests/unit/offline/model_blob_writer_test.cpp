#include <offline/model_blob_writer.hpp>
#include <offline/model_fitting.hpp>
#include <offline/synthetic_demonstrations.hpp>
#include <offline/whole_file.hpp>

#include <gtest/gtest.h>

#include <birp/model_blob_reader.hpp>

#include "../../support/model_json.hpp"

namespace birp::offline {
namespace {

std::string golden(const std::string& name) {
  return std::string(BIRP_GOLDEN_DIR) + "/" + name;
}

template <typename Model>
void expect_golden_bytes(const std::string& stem) {
  Model model;
  testing::model_from_json(testing::load_json(golden(stem + ".json")), model);
  std::vector<std::byte> blob;
  ASSERT_EQ(write_model_blob(model, blob), Status::Ok);
  const std::string expected = read_whole_file(golden(stem + ".birp"));
  ASSERT_EQ(blob.size(), expected.size());
  for (std::size_t i = 0; i < blob.size(); ++i) {
    ASSERT_EQ(static_cast<unsigned char>(blob[i]), static_cast<unsigned char>(expected[i]))
        << stem << ": first difference at byte " << i;
  }
}

// The golden files are written by tests/golden/make_model_blob.py from the format document alone.
TEST(ModelBlobWriter, ReproducesTheGoldenBlobsByteForByte) {
  expect_golden_bytes<BimanualModel<double, 3, 8, 4>>("model_v1_d3");
  expect_golden_bytes<BimanualModel<double, 2, 8, 4>>("model_v1_d2");
  expect_golden_bytes<BimanualPoseModel<double, 8, 4>>("model_v2_pose");
}

TEST(ModelBlobWriter, FittedModelsPassTheRuntimeValidatorUnchangedButForRounding) {
  const DemonstrationSet demos = bezier_demonstrations(3);
  const FrameLayout layout = make_frame_layout(
      "start,end", "start,end", "relative_start,relative_end", Coordination::All, 20.0, demos);
  FitOptions options;
  options.samples = 50;
  options.label = "round trip";
  OfflineModel<3> fitted;
  FitReport report;
  ASSERT_EQ(fit_bimanual_model<3>(demos, layout, options, fitted, report), Status::Ok);
  std::vector<std::byte> blob;
  ASSERT_EQ(write_model_blob(fitted, blob), Status::Ok);
  // The runtime's default capacity (K <= 8, P <= 4) reads it too.
  BimanualModel<float, 3, 8, 4> robot;
  const BlobReport report_robot = read_model_blob<float, 3, 8, 4>(blob, robot);
  ASSERT_EQ(report_robot.status, Status::Ok) << report_robot.field;
  OfflineModel<3> read;
  ASSERT_EQ((read_model_blob<double, 3, kMaxComponents, kMaxFrames>(blob, read).status),
            Status::Ok);
  EXPECT_TRUE(read.has_relative_model);
  EXPECT_EQ(read.timing.phase_samples, 50);
  EXPECT_EQ(std::string(read.label.data()), "round trip");
  const auto f32 = [](double v) { return static_cast<double>(static_cast<float>(v)); };
  EXPECT_EQ(read.tracking.sigma_ctrl, f32(fitted.tracking.sigma_ctrl));
  for (std::size_t h = 0; h < 2; ++h) {
    ASSERT_EQ(read.arm[h].components, fitted.arm[h].components);
    ASSERT_EQ(read.arm[h].frames, 3U);
    EXPECT_EQ(read.arm[h].frame[2].kind, FrameKind::Relative);
    EXPECT_EQ(read.arm[h].frame[2].weight, 20.0);
    for (std::size_t k = 0; k < read.arm[h].components; ++k) {
      const auto& a = read.arm[h].component[k];
      const auto& b = fitted.arm[h].component[k];
      EXPECT_EQ(a.prior, f32(b.prior));
      EXPECT_EQ(a.phase_variance, f32(b.phase_variance));
      for (std::size_t j = 0; j < 3; ++j) {
        EXPECT_EQ(a.in_frame[j].slope(4, 0), f32(b.in_frame[j].slope(4, 0)));
        EXPECT_EQ(a.in_frame[j].covariance(1, 5), f32(b.in_frame[j].covariance(1, 5)));
        EXPECT_EQ(a.in_frame[j].covariance(5, 1), f32(b.in_frame[j].covariance(1, 5)));
      }
    }
  }
}

TEST(ModelBlobWriter, RefusesWhatTheFormatCannotHold) {
  BimanualModel<double, 2, 8, 4> model;
  testing::model_from_json(testing::load_json(golden("model_v1_d2.json")), model);
  std::vector<std::byte> blob;
  BimanualModel<double, 2, 8, 4> bad = model;
  bad.label[3] = '\t';
  EXPECT_EQ(write_model_blob(bad, blob), Status::InvalidArgument);
  bad = model;
  bad.label[30] = 'x';  // text after the NUL padding
  EXPECT_EQ(write_model_blob(bad, blob), Status::InvalidArgument);
  bad = model;
  bad.label.fill('a');  // no terminator
  EXPECT_EQ(write_model_blob(bad, blob), Status::InvalidArgument);
  bad = model;
  bad.arm[1].components = 0;
  EXPECT_EQ(write_model_blob(bad, blob), Status::InvalidArgument);
}

}  // namespace
}  // namespace birp::offline
