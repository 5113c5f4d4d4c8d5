// Lockstep flow control between the plant and the recorders (rov_monitor --csv and the like).
//
// Loop writers keep the last kWriterHistoryDepth samples and never block, so a recorder that
// falls further behind than that, or matches the loop's writers late, would silently miss
// samples. The gate closes that hole without blocking any writer: the plant holds t = 0 until
// `required` recorders are ready (matched on every topic they record) and then steps only while
// every recorder still recording is at most `lead_s` of sim time behind it. A recorder that
// says it has finished is not waited for again.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace rovsim {

class RecorderGate {
 public:
  RecorderGate(int required, double lead_s) : required_(required), lead_s_(lead_s) {}

  // A progress report: recorder `id` has every recorded sample up to sim time `progress`.
  void update(std::uint64_t id, double progress, bool ready, bool finished);

  // May the plant publish the state at sim time t?
  bool allows(double t) const;
  // Why not, for the stall report ("" when it allows).
  std::string waiting_for(double t) const;

  int required() const { return required_; }

 private:
  struct Recorder {
    double progress = 0.0;
    bool ready = false;
    bool finished = false;
  };
  int ready_count() const;
  const Recorder* slowest() const;  // among those still recording; nullptr if none

  int required_;
  double lead_s_;
  std::map<std::uint64_t, Recorder> recorders_;
};

}  // namespace rovsim
