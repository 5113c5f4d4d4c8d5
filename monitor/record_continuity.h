// What a record says of its own completeness (issue 8): whether it starts where the run
// started, every reset of sim time (a plant that began a new run), every rewind (a restarted
// plant continuing from its checkpoint, a few states back), and every outage of a topic (a gap
// between two of its samples longer than outage_after_s: a process killed, frozen or cut off).
//
// Gaps are measured on the wall clock of the samples (source_time_ns) in real time, and on
// sim time in lockstep, where the wall clock means nothing (a frozen recorder holds the plant).
#pragma once

#include <string>
#include <vector>

namespace rovsim {

struct RecordOutage {
  int topic = 0;
  double from_sim_s = 0.0;  // sim time of the last sample before the gap
  double to_sim_s = 0.0;    // and of the first after it
  double gap_s = 0.0;       // the gap: wall seconds in real time, sim seconds in lockstep
};

struct RecordJump {
  double from_sim_s = 0.0;  // the latest sim time before
  double to_sim_s = 0.0;    // the sim time the run went on from
};

struct RecordContinuitySummary {
  double starts_at_s = -1.0;  // sim time of the first state recorded; < 0: none
  bool starts_late = false;   // starts_at_s beyond late_start_after_s: the beginning is missing
  std::vector<RecordJump> resets;   // sim time went back by more than reset_after_s
  std::vector<RecordJump> rewinds;  // went back by less: a resumed plant replaying a few states
  std::vector<RecordOutage> outages;
};

class RecordContinuity {
 public:
  // `state_topic`: which topic index carries the plant's state (its sim time is the run's).
  RecordContinuity(int topics, int state_topic, double outage_after_s, double late_start_after_s,
                   double reset_after_s);

  // A sample of `topic` in the run, at sim time `sim_s`, published at wall time `wall_s`.
  void add(int topic, double sim_s, double wall_s, bool lockstep);

  const RecordContinuitySummary& summary() const { return summary_; }

 private:
  struct Last {
    bool seen = false;
    double sim_s = 0.0;
    double wall_s = 0.0;
  };
  int state_topic_;
  double outage_after_s_;
  double late_start_after_s_;
  double reset_after_s_;
  std::vector<Last> last_;
  RecordContinuitySummary summary_;
};

}  // namespace rovsim
