#include "monitor/record_continuity.h"

namespace rovsim {

RecordContinuity::RecordContinuity(int topics, int state_topic, double outage_after_s,
                                   double late_start_after_s, double reset_after_s)
    : state_topic_(state_topic),
      outage_after_s_(outage_after_s),
      late_start_after_s_(late_start_after_s),
      reset_after_s_(reset_after_s),
      last_(static_cast<std::size_t>(topics)) {}

void RecordContinuity::add(int topic, double sim_s, double wall_s, bool lockstep) {
  Last& last = last_[static_cast<std::size_t>(topic)];
  if (topic == state_topic_) {
    if (summary_.starts_at_s < 0.0) {
      summary_.starts_at_s = sim_s;
      summary_.starts_late = sim_s > late_start_after_s_;
    } else if (sim_s < last.sim_s) {  // the moment sim time goes back
      const RecordJump jump{last.sim_s, sim_s};
      (last.sim_s - sim_s > reset_after_s_ ? summary_.resets : summary_.rewinds).push_back(jump);
    }
  }
  if (last.seen) {
    const double gap = lockstep ? sim_s - last.sim_s : wall_s - last.wall_s;
    if (gap > outage_after_s_) summary_.outages.push_back({topic, last.sim_s, sim_s, gap});
  }
  last = {true, sim_s, wall_s};
}

}  // namespace rovsim
