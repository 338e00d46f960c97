#pragma once

#include <array>
#include <cstdint>
#include <drivers/arm_master.hpp>
#include <runtime/cycle_io.hpp>

namespace birp::runtime {

// One driven arm in one cycle.
struct ArmRecord {
  drivers::ArmPhase phase = drivers::ArmPhase::Idle;
  std::array<double, 6> reference{};  // the Cartesian reference (position, velocity)
  std::array<double, 3> commanded{};  // m, the commanded hand position
  std::array<double, 7> targets{};    // rad, sent to the drives
  std::array<double, 7> measured{};   // rad, the drives' feedback
};

// One control cycle as the robot loop saw it: what goes into the per-cycle log. Plain values,
// written into a buffer the caller preallocated, so that logging never allocates in the cycle.
struct CycleRecord {
  std::int64_t time_ns = 0;  // monotonic, at the cycle's start
  double phase = 0.0;
  CycleStatus status = CycleStatus::NotStarted;
  bool leader_fresh = false;       // a new leader pose arrived this cycle
  std::array<double, 3> leader{};  // m, the newest leader position
  std::array<ArmRecord, 2> arm{};  // indexed by index(Arm); only the driven arms' are filled
  std::uint32_t compute_ns = 0;    // the controller's own time
  std::uint32_t loop_ns = 0;       // the whole cycle: buses, controller, masters
};

}  // namespace birp::runtime
