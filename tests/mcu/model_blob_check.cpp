#include <array>
#include <cstring>
#include <limits>

#include <birp/model_blob_reader.hpp>

#include "blob_edits.hpp"
#include "checks.hpp"
#include "golden_model_blob.hpp"

namespace birp::mcu {
namespace {

constexpr int D = 3;
constexpr int K = 8;  // the CURI default configuration's capacity
constexpr int P = 4;
using Bytes = std::array<std::byte, kGoldenModelBlob.size()>;

// In static storage: a model in double is some 40 kB.
template <typename S, int Components>
BimanualModel<S, D, Components, P> g_model;

template <typename S, int Components>
BlobReport read(std::span<const std::byte> blob) {
  return read_model_blob<S, D, Components, P>(blob, g_model<S, Components>);
}

template <typename S>
bool nothing_left(const BimanualModel<S, D, K, P>& m) {
  return m.arm[0].components + m.arm[1].components + m.relative.components == 0 &&
         !m.has_relative_model;
}

// Offsets into the golden blob (docs/model-blob.md): the first frame weight and the first
// conditional offset of section 0.
constexpr std::size_t kSection0 = blob::kHeaderSize;
constexpr std::size_t kFirstFrameWeight = kSection0 + blob::kSectionHeaderSize + 4;
constexpr std::size_t kFirstComponent =
    kSection0 + blob::kSectionHeaderSize + 3 * blob::kFrameRecordSize;
constexpr std::size_t kFirstConditional = kFirstComponent + 12;

struct Corruption {
  const char* name;
  void (*apply)(Bytes&);
  Status expected;
  const char* field;  // what the report must name
  bool fix_checksum;  // false: the checksum is what must catch it
};

constexpr std::array kCorruptions{
    Corruption{"bad magic", [](Bytes& b) { b[3] = std::byte{'X'}; }, Status::BadMagic, "magic",
               true},
    Corruption{"major version 3", [](Bytes& b) { b[blob::kVersionMajorOffset] = std::byte{3}; },
               Status::UnsupportedVersion, "format major version (this reader reads 1 and 2)",
               true},
    Corruption{"a flipped byte", [](Bytes& b) { b[kFirstConditional] ^= std::byte{1}; },
               Status::BadChecksum, "checksum", false},
    Corruption{"total size too large",
               [](Bytes& b) {
                 testing::put_u32(b, blob::kTotalSizeOffset,
                                  static_cast<std::uint32_t>(b.size() + 4));
               },
               Status::SizeMismatch, "total size", true},
    Corruption{"NaN frame weight",
               [](Bytes& b) {
                 testing::put_f32(b, kFirstFrameWeight, std::numeric_limits<float>::quiet_NaN());
               },
               Status::NonFinite, "frame weight (0, 1e6]", true},
    Corruption{"NaN conditional offset",
               [](Bytes& b) {
                 testing::put_f32(b, kFirstConditional + 8,
                                  std::numeric_limits<float>::quiet_NaN());
               },
               Status::NonFinite, "conditional offset (|x| <= 1e3)", true},
    Corruption{"9 components, capacity 8", [](Bytes& b) { b[kSection0 + 1] = std::byte{K + 1}; },
               Status::CapacityExceeded, "component count", true},
    Corruption{"5 frames, capacity 4", [](Bytes& b) { b[kSection0 + 2] = std::byte{P + 1}; },
               Status::CapacityExceeded, "frame count", true},
};

Bytes g_copy;

}  // namespace

// The golden blob embedded at build time, read on the target: accepted with the counts its .json
// record gives, and refused with the documented status after each corruption (as the host suite
// does), truncated, or read into a model of smaller capacity.
template <typename S>
void check_model_blob(Checker& checker) {
  const auto& model = g_model<S, K>;
  checker.status("golden blob", read<S, K>(kGoldenModelBlob).status, Status::Ok);
  const GoldenModelRecord& record = kGoldenModelRecord;
  checker.holds("sections as recorded", (model.has_relative_model ? 3U : 2U) == record.sections);
  const std::array sections{&model.arm[0], &model.arm[1], &model.relative};
  bool counts = true;
  for (std::size_t s = 0; s < sections.size(); ++s) {
    counts = counts && sections[s]->components == record.components[s] &&
             sections[s]->frames == record.frames[s];
  }
  checker.holds("components and frames per section as recorded", counts);
  checker.holds("phase samples as recorded", model.timing.phase_samples == record.phase_samples);

  for (const Corruption& c : kCorruptions) {
    g_copy = kGoldenModelBlob;
    c.apply(g_copy);
    if (c.fix_checksum) testing::fix_checksum(g_copy);
    const BlobReport report = read<S, K>(g_copy);
    checker.status(c.name, report.status, c.expected);
    checker.holds("  reported at the expected field", std::strcmp(report.field, c.field) == 0);
    checker.holds("  and nothing usable left", nothing_left(model));
  }
  const std::span<const std::byte> truncated =
      std::span<const std::byte>(kGoldenModelBlob).first(kGoldenModelBlob.size() - 10);
  checker.status("truncated by 10 bytes", read<S, K>(truncated).status, Status::SizeMismatch);
  checker.status("2 components of capacity (the right arm has 3)",
                 read<S, 2>(kGoldenModelBlob).status, Status::CapacityExceeded);
}

template void check_model_blob<float>(Checker&);
template void check_model_blob<double>(Checker&);

}  // namespace birp::mcu
