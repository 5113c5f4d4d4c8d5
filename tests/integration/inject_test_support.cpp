#include "tests/integration/inject_test_support.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "common/latest.h"
#include "common/topic_endpoints.h"
#include "tests/support/paper_spiral.h"

namespace rovsim::testing {

namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  return out;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path) {
  CsvTable table;
  std::stringstream in(read_file(path));
  std::string line;
  if (!std::getline(in, line)) return table;
  const std::vector<std::string> header = split(line);
  for (std::size_t i = 0; i < header.size(); ++i) table.columns_[header[i]] = i;
  while (std::getline(in, line)) {
    std::vector<std::string> row = split(line);
    if (row.size() == header.size()) table.cells_.push_back(std::move(row));
  }
  return table;
}

std::size_t CsvTable::index(const std::string& column) const {
  const auto it = columns_.find(column);
  if (it == columns_.end()) throw std::runtime_error("no column " + column);
  return it->second;
}

double CsvTable::number(std::size_t row, const std::string& column) const {
  return std::strtod(cells_.at(row).at(index(column)).c_str(), nullptr);
}

const std::string& CsvTable::text(std::size_t row, const std::string& column) const {
  return cells_.at(row).at(index(column));
}

namespace {

// Row indices of `table` in sim-time order (real time may deliver a repeat out of order).
std::vector<std::size_t> by_sim_time(const CsvTable& table) {
  std::vector<std::size_t> order(table.rows());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return table.number(a, "sim_time") < table.number(b, "sim_time");
  });
  return order;
}

}  // namespace

TrackingRecord spiral_tracking_record(const CsvTable& state) {
  return spiral_tracking_record(state, SpiralShape{});
}

TrackingRecord spiral_tracking_record(const CsvTable& state, const SpiralShape& shape) {
  const std::vector<std::size_t> order = by_sim_time(state);
  const double end = order.empty() ? 0.0 : state.number(order.back(), "sim_time");
  const std::array<double, 3> amplitude = spiral_amplitudes(end, shape);
  const char* position[] = {"x", "y", "z"};
  TrackingRecord record;
  for (std::size_t r : order) {
    const double t = state.number(r, "sim_time");
    const std::array<double, 3> desired = spiral_position(t, shape);
    double worst = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double error = state.number(r, position[i]) - desired[i];
      worst = std::max(worst, std::abs(100.0 * error / amplitude[i]));
    }
    record.t.push_back(t);
    record.worst_pct.push_back(worst);
  }
  return record;
}

int thrust_columns(const CsvTable& table) {
  int n = 0;
  while (table.has("f" + std::to_string(n + 1))) ++n;
  return n;
}

double peak_delivered_thrust(const CsvTable& state) {
  double peak = 0.0;
  const int thrusters = thrust_columns(state);
  for (std::size_t r = 0; r < state.rows(); ++r) {
    for (int i = 1; i <= thrusters; ++i) {
      peak = std::max(peak, std::abs(state.number(r, "f" + std::to_string(i))));
    }
  }
  return peak;
}

double TrackingRecord::max_pct(double from, double to) const {
  double worst = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] >= from && t[k] <= to) worst = std::max(worst, worst_pct[k]);
  }
  return worst;
}

double TrackingRecord::last_outside(double from, double band_pct) const {
  double last = from;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] >= from && worst_pct[k] > band_pct) last = t[k];
  }
  return last;
}

double largest_thrust_step(const CsvTable& thrust, double from, double to) {
  const std::vector<std::size_t> order = by_sim_time(thrust);
  double worst = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const double t = thrust.number(order[k], "sim_time");
    if (t <= from || t > to) continue;
    for (int i = 1; i <= 8; ++i) {
      const std::string f = "f" + std::to_string(i);
      worst =
          std::max(worst, std::abs(thrust.number(order[k], f) - thrust.number(order[k - 1], f)));
    }
  }
  return worst;
}

struct LiveLoop::Clock {
  Clock(int domain, bool data_sharing)
      : participant(settings(domain, data_sharing), "inject_test_clock") {}
  static DdsSettings settings(int domain, bool data_sharing) {
    DdsSettings s;
    s.domain_id = domain;
    s.data_sharing = data_sharing;
    return s;
  }
  DdsParticipant participant;
  Latest<double> sim_time;
  TopicReader<msg::VehicleStatePubSubType> states{participant, topics::kState, TopicQos::kLoop,
                                                  [this](const msg::VehicleState& s) {
                                                    if (s.running()) sim_time.set(s.sim_time());
                                                  }};
};

LiveLoop::LiveLoop(const std::string& name, const LoopOptions& options)
    : options_(options), dir_(fresh_dir(name)) {
  const std::string domain = std::to_string(options.domain);
  std::vector<std::string> common = {"--domain", domain, "--clock", options.clock};
  if (options.data_sharing) common.push_back("--data-sharing");
  auto with = [&](const std::string& config, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"--config", kScenario + config + ".yaml"};
    args.insert(args.end(), common.begin(), common.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  clock_ = std::make_unique<Clock>(options.domain, options.data_sharing);
  std::vector<std::string> plant_args = with("plant");
  if (!options.monitor) {  // no recorder for a lockstep plant to wait for
    plant_args[1] = scenario_copy(dir_, "plant", "lockstep", "{recorders: 0}");
  }
  start("plant", plant_args, "plant");
  start("disturbance", with("disturbance"), "disturbance");
  start("allocator", with("allocator"), "allocator");
  start("controller", with("controller"), "controller");
  if (options.monitor) {
    start("monitor",
          with("monitor", {"--duration", std::to_string(options.duration_s), "--timeout", "120",
                           "--csv", dir_ + "/csv", "--summary", dir_ + "/summary.json"}),
          "monitor");
    monitor_ = members_["monitor"].index;
  }
}

void LiveLoop::start(const std::string& process, const std::vector<std::string>& args,
                     const std::string& log) {
  Member& m = members_[process];
  m.binary = binary("rov_" + process);
  m.args = args;
  m.index = group_.start(m.binary, m.args, dir_ + "/" + log + ".log");
}

void LiveLoop::kill(const std::string& process) {
  const int index = members_.at(process).index;
  group_.signal(index, SIGKILL);
  group_.wait(index, 10.0);
}

void LiveLoop::restart(const std::string& process) {
  const Member m = members_.at(process);
  start(process, m.args, process + ".restarted");
  if (process == "monitor") monitor_ = members_[process].index;
}

LiveLoop::~LiveLoop() {
  group_.stop_all();
}

bool LiveLoop::wait_for_sim_time(double t, double timeout_s) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                             std::chrono::duration<double>(timeout_s));
  double now = 0.0;
  std::uint64_t seen = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (clock_->sim_time.get(now) && now >= t) return true;
    seen = clock_->sim_time.updates();
    clock_->sim_time.wait_beyond(
        seen, std::min(deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
  }
  return clock_->sim_time.get(now) && now >= t;
}

double LiveLoop::sim_time() const {
  double now = 0.0;
  clock_->sim_time.get(now);
  return now;
}

ExitStatus LiveLoop::inject(const std::vector<std::string>& args, std::string& output) const {
  std::vector<std::string> full = {"--domain", std::to_string(options_.domain)};
  if (options_.data_sharing) full.push_back("--data-sharing");
  full.insert(full.end(), args.begin(), args.end());
  return run_to_exit(binary("rov_inject"), full, output, 20.0);
}

ExitStatus LiveLoop::finish(double timeout_s) {
  ExitStatus status;
  if (monitor_ >= 0) status = group_.wait(monitor_, timeout_s);
  clock_.reset();
  group_.stop_all();
  return status;
}

ExitStatus LiveLoop::finish_at(double t, double timeout_s) {
  ExitStatus status;
  const bool reached = wait_for_sim_time(t, timeout_s);
  if (monitor_ >= 0) {
    if (reached) group_.stop(monitor_);
    status = group_.status(monitor_);
  }
  clock_.reset();
  group_.stop_all();
  return reached ? status : ExitStatus{};
}

std::string LiveLoop::log(const std::string& process) const {
  return read_file(dir_ + "/" + process + ".log");
}

double applied_time(const std::string& output) {
  const std::string key = "applied at t = ";
  const auto at = output.find(key);
  if (at == std::string::npos) return -1.0;
  return std::strtod(output.c_str() + at + key.size(), nullptr);
}

namespace {

// `file` of the scenario in `dir` with its `schedule: []` line replaced by `schedule`.
void set_schedule(const std::string& dir, const std::string& file, const std::string& schedule) {
  const std::string path = dir + "/" + file;
  std::string text = read_file(path);
  const std::string empty = "\nschedule: []";
  const std::size_t at = text.find(empty);
  if (at == std::string::npos) throw std::runtime_error(path + " has no empty schedule to replace");
  text.replace(at, empty.size(), "\nschedule: " + schedule);
  std::ofstream(path) << text;
}

}  // namespace

std::string scheduled_scenario(const std::string& name, const std::string& disturbance_schedule,
                               const std::string& controller_schedule) {
  const std::string dir = fresh_dir(name);
  std::filesystem::copy(
      kScenario, dir,
      std::filesystem::copy_options::overwrite_existing | std::filesystem::copy_options::recursive);
  set_schedule(dir, "disturbance.yaml", disturbance_schedule);
  set_schedule(dir, "controller.yaml", controller_schedule);
  return dir;
}

ExitStatus run_lockstep_sim(const std::string& scenario, int domain, const std::string& out,
                            double duration_s) {
  ProcessGroup group;
  const int sim = group.start(
      binary("rov_sim"),
      {"--scenario", scenario, "--clock", "lockstep", "--domain", std::to_string(domain), "--out",
       out, "--duration", std::to_string(duration_s), "--timeout", "60", "--fresh"},
      out + "/rov_sim.log");
  return group.wait(sim, 90.0);
}

}  // namespace rovsim::testing
