// The footprint image: the runtime's Controller in the CURI default configuration (K = 8
// components, P = 4 frames, N = 100 horizon steps of capacity, 7 joints, the default
// ControllerConfig; in the scalar the core computes natively), run as controller_run.hpp says,
// and once more at the horizon's capacity. Its size minus the baseline image's is what libbirp and
// the runtime cost (the build prints both); ctest checks that every cycle tracks and that the
// image holds no heap or exception-handling symbols.

#include <array>

#include "controller_run.hpp"
#include "native_scalar.hpp"

namespace birp::mcu {
namespace {

constexpr std::array kRuns{
    kDefaultRuns[0],
    kDefaultRuns[1],
    kDefaultRuns[2],
    kDefaultRuns[3],
    Run{"leader-follower at the horizon's capacity", runtime::ControlMode::LeaderFollower,
        runtime::kCuriHorizon, false, 200},
};

}  // namespace
}  // namespace birp::mcu

int main() {
  // CuriController is this instantiation in double; the M4F's is the same template in float.
  return birp::mcu::run_all<birp::mcu::NativeScalar, birp::runtime::kCuriComponents,
                            birp::runtime::kCuriFrames, birp::runtime::kCuriHorizon>(
      "CURI default configuration", birp::mcu::kRuns);
}
