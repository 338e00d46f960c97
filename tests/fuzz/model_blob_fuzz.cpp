// Fuzz target: the model blob validator at the offline tool's capacities (2-D and 3-D position
// models and pose models, as `birp inspect` and `birp generate` read a blob) and at the robot's
// (birp-runtime's CURI controller), fed any bytes: as they come (the checksum refuses nearly all of
// them), and with the total size and checksum made to match, so that the field checks behind them
// are reached.
#include <offline/model_capacity.hpp>
#include <runtime/curi_controller.hpp>
#include <vector>

#include <birp/model_blob_reader.hpp>

#include "../support/blob_edits.hpp"
#include "fuzz_input.hpp"

namespace {

template <typename Model>
void read_as(std::span<const std::byte> blob) {
  static Model model;  // large: not on the stack
  const birp::BlobReport report = birp::read_model_blob(blob, model);
  // A refusal points into the blob (or just past its end, for a truncation).
  if (!birp::is_ok(report.status) && report.offset > blob.size()) birp::testing::violated();
}

void read_all(std::span<const std::byte> blob) {
  using namespace birp;
  read_as<offline::OfflineModel<2>>(blob);
  read_as<offline::OfflineModel<3>>(blob);
  read_as<BimanualPoseModel<double, offline::kMaxComponents, offline::kMaxFrames>>(blob);
  read_as<BimanualModel<double, 3, runtime::kCuriComponents, runtime::kCuriFrames>>(blob);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace birp;
  const std::span<const std::byte> blob(reinterpret_cast<const std::byte*>(data), size);
  read_all(blob);
  if (size >= blob::kHeaderSize + blob::kChecksumSize) {
    std::vector<std::byte> fixed(blob.begin(), blob.end());
    testing::put_u32(fixed, blob::kTotalSizeOffset, static_cast<std::uint32_t>(size));
    testing::fix_checksum(fixed);
    read_all(fixed);
  }
  return 0;
}
