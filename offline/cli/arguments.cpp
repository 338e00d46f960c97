#include "arguments.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <offline/text_fields.hpp>

namespace birp::cli {

Arguments::Arguments(std::string usage, std::string description, std::vector<OptionSpec> options,
                     std::size_t min_positionals, std::size_t max_positionals)
    : usage_(std::move(usage)),
      description_(std::move(description)),
      options_(std::move(options)),
      min_positionals_(min_positionals),
      max_positionals_(max_positionals) {
  options_.push_back({"--help", "", "print this help and exit", "", "-h"});
}

bool Arguments::parse(std::span<char* const> arguments) {
  // CLI11 parses; the table above stays the one place that names, documents and reads options.
  CLI::App app;
  app.set_help_flag();
  std::vector<std::pair<const OptionSpec*, CLI::Option*>> declared;
  for (const OptionSpec& o : options_) {
    const std::string names = o.short_name.empty() ? o.name : o.short_name + "," + o.name;
    CLI::Option* option = o.value_name.empty() ? app.add_flag(names)->disable_flag_override()
                                               : app.add_option(names)->type_name(o.value_name);
    if (o.repeatable) option->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    declared.emplace_back(&o, option);
  }
  app.add_option("arguments", positionals_)->expected(0, CLI::detail::expected_max_vector_size);
  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (app.get_option("--help")->count() == 0) throw UsageError(e.what());
  }
  if (app.get_option("--help")->count() > 0) {
    std::cout << help();
    return false;
  }
  for (const auto& [spec, option] : declared) {
    if (!spec->repeatable && option->count() > 1) throw UsageError(spec->name + " given twice");
    if (spec->value_name.empty()) {
      if (option->count() > 0) given_.emplace_back(spec->name, "");
    } else {
      for (const std::string& value : option->results())
        given_.emplace_back(spec->name, value);
    }
  }
  if (positionals_.size() < min_positionals_ || positionals_.size() > max_positionals_) {
    throw UsageError(
        "expected " +
        (min_positionals_ == max_positionals_
             ? std::to_string(min_positionals_)
             : std::to_string(min_positionals_) + " to " + std::to_string(max_positionals_)) +
        " argument(s), got " + std::to_string(positionals_.size()));
  }
  return true;
}

const OptionSpec& Arguments::spec(const std::string& name) const {
  for (const OptionSpec& o : options_) {
    if (o.name == name) return o;
  }
  throw std::logic_error("option " + name + " was not declared");
}

bool Arguments::given(const std::string& name) const {
  for (const auto& [n, v] : given_) {
    if (n == name) return true;
  }
  return false;
}

std::string Arguments::value(const std::string& name) const {
  for (const auto& [n, v] : given_) {
    if (n == name) return v;
  }
  return spec(name).default_value;
}

std::vector<std::string> Arguments::values(const std::string& name) const {
  std::vector<std::string> out;
  for (const auto& [n, v] : given_) {
    if (n == name) out.push_back(v);
  }
  return out;
}

double Arguments::number(const std::string& name) const {
  double v = 0.0;
  if (!offline::parse_number(value(name), v) || !std::isfinite(v)) {
    throw UsageError(name + ": '" + value(name) + "' is not a number");
  }
  return v;
}

int Arguments::integer(const std::string& name) const {
  const double v = number(name);
  if (v != std::floor(v) || std::abs(v) > 1e9) {
    throw UsageError(name + ": '" + value(name) + "' is not an integer");
  }
  return static_cast<int>(v);
}

std::string Arguments::help() const {
  std::string out = "usage: " + usage_ + "\n\n" + description_ + "\n\noptions:\n";
  for (const OptionSpec& o : options_) {
    std::string left = "  " + (o.short_name.empty() ? "" : o.short_name + ", ") + o.name +
                       (o.value_name.empty() ? "" : " " + o.value_name);
    if (left.size() < 30) {
      left.append(30 - left.size(), ' ');
    } else {
      left += "\n" + std::string(30, ' ');
    }
    out += left + o.help;
    if (!o.default_value.empty()) out += " (default " + o.default_value + ")";
    if (o.repeatable) out += " (repeatable)";
    out += "\n";
  }
  return out;
}

}  // namespace birp::cli
