#pragma once

#include <cstddef>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace birp::testing {

// The whole file as bytes; throws (failing the test that asked) when it cannot be read.
inline std::vector<std::byte> read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::byte> out;
  for (auto it = std::istreambuf_iterator<char>(in); it != std::istreambuf_iterator<char>(); ++it) {
    out.push_back(static_cast<std::byte>(*it));
  }
  return out;
}

// The golden D = 3 model blob of tests/golden/ (needs BIRP_GOLDEN_DIR defined by the target).
inline std::vector<std::byte> golden_model_blob(const char* stem = "model_v1_d3") {
  return read_file_bytes(std::string(BIRP_GOLDEN_DIR) + "/" + stem + ".birp");
}

}  // namespace birp::testing
