// The footprint image: libbirp's pieces in the CURI default configuration
// (curi_default_pieces.hpp), each called on made-up but valid inputs and timed with
// InstructionCounter. Its size minus the baseline image's is what libbirp costs in that
// configuration (the build prints both); ctest checks that every call succeeds and that the image
// holds no heap or exception-handling symbols.

#include <array>
#include <cstdint>

#include "console.hpp"
#include "curi_default_pieces.hpp"
#include "instruction_counter.hpp"

namespace birp::mcu {
namespace {

// Scales every input, so that the compiler cannot fold the work away.
volatile double g_scale = 1.0;

// What the runtime would compute before each piece (experts from the model and the frames, the
// horizon's costs from the products, the IK target from the tracker), here from simple formulas.
// The cost of every piece depends on the sizes only, except for the iterations of IK.
template <typename S>
struct Inputs {
  std::array<std::array<Mat<S, kState, kState>, kFrames>, kComponents> precisions;
  std::array<std::array<Vec<S, kState>, kFrames>, kComponents> means;
  std::array<S, kFrames> weights{S(1), S(1), S(1), S(7)};  // the last: the relative frame
  std::array<Mat<S, kState, kState>, kHorizon> Q;
  std::array<Vec<S, kState>, kHorizon> q;
  Vec<S, kJoints> q_previous;

  void make() {
    const auto scale = static_cast<S>(g_scale);
    Vec<S, kState> shape;
    shape << S(1), S(0.5), S(-0.3), S(0.2), S(0.1), S(-0.4);
    for (std::size_t k = 0; k < kSlots<kComponents>; ++k) {
      for (std::size_t j = 0; j < kSlots<kFrames>; ++j) {
        const auto offset = static_cast<S>(k + j);
        precisions[k][j] = (S(1) + S(0.1) * offset) * scale * Mat<S, kState, kState>::Identity() +
                           S(0.05) * shape * shape.transpose();
        for (int i = 0; i < kState; ++i)
          means[k][j][i] = S(0.01) * (static_cast<S>(k + 1) - static_cast<S>(j) + S(i)) * scale;
      }
    }
    Vec<S, kState> diagonal;
    diagonal << S(10), S(10), S(10), S(0.1), S(0.1), S(0.1);
    for (std::size_t t = 0; t < kSlots<kHorizon>; ++t) {
      const auto step = static_cast<S>(t);
      Q[t] = ((S(1) + S(0.01) * step) * scale * diagonal).asDiagonal();
      Vec<S, kState> reference;
      reference << S(0.3) + S(0.001) * step, S(-0.2), S(0.5), S(0), S(0), S(0);
      q[t] = Q[t] * reference;
    }
    q_previous << S(0.1), S(-0.6), S(0.2), S(-2.0), S(0.1), S(1.6), S(0.7);
  }
};

template <typename S>
struct Run {
  CuriDefaultPieces<S> pieces;
  Inputs<S> in;
  std::array<Vec<S, kState>, kComponents> component_means;
  IkResult<S, kJoints> ik_result;
  bool all_ok = true;

  void report(const char* piece, const InstructionCounter& counter, Status status,
              std::uint64_t calls = 1) {
    print("  ");
    print(piece);
    print(": ");
    print_count(counter.qemu_instructions() / calls);
    print(is_ok(status) ? "\n" : "  <-- FAILED\n");
    all_ok = all_ok && is_ok(status);
  }

  void products() {
    InstructionCounter counter;
    Status status = Status::Ok;
    for (std::size_t k = 0; k < kSlots<kComponents> && is_ok(status); ++k)
      status = pieces.products[k].set_precisions(in.precisions[k], in.weights);
    report("product of experts, quadratic part (per component)", counter, status, kComponents);
    counter.restart();
    for (std::size_t k = 0; k < kSlots<kComponents> && is_ok(status); ++k)
      status = pieces.products[k].mean(in.means[k], component_means[k]);
    report("product of experts, mean (per component)", counter, status, kComponents);
  }

  void tracking() {
    Status status = make_double_integrator<S, kPositionAxes>(S(0.01), pieces.system);
    InstructionCounter counter;
    if (is_ok(status)) status = pieces.tracker.factorize(pieces.system, pieces.control_cost, in.Q);
    if (is_ok(status)) status = pieces.tracker.update_targets(in.q);
    report("Riccati full pass (factorize and targets, N = 100)", counter, status);
    counter.restart();
    status = pieces.tracker.update_targets(in.q);
    report("Riccati linear pass (targets, N = 100)", counter, status);
    const Vec<S, kState> x0 = Vec<S, kState>::Constant(S(0.01));
    counter.restart();
    const Vec<S, kPositionAxes> u0 = pieces.tracker.first_control(x0);
    report("first control", counter, u0.allFinite() ? Status::Ok : Status::NonFinite);
  }

  // From the previous cycle's answer to the pose 0.02 rad per joint away.
  void inverse_kinematics() {
    Status status = curi::make_arm_chain<S>(curi::Side::Left, {}, curi::ArmMount::V2,
                                            curi::Tool::HandTcp, pieces.arm);
    RigidTransform<S> pose;
    const Vec<S, kJoints> moved = in.q_previous.array() + S(0.02);
    if (is_ok(status)) status = forward_kinematics(pieces.arm, moved, pose);
    const IkTarget<S> target{pose.translation, pose.rotation, true};
    const InstructionCounter counter;
    if (is_ok(status)) {
      status = solve_ik(pieces.arm, target, in.q_previous, pieces.ik_options, ik_result);
    }
    report("inverse kinematics with orientation (whole solve)", counter, status);
    print("    iterations: ");
    print_count(static_cast<std::uint64_t>(ik_result.iterations));
    print("\n");
  }

  [[nodiscard]] int run() {
    in.make();
    print(sizeof(S) == sizeof(double) ? "CURI default configuration in double"
                                      : "CURI default configuration in float");
    print(" (D = 3, K = 8, P = 4, N = 100), QEMU instructions per call:\n");
    InstructionCounter counter;
    std::uint32_t loops = 100000;
    asm volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(loops) : : "cc");
    report("calibration, a loop of 200000 instructions", counter, Status::Ok);
    products();
    tracking();
    inverse_kinematics();
    return all_ok ? 0 : 1;
  }
};

// In static storage, as the runtime holds it.
Run<CuriScalar> g_run;

}  // namespace
}  // namespace birp::mcu

int main() {
  return birp::mcu::g_run.run();
}
