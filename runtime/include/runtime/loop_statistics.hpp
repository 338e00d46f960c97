#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <runtime/cycle_io.hpp>

namespace birp::runtime {

// Counts, the controller's compute-time statistics and the longest whole cycle of a robot loop,
// fixed size: times go into a histogram of 1 us bins (the last bin takes everything longer), so the
// median needs no stored samples.
class LoopStatistics {
 public:
  static constexpr std::size_t kBins = 20'000;  // 20 ms in 1 us bins
  static constexpr std::size_t kStatuses = 6;   // CycleStatus values

  void add_compute(std::uint64_t ns);
  void add_status(CycleStatus status) {
    ++status_[static_cast<std::size_t>(status)];
    last_status_ = status;
  }
  void add_overrun() { ++overruns_; }
  void add_loop(std::uint64_t ns) {
    if (ns > max_loop_ns_) max_loop_ns_ = ns;
  }

  [[nodiscard]] std::uint64_t samples() const { return samples_; }
  [[nodiscard]] std::uint64_t overruns() const { return overruns_; }
  [[nodiscard]] std::uint64_t max_ns() const { return max_ns_; }
  [[nodiscard]] std::uint64_t max_loop_ns() const { return max_loop_ns_; }
  // The median to the histogram's resolution (the upper edge of the median's bin); 0 if empty.
  [[nodiscard]] std::uint64_t median_ns() const;
  [[nodiscard]] std::uint64_t count(CycleStatus status) const {
    return status_[static_cast<std::size_t>(status)];
  }
  // The latest controlled cycle's status (NotStarted before the first).
  [[nodiscard]] CycleStatus last_status() const { return last_status_; }

 private:
  std::array<std::uint32_t, kBins> bins_{};
  std::array<std::uint64_t, kStatuses> status_{};
  std::uint64_t samples_ = 0;
  std::uint64_t overruns_ = 0;
  std::uint64_t max_ns_ = 0;
  std::uint64_t max_loop_ns_ = 0;
  CycleStatus last_status_ = CycleStatus::NotStarted;
};

}  // namespace birp::runtime
