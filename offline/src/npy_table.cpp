#include <bit>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <offline/npy_table.hpp>
#include <offline/whole_file.hpp>
#include <stdexcept>
#include <variant>
#include <vector>

namespace birp::offline {

namespace {

constexpr std::string_view kMagic = "\x93NUMPY";

// The subset of Python literals an NPY header uses: dicts, lists, tuples, strings, integers,
// True/False.
struct Literal {
  using List = std::vector<Literal>;  // list or tuple
  struct Entry;
  using Dict = std::vector<Entry>;
  std::variant<std::string, long long, bool, List, Dict> value;
};
struct Literal::Entry {
  std::string key;
  Literal value;
};

class LiteralParser {
 public:
  LiteralParser(std::string_view text, std::string source)
      : text_(text), source_(std::move(source)) {}

  Literal parse() {
    Literal v = value();
    skip_space();
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(source_ + ": NPY header: " + what + " at offset " +
                                std::to_string(at_));
  }
  void skip_space() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_])) != 0)
      ++at_;
  }
  bool take(char c) {
    skip_space();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  Literal value() {
    skip_space();
    if (at_ >= text_.size()) fail("unexpected end");
    const char c = text_[at_];
    if (c == '{' || c == '[' || c == '(') {
      // The parser recurses per level: a bound, or a hostile header overflows the stack.
      if (++depth_ > kMaxDepth) fail("nested deeper than " + std::to_string(kMaxDepth) + " levels");
      Literal v = c == '{' ? dict() : sequence(c, c == '[' ? ']' : ')');
      --depth_;
      return v;
    }
    if (c == '\'' || c == '"') return {string()};
    if (text_.substr(at_, 4) == "True") {
      at_ += 4;
      return {true};
    }
    if (text_.substr(at_, 5) == "False") {
      at_ += 5;
      return {false};
    }
    if (std::isdigit(static_cast<unsigned char>(c)) != 0) {
      long long n = 0;
      while (at_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[at_])) != 0) {
        n = n * 10 + (text_[at_++] - '0');
        if (n > (1LL << 48)) fail("integer too large");
      }
      return {n};
    }
    fail(std::string("unexpected '") + c + "'");
  }
  std::string string() {
    const char quote = text_[at_++];
    const std::size_t end = text_.find(quote, at_);
    if (end == std::string_view::npos) fail("unterminated string");
    std::string s(text_.substr(at_, end - at_));
    at_ = end + 1;
    return s;
  }
  Literal sequence(char open, char close) {
    (void)take(open);
    Literal::List items;
    while (!take(close)) {
      items.push_back(value());
      if (!take(',')) {
        if (!take(close)) fail(std::string("expected ',' or '") + close + "'");
        break;
      }
    }
    return {items};
  }
  Literal dict() {
    (void)take('{');
    Literal::Dict entries;
    while (!take('}')) {
      skip_space();
      if (at_ >= text_.size() || (text_[at_] != '\'' && text_[at_] != '"')) fail("expected a key");
      std::string key = string();
      if (!take(':')) fail("expected ':'");
      entries.push_back({std::move(key), value()});
      if (!take(',')) {
        if (!take('}')) fail("expected ',' or '}'");
        break;
      }
    }
    return {entries};
  }

  // A structured array's header nests four deep (dict, field list, field tuple, shape tuple).
  static constexpr int kMaxDepth = 16;

  std::string_view text_;
  std::string source_;
  std::size_t at_ = 0;
  int depth_ = 0;
};

struct Field {
  std::string name;
  char kind = 'f';  // 'f' or 'i'
  std::size_t size = 8;
};

const Literal& entry(const Literal::Dict& dict, const std::string& key, const std::string& source) {
  for (const Literal::Entry& e : dict) {
    if (e.key == key) return e.value;
  }
  throw std::invalid_argument(source + ": NPY header has no '" + key + "'");
}

std::vector<Field> parse_fields(const Literal& descr, const std::string& source) {
  const auto* list = std::get_if<Literal::List>(&descr.value);
  if (list == nullptr) {
    throw std::invalid_argument(source +
                                ": not a structured array (expected named fields such as "
                                "'demo', 'time', 'left_x'; see docs/demonstrations.md)");
  }
  std::vector<Field> fields;
  for (const Literal& item : *list) {
    const auto* tuple = std::get_if<Literal::List>(&item.value);
    if (tuple == nullptr || tuple->size() != 2 ||
        !std::holds_alternative<std::string>((*tuple)[0].value) ||
        !std::holds_alternative<std::string>((*tuple)[1].value)) {
      throw std::invalid_argument(source + ": NPY field is not (name, type) (nested fields?)");
    }
    const std::string& name = std::get<std::string>((*tuple)[0].value);
    const std::string& type = std::get<std::string>((*tuple)[1].value);
    Field f{name, 'f', 8};
    if (type == "<f8") {
      f = {name, 'f', 8};
    } else if (type == "<f4") {
      f = {name, 'f', 4};
    } else if (type == "<i8") {
      f = {name, 'i', 8};
    } else if (type == "<i4") {
      f = {name, 'i', 4};
    } else {
      throw std::invalid_argument(source + ": field '" + name + "' has type '" + type +
                                  "' (little-endian <f8, <f4, <i8 or <i4 expected)");
    }
    fields.push_back(f);
  }
  return fields;
}

double decode(const char* p, const Field& f) {
  std::array<unsigned char, 8> b{};
  std::memcpy(b.data(), p, f.size);
  std::uint64_t bits = 0;
  for (std::size_t i = f.size; i-- > 0;)
    bits = (bits << 8) | b[i];
  if (f.kind == 'f') {
    return f.size == 8
               ? std::bit_cast<double>(bits)
               : static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(bits)));
  }
  if (f.size == 8) return static_cast<double>(std::bit_cast<std::int64_t>(bits));
  return static_cast<double>(std::bit_cast<std::int32_t>(static_cast<std::uint32_t>(bits)));
}

void put_le(std::ostream& out, std::uint64_t bits, std::size_t bytes) {
  for (std::size_t i = 0; i < bytes; ++i)
    out.put(static_cast<char>((bits >> (8 * i)) & 0xFFU));
}

}  // namespace

Table read_npy_table(const std::filesystem::path& path) {
  return parse_npy_table(read_whole_file(path), path.string());
}

Table parse_npy_table(std::string_view bytes, const std::string& source) {
  if (bytes.size() < 10 || bytes.compare(0, kMagic.size(), kMagic) != 0) {
    throw std::invalid_argument(source + ": not an NPY file (bad magic)");
  }
  const auto major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_length = 0;
  std::size_t header_start = 0;
  if (major == 1) {
    header_length = static_cast<unsigned char>(bytes[8]) |
                    (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
    header_start = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw std::invalid_argument(source + ": truncated NPY header");
    for (std::size_t i = 0; i < 4; ++i)
      header_length |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + i]))
                       << (8 * i);
    header_start = 12;
  } else {
    throw std::invalid_argument(source + ": NPY format version " + std::to_string(major) +
                                " (1 to 3 supported)");
  }
  if (header_start + header_length > bytes.size()) {
    throw std::invalid_argument(source + ": truncated NPY header");
  }
  const Literal header = LiteralParser(bytes.substr(header_start, header_length), source).parse();
  const auto* dict = std::get_if<Literal::Dict>(&header.value);
  if (dict == nullptr) throw std::invalid_argument(source + ": NPY header is not a dict");
  const Literal& fortran = entry(*dict, "fortran_order", source);
  if (!std::holds_alternative<bool>(fortran.value) || std::get<bool>(fortran.value)) {
    throw std::invalid_argument(source + ": Fortran-ordered arrays are not supported");
  }
  const std::vector<Field> fields = parse_fields(entry(*dict, "descr", source), source);
  const auto* shape = std::get_if<Literal::List>(&entry(*dict, "shape", source).value);
  if (shape == nullptr || shape->size() != 1 ||
      !std::holds_alternative<long long>((*shape)[0].value)) {
    throw std::invalid_argument(source + ": the structured array must be one-dimensional");
  }
  const auto rows = static_cast<std::size_t>(std::get<long long>((*shape)[0].value));
  std::size_t record = 0;
  for (const Field& f : fields)
    record += f.size;
  const std::size_t data = header_start + header_length;
  // Divided, not multiplied: rows * record can wrap around and match a short file.
  const std::size_t available = bytes.size() - data;
  if (record == 0 || available % record != 0 || available / record != rows) {
    throw std::invalid_argument(source + ": " + std::to_string(bytes.size() - data) +
                                " data bytes for " + std::to_string(rows) + " records of " +
                                std::to_string(record) + " (truncated?)");
  }
  Table table;
  for (const Field& f : fields)
    table.columns.push_back(f.name);
  check_column_names(table.columns, source);
  table.values.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(fields.size()));
  const char* p = bytes.data() + data;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < fields.size(); ++c) {
      table.values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          decode(p, fields[c]);
      p += fields[c].size;
    }
  }
  return table;
}

void write_npy_table(const Table& table, const std::set<std::string>& integer_columns,
                     std::ostream& out) {
  std::string header = "{'descr': [";
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    header += (c == 0 ? "('" : ", ('") + table.columns[c] + "', '" +
              (integer_columns.count(table.columns[c]) != 0 ? "<i8" : "<f8") + "')";
  }
  header += "], 'fortran_order': False, 'shape': (" + std::to_string(table.values.rows()) + ",), }";
  // Magic, version, length, then the header padded with spaces and a newline to 64 bytes.
  const bool wide = header.size() + 12 > 65535;
  const std::size_t prefix = wide ? 12 : 10;
  header.append(64 - (prefix + header.size() + 1) % 64, ' ');
  header += '\n';
  out.write(kMagic.data(), static_cast<std::streamsize>(kMagic.size()));
  out.put(static_cast<char>(wide ? 2 : 1));
  out.put('\0');
  put_le(out, header.size(), wide ? 4 : 2);
  out << header;
  for (Eigen::Index r = 0; r < table.values.rows(); ++r) {
    for (Eigen::Index c = 0; c < table.values.cols(); ++c) {
      const double v = table.values(r, c);
      if (integer_columns.count(table.columns[static_cast<std::size_t>(c)]) != 0) {
        put_le(out, std::bit_cast<std::uint64_t>(static_cast<std::int64_t>(v)), 8);
      } else {
        put_le(out, std::bit_cast<std::uint64_t>(v), 8);
      }
    }
  }
}

}  // namespace birp::offline
