#pragma once

#include <span>
#include <vector>

#include <birp/linear_quadratic_tracker.hpp>

namespace birp::offline {

// libbirp's Riccati tracker over a whole motion, with std::vector storage: the quadratic part
// once per set of precisions, then a linear pass and a roll-out per target sequence.
template <int Nx, int Nu>
class HorizonTracker {
 public:
  using State = Vec<double, Nx>;

  // The quadratic part for stored precisions, each checked PSD (factorize_tracking).
  [[nodiscard]] Status factorize(const LinearSystem<double, Nx, Nu>& system,
                                 const Mat<double, Nu, Nu>& R,
                                 const std::vector<Mat<double, Nx, Nx>>& Q) {
    return store(system, Q.size(), [&] {
      return factorize_tracking<double, Nx, Nu>(system, R, std::span<const Mat<double, Nx, Nx>>(Q),
                                                steps_);
    });
  }

  // The same for T precisions computed on the way by precision_at(t, Q_t) (a Status), PSD by
  // the caller's construction (factorize_tracking).
  template <PrecisionSource<double, Nx> PrecisionAt>
  [[nodiscard]] Status factorize(const LinearSystem<double, Nx, Nu>& system,
                                 const Mat<double, Nu, Nu>& R, std::size_t T,
                                 PrecisionAt&& precision_at) {
    return store(system, T, [&] {
      return factorize_tracking<double, Nx, Nu>(system, R, precision_at, steps_);
    });
  }

  [[nodiscard]] bool factorized() const { return !steps_.empty(); }
  void forget() { steps_.clear(); }  // keeps the storage for the next factorize

  // The optimal states from x0 for the information targets q_t = Q_t r_t.
  [[nodiscard]] Status solve(const std::vector<State>& q, const State& x0,
                             std::vector<State>& states) {
    if (const Status s = update_targets<double, Nx, Nu>(system_, q, steps_); !is_ok(s)) return s;
    states.resize(steps_.size() + 1);
    return roll_out<double, Nx, Nu>(system_, x0, steps_, states, {});
  }

 private:
  // Sizes the steps for T states and runs the factorisation into them; on a refusal the tracker
  // is not factorized(): nothing half-made is solved on.
  template <typename Factorisation>
  [[nodiscard]] Status store(const LinearSystem<double, Nx, Nu>& system, std::size_t T,
                             Factorisation&& factorisation) {
    forget();
    if (T < 2) return Status::InvalidArgument;
    system_ = system;
    steps_.assign(T - 1, TrackerStep<double, Nx, Nu>{});
    const Status status = factorisation();
    if (!is_ok(status)) forget();
    return status;
  }

  LinearSystem<double, Nx, Nu> system_;
  std::vector<TrackerStep<double, Nx, Nu>> steps_;
};

}  // namespace birp::offline
