// A channel's rate cap, a token bucket: on average at most max_hz messages a second (the
// caller's clock, [s]), with bursts of up to max_hz · burst_s (at least one) let through, so
// that a source just below the cap is never thinned by delivery jitter. Above the cap the
// surplus is dropped, never delayed. max_hz <= 0 admits every message.
#pragma once

#include <algorithm>

namespace rovsim::foxglove {

class RateCap {
 public:
  RateCap(double max_hz, double burst_s)
      : rate_hz_(max_hz), capacity_(std::max(1.0, max_hz * burst_s)), tokens_(capacity_) {}
  bool admit(double now_s) {
    if (rate_hz_ <= 0.0) return true;
    if (has_last_) tokens_ = std::min(capacity_, tokens_ + (now_s - last_s_) * rate_hz_);
    has_last_ = true;
    last_s_ = now_s;
    if (tokens_ < 1.0) return false;
    tokens_ -= 1.0;
    return true;
  }

 private:
  double rate_hz_;
  double capacity_;
  double tokens_;
  double last_s_ = 0.0;
  bool has_last_ = false;
};

}  // namespace rovsim::foxglove
