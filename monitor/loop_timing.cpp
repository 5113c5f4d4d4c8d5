#include "monitor/loop_timing.h"

namespace rovsim {

namespace {

double latency_ms(std::int64_t state_ns, std::int64_t answer_ns) {
  return static_cast<double>(answer_ns - state_ns) * 1e-6;
}

}  // namespace

void LoopTiming::add_state(std::uint64_t seq, std::int64_t published_ns, bool on_time) {
  ++states_added_;
  if (on_time) ++on_time_;
  states_[seq] = published_ns;
  const auto [first, last] = waiting_answers_.equal_range(seq);
  for (auto it = first; it != last; ++it) latencies_ms_.add(latency_ms(published_ns, it->second));
  waiting_answers_.erase(first, last);
  prune();
}

void LoopTiming::add_answer(std::uint64_t state_seq, std::int64_t published_ns) {
  const auto state = states_.find(state_seq);
  if (state != states_.end()) {
    latencies_ms_.add(latency_ms(state->second, published_ns));
  } else {
    waiting_answers_.emplace(state_seq, published_ns);
    prune();
  }
}

void LoopTiming::prune() {
  if (states_.empty()) {
    while (waiting_answers_.size() > kMatchWindow) waiting_answers_.erase(waiting_answers_.begin());
    return;
  }
  const std::uint64_t newest = states_.rbegin()->first;
  const std::uint64_t oldest_kept = newest >= kMatchWindow ? newest - kMatchWindow + 1 : 0;
  states_.erase(states_.begin(), states_.lower_bound(oldest_kept));
  waiting_answers_.erase(waiting_answers_.begin(), waiting_answers_.lower_bound(oldest_kept));
  while (waiting_answers_.size() > kMatchWindow) waiting_answers_.erase(waiting_answers_.begin());
}

LoopTimingSummary LoopTiming::summary() const {
  LoopTimingSummary s;
  s.matched = latencies_ms_.count();
  s.states = states_added_;
  s.on_time_steps = on_time_;
  if (states_added_ > 0) {
    s.on_time_fraction = static_cast<double>(on_time_) / static_cast<double>(states_added_);
  }
  s.latency_p50_ms = latencies_ms_.percentile(50.0);
  s.latency_p99_ms = latencies_ms_.percentile(99.0);
  s.latency_max_ms = latencies_ms_.max();
  return s;
}

}  // namespace rovsim
