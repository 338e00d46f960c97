#include <array>
#include <charconv>
#include <cmath>
#include <offline/text_fields.hpp>
#include <stdexcept>

namespace birp::offline {

namespace {
std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}
}  // namespace

std::vector<std::string_view> split_fields(std::string_view line, char separator) {
  line = trimmed(line);
  std::vector<std::string_view> out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = line.find(separator, begin);
    out.push_back(trimmed(line.substr(begin, end == std::string_view::npos ? end : end - begin)));
    if (end == std::string_view::npos) break;
    begin = end + 1;
  }
  return out;
}

bool parse_number(std::string_view field, double& out) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return false;
  double value = 0.0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  // "nan" and "inf" parse, but no input of ours means them: refused here, at every entry point.
  if (error != std::errc() || end != field.data() + field.size() || !std::isfinite(value)) {
    return false;
  }
  out = value;
  return true;
}

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  (void)error;  // 32 characters hold any double
  return {buffer.data(), end};
}

std::vector<double> parse_numbers(std::string_view text, std::size_t count,
                                  const std::string& what) {
  const std::vector<std::string_view> fields = split_fields(text);
  std::vector<double> out(fields.size());
  bool ok = fields.size() == count;
  for (std::size_t i = 0; ok && i < fields.size(); ++i)
    ok = parse_number(fields[i], out[i]);
  if (!ok) {
    throw std::invalid_argument(what + ": '" + std::string(text) + "' is not " +
                                std::to_string(count) + " comma-separated numbers");
  }
  return out;
}

}  // namespace birp::offline
