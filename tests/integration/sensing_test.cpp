// The sensed loop (issue 21, domains 31-34): rov_sensors and rov_navigator with the controller
// on the estimate (config/paper-sensed) in rov_sim, lockstep: two runs record the same samples
// from t = 0, the filter is consistent on a long run (its time-averaged NEES inside the bound on
// the mean), and each sensor fault injected live shows in the navigation error.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/integration/inject_test_support.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper-sensed";
const char* kTopics[] = {"state", "wrench_cmd", "thrust_cmd", "controller_status", "dvl",
                         "depth", "ahrs",       "usbl",       "nav_state"};
constexpr double kDegToRad = M_PI / 180.0;

int start_sim(ProcessGroup& group, const std::string& domain, const std::string& dir,
              double duration_s) {
  return group.start(binary("rov_sim"),
                     {"--scenario", kScenario, "--domain", domain, "--clock", "lockstep", "--out",
                      dir, "--duration", std::to_string(duration_s), "--timeout", "90", "--fresh"},
                     dir + "/rov_sim.log");
}

void run_sim(const std::string& domain, const std::string& dir, double duration_s) {
  ProcessGroup group;
  const int sim = start_sim(group, domain, dir, duration_s);
  const ExitStatus status = group.wait(sim, 120.0);
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(dir + "/rov_sim.log");
}

// Proves lockstep stays deterministic with the sensors and the navigator in the loop (and the
// controller on the estimate): two 12 s runs record bit-identical states, commands, sensor
// samples and estimates from t = 0 (wall-clock column aside; the recorder is ready only once
// nav_state is matched too). 12 s: past 10 s, where the DVL gets bottom lock below 2 m.
TEST(SensingTest, LockstepWithSensorsIsDeterministic) {
  const std::string a = fresh_dir("sensing_deterministic_a");
  const std::string b = fresh_dir("sensing_deterministic_b");
  run_sim("31", a, 12.0);
  run_sim("32", b, 12.0);
  for (const char* topic : kTopics) {
    const std::string left = without_wall_clock(read_file(a + "/csv/" + topic + ".csv"));
    const std::string right = without_wall_clock(read_file(b + "/csv/" + topic + ".csv"));
    EXPECT_GT(left.size(), 500u) << topic;
    EXPECT_TRUE(left == right) << topic << " differs between " << a << " and " << b;
  }
  const nlohmann::json summary = nlohmann::json::parse(read_file(a + "/summary.json"));
  const nlohmann::json& nav = summary.at("navigation");
  std::printf(
      "navigation: %llu estimates, position RMS %.4f m, mean NEES %.2f, inside 95 %% "
      "%.3f, above %.3f\n",
      nav.at("samples").get<unsigned long long>(), nav.at("position_rms_m").get<double>(),
      nav.at("mean_nees").get<double>(), nav.at("nees_inside_95").get<double>(),
      nav.at("nees_above_95").get<double>());
  EXPECT_GT(nav.at("samples").get<int>(), 2000);
}

// Proves the filter is consistent on the real closed loop (issue 21 item 7c): on a 60 s
// lockstep run of config/paper-sensed (the spiral, medium disturbance, the controller on the
// estimate; every estimate from the first running state, 12 000 of them), the time-averaged
// NEES of the 12 states [η, ν] is inside its two-sided 95 % bound on the mean, with the
// correlation of successive estimates accounted for (monitor/navigation_error.h: batch means of
// 1 s give τ, n_eff = n / τ, bound [χ²_{12 n_eff}(0.025), χ²_{12 n_eff}(0.975)] / n_eff; about
// 12 ± 2 here). Overconfident (above) and conservative (below) both fail.
TEST(SensingTest, FilterIsConsistentOnALongLockstepRun) {
  const std::string dir = fresh_dir("sensing_consistency");
  run_sim("34", dir, 60.0);
  const nlohmann::json nav =
      nlohmann::json::parse(read_file(dir + "/summary.json")).at("navigation");
  const double mean = nav.at("mean_nees").get<double>();
  const double low = nav.at("mean_nees_95").at(0).get<double>();
  const double high = nav.at("mean_nees_95").at(1).get<double>();
  std::printf(
      "60 s: %llu estimates, mean NEES %.2f, bound [%.2f, %.2f] (tau %.0f samples, n_eff %.1f); "
      "per sample inside 95 %% %.3f, above %.3f; position RMS %.3f m\n",
      nav.at("samples").get<unsigned long long>(), mean, low, high,
      nav.at("nees_correlation_samples").get<double>(),
      nav.at("nees_effective_samples").get<double>(), nav.at("nees_inside_95").get<double>(),
      nav.at("nees_above_95").get<double>(), nav.at("position_rms_m").get<double>());
  EXPECT_GT(nav.at("samples").get<int>(), 11000);
  EXPECT_GE(mean, low);
  EXPECT_LE(mean, high);
}

// The sim time at which rov_sensors applied the command whose log line matches `what`.
double applied_at(const std::string& log, const std::string& what) {
  const std::regex line("t = ([0-9.]+) s: command [0-9]+: " + what);
  std::smatch m;
  if (!std::regex_search(log, m, line)) return -1.0;
  return std::stod(m[1].str());
}

// Proves each sensor fault, injected live with rov_inject while the lockstep loop runs, shows in
// the navigation error (estimate against the true state, from the record). The three commands
// are sent at once, each for a sim time of its own (--at): DVL dropout for 4 s at 100 s, depth
// bias +1 m at 140 s, heading jump +20° at 180 s (late enough that all three are delivered
// before, at rov_sim's ~35× real time). The scenario is config/paper-sensed with the DVL's
// bottom lock off, so that it is valid all along the 220 s dive.
// - DVL dropout: every DVL sample measured in it is lost, and the filter's σ_u grows to more than
//   twice what it was when the dropout began;
// - depth bias: the estimated depth moves off the true one by more than 0.5 m (the filter trusts
//   the 1.5 cm depth sensor over the ~0.1 m USBL);
// - heading jump: the heading estimate moves off the true one by more than 10°.
TEST(SensingTest, EachSensorFaultShowsInTheNavigationError) {
  const std::string dir = fresh_dir("sensing_faults");
  const std::string scenario = dir + "/scenario";
  std::filesystem::copy(kScenario, scenario);
  const std::string sensors = read_file(scenario + "/sensors.yaml");
  const std::string locked = "    enabled: true";
  ASSERT_NE(sensors.find(locked), std::string::npos);
  std::string unlocked = sensors;
  unlocked.replace(sensors.find(locked), locked.size(), "    enabled: false");
  std::ofstream(scenario + "/sensors.yaml") << unlocked;

  ProcessGroup group;
  const int sim = group.start(binary("rov_sim"),
                              {"--scenario", scenario, "--domain", "33", "--clock", "lockstep",
                               "--out", dir, "--duration", "220", "--timeout", "90", "--fresh"},
                              dir + "/rov_sim.log");
  const std::string log_path = dir + "/rov_sim.log";
  auto inject = [&](const std::vector<std::string>& words) {
    std::vector<std::string> args = {"--domain", "33"};
    args.insert(args.end(), words.begin(), words.end());
    std::string output;
    const ExitStatus s = run_to_exit(binary("rov_inject"), args, output, 30.0);
    EXPECT_TRUE(s.exited && s.code == 0) << output;
  };
  inject({"sensor", "dvl_dropout", "4", "--at", "100"});
  inject({"sensor", "depth_bias", "1.0", "--at", "140"});
  inject({"sensor", "heading_jump", "20", "--at", "180"});
  const ExitStatus status = group.wait(sim, 120.0);
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(log_path);

  const std::string log = read_file(log_path);
  const double t_dvl = applied_at(log, "DVL dropout");
  const double t_depth = applied_at(log, "depth bias step");
  const double t_heading = applied_at(log, "heading jump");
  ASSERT_NEAR(t_dvl, 100.0, 0.01) << log;
  ASSERT_NEAR(t_depth, 140.0, 0.01) << log;
  ASSERT_NEAR(t_heading, 180.0, 0.01) << log;

  const CsvTable state = CsvTable::read(dir + "/csv/state.csv");
  const CsvTable nav = CsvTable::read(dir + "/csv/nav_state.csv");
  const CsvTable dvl = CsvTable::read(dir + "/csv/dvl.csv");
  ASSERT_GT(nav.rows(), 1000u);
  std::map<long long, std::size_t> truth;
  for (std::size_t i = 0; i < state.rows(); ++i) {
    truth[std::llround(state.number(i, "sim_time") * 1e9)] = i;
  }
  // DVL: lost inside the window, and σ_u grown.
  int lost = 0;
  for (std::size_t i = 0; i < dvl.rows(); ++i) {
    const double t = dvl.number(i, "measurement_time");
    if (t >= t_dvl && t < t_dvl + 4.0) {
      EXPECT_EQ(dvl.number(i, "valid"), 0.0) << "t = " << t;
      ++lost;
    }
  }
  EXPECT_GE(lost, 30);  // 8 Hz × 4 s
  double sigma_u_before = 0.0, sigma_u_max = 0.0;
  double max_depth_error_before = 0.0, max_depth_error_after = 0.0;
  double max_heading_error_before = 0.0, max_heading_error_after = 0.0;
  for (std::size_t i = 0; i < nav.rows(); ++i) {
    const double t = nav.number(i, "sim_time");
    const auto it = truth.find(std::llround(t * 1e9));
    if (it == truth.end() || nav.number(i, "initialized") != 1.0) continue;
    const std::size_t row = it->second;
    if (std::abs(t - t_dvl) < 0.003) sigma_u_before = nav.number(i, "sigma_u");
    if (t > t_dvl && t < t_dvl + 4.0) sigma_u_max = std::max(sigma_u_max, nav.number(i, "sigma_u"));
    const double depth_error = std::abs(nav.number(i, "z") - state.number(row, "z"));
    if (t > 60.0 && t < t_depth)
      max_depth_error_before = std::max(max_depth_error_before, depth_error);
    if (t > t_depth && t < t_heading)
      max_depth_error_after = std::max(max_depth_error_after, depth_error);
    const double heading_error =
        std::abs(std::remainder(nav.number(i, "psi") - state.number(row, "psi"), 2.0 * M_PI));
    if (t > 60.0 && t < t_heading) {
      max_heading_error_before = std::max(max_heading_error_before, heading_error);
    }
    if (t > t_heading) max_heading_error_after = std::max(max_heading_error_after, heading_error);
  }
  std::printf(
      "DVL dropout at %.2f s: σ_u %.4f → %.4f m/s; depth bias at %.2f s: |z error| %.3f → "
      "%.3f m; heading jump at %.2f s: |ψ error| %.1f → %.1f deg\n",
      t_dvl, sigma_u_before, sigma_u_max, t_depth, max_depth_error_before, max_depth_error_after,
      t_heading, max_heading_error_before / kDegToRad, max_heading_error_after / kDegToRad);
  EXPECT_GT(sigma_u_before, 0.0);
  EXPECT_GT(sigma_u_max, 2.0 * sigma_u_before);
  EXPECT_LT(max_depth_error_before, 0.2);
  EXPECT_GT(max_depth_error_after, 0.5);
  EXPECT_GT(max_heading_error_after, 10.0 * kDegToRad);
}

}  // namespace
}  // namespace rovsim::testing
