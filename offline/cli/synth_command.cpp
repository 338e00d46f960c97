#include <iostream>
#include <offline/demonstration_file.hpp>
#include <offline/synthetic_demonstrations.hpp>

#include "arguments.hpp"
#include "commands.hpp"

namespace birp::cli {

int synth_command(std::span<char* const> arguments) {
  Arguments args("birp synth bezier2d|bezier3d|pouring|box [--demos N] [--seed S] -o OUT",
                 "Writes synthetic demonstrations (docs/demonstrations.md): the paper's Bezier\n"
                 "curves in 2-D or 3-D (method.md section 9), or the two real task types in\n"
                 "CURI's workspace: pouring (leader-follower, object cup) and box carrying\n"
                 "(synergistic, object box).",
                 {{"--demos", "N", "demonstrations (pouring, box)",
                   std::to_string(offline::kDefaultSyntheticDemos)},
                  {"--seed", "S", "random seed (pouring, box)",
                   std::to_string(offline::kDefaultSyntheticSeed)},
                  {"--output", "OUT", "demonstrations to write (.csv or .npy)", "", "-o"}},
                 1, 1);
  if (!args.parse(arguments)) return 0;
  if (!args.given("--output")) throw UsageError("--output is required");
  const std::string& kind = args.positionals()[0];
  const auto seed = static_cast<std::uint64_t>(args.integer("--seed"));
  if (offline::is_fixed_synthetic_set(kind)) {
    // The paper's fixed set: an option that could not change it must not look as if it did.
    for (const char* option : {"--demos", "--seed"}) {
      if (args.given(option)) throw UsageError(std::string(option) + " is for pouring and box");
    }
  }
  offline::DemonstrationSet set;
  try {
    set = offline::synthetic_demonstrations(kind, args.integer("--demos"), seed);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  offline::write_demonstrations(set, args.value("--output"));
  std::cerr << "wrote " << set.demos.size() << " " << kind << " demonstration(s) to "
            << args.value("--output") << "\n";
  return 0;
}

}  // namespace birp::cli
