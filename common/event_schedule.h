// A scenario's events in sim time (issue 19 item 6, "Campaigns"): commands that the node owning
// them applies at fixed sim times, so that a run with faults and steering at chosen moments is
// as deterministic as one without. No DDS, no clock: the node passes the sim time of each sample.
//
//   An event (at_s, command) is due at the first sample whose sim time t satisfies
//   t >= at_s − kTolerance_s (kTolerance_s = 1 ns absorbs the rounding of t = k · period, so an
//   event at 5 s lands on the sample at 5 s and not one period later). Each event is handed out
//   exactly once; events due at the same sample come in order of at_s, and those with equal at_s
//   in the order they were given (a stable sort). A first sample later than some at_s (a node
//   that joins late) gets every event already due, in that order.
//
// The same class serves both clocks: in lockstep the node calls take_due() with the sim time of
// each state it answers, in real time with the latest sim time the plant published.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rovsim {

template <typename Command>
class EventSchedule {
 public:
  struct Event {
    double at_s = 0.0;  // [s] sim time, finite, >= 0
    Command command;
    std::string text;  // the command as written, for the node's log
  };

  static constexpr double kTolerance_s = 1e-9;  // [s] see the header comment

  EventSchedule() = default;
  // Throws std::invalid_argument naming the event (its index as given) if an at_s is not finite
  // or negative. The events are sorted by at_s, stably.
  explicit EventSchedule(std::vector<Event> events) : events_(std::move(events)) {
    for (std::size_t i = 0; i < events_.size(); ++i) {
      const double at = events_[i].at_s;
      if (!std::isfinite(at) || at < 0.0) {
        throw std::invalid_argument("event " + std::to_string(i) + ": at_s = " +
                                    std::to_string(at) + " is not a finite time >= 0");
      }
    }
    std::stable_sort(events_.begin(), events_.end(),
                     [](const Event& a, const Event& b) { return a.at_s < b.at_s; });
  }

  // The next event due at sim time t, or nullptr; call until nullptr for all of them. Each event
  // is returned once; nothing allocates.
  const Event* take_due(double t) {
    if (next_ == events_.size() || t < events_[next_].at_s - kTolerance_s) return nullptr;
    return &events_[next_++];
  }

  bool empty() const { return events_.empty(); }
  std::size_t size() const { return events_.size(); }
  std::size_t applied() const { return next_; }                 // events handed out so far
  const std::vector<Event>& events() const { return events_; }  // sorted

 private:
  std::vector<Event> events_;
  std::size_t next_ = 0;
};

}  // namespace rovsim
