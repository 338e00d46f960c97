#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <birp/bimanual_model.hpp>
#include <birp/bimanual_pose_model.hpp>
#include <birp/crc32.hpp>
#include <birp/model_blob_format.hpp>

namespace birp::offline {

namespace detail {

// Little-endian writes, the writer's half of libbirp's ByteReader: appended, or placed at an
// offset of the blob (header fields are placed at the offsets of model_blob_format.hpp).
class ByteWriter {
 public:
  explicit ByteWriter(std::size_t initial_size) : bytes_(initial_size) {}

  void u8(std::uint8_t v) { bytes_.push_back(static_cast<std::byte>(v)); }
  void u16(std::uint16_t v) { append(v, 2); }
  void u32(std::uint32_t v) { append(v, 4); }
  void f32(float v) { append(std::bit_cast<std::uint32_t>(v), 4); }

  void u8_at(std::size_t offset, std::uint8_t v) { bytes_[offset] = static_cast<std::byte>(v); }
  void u16_at(std::size_t offset, std::uint16_t v) { place(offset, v, 2); }
  void u32_at(std::size_t offset, std::uint32_t v) { place(offset, v, 4); }
  void f32_at(std::size_t offset, float v) { place(offset, std::bit_cast<std::uint32_t>(v), 4); }

  [[nodiscard]] std::size_t size() const { return bytes_.size(); }
  [[nodiscard]] std::vector<std::byte>& bytes() { return bytes_; }

 private:
  void append(std::uint32_t v, std::size_t count) {
    bytes_.resize(bytes_.size() + count);
    place(bytes_.size() - count, v, count);
  }
  void place(std::size_t offset, std::uint32_t v, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i)
      bytes_[offset + i] = static_cast<std::byte>((v >> (8 * i)) & 0xFFU);
  }
  std::vector<std::byte> bytes_;
};

// One section; a pose model's arm section also writes its base orientations.
template <typename S, int D, int K, int P>
[[nodiscard]] Status write_section(const PhaseModel<S, D, K, P>& model, blob::SectionRole role,
                                   const typename PoseModel<S, K, P>::Bases* bases,
                                   ByteWriter& out) {
  constexpr int N = 2 * D;
  if (model.components < 1 || model.components > 255 || model.frames < 1 || model.frames > 255) {
    return Status::InvalidArgument;
  }
  out.u8(static_cast<std::uint8_t>(role));
  out.u8(static_cast<std::uint8_t>(model.components));
  out.u8(static_cast<std::uint8_t>(model.frames));
  out.u8(0);
  for (std::size_t j = 0; j < model.frames; ++j) {
    out.u8(static_cast<std::uint8_t>(model.frame[j].kind));
    out.u8(model.frame[j].object);
    out.u16(0);
    out.f32(static_cast<float>(model.frame[j].weight));
  }
  for (std::size_t k = 0; k < model.components; ++k) {
    const PhaseComponent<S, D, P>& c = model.component[k];
    out.f32(static_cast<float>(c.prior));
    out.f32(static_cast<float>(c.phase_mean));
    out.f32(static_cast<float>(c.phase_variance));
    for (std::size_t j = 0; j < model.frames; ++j) {
      const AffineConditional<S, 1, N>& conditional = c.in_frame[j];
      for (int i = 0; i < N; ++i)
        out.f32(static_cast<float>(conditional.offset[i]));
      for (int i = 0; i < N; ++i)
        out.f32(static_cast<float>(conditional.slope(i, 0)));
      for (int r = 0; r < N; ++r) {
        for (int col = r; col < N; ++col)
          out.f32(static_cast<float>(conditional.covariance(r, col)));
      }
      if (bases != nullptr) {
        for (int i = 0; i < static_cast<int>(blob::kQuaternionReals); ++i)
          out.f32(static_cast<float>((*bases)[k][j].coeffs()[i]));
      }
    }
  }
  return Status::Ok;
}

// Header, sections and checksum of either model: `major` and `state` say which it is.
template <typename Model>
[[nodiscard]] Status write_blob(const Model& model, std::uint16_t major, blob::StateKind state,
                                std::uint8_t dimension, std::vector<std::byte>& out) {
  bool label_ended = false;
  for (const char c : model.label) {
    label_ended = label_ended || c == '\0';
    const auto u = static_cast<unsigned char>(c);
    if ((label_ended && c != '\0') || (!label_ended && (u < 0x20 || u > 0x7E))) {
      return Status::InvalidArgument;
    }
  }
  if (!label_ended) return Status::InvalidArgument;  // the reader needs its terminator
  ByteWriter w(blob::kHeaderSize);                   // reserved fields stay zero
  for (std::size_t i = 0; i < blob::kMagic.size(); ++i)
    w.u8_at(blob::kMagicOffset + i, static_cast<std::uint8_t>(blob::kMagic[i]));
  w.u16_at(blob::kVersionMajorOffset, major);
  w.u16_at(blob::kVersionMinorOffset, blob::kVersionMinor);
  w.u32_at(blob::kByteOrderOffset, blob::kByteOrderMark);
  w.u8_at(blob::kDimensionOffset, dimension);
  w.u8_at(blob::kSectionCountOffset, model.has_relative_model ? 3 : 2);
  w.u8_at(blob::kRealSizeOffset, blob::kRealSize);
  w.u8_at(blob::kStateOffset, static_cast<std::uint8_t>(state));
  w.f32_at(blob::kDurationOffset, static_cast<float>(model.timing.duration));
  w.f32_at(blob::kTimeStepOffset, static_cast<float>(model.timing.time_step));
  w.u16_at(blob::kPhaseSamplesOffset, model.timing.phase_samples);
  w.f32_at(blob::kControlCostOffset, static_cast<float>(model.tracking.control_cost));
  w.f32_at(blob::kSigmaCtrlOffset, static_cast<float>(model.tracking.sigma_ctrl));
  w.f32_at(blob::kMinPrecisionOffset, static_cast<float>(model.tracking.min_precision));
  w.f32_at(blob::kMaxPrecisionOffset, static_cast<float>(model.tracking.max_precision));
  for (std::size_t i = 0; i < blob::kLabelSize && i < model.label.size(); ++i)
    w.u8_at(blob::kLabelOffset + i, static_cast<std::uint8_t>(model.label[i]));
  for (const Arm arm : {Arm::Left, Arm::Right}) {
    const auto role = arm == Arm::Left ? blob::SectionRole::LeftArm : blob::SectionRole::RightArm;
    if (const Status s =
            write_section(arm_chart(model, index(arm)), role, arm_bases(model, index(arm)), w);
        !is_ok(s)) {
      return s;
    }
  }
  if (model.has_relative_model) {
    if (const Status s =
            write_section(model.relative, blob::SectionRole::RelativeMotion, nullptr, w);
        !is_ok(s)) {
      return s;
    }
  }
  w.u32_at(blob::kTotalSizeOffset, static_cast<std::uint32_t>(w.size() + blob::kChecksumSize));
  w.u32(crc32(w.bytes()));
  out = std::move(w.bytes());
  return Status::Ok;
}

}  // namespace detail

// The model blob of docs/model-blob.md (every offset and size from model_blob_format.hpp), reals
// rounded to binary32: format 1.0 for a position model (what 1.0 readers run). InvalidArgument
// for what the format cannot hold: a label that is not printable ASCII or not NUL-terminated
// within its 40 bytes, counts above 255, D above 255. The values themselves are checked by
// reading the blob back (read_model_blob), which `birp fit` does before writing the file.
template <typename S, int D, int K, int P>
[[nodiscard]] Status write_model_blob(const BimanualModel<S, D, K, P>& model,
                                      std::vector<std::byte>& out) {
  static_assert(D >= 1 && D <= 255, "D is one byte in the blob");
  return detail::write_blob(model, blob::kPositionVersionMajor, blob::StateKind::Positions,
                            static_cast<std::uint8_t>(D), out);
}

// The same for a pose model: format 2.0, state "poses" (the base orientations as they are: the
// reader checks that they are unit quaternions).
template <typename S, int K, int P>
[[nodiscard]] Status write_model_blob(const BimanualPoseModel<S, K, P>& model,
                                      std::vector<std::byte>& out) {
  return detail::write_blob(model, blob::kVersionMajor, blob::StateKind::Poses,
                            static_cast<std::uint8_t>(blob::kPosePositionDimension), out);
}

}  // namespace birp::offline
