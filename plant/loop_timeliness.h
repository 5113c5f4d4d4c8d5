// Whether each plant step applied the thrust that answers the state that opened it (issue 10).
//
// The plant publishes state k at sim time t_k, then integrates [t_k, t_k+1) with the thrust
// command it holds. A thrust command names the state its wrench answered (state_seq, sim_time)
// and the sim time it is meant for until (valid_until: the controller's next tick). The step
// from t_k is on time when its command
//   - answers a state this run published: the same seq at the same sim time, and
//   - is the one meant for t_k: sim_time <= t_k < valid_until.
// With the controller at the state rate that is state k itself; at state_hz / N it is the
// latest state the controller was due to answer. A command that answered an earlier state (the
// answer to state k arrived after the step began) is late, as is a step with no command.
//
// Seqs restart at 0 when sim time starts (TopicWriter::restart_sequence): restart() forgets
// the states of the start-up handshake, so that their seqs never match a command of the run.
#pragma once

#include <array>
#include <cstdint>

namespace rovsim {

// What the plant holds of the last thrust command.
struct ThrustAnswer {
  bool present = false;
  std::uint64_t state_seq = 0;  // VehicleState.seq its wrench answered
  double sim_time = 0.0;        // [s] sim time of that state
  double valid_until = 0.0;     // [s] sim time of the controller's next command
};

class LoopTimeliness {
 public:
  // Sim time starts: the states published so far are forgotten, the counts start from 0.
  void restart();
  // The plant published a running state.
  void published(std::uint64_t seq, double sim_time);
  // Whether `thrust` answers a state published since restart() (the same seq at the same time).
  bool answers_run_state(const ThrustAnswer& thrust) const;
  // Whether `thrust` is on time for the step from sim time t (nothing counted).
  bool on_time(double t, const ThrustAnswer& thrust) const;
  // The step from sim time t opens with `thrust`: counts it; true if on time.
  bool step(double t, const ThrustAnswer& thrust);

  std::uint64_t steps() const { return steps_; }
  std::uint64_t on_time() const { return on_time_; }
  // on_time / steps; 1 before any step.
  double fraction() const;

  // States remembered: a command answering an older one cannot be on time at the controller
  // rates this allows (state_hz / N for N < kRemembered).
  static constexpr int kRemembered = 64;

 private:
  struct Published {
    bool valid = false;
    std::uint64_t seq = 0;
    double sim_time = 0.0;  // [s]
  };
  std::array<Published, kRemembered> published_{};  // indexed by seq % kRemembered
  std::uint64_t steps_ = 0;
  std::uint64_t on_time_ = 0;
};

}  // namespace rovsim
