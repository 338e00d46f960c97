#pragma once

#include <cstring>
#include <span>
#include <type_traits>
#include <utility>

#include <birp/bimanual_model.hpp>
#include <birp/bimanual_pose_model.hpp>
#include <birp/byte_reader.hpp>
#include <birp/crc32.hpp>
#include <birp/model_blob_format.hpp>

namespace birp {

// Why a blob was refused, and where: the byte offset of the offending field, a short name for
// it, and (when it applies) the section, component and frame it belongs to.
struct BlobReport {
  Status status = Status::Ok;
  std::size_t offset = 0;
  const char* field = "";
  int section = -1;
  int component = -1;
  int frame = -1;
};

namespace detail {

template <typename S, int K, int P, typename Model>
class BlobParser {
 public:
  // A position model's arms are phase models at its D, a pose model's charts at D = 6 with a
  // base orientation per component and frame (its D byte says 3).
  static constexpr bool kPoses = is_pose_model<Model>;
  using Chart = std::remove_reference_t<decltype(arm_chart(std::declval<Model&>(), 0))>;
  static constexpr int D =
      kPoses ? static_cast<int>(blob::kPosePositionDimension) : Chart::kDimension;

  BlobParser(std::span<const std::byte> blob, Model& out) : blob_(blob), in_(blob), out_(out) {}

  BlobReport parse() {
    if (!header()) return report_;
    for (std::size_t s = 0; s < sections_; ++s) {
      section_ = static_cast<int>(s);
      const bool ok =
          s < 2 ? section(arm_chart(out_, s), arm_bases(out_, s)) : section(out_.relative, nullptr);
      if (!ok) return report_;
    }
    section_ = -1;
    if (in_.offset() != blob_.size() - blob::kChecksumSize) {
      fail(Status::SizeMismatch, in_.offset(), "end of sections");
    }
    return report_;
  }

 private:
  bool fail(Status status, std::size_t offset, const char* field) {
    report_ = {status, offset, field, section_, component_, frame_};
    return false;
  }

  bool header() {
    if (blob_.size() < blob::kHeaderSize + blob::kChecksumSize) {
      return fail(Status::SizeMismatch, 0, "header");
    }
    for (std::size_t i = 0; i < blob::kMagic.size(); ++i) {
      if (static_cast<char>(blob_[i]) != blob::kMagic[i]) return fail(Status::BadMagic, 0, "magic");
    }
    in_.seek(blob::kVersionMajorOffset);
    std::uint16_t major = 0;
    std::uint16_t minor = 0;
    std::uint32_t byte_order = 0;
    std::uint32_t total = 0;
    (void)(in_.u16(major) && in_.u16(minor) && in_.u32(byte_order) && in_.u32(total));
    if (major != blob::kPositionVersionMajor && major != blob::kVersionMajor) {
      return fail(Status::UnsupportedVersion, blob::kVersionMajorOffset,
                  "format major version (this reader reads 1 and 2)");
    }
    if (byte_order != blob::kByteOrderMark) {
      return fail(
          byte_order == blob::kSwappedByteOrderMark ? Status::WrongByteOrder : Status::BadMagic,
          blob::kByteOrderOffset, "byte-order mark");
    }
    if (total != blob_.size())
      return fail(Status::SizeMismatch, blob::kTotalSizeOffset, "total size");
    ByteReader trailer(blob_, blob_.size() - blob::kChecksumSize);
    std::uint32_t stored = 0;
    (void)trailer.u32(stored);
    if (crc32(blob_.first(blob_.size() - blob::kChecksumSize)) != stored) {
      return fail(Status::BadChecksum, blob_.size() - blob::kChecksumSize, "checksum");
    }
    std::uint8_t dimension = 0;
    std::uint8_t sections = 0;
    std::uint8_t real_size = 0;
    std::uint8_t state = 0;
    in_.seek(blob::kDimensionOffset);
    (void)(in_.u8(dimension) && in_.u8(sections) && in_.u8(real_size) && in_.u8(state));
    if (major == blob::kPositionVersionMajor) state = 0;  // reserved in 1.0
    if (state > static_cast<std::uint8_t>(blob::StateKind::Poses)) {
      return fail(Status::InvalidArgument, blob::kStateOffset, "state (0 positions, 1 poses)");
    }
    if ((state == static_cast<std::uint8_t>(blob::StateKind::Poses)) != kPoses) {
      return fail(Status::DimensionMismatch, blob::kStateOffset,
                  kPoses ? "state (a position model: this reader reads poses)"
                         : "state (a pose model: this reader reads positions)");
    }
    if (dimension != D) return fail(Status::DimensionMismatch, blob::kDimensionOffset, "dimension");
    if (real_size != blob::kRealSize) {
      return fail(Status::UnsupportedVersion, blob::kRealSizeOffset, "real size");
    }
    if (sections != 2 && sections != 3) {
      return fail(Status::InvalidArgument, blob::kSectionCountOffset, "section count");
    }
    sections_ = sections;
    out_.has_relative_model = sections == 3;
    std::uint16_t samples = 0;
    if (!within(blob::kDurationOffset, "duration (0, 3600] s", out_.timing.duration, 0.0,
                blob::kMaxDuration, false) ||
        !positive(blob::kTimeStepOffset, "time step", out_.timing.time_step)) {
      return false;
    }
    in_.seek(blob::kPhaseSamplesOffset);
    (void)in_.u16(samples);
    if (samples < 2)
      return fail(Status::InvalidArgument, blob::kPhaseSamplesOffset, "phase samples");
    out_.timing.phase_samples = samples;
    const S grid = out_.timing.time_step * static_cast<S>(samples - 1);
    if (std::abs(grid - out_.timing.duration) > S(1e-4) * out_.timing.duration) {
      return fail(Status::InvalidArgument, blob::kTimeStepOffset,
                  "time step x (samples - 1) != duration");
    }
    auto& t = out_.tracking;
    if (!within(blob::kControlCostOffset, "control cost [1e-9, 1e6]", t.control_cost,
                blob::kMinControlCost, blob::kMaxControlCost) ||
        !within(blob::kSigmaCtrlOffset, "sigma_ctrl [0, 1e6]", t.sigma_ctrl, 0.0,
                blob::kMaxWeight) ||
        !within(blob::kMinPrecisionOffset, "min precision [1e-12, 1e12]", t.min_precision,
                blob::kMinPrecision, blob::kMaxPrecision) ||
        !within(blob::kMaxPrecisionOffset, "max precision [1e-12, 1e12]", t.max_precision,
                blob::kMinPrecision, blob::kMaxPrecision)) {
      return false;
    }
    if (t.max_precision < t.min_precision) {
      return fail(Status::InvalidArgument, blob::kMaxPrecisionOffset,
                  "max precision < min precision");
    }
    if (!label()) return false;
    in_.seek(blob::kHeaderSize);
    return true;
  }

  bool label() {
    bool ended = false;
    for (std::size_t i = 0; i < blob::kLabelSize; ++i) {
      const auto c = static_cast<unsigned char>(blob_[blob::kLabelOffset + i]);
      ended = ended || c == 0;
      if ((ended && c != 0) || (!ended && (c < 0x20 || c > 0x7E))) {
        return fail(Status::InvalidArgument, blob::kLabelOffset + i, "label (printable ASCII)");
      }
      out_.label[i] = static_cast<char>(c);
    }
    // Consumers print it as a C string: a label filling all 40 bytes would run past them.
    if (!ended) {
      return fail(Status::InvalidArgument, blob::kLabelOffset + blob::kLabelSize - 1,
                  "label (at most 39 characters, NUL-terminated)");
    }
    return true;
  }

  using Bases = typename PoseModel<S, K, P>::Bases;

  // Section section_ into `model`; an arm section of a pose model also fills `bases`.
  template <int Ds>
  bool section(PhaseModel<S, Ds, K, P>& model, Bases* bases) {
    const std::size_t start = in_.offset();
    std::uint8_t role = 0;
    std::uint8_t components = 0;
    std::uint8_t frames = 0;
    std::uint8_t reserved = 0;
    if (!(in_.u8(role) && in_.u8(components) && in_.u8(frames) && in_.u8(reserved))) {
      return fail(Status::SizeMismatch, start, "section header");
    }
    if (role != static_cast<std::uint8_t>(section_)) {
      return fail(Status::InvalidArgument, start, "section role (left, right, relative in order)");
    }
    if (components == 0 || frames == 0)
      return fail(Status::InvalidArgument, start + 1, "component or frame count");
    if (components > K) return fail(Status::CapacityExceeded, start + 1, "component count");
    if (frames > P) return fail(Status::CapacityExceeded, start + 2, "frame count");
    if (start + blob::section_size(Ds, components, frames, bases != nullptr) >
        blob_.size() - blob::kChecksumSize) {
      return fail(Status::SizeMismatch, start, "section length");
    }
    const bool relative_model =
        role == static_cast<std::uint8_t>(blob::SectionRole::RelativeMotion);
    bool seen_relative_frame = false;
    for (std::size_t j = 0; j < frames; ++j) {
      frame_ = static_cast<int>(j);
      const std::size_t at = in_.offset();
      std::uint8_t kind = 0;
      std::uint8_t object = 0;
      std::uint16_t unused = 0;
      (void)(in_.u8(kind) && in_.u8(object) && in_.u16(unused));
      const auto k = static_cast<FrameKind>(kind);
      const bool arm_kind = k == FrameKind::Start || k == FrameKind::End ||
                            k == FrameKind::Object || k == FrameKind::Relative;
      const bool relative_kind =
          k == FrameKind::RelativeStart || k == FrameKind::RelativeEnd || k == FrameKind::Object;
      if (kind > static_cast<std::uint8_t>(FrameKind::RelativeEnd) ||
          (relative_model ? !relative_kind : !arm_kind) ||
          (k == FrameKind::Relative && seen_relative_frame)) {
        return fail(Status::InvalidArgument, at, "frame kind");
      }
      seen_relative_frame = seen_relative_frame || k == FrameKind::Relative;
      if (object > blob::kMaxObjectIndex)
        return fail(Status::InvalidArgument, at + 1, "object index");
      model.frame[j].kind = k;
      model.frame[j].object = object;
      if (!within(in_.offset(), "frame weight (0, 1e6]", model.frame[j].weight, 0.0,
                  blob::kMaxWeight, false)) {
        return false;
      }
    }
    frame_ = -1;
    S prior_sum = S(0);
    for (std::size_t k = 0; k < components; ++k) {
      component_ = static_cast<int>(k);
      if (!component(model.component[k], frames, bases == nullptr ? nullptr : &(*bases)[k])) {
        return false;
      }
      prior_sum += model.component[k].prior;
    }
    component_ = -1;
    if (std::abs(prior_sum - S(1)) > S(1e-4))
      return fail(Status::InvalidArgument, start, "priors (sum != 1)");
    model.components = components;
    model.frames = frames;
    return true;
  }

  template <int Ds>
  bool component(PhaseComponent<S, Ds, P>& c, std::size_t frames,
                 std::array<Quaternion<S>, kSlots<P>>* base) {
    constexpr int N = 2 * Ds;
    if (!real(in_.offset(), "prior", c.prior)) return false;
    if (c.prior < S(0)) return fail(Status::InvalidArgument, in_.offset() - 4, "prior");
    if (!within(in_.offset(), "phase mean [-1, 2]", c.phase_mean, blob::kPhaseMeanMin,
                blob::kPhaseMeanMax) ||
        !within(in_.offset(), "phase variance (0, 100]", c.phase_variance, 0.0,
                blob::kMaxPhaseVariance, false)) {
      return false;
    }
    for (std::size_t j = 0; j < frames; ++j) {
      frame_ = static_cast<int>(j);
      auto& conditional = c.in_frame[j];
      for (int i = 0; i < N; ++i) {
        if (!within(in_.offset(), "conditional offset (|x| <= 1e3)", conditional.offset[i],
                    -blob::kMaxPlausiblePosition, blob::kMaxPlausiblePosition)) {
          return false;
        }
      }
      for (int i = 0; i < N; ++i) {
        if (!within(in_.offset(), "conditional slope (|x| <= 1e6)", conditional.slope(i, 0),
                    -blob::kMaxSlope, blob::kMaxSlope)) {
          return false;
        }
      }
      const std::size_t at = in_.offset();
      for (int r = 0; r < N; ++r) {
        for (int col = r; col < N; ++col) {
          if (!within(in_.offset(), "conditional covariance (|x| <= 1e6)",
                      conditional.covariance(r, col), -blob::kMaxVariance, blob::kMaxVariance)) {
            return false;
          }
          conditional.covariance(col, r) = conditional.covariance(r, col);
        }
      }
      Cholesky<S, N> factor;
      if (!is_ok(factor.compute(conditional.covariance))) {
        return fail(Status::NotPositiveDefinite, at, "conditional covariance");
      }
      if (base != nullptr && !base_orientation((*base)[j])) return false;
    }
    frame_ = -1;
    return true;
  }

  // x, y, z, w of a unit quaternion (to kQuaternionNormTolerance), normalised.
  bool base_orientation(Quaternion<S>& q) {
    const std::size_t at = in_.offset();
    for (std::size_t i = 0; i < blob::kQuaternionReals; ++i) {
      if (!real(in_.offset(), "base orientation (unit quaternion)",
                q.coeffs()[static_cast<int>(i)])) {
        return false;
      }
    }
    if (std::abs(q.norm() - S(1)) > static_cast<S>(blob::kQuaternionNormTolerance)) {
      return fail(Status::InvalidArgument, at, "base orientation (unit quaternion)");
    }
    q.normalize();
    return true;
  }

  bool real(std::size_t at, const char* field, S& out) {
    in_.seek(at);
    float v = 0.0F;
    if (!in_.f32(v)) return fail(Status::SizeMismatch, at, field);
    if (!std::isfinite(v)) return fail(Status::NonFinite, at, field);
    out = static_cast<S>(v);
    return true;
  }

  bool positive(std::size_t at, const char* field, S& out) {
    if (!real(at, field, out)) return false;
    return out > S(0) || fail(Status::InvalidArgument, at, field);
  }

  // A real in [lo, hi] (in (lo, hi] when !closed_below): the plausible magnitudes.
  bool within(std::size_t at, const char* field, S& out, double lo, double hi,
              bool closed_below = true) {
    if (!real(at, field, out)) return false;
    const bool above = closed_below ? out >= static_cast<S>(lo) : out > static_cast<S>(lo);
    return (above && out <= static_cast<S>(hi)) || fail(Status::InvalidArgument, at, field);
  }

  std::span<const std::byte> blob_;
  ByteReader in_;
  Model& out_;
  BlobReport report_{};
  std::size_t sections_ = 0;
  int section_ = -1;
  int component_ = -1;
  int frame_ = -1;
};

}  // namespace detail

// Validates a model blob (docs/model-blob.md) and reads it into `out`, without allocating:
// magic, version, byte order, size, checksum, dimension against D, counts against the capacity
// K and P, every real finite, every covariance positive definite, priors summing to one. On
// failure `out` holds no usable model (its counts are zero) and the report says why and where.
// A pose model blob (DimensionMismatch at the state byte for a position model, and the other
// way round) is read by the overload below.
template <typename S, int D, int K, int P>
[[nodiscard]] BlobReport read_model_blob(std::span<const std::byte> blob,
                                         BimanualModel<S, D, K, P>& out) {
  const BlobReport report =
      detail::BlobParser<S, K, P, BimanualModel<S, D, K, P>>(blob, out).parse();
  if (!is_ok(report.status)) {
    for (auto& arm : out.arm)
      arm.components = arm.frames = 0;
    out.relative.components = out.relative.frames = 0;
    out.has_relative_model = false;
  }
  return report;
}

// The same for a pose model (format 2.0 with poses): also every base orientation a unit
// quaternion, to kQuaternionNormTolerance, stored normalised.
template <typename S, int K, int P>
[[nodiscard]] BlobReport read_model_blob(std::span<const std::byte> blob,
                                         BimanualPoseModel<S, K, P>& out) {
  const BlobReport report =
      detail::BlobParser<S, K, P, BimanualPoseModel<S, K, P>>(blob, out).parse();
  if (!is_ok(report.status)) {
    for (auto& arm : out.arm)
      arm.chart.components = arm.chart.frames = 0;
    out.relative.components = out.relative.frames = 0;
    out.has_relative_model = false;
  }
  return report;
}

}  // namespace birp
