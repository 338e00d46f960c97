#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <drivers/can_bus.hpp>
#include <span>

namespace birp::testing {

// An in-process CAN bus for unit tests: every frame one endpoint sends reaches every other
// endpoint on the same network (filters applied), as on a real bus. Fixed-size queues, so code
// under an allocation check can use it. Tests can refuse sends and set the controller state.
class MemoryCanBus final : public drivers::CanBus {
 public:
  static constexpr std::size_t kQueue = 4096;
  static constexpr std::size_t kMaxEndpoints = 4;

  class Network {
   public:
    void attach(MemoryCanBus* bus) {
      if (count_ == endpoints_.size()) std::abort();  // a test with more endpoints than planned
      endpoints_[count_++] = bus;
    }
    void detach(const MemoryCanBus* bus) {
      for (std::size_t i = 0; i < count_; ++i) {
        if (endpoints_[i] == bus) endpoints_[i] = endpoints_[--count_];
      }
    }
    void deliver(const MemoryCanBus* from, const drivers::CanFrame& frame) {
      for (std::size_t i = 0; i < count_; ++i) {
        if (endpoints_[i] != from) endpoints_[i]->enqueue(frame);
      }
    }

   private:
    std::array<MemoryCanBus*, kMaxEndpoints> endpoints_{};
    std::size_t count_ = 0;
  };

  explicit MemoryCanBus(Network& network) : network_(network) { network.attach(this); }
  ~MemoryCanBus() override { network_.detach(this); }

  drivers::Status send(const drivers::CanFrame& frame) override {
    if (!drivers::is_well_formed(frame)) return drivers::Status::InvalidArgument;
    if (refuse_sends_ > 0) {
      --refuse_sends_;
      ++counters_.tx_dropped;
      return drivers::Status::TxBufferFull;
    }
    ++counters_.sent;
    network_.deliver(this, frame);
    return drivers::Status::Ok;
  }

  drivers::Status receive(drivers::CanFrame& frame, std::int64_t /*timeout_us*/) override {
    if (head_ == tail_) return drivers::Status::Timeout;
    frame = queue_[head_ % kQueue];
    ++head_;
    ++counters_.received;
    return drivers::Status::Ok;
  }

  drivers::Status set_filters(std::span<const drivers::CanFilter> filters) override {
    if (filters.size() > filters_.size()) return drivers::Status::InvalidArgument;
    filter_count_ = filters.size();
    for (std::size_t i = 0; i < filters.size(); ++i)
      filters_[i] = filters[i];
    return drivers::Status::Ok;
  }

  drivers::BusState state() const override { return state_; }
  drivers::BusCounters counters() const override { return counters_; }

  void set_state(drivers::BusState state) { state_ = state; }
  void refuse_next_sends(std::size_t count) { refuse_sends_ = count; }
  [[nodiscard]] std::size_t pending() const { return tail_ - head_; }

 private:
  void enqueue(const drivers::CanFrame& frame) {
    if (!accepts(frame)) return;
    if (tail_ - head_ == kQueue) {
      ++counters_.rx_overflow;
      return;
    }
    queue_[tail_ % kQueue] = frame;
    ++tail_;
  }

  [[nodiscard]] bool accepts(const drivers::CanFrame& frame) const {
    if (filter_count_ == 0 || frame.error) return true;
    for (std::size_t i = 0; i < filter_count_; ++i) {
      const drivers::CanFilter& f = filters_[i];
      if (f.extended == frame.extended && (frame.id & f.mask) == (f.id & f.mask)) return true;
    }
    return false;
  }

  Network& network_;
  std::array<drivers::CanFrame, kQueue> queue_{};
  std::size_t head_ = 0;
  std::size_t tail_ = 0;
  std::array<drivers::CanFilter, 16> filters_{};
  std::size_t filter_count_ = 0;
  std::size_t refuse_sends_ = 0;
  drivers::BusState state_ = drivers::BusState::ErrorActive;
  drivers::BusCounters counters_;
};

}  // namespace birp::testing
