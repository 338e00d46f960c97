#include "arguments.hpp"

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
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    std::string arg = arguments[i];
    if (arg.size() < 2 || arg[0] != '-' ||
        (arg.size() > 1 && std::isdigit(static_cast<unsigned char>(arg[1])) != 0)) {
      positionals_.push_back(arg);
      continue;
    }
    std::string inline_value;
    bool has_inline = false;
    if (const std::size_t eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      inline_value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      has_inline = true;
    }
    const OptionSpec* found = nullptr;
    for (const OptionSpec& o : options_) {
      if (o.name == arg || (!o.short_name.empty() && o.short_name == arg)) found = &o;
    }
    if (found == nullptr) throw UsageError("unknown option " + arg);
    if (found->name == "--help") {
      std::cout << help();
      return false;
    }
    std::string value;
    if (!found->value_name.empty()) {
      if (has_inline) {
        value = inline_value;
      } else if (i + 1 < arguments.size()) {
        value = arguments[++i];
      } else {
        throw UsageError(found->name + " needs a value (" + found->value_name + ")");
      }
    } else if (has_inline) {
      throw UsageError(found->name + " takes no value");
    }
    if (!found->repeatable && given(found->name)) throw UsageError(found->name + " given twice");
    given_.emplace_back(found->name, value);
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
