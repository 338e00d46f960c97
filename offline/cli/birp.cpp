// birp: the workstation tool. Dispatches to the subcommands and turns their errors into a
// message and an exit status: 2 for a bad command line, 1 for anything else.
#include <cstring>
#include <exception>
#include <iostream>
#include <offline/output_set.hpp>
#include <span>
#include <string>

#include "arguments.hpp"
#include "commands.hpp"

namespace {

struct Command {
  const char* name;
  int (*run)(std::span<char* const>);
  const char* summary;
};

constexpr Command kCommands[] = {
    {"import", birp::cli::import_command,
     "import motive TAKE.csv: a Motive take into demonstrations"},
    {"synth", birp::cli::synth_command,
     "synthetic demonstrations (bezier2d, bezier3d, pouring, box)"},
    {"fit", birp::cli::fit_command, "fit a coordinated TP-GMM model and write its blob"},
    {"inspect", birp::cli::inspect_command, "validate a model blob and print what is inside"},
    {"generate", birp::cli::generate_command, "generate both arms' motions for a new task"},
    {"plot", birp::cli::plot_command, "draw demonstrations, models and motions as SVG"},
    {"paper", birp::cli::paper_command, "reproduce the paper's synthetic experiments"},
    {"sweep", birp::cli::sweep_command, "sweep sigma_repr and sigma_ctrl on those experiments"},
    {"meet", birp::cli::meet_command, "those experiments on held-out meeting points and starts"},
    {"fk", birp::cli::fk_command, "where an arm's tool is for given joint angles"},
    {"ik", birp::cli::ik_command, "joint angles that put an arm's tool at a pose"},
    {"review", birp::cli::review_command, "a robot run's log against the offline motion it ran"},
};

void print_usage(std::ostream& out) {
  out << "usage: birp COMMAND [ARGS...]   (birp COMMAND --help for its options)\n\n"
         "Demonstrations in, coordinated models and motions out (docs/ and offline/README.md).\n\n"
         "commands:\n";
  for (const Command& c : kCommands) {
    std::string name = c.name;
    name.resize(10, ' ');
    out << "  " << name << c.summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  // An interrupted command leaves its outputs as they were and no temporary behind.
  birp::offline::remove_temporaries_on_signals();
  const std::span<char* const> args(argv, static_cast<std::size_t>(argc));
  if (args.size() < 2 || std::strcmp(args[1], "--help") == 0 || std::strcmp(args[1], "-h") == 0) {
    print_usage(args.size() < 2 ? std::cerr : std::cout);
    return args.size() < 2 ? 2 : 0;
  }
  for (const Command& c : kCommands) {
    if (std::strcmp(args[1], c.name) != 0) continue;
    try {
      return c.run(args.subspan(2));
    } catch (const birp::cli::UsageError& e) {
      std::cerr << "birp " << c.name << ": " << e.what() << " (see birp " << c.name << " --help)\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "birp " << c.name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "birp: unknown command '" << args[1] << "'\n";
  print_usage(std::cerr);
  return 2;
}
