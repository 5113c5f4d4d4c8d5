// A failsafe on one input: stale when nothing has arrived for `timeout_s`. The node feeds it
// each valid sample and checks it on its own timer; check() reports each change once, so that
// the node logs "input lost" once when it trips and "input back" once when it clears.
//
// Times are seconds on any monotonic clock the node reads (STYLE.md rule 2: no clock in here).
// Before the first sample it is stale but has not tripped: a process that starts before its
// peers waits for them, it does not raise a failsafe.
#pragma once

#include <stdexcept>
#include <string>

namespace rovsim {

class InputWatchdog {
 public:
  enum class Change { kNone, kTripped, kCleared };

  // Throws std::invalid_argument unless timeout_s is positive and finite.
  explicit InputWatchdog(double timeout_s) : timeout_s_(timeout_s) {
    if (!(timeout_s > 0.0) || timeout_s > 1e9) {
      throw std::invalid_argument("InputWatchdog: timeout must be > 0 s, got " +
                                  std::to_string(timeout_s));
    }
  }

  // A valid sample arrived at `now`.
  void feed(double now) {
    last_ = now;
    fed_ = true;
  }

  // Re-evaluates at `now`; returns what changed since the last check.
  Change check(double now) {
    const bool stale_now = fed_ && now - last_ > timeout_s_;
    if (stale_now == tripped_) return Change::kNone;
    tripped_ = stale_now;
    if (tripped_) ++trips_;
    return tripped_ ? Change::kTripped : Change::kCleared;
  }

  bool tripped() const { return tripped_; }  // as of the last check()
  bool ever_fed() const { return fed_; }
  double age(double now) const { return fed_ ? now - last_ : 0.0; }  // [s] since the last sample
  double timeout_s() const { return timeout_s_; }
  int trips() const { return trips_; }

 private:
  double timeout_s_;
  double last_ = 0.0;
  bool fed_ = false;
  bool tripped_ = false;
  int trips_ = 0;
};

}  // namespace rovsim
