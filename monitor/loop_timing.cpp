#include "monitor/loop_timing.h"

#include <algorithm>

namespace rovsim {

namespace {

double latency_ms(std::int64_t state_ns, std::int64_t answer_ns) {
  return static_cast<double>(answer_ns - state_ns) * 1e-6;
}

}  // namespace

void LoopTiming::add_state(std::uint64_t seq, std::int64_t published_ns, bool on_time) {
  ++states_added_;
  if (on_time) ++on_time_;
  newest_ = any_state_ ? std::max(newest_, seq) : seq;
  any_state_ = true;
  if (seq >= oldest_kept()) states_[seq % kMatchWindow] = {seq, published_ns, true};
  const auto first =
      std::lower_bound(waiting_answers_.begin(), waiting_answers_.end(), seq,
                       [](const Answer& a, std::uint64_t s) { return a.state_seq < s; });
  auto last = first;
  for (; last != waiting_answers_.end() && last->state_seq == seq; ++last) {
    latencies_ms_.add(latency_ms(published_ns, last->published_ns));
  }
  waiting_answers_.erase(first, last);
  prune();
}

void LoopTiming::add_answer(std::uint64_t state_seq, std::int64_t published_ns) {
  const State& state = states_[state_seq % kMatchWindow];
  if (any_state_ && state_seq >= oldest_kept() && state.kept && state.seq == state_seq) {
    latencies_ms_.add(latency_ms(state.published_ns, published_ns));
  } else {
    const auto at =
        std::upper_bound(waiting_answers_.begin(), waiting_answers_.end(), state_seq,
                         [](std::uint64_t s, const Answer& a) { return s < a.state_seq; });
    waiting_answers_.insert(at, Answer{state_seq, published_ns});
    prune();
  }
}

void LoopTiming::prune() {
  if (any_state_) {
    const std::uint64_t oldest = oldest_kept();
    const auto stale =
        std::lower_bound(waiting_answers_.begin(), waiting_answers_.end(), oldest,
                         [](const Answer& a, std::uint64_t s) { return a.state_seq < s; });
    waiting_answers_.erase(waiting_answers_.begin(), stale);
  }
  if (waiting_answers_.size() > kMatchWindow) {
    waiting_answers_.erase(waiting_answers_.begin(),
                           waiting_answers_.end() - static_cast<std::ptrdiff_t>(kMatchWindow));
  }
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
