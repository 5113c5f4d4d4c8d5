// Per-topic sample counts, rates and ages for the live view. Times are passed in (steady clock
// of the caller), nothing here reads a clock.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace rovsim {

struct TopicActivity {
  std::string name;
  std::uint64_t samples = 0;
  double rate_hz = 0.0;  // over the last TopicActivityTracker window
  double age_s = -1.0;   // since the last sample; < 0: never seen
  // A periodic topic is stale when nothing arrived for longer than this [s]; <= 0 marks an
  // event topic (commands), which is never stale: silence is normal there.
  double stale_after_s = 1.0;
  // Writers heard on the topic (the recorder tells them apart by GUID); more than one on a loop
  // topic is a second writer (a rogue, or a process started twice): the loop hears only the
  // first (common/topic_endpoints.h).
  int writers = 0;

  bool stale() const { return stale_after_s > 0.0 && (age_s < 0.0 || age_s > stale_after_s); }
};

class TopicActivityTracker {
 public:
  using Clock = std::chrono::steady_clock;

  // `topics` gives each topic's name and stale_after_s; rates are averaged over window_s.
  explicit TopicActivityTracker(std::vector<TopicActivity> topics, double window_s = 1.0);

  // A sample of topic `index` arrived at `now`.
  void arrived(std::size_t index, Clock::time_point now);
  // Every topic as of `now`. Each call is a point of the rate window, so call it at the display
  // rate: the rate is the samples counted since the oldest call within window_s.
  std::vector<TopicActivity> activity(Clock::time_point now);

 private:
  struct Point {
    Clock::time_point time;
    std::vector<std::uint64_t> samples;
  };
  std::vector<TopicActivity> topics_;
  std::vector<Clock::time_point> last_arrival_;
  Clock::duration window_;
  std::deque<Point> history_;  // earlier activity() calls, oldest first
};

}  // namespace rovsim
