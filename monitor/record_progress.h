// How far a recording is complete, for the lockstep plant's RecorderGate
// (rovsim/recorder_progress).
//
// Each recorded topic's newest sim time is tracked; the record is complete up to the oldest of
// them (topics that have not published yet do not count: a run may lack one). A report is due
// when the recorder becomes ready, or when the record has grown by report_every_s of sim time
// since the last report — so the plant hears a few times per sim second, not per sample.
#pragma once

#include <vector>

namespace rovsim {

class RecordProgress {
 public:
  RecordProgress(int topic_count, double report_every_s);

  void arrived(int topic, double sim_time);
  // Sim time up to which every topic that has published has arrived.
  double complete_up_to() const;

  // True when a report should go out now for (complete_up_to(), ready); remembers it as sent.
  bool report_due(bool ready);

 private:
  std::vector<double> newest_;  // < 0: nothing yet
  double report_every_s_;
  double last_reported_ = -1.0;
  bool reported_ready_ = false;
};

}  // namespace rovsim
