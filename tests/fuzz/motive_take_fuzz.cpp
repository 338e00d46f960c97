// Fuzz target: an OptiTrack Motive take (the real take's bodies: Left, Right, Box), imported as
// `birp import` does, then split at its rests (`--segments auto`): the segments lie inside the
// take, in order, without overlapping.
#include <offline/motive_import.hpp>
#include <offline/motive_take.hpp>
#include <stdexcept>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace birp::offline;
  MotiveImportOptions options;
  options.left = "Left";
  options.right = "Right";
  options.objects = {{"Box", "box"}};
  try {
    const MotiveTake take =
        parse_motive_take(birp::testing::as_text(data, size), "fuzz.csv", {"Left", "Right", "Box"});
    const DemonstrationSet set = import_motive(take, options);
    const Demonstration& whole = set.demos.front();
    const std::vector<TimeRange> segments = find_motion_segments(whole, RestRule{});
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const TimeRange& s = segments[i];
      if (!(s.begin < s.end) || s.begin < whole.time.front() || s.end > whole.time.back() ||
          (i > 0 && segments[i - 1].end > s.begin)) {
        birp::testing::violated();
      }
    }
    (void)split_demonstrations(set, segments);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
