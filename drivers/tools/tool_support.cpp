#include "tool_support.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace birp::drivers::tools {

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const char* usage) {
  app.set_help_flag();
  bool help = false;
  app.add_flag("--help,-h", help);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (!help) {
      std::fprintf(stderr, "error: %s\n%s", e.what(), usage);
      return 2;
    }
  }
  if (help) {
    std::fputs(usage, stdout);
    return 0;
  }
  return std::nullopt;
}

bool parse_double(std::string_view text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  return error == std::errc{} && ptr == end && std::isfinite(value);
}

bool parse_unsigned(std::string_view text, std::uint64_t& value) {
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    text.remove_prefix(2);
    base = 16;
  }
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value, base);
  return !text.empty() && error == std::errc{} && ptr == end;
}

bool parse_csv_numbers(std::string_view line, std::span<double> values) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
    line.remove_suffix(1);
  std::size_t count = 0;
  while (true) {
    const std::size_t comma = line.find(',');
    std::string_view field = line.substr(0, comma);
    while (!field.empty() && field.front() == ' ')
      field.remove_prefix(1);
    while (!field.empty() && field.back() == ' ')
      field.remove_suffix(1);
    if (count == values.size() || !parse_double(field, values[count])) return false;
    ++count;
    if (comma == std::string_view::npos) break;
    line.remove_prefix(comma + 1);
  }
  return count == values.size();
}

}  // namespace birp::drivers::tools
