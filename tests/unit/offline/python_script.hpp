#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace birp::testing {

// Runs a Python script with Debian's interpreter (BIRP_PYTHON) and returns its exit status; the
// script is written beside the data it works on. numpy comes from python3-numpy, which
// scripts/test installs: a missing module fails the test rather than skipping it.
inline int run_python(const std::filesystem::path& script_path, const std::string& script) {
  {
    std::ofstream out(script_path);
    out << script;
  }
  const std::string command = std::string(BIRP_PYTHON) + " '" + script_path.string() + "'";
  return std::system(command.c_str());
}

}  // namespace birp::testing
