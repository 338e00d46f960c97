#pragma once

#include <span>

namespace birp::cli {

// The subcommands of `birp`; each gets the arguments after its name and returns the exit
// status. Errors are thrown: UsageError (exit 2) or any std::exception (exit 1), reported by
// main.
int import_command(std::span<char* const> arguments);
int synth_command(std::span<char* const> arguments);
int fit_command(std::span<char* const> arguments);
int inspect_command(std::span<char* const> arguments);
int generate_command(std::span<char* const> arguments);
int plot_command(std::span<char* const> arguments);
int paper_command(std::span<char* const> arguments);
int sweep_command(std::span<char* const> arguments);
int meet_command(std::span<char* const> arguments);
int fk_command(std::span<char* const> arguments);
int ik_command(std::span<char* const> arguments);
int review_command(std::span<char* const> arguments);

}  // namespace birp::cli
