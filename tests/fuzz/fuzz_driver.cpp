// Runs a libFuzzer-style target without libFuzzer (GCC builds): the given inputs (files, or
// every file in a directory: the seeds and regression inputs), then a bounded, seeded number of
// random inputs, so that a fuzz ctest is repeatable and can fail. Usage:
//   <target> [--runs N] [--seed S] [--max-length L] [FILE|DIRECTORY...]
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  unsigned long runs = 10000;
  unsigned long seed = 1;
  std::size_t max_length = 512;
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
      runs = std::strtoul(argv[++i], nullptr, 10);
    } else if (std::strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
      seed = std::strtoul(argv[++i], nullptr, 10);
    } else if (std::strcmp(argv[i], "--max-length") == 0 && i + 1 < argc) {
      max_length = std::strtoul(argv[++i], nullptr, 10);
    } else if (std::filesystem::is_directory(argv[i])) {
      for (const auto& entry : std::filesystem::directory_iterator(argv[i]))
        files.push_back(entry.path());
    } else {
      files.push_back(argv[i]);
    }
  }
  for (const std::filesystem::path& path : files) {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
      std::fprintf(stderr, "error: cannot read %s\n", path.c_str());
      return 2;
    }
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), {});
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
  }
  std::mt19937_64 random(seed);
  std::vector<std::uint8_t> input;
  std::uniform_int_distribution<std::size_t> length(0, max_length);
  for (unsigned long run = 0; run < runs; ++run) {
    input.resize(length(random));
    for (std::uint8_t& b : input)
      b = static_cast<std::uint8_t>(random());
    LLVMFuzzerTestOneInput(input.data(), input.size());
  }
  std::printf("%lu random inputs (seed %lu), %zu files: no crash\n", runs, seed, files.size());
  return 0;
}
