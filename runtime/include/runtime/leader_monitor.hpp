#pragma once

#include <runtime/cycle_io.hpp>

#include <birp/linear_algebra.hpp>

namespace birp::runtime {

// What the controller knows of the leader at this cycle.
template <typename S>
struct LeaderEstimate {
  bool available = false;                  // a sample has been accepted since reset()
  bool stale = true;                       // no accepted sample within the timeout
  Vec<S, 3> position = Vec<S, 3>::Zero();  // extrapolated to now
  Vec<S, 3> velocity = Vec<S, 3>::Zero();  // low-pass filtered
};

// Supervises the leader's pose stream: accepts new samples, rejects non-finite, out-of-order
// and implausible ones (a jump is accepted only once `confirmation` consecutive samples agree on
// the new place, and then without a velocity spike), estimates the velocity, and says when the
// stream went stale. After a stale silence the stream starts afresh, as at its first sample. Never
// allocates; every input is data from the bus and may be garbage.
template <typename S>
class LeaderMonitor {
 public:
  void configure(S stale_timeout, S max_speed, std::size_t confirmation, S velocity_time_constant) {
    stale_timeout_ = stale_timeout;
    max_speed_ = max_speed;
    confirmation_ = confirmation;
    time_constant_ = velocity_time_constant;
    reset();
  }

  void reset() {
    accepted_ = false;
    seen_any_ = false;
    pending_count_ = 0;
    velocity_.setZero();
  }

  LeaderEstimate<S> update(const LeaderPose<S>& pose, S now, CycleEvents& events) {
    if (pose.valid && (!seen_any_ || pose.sequence != last_sequence_)) {
      seen_any_ = true;
      last_sequence_ = pose.sequence;
      consider(pose, events);
    }
    LeaderEstimate<S> out;
    out.available = accepted_;
    const S age = now - last_received_;
    out.stale = !accepted_ || !std::isfinite(now) || age > stale_timeout_;
    if (accepted_) {
      const S lead = age < S(0) ? S(0) : (age > stale_timeout_ ? stale_timeout_ : age);
      out.position = position_ + velocity_ * lead;
      out.velocity = out.stale ? Vec<S, 3>::Zero() : velocity_;
    }
    return out;
  }

 private:
  void consider(const LeaderPose<S>& pose, CycleEvents& events) {
    if (!pose.position.allFinite() || !std::isfinite(pose.stamp) || !std::isfinite(pose.received)) {
      events.leader_non_finite_rejected = true;
      return;
    }
    // The first sample, and the first after a stale silence, start the stream: a leader that
    // rebooted restarts its clock, and nothing that came before bounds where it is now.
    if (!accepted_ || pose.received - last_received_ > stale_timeout_) {
      accept(pose, Vec<S, 3>::Zero());
      events.leader_sample_accepted = true;
      return;
    }
    const S dt = pose.stamp - stamp_;
    if (!(dt > S(0))) {
      events.leader_out_of_order_rejected = true;
      return;
    }
    const Vec<S, 3> step = pose.position - position_;
    if (step.norm() > max_speed_ * dt) {
      // Implausible from the last accepted sample: wait until enough samples agree on the new
      // place (each consistent with the one before it), then take it without a velocity spike.
      const bool consistent =
          pending_count_ > 0 && pose.stamp > pending_stamp_ &&
          (pose.position - pending_position_).norm() <= max_speed_ * (pose.stamp - pending_stamp_);
      pending_count_ = consistent ? pending_count_ + 1 : 1;
      pending_position_ = pose.position;
      pending_stamp_ = pose.stamp;
      if (pending_count_ < confirmation_) {
        events.leader_jump_rejected = true;
        return;
      }
      accept(pose, Vec<S, 3>::Zero());
      events.leader_sample_accepted = true;
      return;
    }
    const S alpha = dt / (time_constant_ + dt);
    accept(pose, velocity_ + alpha * (step / dt - velocity_));
    events.leader_sample_accepted = true;
  }

  void accept(const LeaderPose<S>& pose, const Vec<S, 3>& velocity) {
    accepted_ = true;
    pending_count_ = 0;
    position_ = pose.position;
    velocity_ = velocity;
    stamp_ = pose.stamp;
    last_received_ = pose.received;
  }

  S stale_timeout_ = S(0.05);
  S max_speed_ = S(2);
  std::size_t confirmation_ = 5;
  S time_constant_ = S(0.03);
  bool accepted_ = false;
  bool seen_any_ = false;
  std::uint32_t last_sequence_ = 0;
  Vec<S, 3> position_ = Vec<S, 3>::Zero();
  Vec<S, 3> velocity_ = Vec<S, 3>::Zero();
  S stamp_ = S(0);
  S last_received_ = S(0);
  std::size_t pending_count_ = 0;
  Vec<S, 3> pending_position_ = Vec<S, 3>::Zero();
  S pending_stamp_ = S(0);
};

}  // namespace birp::runtime
