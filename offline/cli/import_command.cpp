#include <cstdio>
#include <iostream>
#include <offline/demonstration_file.hpp>
#include <offline/motive_import.hpp>
#include <offline/text_fields.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "distinct_paths.hpp"

namespace birp::cli {

int import_command(std::span<char* const> arguments) {
  Arguments args(
      "birp import motive TAKE.csv --left BODY --right BODY [--object BODY[=NAME]]... -o OUT",
      "Reads an OptiTrack Motive CSV export (format 1.2x) into canonical demonstrations\n"
      "(docs/demonstrations.md): rigid bodies by name, mm to m, Motive's Y-up frame to the\n"
      "robot's by --rotation and --offset, short occlusions interpolated, quaternion signs\n"
      "continuous. Without --segments the whole take is one demonstration; --segments auto\n"
      "splits it at rest periods (inspect the split with --list-segments first).",
      {{"--left", "BODY", "rigid body of the left hand"},
       {"--right", "BODY", "rigid body of the right hand"},
       {"--object", "BODY[=NAME]", "an object's rigid body, named NAME in the output", "", "",
        true},
       {"--segments", "auto|B:E,...",
        "split into demonstrations: automatically or by time ranges (s)"},
       {"--list-segments", "", "print the segments and write nothing"},
       {"--rotation", "R", "capture-to-robot rotation: yup-to-zup, identity or AXIS:DEG,...",
        "yup-to-zup"},
       {"--offset", "X,Y,Z", "added after the rotation, m", "0,0,0"},
       {"--max-gap", "S", "longest occlusion interpolated, s", "0.1"},
       {"--rest-speed", "V", "--segments auto: hand speed below which they rest, m/s", "0.05"},
       {"--rest-time", "S", "--segments auto: shortest rest that separates demonstrations, s",
        "0.4"},
       {"--output", "OUT", "demonstrations to write (.csv or .npy)", "", "-o"}},
      2, 2);
  if (!args.parse(arguments)) return 0;
  if (args.positionals()[0] != "motive") throw UsageError("the only import format is 'motive'");
  if (!args.given("--left") || !args.given("--right"))
    throw UsageError("--left and --right are required");
  if (!args.given("--output") && !args.given("--list-segments"))
    throw UsageError("--output is required");
  require_distinct_outputs({{"TAKE", args.positionals()[1]}}, given_paths(args, {"--output"}));
  offline::MotiveImportOptions options;
  options.left = args.value("--left");
  options.right = args.value("--right");
  for (const std::string& spec : args.values("--object"))
    options.objects.push_back(offline::parse_motive_object(spec));
  options.mapping.rotation = offline::parse_rotation(args.value("--rotation"));
  const std::vector<double> offset = offline::parse_numbers(args.value("--offset"), 3, "--offset");
  options.mapping.offset = Eigen::Vector3d(offset[0], offset[1], offset[2]);
  options.max_gap = args.number("--max-gap");

  const offline::MotiveTake take =
      offline::read_motive_take(args.positionals()[1], offline::motive_bodies(options));
  std::cerr << take.source << ": " << take.frame.size() << " frames at "
            << offline::format_number(take.frame_rate) << " Hz, " << take.time.back()
            << " s, units " << take.length_units << "\n";
  offline::DemonstrationSet set = offline::import_motive(take, options);
  if (args.given("--segments")) {
    offline::RestRule rule;
    rule.rest_speed = args.number("--rest-speed");
    rule.min_rest = args.number("--rest-time");
    offline::SegmentedTake segmented = offline::segment_take(set, args.value("--segments"), rule);
    const std::vector<offline::TimeRange>& ranges = segmented.ranges;
    for (std::size_t i = 0; i < ranges.size(); ++i) {
      std::printf("segment %zu: %.3f - %.3f s (%.3f s)\n", i, ranges[i].begin, ranges[i].end,
                  ranges[i].end - ranges[i].begin);
    }
    set = std::move(segmented.set);
  }
  if (args.given("--list-segments")) return 0;
  offline::write_demonstrations(set, args.value("--output"));
  std::cerr << "wrote " << set.demos.size() << " demonstration(s) to " << args.value("--output")
            << "\n";
  return 0;
}

}  // namespace birp::cli
