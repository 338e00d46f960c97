#include <drivers/system_integer.hpp>
#include <runtime/loop_statistics.hpp>

namespace birp::runtime {

void LoopStatistics::add_compute(std::uint64_t ns) {
  const std::uint64_t us = ns / 1000;
  // Compared in 64 bits, then an index below kBins (size_t may be 32 bits).
  const std::size_t bin = us < kBins ? drivers::to_system_integer<std::size_t>(us) : kBins - 1;
  ++bins_[bin];
  ++samples_;
  if (ns > max_ns_) max_ns_ = ns;
}

std::uint64_t LoopStatistics::median_ns() const {
  if (samples_ == 0) return 0;
  const std::uint64_t half = (samples_ + 1) / 2;
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < kBins; ++b) {
    seen += bins_[b];
    if (seen >= half) return (b + 1) * 1000;
  }
  return kBins * 1000;
}

}  // namespace birp::runtime
