#include "monitor/topic_activity.h"

#include <stdexcept>

namespace rovsim {

TopicActivityTracker::TopicActivityTracker(std::vector<TopicActivity> topics, double window_s)
    : topics_(std::move(topics)),
      last_arrival_(topics_.size()),
      window_(
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(window_s))) {
  if (!(window_s > 0.0)) {
    throw std::invalid_argument("TopicActivityTracker: window_s must be > 0, got " +
                                std::to_string(window_s));
  }
}

void TopicActivityTracker::arrived(std::size_t index, Clock::time_point now) {
  ++topics_.at(index).samples;
  last_arrival_[index] = now;
}

std::vector<TopicActivity> TopicActivityTracker::activity(Clock::time_point now) {
  // Keep the newest point at least one window old, so that the rate spans a whole window.
  while (history_.size() >= 2 && now - history_[1].time >= window_) history_.pop_front();
  std::vector<TopicActivity> out = topics_;
  for (std::size_t i = 0; i < out.size(); ++i) {
    TopicActivity& t = out[i];
    t.age_s = t.samples == 0 ? -1.0 : std::chrono::duration<double>(now - last_arrival_[i]).count();
    if (!history_.empty()) {
      const double span_s = std::chrono::duration<double>(now - history_.front().time).count();
      if (span_s > 0.0) t.rate_hz = (t.samples - history_.front().samples[i]) / span_s;
    }
  }
  Point point{now, {}};
  for (const auto& t : topics_) point.samples.push_back(t.samples);
  history_.push_back(std::move(point));
  return out;
}

}  // namespace rovsim
