#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace birp::cli {

// Bad command lines: reported with the command's usage, exit status 2.
struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct OptionSpec {
  std::string name;        // "--output"
  std::string value_name;  // "FILE"; empty for a flag
  std::string help;
  std::string default_value = {};
  std::string short_name = {};  // "-o"
  bool repeatable = false;
};

// A command's options as a table (name, value, help, default), parsed by CLI11: `--name value`,
// `--name=value`, flags, short aliases, positional arguments and --help, whose text is written
// from the table. Unknown options, missing values, repeats of a non-repeatable option and wrong
// positional counts throw UsageError.
class Arguments {
 public:
  Arguments(std::string usage, std::string description, std::vector<OptionSpec> options,
            std::size_t min_positionals, std::size_t max_positionals);

  // false when --help was asked for (the help is printed to stdout).
  [[nodiscard]] bool parse(std::span<char* const> arguments);

  [[nodiscard]] bool given(const std::string& name) const;
  [[nodiscard]] std::string value(const std::string& name) const;  // or the default
  [[nodiscard]] std::vector<std::string> values(const std::string& name) const;
  [[nodiscard]] double number(const std::string& name) const;
  [[nodiscard]] int integer(const std::string& name) const;
  [[nodiscard]] const std::vector<std::string>& positionals() const { return positionals_; }
  [[nodiscard]] std::string help() const;

 private:
  [[nodiscard]] const OptionSpec& spec(const std::string& name) const;

  std::string usage_;
  std::string description_;
  std::vector<OptionSpec> options_;
  std::size_t min_positionals_;
  std::size_t max_positionals_;
  std::vector<std::pair<std::string, std::string>> given_;
  std::vector<std::string> positionals_;
};

}  // namespace birp::cli
