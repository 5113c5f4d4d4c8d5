// What the rov_inject integration tests share: the five processes of config/paper running on a
// private domain, rov_inject runs against them, and the monitor's CSV record read back.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tests/integration/process_group.h"
#include "tests/support/paper_spiral.h"

namespace rovsim::testing {

// One CSV file of the monitor's record (--csv DIR): a header row and numeric or text cells.
class CsvTable {
 public:
  static CsvTable read(const std::string& path);  // empty table if the file is missing

  std::size_t rows() const { return cells_.size(); }
  double number(std::size_t row, const std::string& column) const;
  const std::string& text(std::size_t row, const std::string& column) const;
  bool has(const std::string& column) const { return columns_.count(column) > 0; }

 private:
  std::size_t index(const std::string& column) const;
  std::map<std::string, std::size_t> columns_;
  std::vector<std::vector<std::string>> cells_;
};

// Relative tracking error (DESIGN.md §6) per sample of a record, in sim-time order.
struct TrackingRecord {
  std::vector<double> t;
  std::vector<double> worst_pct;  // max over x, y, z of |relative error|
  // Largest |relative error| over samples with from <= t <= to.
  double max_pct(double from, double to) const;
  // The last sample time >= from at which |relative error| > band_pct (from if none): after it
  // the error stays inside the band to the end of the record.
  double last_outside(double from, double band_pct) const;
  double end() const { return t.empty() ? 0.0 : t.back(); }
};
// Computed from the plant's own pose (state.csv) against the paper's spiral written out again
// in tests/support/paper_spiral.h, not from the controller's error: 100 · e_i / A_i for x, y, z,
// A_i = max |η_d,i| up to the record's last sim time.
TrackingRecord spiral_tracking_record(const CsvTable& state);
// The same against a scaled spiral (a scenario's own reference).
TrackingRecord spiral_tracking_record(const CsvTable& state, const SpiralShape& shape);

// Largest |f_i| the plant delivered (state.csv f1..fN), whatever was commanded.
double peak_delivered_thrust(const CsvTable& state);
// How many thrust columns f1, f2, … a record has.
int thrust_columns(const CsvTable& table);

// Largest |f_i,k − f_i,k−1| over thrust_cmd samples (in sim-time order) with from < t <= to.
double largest_thrust_step(const CsvTable& thrust, double from, double to);

struct LoopOptions {
  int domain = 0;
  std::string clock = "realtime";
  double duration_s = 30.0;  // monitor --duration; 0: until stopped
  bool monitor = true;
  bool data_sharing = false;  // --data-sharing on every process, the clock and rov_inject
};

// The five processes of config/paper on their own domain, logs and the record in `dir`.
class LiveLoop {
 public:
  LiveLoop(const std::string& name, const LoopOptions& options);
  ~LiveLoop();

  // Waits until the plant's sim time reaches t (a DDS reader in this process); false on the
  // wall-clock timeout.
  bool wait_for_sim_time(double t, double timeout_s);
  // The plant's latest sim time seen by that reader (0 before it runs).
  double sim_time() const;
  // rov_inject --domain D ARGS…, to completion; its output in `output`.
  ExitStatus inject(const std::vector<std::string>& args, std::string& output) const;
  // SIGKILL to one of the loop's processes ("plant", "allocator", …), waited for.
  void kill(const std::string& process);
  // Starts it again with its same command line; its output goes to log(process + ".restarted").
  void restart(const std::string& process);
  // Waits for the monitor to reach its duration and stops every process. Returns the
  // monitor's exit status.
  ExitStatus finish(double timeout_s);
  // Waits (up to timeout_s of wall time) until the plant's sim time reaches t, then stops the
  // monitor with SIGINT, as Ctrl-C would (it writes its record and summary and exits 0), and
  // every other process. Returns the monitor's exit status. For a run whose end depends on
  // when something happened in it: the monitor's --duration is then only an upper bound.
  ExitStatus finish_at(double t, double timeout_s);

  const std::string& dir() const { return dir_; }
  std::string log(const std::string& process) const;  // "plant", "controller", …
  int domain() const { return options_.domain; }
  CsvTable csv(const std::string& topic) const {
    return CsvTable::read(dir_ + "/csv/" + topic + ".csv");
  }

 private:
  struct Clock;    // the sim-time reader (DDS), defined in the .cpp
  struct Member {  // one of the loop's processes, as started
    std::string binary;
    std::vector<std::string> args;
    int index = -1;  // in group_
  };
  void start(const std::string& process, const std::vector<std::string>& args,
             const std::string& log);
  LoopOptions options_;
  std::string dir_;
  ProcessGroup group_;
  std::map<std::string, Member> members_;
  int monitor_ = -1;
  std::unique_ptr<Clock> clock_;
};

// "applied at t = 12.345 s" in rov_inject's output → 12.345; < 0 if absent.
double applied_time(const std::string& inject_output);

// ---- the same events at an exact sim time, in lockstep (scheduled events, issue 19 item 6) ----

// A copy of config/paper in a fresh folder `name`, with the empty `schedule: []` of
// disturbance.yaml and of controller.yaml replaced by the given YAML flow lists ("[]": none),
// e.g. "[{at_s: 14, command: \"force 3000 0 0 --for 5\"}]". Returns the folder.
std::string scheduled_scenario(const std::string& name, const std::string& disturbance_schedule,
                               const std::string& controller_schedule = "[]");
// rov_sim hosting the five of `scenario` in lockstep on `domain` for duration_s of sim time,
// waited for: its record in out/csv, its log in out/rov_sim.log. Returns its exit status.
ExitStatus run_lockstep_sim(const std::string& scenario, int domain, const std::string& out,
                            double duration_s);

}  // namespace rovsim::testing
