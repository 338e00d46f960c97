#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace birp::drivers::tools {

// Parses a program's command line (CLI11), with `usage` as its help (--help, -h). Empty to go
// on; else the exit status: 0 after printing the help, 2 after saying what is wrong on stderr.
[[nodiscard]] std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv,
                                                    const char* usage);

// Whole-string number parsing for options and files: false on anything but a number.
[[nodiscard]] bool parse_double(std::string_view text, double& value);
[[nodiscard]] bool parse_unsigned(std::string_view text, std::uint64_t& value);  // 0x.. allowed

// Splits a comma-separated line into numbers; false unless it has exactly values.size().
[[nodiscard]] bool parse_csv_numbers(std::string_view line, std::span<double> values);

}  // namespace birp::drivers::tools
