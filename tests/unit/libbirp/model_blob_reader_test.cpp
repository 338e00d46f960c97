#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <birp/crc32.hpp>
#include <birp/model_blob_reader.hpp>

#include "../../support/blob_edits.hpp"
#include "../../support/file_bytes.hpp"
#include "../../support/model_json.hpp"
#include "../../support/random_problems.hpp"

namespace birp {
namespace {

using Bytes = std::vector<std::byte>;
using Model3 = BimanualModel<double, 3, 8, 4>;

Bytes read_file(const std::string& path) {
  return testing::read_file_bytes(path);
}

std::string golden(const std::string& name) {
  return std::string(BIRP_GOLDEN_DIR) + "/" + name;
}

using testing::fix_checksum;
using testing::put_f32;
using testing::put_u32;

TEST(Crc32, MatchesTheStandardCheckValue) {
  const char* text = "123456789";
  const auto bytes = std::as_bytes(std::span(text, 9));
  EXPECT_EQ(crc32(bytes), 0xCBF43926U);
  EXPECT_EQ(crc32(bytes.subspan(4), crc32(bytes.first(4))), 0xCBF43926U);  // chained
}

template <typename S, int D, int K, int P>
void expect_same_section(const PhaseModel<S, D, K, P>& got, const PhaseModel<S, D, K, P>& want) {
  ASSERT_EQ(got.components, want.components);
  ASSERT_EQ(got.frames, want.frames);
  for (std::size_t j = 0; j < got.frames; ++j) {
    EXPECT_EQ(got.frame[j].kind, want.frame[j].kind);
    EXPECT_EQ(got.frame[j].object, want.frame[j].object);
    EXPECT_EQ(got.frame[j].weight, want.frame[j].weight);
  }
  for (std::size_t k = 0; k < got.components; ++k) {
    EXPECT_EQ(got.component[k].prior, want.component[k].prior);
    EXPECT_EQ(got.component[k].phase_mean, want.component[k].phase_mean);
    EXPECT_EQ(got.component[k].phase_variance, want.component[k].phase_variance);
    for (std::size_t j = 0; j < got.frames; ++j) {
      EXPECT_EQ(got.component[k].in_frame[j].offset, want.component[k].in_frame[j].offset);
      EXPECT_EQ(got.component[k].in_frame[j].slope, want.component[k].in_frame[j].slope);
      EXPECT_EQ(got.component[k].in_frame[j].covariance, want.component[k].in_frame[j].covariance);
    }
  }
}

template <typename Model>
void expect_same_header(const Model& model, const Model& expected) {
  EXPECT_EQ(model.timing.duration, expected.timing.duration);
  EXPECT_EQ(model.timing.time_step, expected.timing.time_step);
  EXPECT_EQ(model.timing.phase_samples, expected.timing.phase_samples);
  EXPECT_EQ(model.tracking.control_cost, expected.tracking.control_cost);
  EXPECT_EQ(model.tracking.sigma_ctrl, expected.tracking.sigma_ctrl);
  EXPECT_EQ(model.tracking.min_precision, expected.tracking.min_precision);
  EXPECT_EQ(model.tracking.max_precision, expected.tracking.max_precision);
  EXPECT_EQ(model.label, expected.label);
}

template <typename S, int D>
void expect_golden_read(const std::string& stem) {
  const Bytes blob = read_file(golden(stem + ".birp"));
  BimanualModel<S, D, 8, 4> model;
  const BlobReport report = read_model_blob<S, D, 8, 4>(blob, model);
  ASSERT_EQ(report.status, Status::Ok) << report.field << " at " << report.offset;
  BimanualModel<S, D, 8, 4> expected;
  testing::model_from_json(testing::load_json(golden(stem + ".json")), expected);
  expect_same_header(model, expected);
  ASSERT_EQ(model.has_relative_model, expected.has_relative_model);
  expect_same_section(model.arm[0], expected.arm[0]);
  expect_same_section(model.arm[1], expected.arm[1]);
  expect_same_section(model.relative, expected.relative);
}

// The golden blobs were written by tests/golden/make_model_blob.py from docs/model-blob.md
// alone; reading them gives exactly the content it recorded (binary32 values are exact in both
// float and double).
TEST(ModelBlobReader, ReadsTheGoldenBlobs) {
  expect_golden_read<double, 3>("model_v1_d3");
  expect_golden_read<float, 3>("model_v1_d3");
  expect_golden_read<double, 2>("model_v1_d2");
}

// Offsets into the golden D = 3 blob (layout in docs/model-blob.md).
constexpr std::size_t kSection0 = blob::kHeaderSize;
constexpr std::size_t kSection0Frames = kSection0 + blob::kSectionHeaderSize;
constexpr std::size_t kSection0Components = kSection0Frames + 3 * blob::kFrameRecordSize;
constexpr std::size_t kConditional = kSection0Components + 12;  // component 0, frame 0

struct Corruption {
  const char* name;
  std::function<void(Bytes&)> apply;
  Status expected;
  const char* field;
  bool keep_checksum =
      false;  // leave the CRC as it was (the corruption is meant to be caught by it)
};

// Every class of field, corrupted one at a time (checksum recomputed so the field check itself
// is what refuses it): the documented status and field name, and nothing usable left behind.
TEST(ModelBlobReader, RefusesEveryFieldClassWithItsReason) {
  const Bytes golden_blob = read_file(golden("model_v1_d3.birp"));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Corruption> corruptions{
      {"magic", [](Bytes& b) { b[3] = std::byte{'X'}; }, Status::BadMagic, "magic"},
      {"major version", [](Bytes& b) { b[blob::kVersionMajorOffset] = std::byte{3}; },
       Status::UnsupportedVersion, "format major version (this reader reads 1 and 2)"},
      {"state",
       [](Bytes& b) {
         b[blob::kVersionMajorOffset] = std::byte{2};
         b[blob::kStateOffset] = std::byte{7};
       },
       Status::InvalidArgument, "state (0 positions, 1 poses)"},
      {"state says poses",
       [](Bytes& b) {
         b[blob::kVersionMajorOffset] = std::byte{2};
         b[blob::kStateOffset] = std::byte{1};
       },
       Status::DimensionMismatch, "state (a pose model: this reader reads positions)"},
      {"byte order swapped",
       [](Bytes& b) { put_u32(b, blob::kByteOrderOffset, blob::kSwappedByteOrderMark); },
       Status::WrongByteOrder, "byte-order mark"},
      {"byte order garbage", [](Bytes& b) { put_u32(b, blob::kByteOrderOffset, 7); },
       Status::BadMagic, "byte-order mark"},
      {"total size",
       [](Bytes& b) {
         put_u32(b, blob::kTotalSizeOffset, static_cast<std::uint32_t>(b.size() + 4));
       },
       Status::SizeMismatch, "total size"},
      {"checksum", [](Bytes& b) { b[kConditional] ^= std::byte{1}; }, Status::BadChecksum,
       "checksum", true},
      {"dimension", [](Bytes& b) { b[blob::kDimensionOffset] = std::byte{2}; },
       Status::DimensionMismatch, "dimension"},
      {"real size", [](Bytes& b) { b[blob::kRealSizeOffset] = std::byte{8}; },
       Status::UnsupportedVersion, "real size"},
      {"section count", [](Bytes& b) { b[blob::kSectionCountOffset] = std::byte{4}; },
       Status::InvalidArgument, "section count"},
      {"duration", [](Bytes& b) { put_f32(b, blob::kDurationOffset, -1.0F); },
       Status::InvalidArgument, "duration (0, 3600] s"},
      {"duration NaN", [nan](Bytes& b) { put_f32(b, blob::kDurationOffset, nan); },
       Status::NonFinite, "duration (0, 3600] s"},
      {"duration over an hour", [](Bytes& b) { put_f32(b, blob::kDurationOffset, 1e5F); },
       Status::InvalidArgument, "duration (0, 3600] s"},
      {"time step", [](Bytes& b) { put_f32(b, blob::kTimeStepOffset, 0.05F); },
       Status::InvalidArgument, "time step x (samples - 1) != duration"},
      {"phase samples", [](Bytes& b) { b[blob::kPhaseSamplesOffset] = std::byte{1}; },
       Status::InvalidArgument, "phase samples"},
      {"control cost", [](Bytes& b) { put_f32(b, blob::kControlCostOffset, 0.0F); },
       Status::InvalidArgument, "control cost [1e-9, 1e6]"},
      {"control cost absurd", [](Bytes& b) { put_f32(b, blob::kControlCostOffset, 1e38F); },
       Status::InvalidArgument, "control cost [1e-9, 1e6]"},
      {"sigma_ctrl", [](Bytes& b) { put_f32(b, blob::kSigmaCtrlOffset, -2.0F); },
       Status::InvalidArgument, "sigma_ctrl [0, 1e6]"},
      {"sigma_ctrl absurd", [](Bytes& b) { put_f32(b, blob::kSigmaCtrlOffset, 1e38F); },
       Status::InvalidArgument, "sigma_ctrl [0, 1e6]"},
      {"max precision absurd", [](Bytes& b) { put_f32(b, blob::kMaxPrecisionOffset, 1e38F); },
       Status::InvalidArgument, "max precision [1e-12, 1e12]"},
      {"precision bounds", [](Bytes& b) { put_f32(b, blob::kMaxPrecisionOffset, 1e-3F); },
       Status::InvalidArgument, "max precision < min precision"},
      {"label", [](Bytes& b) { b[blob::kLabelOffset + 2] = std::byte{0x07}; },
       Status::InvalidArgument, "label (printable ASCII)"},
      {"label without terminator",
       [](Bytes& b) {
         for (std::size_t i = 0; i < blob::kLabelSize; ++i)
           b[blob::kLabelOffset + i] = std::byte{'a'};
       },
       Status::InvalidArgument, "label (at most 39 characters, NUL-terminated)"},
      {"section role", [](Bytes& b) { b[kSection0] = std::byte{1}; }, Status::InvalidArgument,
       "section role (left, right, relative in order)"},
      {"zero components", [](Bytes& b) { b[kSection0 + 1] = std::byte{0}; },
       Status::InvalidArgument, "component or frame count"},
      {"components over capacity", [](Bytes& b) { b[kSection0 + 1] = std::byte{9}; },
       Status::CapacityExceeded, "component count"},
      {"frames over capacity", [](Bytes& b) { b[kSection0 + 2] = std::byte{5}; },
       Status::CapacityExceeded, "frame count"},
      {"section length", [](Bytes& b) { b[kSection0 + 1] = std::byte{8}; }, Status::SizeMismatch,
       "section length"},
      {"frame kind", [](Bytes& b) { b[kSection0Frames] = std::byte{4}; }, Status::InvalidArgument,
       "frame kind"},
      {"second relative frame", [](Bytes& b) { b[kSection0Frames] = std::byte{3}; },
       Status::InvalidArgument, "frame kind"},
      {"object index", [](Bytes& b) { b[kSection0Frames + 1] = std::byte{16}; },
       Status::InvalidArgument, "object index"},
      {"frame weight", [nan](Bytes& b) { put_f32(b, kSection0Frames + 4, nan); }, Status::NonFinite,
       "frame weight (0, 1e6]"},
      {"frame weight absurd", [](Bytes& b) { put_f32(b, kSection0Frames + 4, 1e38F); },
       Status::InvalidArgument, "frame weight (0, 1e6]"},
      {"prior", [](Bytes& b) { put_f32(b, kSection0Components, -0.5F); }, Status::InvalidArgument,
       "prior"},
      {"priors sum", [](Bytes& b) { put_f32(b, kSection0Components, 0.9F); },
       Status::InvalidArgument, "priors (sum != 1)"},
      {"phase mean absurd", [](Bytes& b) { put_f32(b, kSection0Components + 4, 1e30F); },
       Status::InvalidArgument, "phase mean [-1, 2]"},
      {"phase variance", [](Bytes& b) { put_f32(b, kSection0Components + 8, 0.0F); },
       Status::InvalidArgument, "phase variance (0, 100]"},
      {"phase variance absurd", [](Bytes& b) { put_f32(b, kSection0Components + 8, 1e30F); },
       Status::InvalidArgument, "phase variance (0, 100]"},
      {"offset NaN", [nan](Bytes& b) { put_f32(b, kConditional + 8, nan); }, Status::NonFinite,
       "conditional offset (|x| <= 1e3)"},
      {"offset absurd", [](Bytes& b) { put_f32(b, kConditional + 8, 1e38F); },
       Status::InvalidArgument, "conditional offset (|x| <= 1e3)"},
      {"slope infinite",
       [](Bytes& b) { put_f32(b, kConditional + 24, std::numeric_limits<float>::infinity()); },
       Status::NonFinite, "conditional slope (|x| <= 1e6)"},
      {"slope absurd", [](Bytes& b) { put_f32(b, kConditional + 24, -1e38F); },
       Status::InvalidArgument, "conditional slope (|x| <= 1e6)"},
      {"covariance absurd", [](Bytes& b) { put_f32(b, kConditional + 48, 1e38F); },
       Status::InvalidArgument, "conditional covariance (|x| <= 1e6)"},
      {"covariance not SPD", [](Bytes& b) { put_f32(b, kConditional + 48, -1.0F); },
       Status::NotPositiveDefinite, "conditional covariance"},
      {"trailing bytes",
       [](Bytes& b) {
         b.insert(b.end() - 4, 4, std::byte{0});
         put_u32(b, blob::kTotalSizeOffset, static_cast<std::uint32_t>(b.size()));
       },
       Status::SizeMismatch, "end of sections"},
      {"truncated", [](Bytes& b) { b.erase(b.end() - 10, b.end()); }, Status::SizeMismatch,
       "total size"},
      {"empty", [](Bytes& b) { b.clear(); }, Status::SizeMismatch, "header"},
  };
  for (const Corruption& c : corruptions) {
    SCOPED_TRACE(c.name);
    Bytes blob = golden_blob;
    c.apply(blob);
    if (!c.keep_checksum && blob.size() >= blob::kHeaderSize + 4) fix_checksum(blob);
    Model3 model;
    const BlobReport report = read_model_blob<double, 3, 8, 4>(blob, model);
    EXPECT_EQ(report.status, c.expected) << "field " << report.field << " at " << report.offset;
    EXPECT_STREQ(report.field, c.field);
    EXPECT_EQ(model.arm[0].components + model.arm[1].components + model.relative.components, 0U);
  }
}

// A 1.0 position blob is a 2.0 one with state 0; byte 23 was reserved in 1.0 and stays ignored.
TEST(ModelBlobReader, ReadsPositionModelsAsOneOrTwo) {
  const Bytes one = read_file(golden("model_v1_d3.birp"));
  Bytes reserved_set = one;
  reserved_set[blob::kStateOffset] = std::byte{0x5A};
  fix_checksum(reserved_set);
  Bytes two = one;
  two[blob::kVersionMajorOffset] = std::byte{2};
  fix_checksum(two);
  for (const Bytes* blob : std::array<const Bytes*, 3>{&one, &reserved_set, &two}) {
    Model3 model;
    EXPECT_EQ((read_model_blob<double, 3, 8, 4>(*blob, model).status), Status::Ok);
    EXPECT_EQ(model.arm[1].components, 3U);
  }
}

using PoseModel3 = BimanualPoseModel<double, 8, 4>;

// The golden pose blob, as make_model_blob.py recorded it: the charts' content exactly, the base
// orientations to the rounding of their normalisation.
template <typename S>
void expect_golden_pose_read() {
  const Bytes blob = read_file(golden("model_v2_pose.birp"));
  BimanualPoseModel<S, 8, 4> model;
  const BlobReport report = read_model_blob(blob, model);
  ASSERT_EQ(report.status, Status::Ok) << report.field << " at " << report.offset;
  BimanualPoseModel<S, 8, 4> expected;
  testing::model_from_json(testing::load_json(golden("model_v2_pose.json")), expected);
  expect_same_header(model, expected);
  ASSERT_TRUE(model.has_relative_model);
  for (std::size_t h = 0; h < 2; ++h) {
    expect_same_section(model.arm[h].chart, expected.arm[h].chart);
    for (std::size_t k = 0; k < model.arm[h].chart.components; ++k) {
      for (std::size_t j = 0; j < model.arm[h].chart.frames; ++j) {
        EXPECT_TRUE(model.arm[h].base[k][j].coeffs().isApprox(expected.arm[h].base[k][j].coeffs(),
                                                              S(1e-6)));
      }
    }
  }
  expect_same_section(model.relative, expected.relative);
}

TEST(ModelBlobReader, ReadsTheGoldenPoseBlob) {
  expect_golden_pose_read<double>();
  expect_golden_pose_read<float>();
}

// Each reader refuses the other kind at the state byte, saying which it is.
TEST(ModelBlobReader, TellsPoseAndPositionModelsApart) {
  const Bytes pose = read_file(golden("model_v2_pose.birp"));
  Model3 positions;
  const BlobReport as_positions = read_model_blob<double, 3, 8, 4>(pose, positions);
  EXPECT_EQ(as_positions.status, Status::DimensionMismatch);
  EXPECT_EQ(as_positions.offset, blob::kStateOffset);
  EXPECT_STREQ(as_positions.field, "state (a pose model: this reader reads positions)");
  PoseModel3 poses;
  const BlobReport as_poses = read_model_blob(read_file(golden("model_v1_d3.birp")), poses);
  EXPECT_EQ(as_poses.status, Status::DimensionMismatch);
  EXPECT_STREQ(as_poses.field, "state (a position model: this reader reads poses)");
  EXPECT_EQ(poses.arm[0].chart.components, 0U);
}

// The base orientation of component 0, frame 0 of the left arm's section in the golden pose blob.
constexpr std::size_t kPoseBase0 = blob::kHeaderSize + blob::kSectionHeaderSize +
                                   3 * blob::kFrameRecordSize + 12 +
                                   blob::kRealSize * blob::reals_per_frame(6);

TEST(ModelBlobReader, RefusesBadBaseOrientations) {
  const Bytes golden_blob = read_file(golden("model_v2_pose.birp"));
  const struct {
    const char* name;
    float scale;
    Status expected;
    const char* field;
  } cases[] = {{"not unit", 1.01F, Status::InvalidArgument, "base orientation (unit quaternion)"},
               {"zero", 0.0F, Status::InvalidArgument, "base orientation (unit quaternion)"},
               {"NaN", std::numeric_limits<float>::quiet_NaN(), Status::NonFinite,
                "base orientation (unit quaternion)"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    Bytes blob = golden_blob;
    for (std::size_t i = 0; i < 4; ++i) {
      float v = 0.0F;
      std::memcpy(&v, &blob[kPoseBase0 + 4 * i], 4);
      put_f32(blob, kPoseBase0 + 4 * i, v * c.scale);
    }
    fix_checksum(blob);
    PoseModel3 model;
    const BlobReport report = read_model_blob(blob, model);
    EXPECT_EQ(report.status, c.expected);
    EXPECT_STREQ(report.field, c.field);
    EXPECT_GE(report.offset, kPoseBase0);
    EXPECT_LT(report.offset, kPoseBase0 + 16);
    EXPECT_EQ(model.arm[0].chart.components + model.arm[1].chart.components, 0U);
  }
  // The sign is free (q and -q are one orientation), and a slightly unnormalised one is
  // normalised.
  Bytes flipped = golden_blob;
  for (std::size_t i = 0; i < 4; ++i) {
    float v = 0.0F;
    std::memcpy(&v, &flipped[kPoseBase0 + 4 * i], 4);
    put_f32(flipped, kPoseBase0 + 4 * i, -v * 1.00005F);
  }
  fix_checksum(flipped);
  PoseModel3 model;
  ASSERT_EQ(read_model_blob(flipped, model).status, Status::Ok);
  EXPECT_NEAR(model.arm[0].base[0][0].norm(), 1.0, 1e-12);
}

// Cut anywhere in its sections, with the total size and checksum made to match (so that the
// section checks, not the header's, see it): refused inside a section, mostly as one too long
// for the blob (at a cut between sections the next header is read from the checksum).
TEST(ModelBlobReader, RefusesEveryTruncatedPoseBlob) {
  const Bytes golden_blob = read_file(golden("model_v2_pose.birp"));
  PoseModel3 model;
  for (std::size_t n = blob::kHeaderSize; n + blob::kChecksumSize < golden_blob.size(); n += 3) {
    Bytes cut(golden_blob.begin(), golden_blob.begin() + static_cast<std::ptrdiff_t>(n));
    cut.resize(n + blob::kChecksumSize);
    put_u32(cut, blob::kTotalSizeOffset, static_cast<std::uint32_t>(cut.size()));
    fix_checksum(cut);
    const BlobReport report = read_model_blob(cut, model);
    EXPECT_NE(report.status, Status::Ok) << n;
    EXPECT_GE(report.section, 0) << n << ": " << report.field;
  }
}

TEST(ModelBlobReader, ReportsWhereInsideTheModel) {
  Bytes blob = read_file(golden("model_v1_d3.birp"));
  const std::size_t component1 = kSection0Components + blob::component_record_size(3, 3);
  const std::size_t frame2 = component1 + 12 + 2 * blob::reals_per_frame(3) * blob::kRealSize;
  put_f32(blob, frame2 + 4, std::numeric_limits<float>::quiet_NaN());
  fix_checksum(blob);
  Model3 model;
  const BlobReport report = read_model_blob<double, 3, 8, 4>(blob, model);
  EXPECT_EQ(report.status, Status::NonFinite);
  EXPECT_EQ(report.offset, frame2 + 4);
  EXPECT_EQ(report.section, 0);
  EXPECT_EQ(report.component, 1);
  EXPECT_EQ(report.frame, 2);
}

TEST(ModelBlobReader, RefusesModelsBeyondTheBuildsCapacity) {
  const Bytes blob = read_file(golden("model_v1_d3.birp"));
  BimanualModel<double, 3, 2, 4> two_components;  // the right arm has 3
  EXPECT_EQ((read_model_blob<double, 3, 2, 4>(blob, two_components).status),
            Status::CapacityExceeded);
  BimanualModel<double, 3, 8, 2> two_frames;  // the left arm has 3
  EXPECT_EQ((read_model_blob<double, 3, 8, 2>(blob, two_frames).status), Status::CapacityExceeded);
  BimanualModel<double, 2, 8, 4> planar;
  EXPECT_EQ((read_model_blob<double, 2, 8, 4>(blob, planar).status), Status::DimensionMismatch);
}

// Every truncation is refused; random corruption (checksum fixed up, so that the field checks
// see it) never crashes and never yields a model with non-finite or unvalidated content.
TEST(ModelBlobReader, SurvivesTruncationAndRandomCorruption) {
  const Bytes golden_blob = read_file(golden("model_v1_d3.birp"));
  Model3 model;
  for (std::size_t n = 0; n < golden_blob.size(); ++n) {
    const Bytes cut(golden_blob.begin(), golden_blob.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_NE((read_model_blob<double, 3, 8, 4>(cut, model).status), Status::Ok) << n;
  }
  std::mt19937_64 rng(81);
  int accepted = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Bytes blob = golden_blob;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) {
      blob[testing::random_index(rng, blob.size() - 4)] = static_cast<std::byte>(rng() & 0xFFU);
    }
    fix_checksum(blob);
    const BlobReport report = read_model_blob<double, 3, 8, 4>(blob, model);
    if (report.status != Status::Ok) {
      EXPECT_EQ(model.arm[0].components, 0U);
      continue;
    }
    ++accepted;  // e.g. a flipped reserved byte or a still-valid value
    for (std::size_t k = 0; k < model.arm[0].components; ++k) {
      for (std::size_t j = 0; j < model.arm[0].frames; ++j) {
        EXPECT_TRUE(model.arm[0].component[k].in_frame[j].covariance.allFinite());
        Cholesky<double, 6> factor;
        EXPECT_EQ(factor.compute(model.arm[0].component[k].in_frame[j].covariance), Status::Ok);
      }
    }
  }
  ::testing::Test::RecordProperty("accepted_mutations", accepted);
}

}  // namespace
}  // namespace birp
