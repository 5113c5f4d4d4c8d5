#include "monitor/record_progress.h"

#include <algorithm>

namespace rovsim {

RecordProgress::RecordProgress(int topic_count, double report_every_s)
    : newest_(static_cast<std::size_t>(topic_count), -1.0), report_every_s_(report_every_s) {}

void RecordProgress::arrived(int topic, double sim_time) {
  double& newest = newest_[static_cast<std::size_t>(topic)];
  newest = std::max(newest, sim_time);
}

double RecordProgress::complete_up_to() const {
  double oldest = -1.0;
  for (double t : newest_) {
    if (t >= 0.0 && (oldest < 0.0 || t < oldest)) oldest = t;
  }
  return std::max(oldest, 0.0);
}

bool RecordProgress::report_due(bool ready) {
  const double progress = complete_up_to();
  const bool due = (ready && !reported_ready_) || last_reported_ < 0.0 ||
                   progress >= last_reported_ + report_every_s_;
  if (!due) return false;
  reported_ready_ = reported_ready_ || ready;
  last_reported_ = progress;
  return true;
}

}  // namespace rovsim
